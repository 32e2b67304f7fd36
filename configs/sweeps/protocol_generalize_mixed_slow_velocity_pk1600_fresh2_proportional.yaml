# The second fresh set (protocol_generalize_mixed_slow_velocity_fresh2_proportional.yaml, the
# proportional pressure loop) with the rest of the settings of
# configs/protocols/generalize_mixed_slow_velocity_pk1600_proportional.yaml: 1,600 Purkinje, olive
# and DCN cells and the warm-up held on the reference's own first state. The SNN, seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_fresh2_proportional.yaml
set:
  cerebellum.sizes.pk: 1600
  cerebellum.sizes.io: 1600
  cerebellum.sizes.dcn: 1600
  feedforward_warmup_state: desired
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
