# protocol_generalize_mixed_slow_velocity_insample.yaml (the base: every learner trained on the
# 0.18 Hz 10 deg sine itself) for the SNN with 1,600 Purkinje, olive and DCN cells, as
# generalize_mixed_slow_velocity_pk1600.yaml has them, with the default trial_end: drop and with
# rest, seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_insample_pk1600 \
#     --by cerebellum.learning.trial_end --wide --markdown
base: protocol_generalize_mixed_slow_velocity_insample.yaml
set:
  cerebellum.sizes.pk: 1600
  cerebellum.sizes.io: 1600
  cerebellum.sizes.dcn: 1600
grid:
  feedforward: [snn]
  cerebellum.learning.trial_end: [drop, rest]
seeds: [0, 1, 2, 3, 4]
