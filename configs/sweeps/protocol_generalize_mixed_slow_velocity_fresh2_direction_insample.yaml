# As protocol_generalize_mixed_slow_velocity_fresh2_direction.yaml, with the filter trained on one
# of the two smallest fresh2 references itself (the rows of
# protocol_generalize_mixed_slow_velocity_fresh2_insample.yaml), on its Gaussians (as shipped) and
# on the linear channels alone (basis filters, no low-passes: the desired angle and velocity and a
# bias), each with and without the direction signal tanh(qdot_d / 0.02 rad/s). On the linear
# basis the direction signal is the only way to a step in the velocity, so its learned weight
# reads directly as the learner's sign term (docs/protocols.md, "What a learner alone lacks on the
# small references"). One seed (the filter draws no random numbers). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_direction_insample \
#     --by adaptive_filter.basis,adaptive_filter.direction_scale_rad_s,phases.0.references
base: protocol_generalize_mixed_slow_velocity_fresh2.yaml
set:
  feedforward: adaptive_filter
  adaptive_filter.filter_time_constants_ms: []
grid:
  adaptive_filter.basis: [rbf, filters]
  adaptive_filter.direction_scale_rad_s: [null, 0.02]
  trained:
    - {phases.0.references: [{kind: smooth_random, amplitude_deg: 8.0, frequency_hz: 0.75, random_seed: 24}],
       phases.1.references: [{kind: smooth_random, amplitude_deg: 8.0, frequency_hz: 0.75, random_seed: 24}]}
    - {phases.0.references: [{kind: sum_of_sines, amplitudes_deg: [8.0, 4.0], frequencies_hz: [0.25, 0.37], phases_deg: [296.0, 76.0]}],
       phases.1.references: [{kind: sum_of_sines, amplitudes_deg: [8.0, 4.0], frequencies_hz: [0.25, 0.37], phases_deg: [296.0, 76.0]}]}
seeds: [0]
