# Load switching with a constant torque (a force field of the simplest kind, after Casellato et al.
# 2014, PLoS ONE 9:e112265, who switched force fields on and off): the main job's learner trained on
# the nominal arm (as configs/ff_pd.yaml), then a constant external torque of +2 N m and of -2 N m on
# the joint (disturbance kind step from t = 0, about a ninth of what the muscles hold), alternating
# in blocks of 15 trials, learning on throughout, the learner carried over. Unlike the payload of
# context_switch.yaml, the two loads ask for opposite changes of the command at every desired
# state, so a learner that is not told which load it is under must unlearn one to learn the other.
# The summary: per block its first and last trial over PD alone under its load, and the switch cost,
# the first trial back under a load over the level the previous block under it ended at
# (docs/protocols.md, "A context signal"). Labels: nominal 0, +2 N m 1, -2 N m 2; as written the
# learner has one label and is told nothing. Told:
#   python -m experiments.run configs/protocols/context_switch_torque.yaml \
#       --set cerebellum.encoding.contexts=3 --set cerebellum.sizes.gr=300
# (adaptive_filter.contexts=3 / ilc.contexts=3 for the yardsticks); both arms, every learner:
# configs/sweeps/protocol_context_torque.yaml. The loaded phases run no undisturbed twin
# (undisturbed_twin: false): a load on from t = 0 has no response to a disturbance to measure.
name: context_switch_torque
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
protocol: {kind: alternation, blocks: [train, plus_1, minus_1, plus_2, minus_2, plus_3, minus_3]}
phases:
  - {name: pd_nominal, controller: pd}
  - {name: pd_plus,    controller: pd,    context: 1, undisturbed_twin: false,
                  disturbance: &plus {kind: step, torque_n_m: 2.0, start_s: 0.0}}
  - {name: pd_minus,   controller: pd,    context: 2, undisturbed_twin: false,
                  disturbance: &minus {kind: step, torque_n_m: -2.0, start_s: 0.0}}
  - {name: train,      controller: pd+ff, learning: true, trials: 40}
  - {name: plus_1,     controller: pd+ff, learning: true, trials: 15, context: 1, undisturbed_twin: false, disturbance: *plus}
  - {name: minus_1,    controller: pd+ff, learning: true, trials: 15, context: 2, undisturbed_twin: false, disturbance: *minus}
  - {name: plus_2,     controller: pd+ff, learning: true, trials: 15, context: 1, undisturbed_twin: false, disturbance: *plus}
  - {name: minus_2,    controller: pd+ff, learning: true, trials: 15, context: 2, undisturbed_twin: false, disturbance: *minus}
  - {name: plus_3,     controller: pd+ff, learning: true, trials: 15, context: 1, undisturbed_twin: false, disturbance: *plus}
  - {name: minus_3,    controller: pd+ff, learning: true, trials: 15, context: 2, undisturbed_twin: false, disturbance: *minus}
