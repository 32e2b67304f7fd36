# The generalize protocol on generalize_trained_span.yaml's model (1,000 granule cells, fields 1.5
# spacings wide, the inputs clipped to the trained span) with five times the Purkinje, olive and
# DCN cells: 400 agonist-antagonist pairs instead of the paper's 80 (sizes.pk = io = dcn = 800).
# Each cell of a half sees the same granule spikes and the same coded error, so what differs
# between them is their own climbing-fibre and membrane noise, which the learning freezes into
# their weights; the decoder reads each half's mean rate, so five times the cells leave
# 1/sqrt(5) of that noise in the learned map (scripts/pk_map_noise.py). Nothing else changes:
# every PK cell's statistics do not depend on how many there are (docs/model.md, "Scaling the
# granule layer"). About 2.4 times the wall time of generalize_trained_span.yaml.
# docs/protocols.md, "More Purkinje cells"; configs/sweeps/protocol_generalize_pk.yaml runs
# 160 / 800 / 1,600 cells, seeds 0-4.
name: generalize_pk800
seed: 0
dt_ms: 1.0
feedforward_clip: trained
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
