# multi_joint: the tuned model for arms of several joints (one microcomplex per joint, the
# MuJoCo tasks). Its one change, a DCN low-pass twice as slow, keeps the learned command out of
# the joints' 1-2 Hz resonances, where learning from the PD's command grew them trial by trial
# (docs/model.md section 5.4).
version: 1
feedforward: snn
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
cerebellum:
  learning: {nu1: 1.2e-2, nu0: 9.72e-3, w_max: 10.0}
  encoding: {mf_code: regular}
  decoding: {filter_tau_ms: 200.0, gain_pa_per_hz: 2000.0}
  noise: {pk_sigma_mv: 2.0, dcn_sigma_mv: 2.0}
