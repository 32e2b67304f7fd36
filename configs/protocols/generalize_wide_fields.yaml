# The generalize protocol (configs/protocols/generalize.yaml, the same phases) with a larger and
# broader granule code: sizes.gr 1,000 under the scaling rule (10 copies of the 10 x 10 grid) and
# mossy-fibre receptive fields 1.5 centre spacings wide instead of 1.0, so that more granule cells
# are driven at every point and a trained ellipse reaches further into the state space. Not the
# main job's model: on the trained sine it gives PD + SNN / PD 0.142 and SNN alone / PD 0.867
# (seeds 0-4) against the main job's 0.154 and 0.841. docs/protocols.md, "Wider fields on a larger
# granule layer" (configs/sweeps/protocol_generalize_rf_width.yaml measured 1.25 and 1.5 at 1,000
# and 10,000 cells). Another learner: --set feedforward=adaptive_filter (its own rf_width applies).
name: generalize_wide_fields
seed: 0
dt_ms: 1.0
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
