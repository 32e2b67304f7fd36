# Payload adaptation (Casellato et al. 2014's picture; Luque et al. 2011 switched payloads every
# 15 trials): the main job's learner trained on the nominal arm (as configs/ff_pd.yaml), then a
# 0.125 kg tip payload, which doubles the link's inertia (J = 0.0111 -> 0.0224 kg m^2), for 15
# trials with learning on, then the payload off again for 15. PD alone on each arm first (the
# figure's dashed lines), and last the same learner trained from its initial state for 40 trials
# on the loaded arm: the level the re-adaptation is measured against (docs/protocols.md).
# The model blocks are the main job's (a test keeps them equal). Another learner:
#   python -m experiments.run configs/protocols/payload.yaml --set feedforward=adaptive_filter   (or ilc)
name: payload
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
protocol: {kind: adaptation, before: train, change: loaded, after: unloaded, scratch: scratch_loaded}
phases:
  - {name: pd_nominal,     controller: pd}
  - {name: pd_loaded,      controller: pd,    plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: train,          controller: pd+ff, learning: true, trials: 40}
  - {name: loaded,         controller: pd+ff, learning: true, trials: 15, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: unloaded,       controller: pd+ff, learning: true, trials: 15}
  - {name: scratch_loaded, controller: pd+ff, learning: true, trials: 40, restart_learner: true,
     plant: {arm: {payload_mass_kg: 0.125}}}
