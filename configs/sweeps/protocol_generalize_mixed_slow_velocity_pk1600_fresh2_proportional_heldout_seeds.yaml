# The second fresh set on generalize_mixed_slow_velocity_pk1600_proportional.yaml
# (protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional.yaml), the SNN on seeds 5-9,
# which no choice of that config saw (it was fixed on seeds 0-4). About 6 min a run, one at a time
# beside another sweep on the 2-core machine. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional_heldout_seeds --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional.yaml
grid:
  feedforward: [snn]
seeds: [5, 6, 7, 8, 9]
