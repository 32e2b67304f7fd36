# The noise-free adaptive filter of generalize_mixed_slow_velocity.yaml on the second fresh set
# (protocol_generalize_mixed_slow_velocity_fresh2.yaml is the base: the same training, tests and
# report), with and without a basis signal for the sign of the desired velocity,
# tanh(qdot_d / s) (adaptive_filter.direction_scale_rad_s). Why: on the two smallest references
# the filter alone is at about twice PD, and the PD's command beside it there has a term that steps
# with the direction of motion (the pressure loop's hold band), which Gaussians in the velocity can
# only smooth. The question is whether a learner given a signal that can hold that step learns it
# (docs/protocols.md, "What a learner alone lacks on the small references"): on the Gaussians as
# shipped (basis rbf) and on the linear channels alone (basis filters with no low-passes: the
# desired angle and velocity and a bias), where the direction signal is the only way to a step
# in the velocity. The filter draws no random numbers, so one seed. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_direction \
#     --by adaptive_filter.basis,adaptive_filter.direction_scale_rad_s --wide --markdown
base: protocol_generalize_mixed_slow_velocity_fresh2.yaml
set:
  feedforward: adaptive_filter
  adaptive_filter.filter_time_constants_ms: []
grid:
  adaptive_filter.basis: [rbf, filters]
  adaptive_filter.direction_scale_rad_s: [null, 0.02, 0.005]
seeds: [0]
