# protocol_generalize_mixed_slow_velocity_insample.yaml (the base) for the SNN with
# cerebellum.learning.trial_end: rest, the LTD the olive's baseline still owes applied at each
# learning trial's end (docs/model.md, after the drift balance), seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_insample_rest --wide --markdown
base: protocol_generalize_mixed_slow_velocity_insample.yaml
set:
  cerebellum.learning.trial_end: rest
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
