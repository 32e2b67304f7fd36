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
name: generalize_mixed_slow_velocity
seed: 0
dt_ms: 1.0
feedforward_clip: trained
feedforward_preview_ms: 100.0
feedforward_preview_kind: lead
feedforward_warmup_ms: 500.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
plant: {start_pressures: holding}
pd: {kp: 2.5e+6, kd: 2.0e+4}
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
cerebellum:
  learning: {nu1: 1.2e-2, nu0: 9.72e-3, w_max: 10.0}
  sizes: {gr: 4000, pk: 800, io: 800, dcn: 800}
  encoding: {mf_code: regular, rf_width: 1.5, velocity_field_scale_rad_s: 0.3}
  decoding: {filter_tau_ms: 100.0, gain_pa_per_hz: 2000.0}
adaptive_filter: {basis: rbf, beta_pa_per_s: 5.0e+3, io_delay_ms: 50.0, velocity_field_scale_rad_s: 0.3}
ilc: {error: pd_output, gain_p: 0.2, lead_ms: 20.0, q_cutoff_hz: 20.0}
protocol: {kind: generalize}
phases:
  - name: train
    controller: pd+ff
    learning: true
    trials: 60
    references: &mix
      - {}
      - {frequency_hz: 0.25, amplitude_deg: 15.0}
      - {kind: sum_of_sines, amplitudes_deg: [10.0, 8.0], frequencies_hz: [0.5, 1.0], phases_deg: [0.0, 45.0]}
      - {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 1.0, random_seed: 2}
      - {frequency_hz: 0.8, amplitude_deg: 12.0}
      - {kind: smooth_random, amplitude_deg: 14.0, frequency_hz: 1.0, random_seed: 11}
      - {frequency_hz: 0.4, amplitude_deg: 7.0}
      - {kind: sum_of_sines, amplitudes_deg: [7.0, 9.0], frequencies_hz: [0.4, 0.65], phases_deg: [30.0, 0.0]}
      - {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.8, random_seed: 12}
      - {kind: smooth_random, amplitude_deg: 10.0, frequency_hz: 1.0, random_seed: 13}
  - {name: anneal, controller: pd+ff, learning: true, trials: 20, learning_rate_scale: 0.25, references: *mix}
  - {name: pd_trained,   controller: pd}
  - {name: pdff_trained, controller: pd+ff, trials: 3}
  - {name: ff_trained,   controller: ff,    trials: 3}
  - {name: pd_sine,      controller: pd,    trajectory: &sine {frequency_hz: 0.35, amplitude_deg: 18.0}}
  - {name: pdff_sine,    controller: pd+ff, trials: 3, trajectory: *sine}
  - {name: ff_sine,      controller: ff,    trials: 3, trajectory: *sine}
  - {name: pd_sines,     controller: pd,    trajectory: &sines {kind: sum_of_sines, amplitudes_deg: [12.0, 6.0], frequencies_hz: [0.25, 0.75], phases_deg: [0.0, 90.0]}}
  - {name: pdff_sines,   controller: pd+ff, trials: 3, trajectory: *sines}
  - {name: ff_sines,     controller: ff,    trials: 3, trajectory: *sines}
  - {name: pd_random,    controller: pd,    trajectory: &random {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.75, random_seed: 1}}
  - {name: pdff_random,  controller: pd+ff, trials: 3, trajectory: *random}
  - {name: ff_random,    controller: ff,    trials: 3, trajectory: *random}
  - {name: pd_small,     controller: pd,    trajectory: &small {amplitude_deg: 10.0}}
  - {name: pdff_small,   controller: pd+ff, trials: 3, trajectory: *small}
  - {name: ff_small,     controller: ff,    trials: 3, trajectory: *small}
  - {name: pd_sines2,    controller: pd,    trajectory: &sines2 {kind: sum_of_sines, amplitudes_deg: [8.0, 8.0], frequencies_hz: [0.3, 0.8], phases_deg: [0.0, 90.0]}}
  - {name: pdff_sines2,  controller: pd+ff, trials: 3, trajectory: *sines2}
  - {name: ff_sines2,    controller: ff,    trials: 3, trajectory: *sines2}
  - {name: pd_random2,   controller: pd,    trajectory: &random2 {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.75, random_seed: 3}}
  - {name: pdff_random2, controller: pd+ff, trials: 3, trajectory: *random2}
  - {name: ff_random2,   controller: ff,    trials: 3, trajectory: *random2}
  - {name: pd_larger,    controller: pd,    trajectory: &larger {amplitude_deg: 30.0}}
  - {name: pdff_larger,  controller: pd+ff, trials: 3, trajectory: *larger}
  - {name: ff_larger,    controller: ff,    trials: 3, trajectory: *larger}
