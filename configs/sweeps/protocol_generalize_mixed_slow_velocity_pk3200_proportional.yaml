# protocol_generalize_mixed_slow_velocity_pk1600_proportional.yaml (the proportional pressure loop,
# the warm-up held on the reference's own first state, the six held-out references) with twice the
# Purkinje, olive and DCN cells again (3,200 each; 4,000 granule cells as there), the SNN, seeds
# 0-4: whether the larger model that brings the second fresh set's smallest reference under 1.0
# of PD keeps the other references where the 1,600-cell model has them. About 10 min a run, two
# at a time on the 2-core python machine. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk3200_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk1600_proportional.yaml
set:
  cerebellum.sizes.pk: 3200
  cerebellum.sizes.io: 3200
  cerebellum.sizes.dcn: 3200
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
