# The main job (configs/ff_pd.yaml, every model block the same) on a pressure loop without a
# hold band: each muscle's valves open in proportion to its pressure error
# (plant.pressure_controller.kind: proportional, full opening at 5 kPa), as in the authors'
# Simulink model, whose pressure loop is a continuous PI driving a proportional spool valve
# (docs/model.md section 4, item 15), instead of the bang-bang solenoid valves with an 8 kPa
# hold band that the main job keeps. The PD, the learner and the reference are the main job's.
# docs/model.md 1.6 ("The proportional law") and docs/protocols.md ("A pressure loop without a
# hold band") give what it changes.
base: ff_pd.yaml
set:
  name: ff_pd_proportional
  plant.pressure_controller.kind: proportional
