# Every learner trained on one of the two smallest references of the second fresh set itself (an
# 8 deg smooth random reference, seed 24, below 0.75 Hz; 8 deg at 0.25 Hz + 4 deg at 0.37 Hz),
# 80 trials as the mix's, instead of on the mix (protocol_generalize_mixed_slow_velocity_fresh2.yaml
# is the base: the same model, tests and report). Each learner alone on the reference it was
# trained on is its floor there; against it the same learner's miss after the mix reads as part
# floor, part generalisation (as protocol_generalize_mixed_slow_velocity_insample.yaml does for
# the 0.18 Hz sine). Seeds 0-2 (the filter and ILC have no random draws). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_insample \
#     --by feedforward,phases.0.references
# and read each run on the reference it was trained on (docs/protocols.md, "A second fresh set, drawn").
base: protocol_generalize_mixed_slow_velocity_fresh2.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
  trained:
    - {phases.0.references: [{kind: smooth_random, amplitude_deg: 8.0, frequency_hz: 0.75, random_seed: 24}],
       phases.1.references: [{kind: smooth_random, amplitude_deg: 8.0, frequency_hz: 0.75, random_seed: 24}]}
    - {phases.0.references: [{kind: sum_of_sines, amplitudes_deg: [8.0, 4.0], frequencies_hz: [0.25, 0.37], phases_deg: [296.0, 76.0]}],
       phases.1.references: [{kind: sum_of_sines, amplitudes_deg: [8.0, 4.0], frequencies_hz: [0.25, 0.37], phases_deg: [296.0, 76.0]}]}
seeds: [0, 1, 2]
