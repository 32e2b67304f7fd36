# The generalize protocol on the wide-field granule code of generalize_wide_fields.yaml (sizes.gr
# 1,000, rf_width 1.5), with the learner's state inputs clipped to the span of the trained sine
# (feedforward_clip: trained, which writes cerebellum.encoding.angle_clip_rad / velocity_clip_rad_s
# and the adaptive filter's: here +-20 deg = +-0.349 rad and 2 pi 0.5 Hz x 0.349 rad = +-1.097 rad/s).
# The mossy fibres' centres still span the default range (+-0.5 rad, +-1.5 rad/s), so inside the
# trained span the code is generalize_wide_fields.yaml's; beyond it a movement drives the cells
# trained at the span's edge instead of cells that never learned (which keep their initial weights
# and give nothing). Train on another reference (--set trajectory....) and the clip follows it.
# docs/protocols.md, "Clipping the code at the trained span";
# configs/sweeps/protocol_generalize_trained_span.yaml runs seeds 0-4.
name: generalize_trained_span
seed: 0
dt_ms: 1.0
feedforward_clip: trained
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
cerebellum:
  learning: {nu1: 1.2e-2, nu0: 9.72e-3, w_max: 10.0}
  sizes: {gr: 1000}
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
