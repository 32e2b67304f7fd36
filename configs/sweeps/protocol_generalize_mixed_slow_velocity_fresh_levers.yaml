# Three levers on what generalize_mixed_slow_velocity.yaml's SNN alone still misses, the six fresh
# held-out references (protocol_generalize_mixed_slow_velocity_fresh.yaml is the base, so the same
# references and model): twice and four times the Purkinje, olive and DCN cells (1,600 and 3,200
# each, against 800), and a longer, slower anneal (60 trials at 0.1 of the learning rates instead
# of 20 at 0.25). Each is a reading of the seed spread there: the climbing-fibre noise that the
# learning freezes into the weights, which more cells average and a lower rate shrinks.
# Measured here (docs/protocols.md, "What the dense code leaves on the slowest references"):
# pk 1,600 and 3,200 on seeds 0-4 (3,200: 584-1,127 s a run, two at once), the anneal on
# seeds 1 and 2. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh_levers \
#     --by cerebellum.sizes.pk,phases.1.trials --wide --markdown
base: protocol_generalize_mixed_slow_velocity_fresh.yaml
grid:
  lever:
    - {cerebellum.sizes.pk: 1600, cerebellum.sizes.io: 1600, cerebellum.sizes.dcn: 1600,
       recording.max_memory_mb: 9000, phases.1.trials: null, phases.1.learning_rate_scale: null}
    - {cerebellum.sizes.pk: 3200, cerebellum.sizes.io: 3200, cerebellum.sizes.dcn: 3200,
       recording.max_memory_mb: 20000, phases.1.trials: null, phases.1.learning_rate_scale: null}
    - {cerebellum.sizes.pk: null, cerebellum.sizes.io: null, cerebellum.sizes.dcn: null,
       recording.max_memory_mb: null, phases.1.trials: 60, phases.1.learning_rate_scale: 0.1}
seeds: [0, 1, 2, 3, 4]
