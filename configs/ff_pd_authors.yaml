# Zhang et al.'s own regime, as far as this package can express it: the values of their code at
# commit 370b7ac of GitHub Yujia-Zhang0913/bindsnet (feedback + network, probably the paper's
# Fig. (a); docs/model.md section 4 gives each value's file and line). What this config cannot
# express is listed in docs/model.md section 4 ("What ff_pd_authors.yaml cannot express"); the
# plant is ours throughout (2/2 valves, Tondu-Lopez muscles), not their Simscape model.
name: ff_pd_authors
seed: 0
dt_ms: 1.0
# their pressure loop is a continuous PI driving a proportional spool valve, with no hold band
# (docs/model.md section 4, item 15): the nearest law here is the proportional opening
plant: {pressure_controller: {kind: proportional}}
# 10 - 10 cos(0.2 t) deg: 0.2 rad/s = 0.0318 Hz, one 50 s episode per trial
trajectory: {kind: sine, amplitude_deg: 10.0, frequency_hz: 0.031830988618379, offset_deg: 10.0,
             phase_deg: -90.0, duration_s: 50.0}
# their outer loop is a PI, Kc (1 + 1/(Ti s)), Kc 0.6-0.8 x 1e4 Pa/deg per muscle (0.7e4 Pa/deg
# = 4.01e5 Pa/rad here, on the pressure difference), Ti 30 s, no derivative
pd: {kp: 4.0107e+5, kd: 0.0, ki: 1.3369e+4}
# the olive codes the angle error, saturating at e_max = 2.5 deg (a linear ramp here, a sigmoid
# there)
teaching: {signal: error, velocity_gain_s: 0.0, error_scale_deg: 2.5}
# the network steps on inputs held over a 100 ms control step; the command is the count over it
feedforward_period_ms: 100.0
cerebellum:
  # LIF decay 100 steps, refractory 0, BindsNET's default voltages (as ours)
  neurons:
    gr: {tau_membrane_ms: 100.0, refrac_ms: 0.0}
    pk: {tau_membrane_ms: 100.0, refrac_ms: 0.0}
    dcn: {tau_membrane_ms: 100.0, refrac_ms: 0.0}
  # GR->PK: every weight 0.1 in [0.1, 5]; nu = (0.01, 0.05); the kernel in 1-step units (its
  # 5-step window holds 99 % of the kernel's sum); no drift balance in their code
  learning: {nu0: 0.01, nu1: 0.05, tau_kernel_ms: 1.0, w_init: 0.1, w_init_jitter: 0.0, w_min: 0.1,
             w_max: 5.0, drift_tolerance: .inf}
  # MF: the desired angle, centres 0-27 deg, sigma 1 deg, 0.6 spikes a step at a centre (the
  # velocity fibres are ours: their velocity coding was a to-do); the olive one-sided per half,
  # 168.75 Hz floor to 895 Hz
  encoding: {angle_range_rad: [0.0, 0.471238898], velocity_range_rad_s: [-0.05, 0.05], rf_width: 0.7,
             mf_max_rate_hz: 600.0, measured_weight: 0.0, io_code: one_sided, io_baseline_rate_hz: 168.75,
             io_max_rate_hz: 895.0}
  # their IO->PK connection never drives the PK (the olive's output spikes are zeroed; it only
  # teaches the rule)
  connectivity: {io_pk_mv: 0.0}
  # decoder: spikes per cell per step x 2e4 Pa per half = 20 Pa/Hz; the 50-step count as a
  # first-order filter of similar length
  decoding: {filter_tau_ms: 25.0, gain_pa_per_hz: 20.0}
  # no background noise in their code
  noise: {pk_sigma_mv: 0.0, dcn_sigma_mv: 0.0}
# 20 episodes with learning on (their runs never switched it off: the two test trials are ours)
phases:
  - {name: pd_baseline, controller: pd,    learning: false, trials: 1}
  - {name: train,       controller: pd+ff, learning: true,  trials: 20}
  - {name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}
  - {name: test_ff,     controller: ff,    learning: false, trials: 1}
