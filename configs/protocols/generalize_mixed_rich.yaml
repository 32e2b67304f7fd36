# Mixed training on a richer mix than generalize_mixed_warm.yaml, on a larger granule layer, and
# each test repeated: what the SNN alone does on references it never saw, measured with the
# noise of one trial averaged out.
# - The mix: ten references that span the trained range in amplitude (7-20 deg), frequency
#   (0.25-1 Hz) and shape (sines, sums of sines, smooth random draws), instead of four. Every
#   reference tested is held out of it.
# - The granule layer: 4,000 cells (40 copies of the 10 x 10 grid, the scaling rule of
#   docs/model.md, "Scaling the granule layer"), against 1,000.
# - The tests: six untrained references inside the trained range (generalize_mixed_warm.yaml's
#   three and three more) and the 1.5x sine. PD + learner and learner alone run 3 trials each,
#   learning off, and the summary takes their mean: one 4 s trial's noise moves the SNN alone's
#   ratio by up to 0.4 for the same weights.
# - The start: every trial starts from the pressures that hold the arm at rest at the reference's
#   first angle (plant.start_pressures: holding), not both at P0, which hold it only at 0 deg:
#   ten of the seventeen references here start elsewhere (-5 to 13 deg), and the released
#   arm's transient was taught to every learner and carried by every test.
# - The preview: the learner is told the first-order lead of the desired state, (q_d + P qdot_d,
#   qdot_d + P qddot_d) with P the decoder filter's 100 ms, which the filter undoes exactly for a
#   linear map, instead of the reference P ahead, which undoes it only to first order in P times
#   the frequency (feedforward_preview_kind: lead).
# The rest is generalize_mixed_warm.yaml: 100 ms preview, 500 ms warm-up, the trained-span clip,
# 60 mixed trials then 20 at a quarter of the rates.
# docs/protocols.md, "A richer mix, a larger granule layer, repeated tests", "The arm held at its
# start" and "A lead instead of a shift";
# configs/sweeps/protocol_generalize_mixed_rich.yaml runs every learner on seeds 0-4.
name: generalize_mixed_rich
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
