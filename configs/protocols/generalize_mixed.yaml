# Generalisation after mixed training: the learner trained for 60 trials cycling through four
# references (the main sine, a slower larger-swing sine, a sum of sines, a smooth random one),
# then tested with learning off on four it never saw (a sine between the trained frequencies,
# another sum of sines, another smooth random draw, and the 1.5x amplitude sine), each against
# PD alone on the same reference. Every reference lasts 4 s. ILC keeps one command per tick and
# so learns the trials' mean: see docs/protocols.md.
# The model blocks are the main job's (a test keeps them equal). Another learner:
#   python -m experiments.run configs/protocols/generalize_mixed.yaml --set feedforward=adaptive_filter   (or ilc)
name: generalize_mixed
seed: 0
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
cerebellum:
  learning: {nu1: 1.2e-2, nu0: 9.72e-3, w_max: 10.0}
  encoding: {mf_code: regular}
  decoding: {filter_tau_ms: 100.0, gain_pa_per_hz: 2000.0}
adaptive_filter: {basis: rbf, beta_pa_per_s: 5.0e+3, io_delay_ms: 50.0}
ilc: {error: pd_output, gain_p: 0.2, lead_ms: 20.0, q_cutoff_hz: 20.0}
protocol: {kind: generalize}
phases:
  - name: train
    controller: pd+ff
    learning: true
    trials: 60
    references:
      - {}
      - {frequency_hz: 0.25, amplitude_deg: 15.0}
      - {kind: sum_of_sines, amplitudes_deg: [10.0, 8.0], frequencies_hz: [0.5, 1.0], phases_deg: [0.0, 45.0]}
      - {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 1.0, random_seed: 2}
  - {name: pd_trained,   controller: pd}
  - {name: pdff_trained, controller: pd+ff}
  - {name: ff_trained,   controller: ff}
  - {name: pd_sine,      controller: pd,    trajectory: &sine {frequency_hz: 0.35, amplitude_deg: 18.0}}
  - {name: pdff_sine,    controller: pd+ff, trajectory: *sine}
  - {name: ff_sine,      controller: ff,    trajectory: *sine}
  - {name: pd_sines,     controller: pd,    trajectory: &sines {kind: sum_of_sines, amplitudes_deg: [12.0, 6.0], frequencies_hz: [0.25, 0.75], phases_deg: [0.0, 90.0]}}
  - {name: pdff_sines,   controller: pd+ff, trajectory: *sines}
  - {name: ff_sines,     controller: ff,    trajectory: *sines}
  - {name: pd_random,    controller: pd,    trajectory: &random {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.75, random_seed: 1}}
  - {name: pdff_random,  controller: pd+ff, trajectory: *random}
  - {name: ff_random,    controller: ff,    trajectory: *random}
  - {name: pd_larger,    controller: pd,    trajectory: &larger {amplitude_deg: 30.0}}
  - {name: pdff_larger,  controller: pd+ff, trajectory: *larger}
  - {name: ff_larger,    controller: ff,    trajectory: *larger}
