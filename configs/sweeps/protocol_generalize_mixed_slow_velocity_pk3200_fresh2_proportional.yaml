# The second fresh set on generalize_mixed_slow_velocity_pk1600_proportional.yaml with twice the
# Purkinje, olive and DCN cells again (3,200 each; 4,000 granule cells as there), the SNN, seeds
# 0-4: whether the SNN alone's miss on the smallest reference (the 8 deg random one, 0.995 on the
# mean with 1,600, two seeds of five over) is its precision, which more cells buy. About 13 min a
# run, one at a time beside another sweep on the 2-core machine. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk3200_fresh2_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional.yaml
set:
  cerebellum.sizes.pk: 3200
  cerebellum.sizes.io: 3200
  cerebellum.sizes.dcn: 3200
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
