# protocol_generalize_mixed_slow_velocity_fresh.yaml (that sweep is the base: the same held-out
# references and model) with 1,600 Purkinje, olive and DCN cells, as
# generalize_mixed_slow_velocity_pk1600.yaml has them, for the SNN, seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600_fresh --wide --markdown
base: protocol_generalize_mixed_slow_velocity_fresh.yaml
set:
  cerebellum.sizes.pk: 1600
  cerebellum.sizes.io: 1600
  cerebellum.sizes.dcn: 1600
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
