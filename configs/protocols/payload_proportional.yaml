# The payload protocol (configs/protocols/payload.yaml: the same phases, PD, model and 0.125 kg
# payload) on the proportional pressure loop of configs/ff_pd_proportional.yaml, which has no
# hold band (plant.pressure_controller.kind: proportional). Why: on the main job's bang-bang
# valves the PD loop oscillates at 11 Hz with this payload, and that oscillation, 0.34 of PD's
# error, is below what any learner whose command is smooth in the reference can remove. With
# the proportional loop PD alone shows no such line up to 0.15 kg (measured on PD alone, before
# any learner ran:
#   python -m experiments.run scripts/payload_limit_cycle.yaml --set plant.pressure_controller.kind=proportional
#   PYTHONPATH=. python scripts/limit_cycle.py RUN_DIR
# ), from 0.2 kg on it does again. Ratios to PD are not comparable with payload.yaml's: PD alone is
# 1.384 deg on the nominal arm here against 1.415 (docs/protocols.md, "A pressure loop without a
# hold band"). Another learner:
#   python -m experiments.run configs/protocols/payload_proportional.yaml --set feedforward=adaptive_filter   (or ilc)
base: payload.yaml
set:
  name: payload_proportional
  plant.pressure_controller.kind: proportional
