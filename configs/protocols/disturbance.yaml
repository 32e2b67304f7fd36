# Disturbance rejection (the paper's claim of a faster response and disturbance rejection): the
# main job's learner trained on its sine for 40 trials, then, with learning off, a torque pulse
# of 2 N m (about four times the link's gravity torque; 24 kPa of pressure difference to hold)
# for 200 ms from t = 1.2 s, near the sine's peak velocity, under PD alone and under PD + learner;
# then a held step of -1 N m from t = 2 s. Each disturbed trial runs twice, first without the
# torque from the same learner state and random streams: its deviation from that twin is the
# disturbance's effect alone (peak deviation; time to come back within 0.5 deg, docs/protocols.md).
# A spiking learner's twin drifts apart from any change at all (a spike moved by one tick moves the
# rest): the 1 mN m pulse, 2000 times smaller, measures that floor for each controller.
# The model blocks are the main job's (a test keeps them equal). Another learner:
#   python -m experiments.run configs/protocols/disturbance.yaml --set feedforward=adaptive_filter   (or ilc)
name: disturbance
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
protocol: {kind: disturbance}
phases:
  - {name: train,      controller: pd+ff, learning: true, trials: 40}
  - {name: pd_pulse,   controller: pd,    disturbance: &pulse {kind: pulse, torque_n_m: 2.0, start_s: 1.2, duration_s: 0.2}}
  - {name: pdff_pulse, controller: pd+ff, disturbance: *pulse}
  - {name: pd_step,    controller: pd,    disturbance: &step {kind: step, torque_n_m: -1.0, start_s: 2.0}}
  - {name: pdff_step,  controller: pd+ff, disturbance: *step}
  - {name: pd_floor,   controller: pd,    disturbance: &floor {kind: pulse, torque_n_m: 0.001, start_s: 1.2, duration_s: 0.2}}
  - {name: pdff_floor, controller: pd+ff, disturbance: *floor}
