# protocol_generalize_mixed_slow_velocity_fresh2_proportional.yaml (the second fresh set on the
# proportional pressure loop) with the warm-up held on the reference's own first state
# (feedforward_warmup_state: desired): the settings of
# configs/protocols/generalize_mixed_slow_velocity_pk1600_proportional.yaml with the 800 cells of
# generalize_mixed_slow_velocity.yaml, the SNN, seeds 0-4 (the adaptive filter's Gaussians have
# no state to warm: it is that sweep's). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_proportional_warmup --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_fresh2_proportional.yaml
set:
  feedforward_warmup_state: desired
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
