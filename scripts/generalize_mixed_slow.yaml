# A failed lever on the one held-out reference where the SNN alone misses 1.0 of PD after mixed
# training (docs/snn_generalisation_notes.md, point 12): configs/protocols/generalize_mixed_rich.yaml
# with two slow references added to its training mix, a 12 deg sine at 0.15 Hz and 8 deg at
# 0.15 Hz + 7 deg at 0.7 Hz, so that the trained frequencies reach below the 0.2 Hz line of the
# three-sine sum (the slowest trained line is 0.25 Hz there). Tested on the six more held-out
# references of configs/sweeps/protocol_generalize_mixed_rich_more.yaml, written out here as the
# test phases' references. Run it with
#   python -m experiments.run scripts/generalize_mixed_slow.yaml --set seed=S
#   PYTHONPATH=. python scripts/error_lines.py RUN_DIR ff_sines
# and compare with that sweep's lead column. The SNN alone on the three-sine sum gets worse, not
# better (seeds 0, 1, 3), and so does its amplitude at the 0.2 Hz line.
name: generalize_mixed_slow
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
      - {frequency_hz: 0.15, amplitude_deg: 12.0}
      - {kind: sum_of_sines, amplitudes_deg: [8.0, 7.0], frequencies_hz: [0.15, 0.7], phases_deg: [0.0, 30.0]}
  - {name: anneal, controller: pd+ff, learning: true, trials: 20, learning_rate_scale: 0.25, references: *mix}
  - {name: pd_trained,   controller: pd}
  - {name: pdff_trained, controller: pd+ff, trials: 3}
  - {name: ff_trained,   controller: ff,    trials: 3}
  - {name: pd_sine,      controller: pd,    trajectory: &sine {frequency_hz: 0.6, amplitude_deg: 14.0}}
  - {name: pdff_sine,    controller: pd+ff, trials: 3, trajectory: *sine}
  - {name: ff_sine,      controller: ff,    trials: 3, trajectory: *sine}
  - {name: pd_sines,     controller: pd,    trajectory: &sines {kind: sum_of_sines, amplitudes_deg: [6.0, 6.0, 4.0], frequencies_hz: [0.2, 0.5, 0.9], phases_deg: [0.0, 60.0, 120.0]}}
  - {name: pdff_sines,   controller: pd+ff, trials: 3, trajectory: *sines}
  - {name: ff_sines,     controller: ff,    trials: 3, trajectory: *sines}
  - {name: pd_random,    controller: pd,    trajectory: &random {kind: smooth_random, amplitude_deg: 15.0, frequency_hz: 0.75, random_seed: 4}}
  - {name: pdff_random,  controller: pd+ff, trials: 3, trajectory: *random}
  - {name: ff_random,    controller: ff,    trials: 3, trajectory: *random}
  - {name: pd_small,     controller: pd,    trajectory: &small {frequency_hz: 0.9, amplitude_deg: 8.0}}
  - {name: pdff_small,   controller: pd+ff, trials: 3, trajectory: *small}
  - {name: ff_small,     controller: ff,    trials: 3, trajectory: *small}
  - {name: pd_sines2,    controller: pd,    trajectory: &sines2 {kind: sum_of_sines, amplitudes_deg: [10.0, 5.0], frequencies_hz: [0.35, 0.9], phases_deg: [0.0, 90.0]}}
  - {name: pdff_sines2,  controller: pd+ff, trials: 3, trajectory: *sines2}
  - {name: ff_sines2,    controller: ff,    trials: 3, trajectory: *sines2}
  - {name: pd_random2,   controller: pd,    trajectory: &random2 {kind: smooth_random, amplitude_deg: 18.0, frequency_hz: 0.5, random_seed: 5}}
  - {name: pdff_random2, controller: pd+ff, trials: 3, trajectory: *random2}
  - {name: ff_random2,   controller: ff,    trials: 3, trajectory: *random2}
  - {name: pd_larger,    controller: pd,    trajectory: &larger {amplitude_deg: 30.0}}
  - {name: pdff_larger,  controller: pd+ff, trials: 3, trajectory: *larger}
  - {name: ff_larger,    controller: ff,    trials: 3, trajectory: *larger}
