# protocol_generalize_mixed_slow_velocity_fresh2.yaml (the second fresh set on the shipped
# bang-bang pressure loop) with the warm-up held on the reference's own first state
# (feedforward_warmup_state: desired) instead of the previewed one, the SNN, seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_warmup --wide --markdown
# (docs/protocols.md, "The warm-up and the lead").
base: protocol_generalize_mixed_slow_velocity_fresh2.yaml
set:
  feedforward_warmup_state: desired
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
