# The payload protocol (configs/protocols/payload.yaml, the same phases and model) on a PD loop
# that does not limit-cycle with the payload: kp 2.25e6 Pa/rad instead of the main job's 2.5e6.
# With the main job's PD, PD alone on the arm oscillates at 7-16 Hz with any tip payload from
# 0.05 kg on (the relay pressure loop with more inertia), and at 0.125 kg that oscillation is 0.34
# of PD's error, which no learner whose command is a smooth function of the reference removes
# (docs/protocols.md, "Payload adaptation"). kp 2.25e6 is the largest kp on a 0.25e6 grid below
# 2.5e6 (kd kept at 2e4) whose loop shows no such line at any payload up to 0.25 kg:
#   python -m experiments.run scripts/payload_limit_cycle.yaml --set pd.kp=2.25e+6
#   PYTHONPATH=. python scripts/limit_cycle.py RUN_DIR
# It is not tuned on any learner's result. It costs the main job's yardstick: PD alone is 1.559 deg
# on the nominal arm here against 1.415, so ratios to PD are not comparable with payload.yaml's.
# Another learner:
#   python -m experiments.run configs/protocols/payload_stable_pd.yaml --set feedforward=adaptive_filter   (or ilc)
name: payload_stable_pd
seed: 0
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.25e+6, kd: 2.0e+4}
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
