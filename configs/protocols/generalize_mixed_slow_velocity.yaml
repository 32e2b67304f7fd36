# generalize_mixed_rich.yaml with the velocity fibres' fields dense and narrow near zero velocity
# (cerebellum.encoding.velocity_field_scale_rad_s: 0.3, the same for the adaptive filter's
# Gaussians): the centres evenly spaced in asinh(v / 0.3 rad/s) over the same +-1.5 rad/s, not in
# v. Near 0 the 20 fibres are 0.07 rad/s apart (sigma 0.11 rad/s at rf_width 1.5) instead of 0.16
# (sigma 0.24); at 1.1 rad/s, the trained sine's peak, 0.28 apart (sigma 0.42).
# Why: a slow reference stays inside the even code's one or two central fields, where the valves'
# hold band asks for a step in the command with the sign of the velocity, which those fields can
# only smooth; there every learner alone fell short of PD (docs/protocols.md, "Velocity fields
# dense near zero"). 0.3 rad/s is about the peak velocity of the slowest trained sines (0.25 Hz at
# 15 deg: 0.41 rad/s; 0.4 Hz at 7 deg: 0.31). It was chosen over 0.1 on two pure 0.2 Hz sines,
# in runs that also tested four of this config's six held-out references; the six more and six
# fresh ones played no part in it.
# Measured (seeds 0-4, eighteen held-out references): the filter alone at or below 0.994 of PD
# on all; for the SNN alone a trade, not a fix (fewer misses on the means, more seed spread).
# Everything else is generalize_mixed_rich.yaml's; configs/sweeps/protocol_generalize_mixed_slow_velocity*.yaml
# run it on that config's six held-out references, its six more and six fresh ones.
base: generalize_mixed_rich.yaml
set:
  cerebellum.encoding.velocity_field_scale_rad_s: 0.3
  adaptive_filter.velocity_field_scale_rad_s: 0.3
