# generalize_mixed_anneal.yaml (mixed training on generalize_pk800.yaml's model, the reference
# 100 ms ahead for the decoder's lag, 20 last trials at a quarter of the learning rates) with a
# warm-up before every trial: the learner runs 500 ms on the trial's first desired state, the arm
# held at rest where it starts, learning off and its command not applied
# (feedforward_warmup_ms), so that a trial starts at that state's operating point instead of
# from a network at rest and a zero command: five of the decoder filter's 100 ms time
# constants. A cerebellum that keeps running while the arm is held does not start each
# movement from rest; the SNN alone's largest error was its first half second.
# docs/protocols.md, "A warm-up before each trial"; configs/sweeps/protocol_generalize_mixed_warm.yaml
# runs every learner on seeds 0-4.
name: generalize_mixed_warm
seed: 0
dt_ms: 1.0
feedforward_clip: trained
feedforward_preview_ms: 100.0
feedforward_warmup_ms: 500.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
cerebellum:
  learning: {nu1: 1.2e-2, nu0: 9.72e-3, w_max: 10.0}
  sizes: {gr: 1000, pk: 800, io: 800, dcn: 800}
  encoding: {mf_code: regular, rf_width: 1.5}
  decoding: {filter_tau_ms: 100.0, gain_pa_per_hz: 2000.0}
adaptive_filter: {basis: rbf, beta_pa_per_s: 5.0e+3, io_delay_ms: 50.0}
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
  - {name: anneal, controller: pd+ff, learning: true, trials: 20, learning_rate_scale: 0.25, references: *mix}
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
