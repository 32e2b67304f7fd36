# Seven levers on what generalize_mixed_slow_velocity.yaml's SNN alone still misses, the six fresh
# held-out references (protocol_generalize_mixed_slow_velocity_fresh.yaml is the base, so the same
# references and model): twice and four times the Purkinje, olive and DCN cells (1,600 and 3,200
# each, against 800), a longer, slower anneal (60 trials at 0.1 of the learning rates instead
# of 20 at 0.25), 1,600 cells with the owed LTD applied at each learning trial's end
# (cerebellum.learning.trial_end: rest), and the olive's rates four times higher with a quarter
# of the LTD per climbing-fibre spike (nu1) and of its jump on the Purkinje cell (io_pk_mv), so
# the same mean learning signal from four times the spikes (nu0 and the drift balance unchanged),
# and three times the full-rate mixed training (180 trials before the anneal, with the default
# trial_end: drop and with rest): scripts/held_map.py finds the map at the slow references' states
# still rising when the learning stops.
# Each is a reading of the seed spread there: the climbing-fibre noise that the learning freezes
# into the weights, which more cells or more olive spikes average and a lower rate shrinks.
# Measured here (docs/protocols.md, "What the dense code leaves on the slowest references"):
# pk 1,600 and 3,200 and rest with 1,600 on seeds 0-4 (3,200: 584-1,127 s a run, two at once),
# the anneal and the olive x4 on two seeds each, the longer training on seeds 0-4 (380-533 s a run). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh_levers \
#     --by cerebellum.sizes.pk,phases.1.trials,cerebellum.learning.trial_end,cerebellum.learning.nu1,phases.0.trials \
#     --wide --markdown
base: protocol_generalize_mixed_slow_velocity_fresh.yaml
grid:
  lever:
    - {cerebellum.sizes.pk: 1600, cerebellum.sizes.io: 1600, cerebellum.sizes.dcn: 1600,
       recording.max_memory_mb: 9000, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: null, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: null}
    - {cerebellum.sizes.pk: 3200, cerebellum.sizes.io: 3200, cerebellum.sizes.dcn: 3200,
       recording.max_memory_mb: 20000, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: null, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: null}
    - {cerebellum.sizes.pk: null, cerebellum.sizes.io: null, cerebellum.sizes.dcn: null,
       recording.max_memory_mb: null, phases.1.trials: 60, phases.1.learning_rate_scale: 0.1,
       cerebellum.learning.trial_end: null, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: null}
    - {cerebellum.sizes.pk: 1600, cerebellum.sizes.io: 1600, cerebellum.sizes.dcn: 1600,
       recording.max_memory_mb: null, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: rest, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: null}
    - {cerebellum.sizes.pk: null, cerebellum.sizes.io: null, cerebellum.sizes.dcn: null,
       recording.max_memory_mb: null, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: null, cerebellum.encoding.io_baseline_rate_hz: 20.0,
       cerebellum.encoding.io_max_rate_hz: 40.0, cerebellum.learning.nu1: 3.0e-3,
       cerebellum.connectivity.io_pk_mv: 0.5, phases.0.trials: null}
    - {cerebellum.sizes.pk: null, cerebellum.sizes.io: null, cerebellum.sizes.dcn: null,
       recording.max_memory_mb: null, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: null, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: 180}
    - {cerebellum.sizes.pk: null, cerebellum.sizes.io: null, cerebellum.sizes.dcn: null,
       recording.max_memory_mb: null, phases.1.trials: null, phases.1.learning_rate_scale: null,
       cerebellum.learning.trial_end: rest, cerebellum.encoding.io_baseline_rate_hz: null,
       cerebellum.encoding.io_max_rate_hz: null, cerebellum.learning.nu1: null,
       cerebellum.connectivity.io_pk_mv: null, phases.0.trials: 180}
seeds: [0, 1, 2, 3, 4]
