# The six more held-out references of protocol_generalize_mixed_rich_more.yaml (that sweep is the
# base: its config and its set: lines; training unchanged, the SNN with the lead preview
# generalize_mixed_rich.yaml ships with) on an arm whose valves hold each muscle's pressure within
# +-4 kPa of its set point instead of the shipped +-8 kPa, a value of ours with no source
# (plant/pressure_controller.py).
# A learner alone drives the arm through that relay open loop; part of its error off the
# reference's lines follows the band (docs/protocols.md, "The valves' hold band" and "Where the
# error of a learner alone lies"). Compare with that sweep's lead column (8 kPa). Seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_rich_more_hold_band --wide --markdown
base: protocol_generalize_mixed_rich_more.yaml
set:
  plant.pressure_controller.deadband_pa: 4.0e+3
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
