# Generalisation to references never trained (Tolu et al. 2013; Antonietti et al. 2019): the main
# job's learner trained on its sine (0.5 Hz, 20 deg) for 40 trials, then, with learning off, PD
# alone, PD + learner and the learner alone on the trained sine and on six untrained references:
# slower, faster, smaller and 1.5x larger than trained, a sum of sines and a smooth random one.
# Every reference lasts 4 s (ILC stores one command per tick of one trial length; it replays the
# trained sine's command on each: what a learner that cannot generalise does).
# The model blocks are the main job's (a test keeps them equal). Another learner:
#   python -m experiments.run configs/protocols/generalize.yaml --set feedforward=adaptive_filter   (or ilc)
name: generalize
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
  - {name: train,         controller: pd+ff, learning: true, trials: 40}
  - {name: pd_trained,    controller: pd}
  - {name: pdff_trained,  controller: pd+ff}
  - {name: ff_trained,    controller: ff}
  - {name: pd_slower,     controller: pd,    trajectory: {frequency_hz: 0.25}}
  - {name: pdff_slower,   controller: pd+ff, trajectory: {frequency_hz: 0.25}}
  - {name: ff_slower,     controller: ff,    trajectory: {frequency_hz: 0.25}}
  - {name: pd_faster,     controller: pd,    trajectory: {frequency_hz: 0.75, amplitude_deg: 15.0}}
  - {name: pdff_faster,   controller: pd+ff, trajectory: {frequency_hz: 0.75, amplitude_deg: 15.0}}
  - {name: ff_faster,     controller: ff,    trajectory: {frequency_hz: 0.75, amplitude_deg: 15.0}}
  - {name: pd_smaller,    controller: pd,    trajectory: {amplitude_deg: 10.0}}
  - {name: pdff_smaller,  controller: pd+ff, trajectory: {amplitude_deg: 10.0}}
  - {name: ff_smaller,    controller: ff,    trajectory: {amplitude_deg: 10.0}}
  - {name: pd_larger,     controller: pd,    trajectory: {amplitude_deg: 30.0}}
  - {name: pdff_larger,   controller: pd+ff, trajectory: {amplitude_deg: 30.0}}
  - {name: ff_larger,     controller: ff,    trajectory: {amplitude_deg: 30.0}}
  - {name: pd_sines,      controller: pd,    trajectory: &sines {kind: sum_of_sines, amplitudes_deg: [12.0, 6.0], frequencies_hz: [0.25, 0.75], phases_deg: [0.0, 90.0]}}
  - {name: pdff_sines,    controller: pd+ff, trajectory: *sines}
  - {name: ff_sines,      controller: ff,    trajectory: *sines}
  - {name: pd_random,     controller: pd,    trajectory: &random {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.75, random_seed: 1}}
  - {name: pdff_random,   controller: pd+ff, trajectory: *random}
  - {name: ff_random,     controller: ff,    trajectory: *random}
