# Payload switching (Luque et al. 2011, Int. J. Neural Syst. 21:385, switched the payload every 15
# trials): the main job's learner trained on the nominal arm (as configs/ff_pd.yaml), then the
# 0.125 kg tip payload of payload.yaml on and off in blocks of 15 trials, learning on throughout,
# the learner carried over. The summary: per block its first and last trial over PD alone on its
# arm, and the switch cost, the first trial back on an arm over that arm's level at the end of its
# previous block (docs/protocols.md). The loaded phases carry context label 1, the nominal ones 0; as
# written the learner has one label, so it is not told which arm it is on. With a context signal
# (Luque et al. 2011 gave the payload on a few mossy fibres), a learner of two labels:
#   python -m experiments.run configs/protocols/context_switch.yaml \
#       --set cerebellum.encoding.contexts=2 --set cerebellum.sizes.gr=200
# (two granule sub-grids, one per label: cerebellum_snn/network.py), or --set feedforward=adaptive_filter
# --set adaptive_filter.contexts=2 (a weight vector per label), or ilc / ilc.contexts=2 (a command each).
# Both arms, every learner: configs/sweeps/protocol_context_signal.yaml. With --set
# phases.3.context_from=0 the loaded arm's label starts from the nominal arm's map
# (configs/sweeps/protocol_context_from.yaml).
# With the main job's PD the loaded arm's error is mostly the PD loop's limit cycle; the same
# protocol on the stable PD loop of payload_stable_pd.yaml:
#   python -m experiments.run configs/protocols/context_switch.yaml --set pd.kp=2.25e+6
# Another learner: --set feedforward=adaptive_filter (or ilc).
name: context_switch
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
protocol: {kind: alternation, blocks: [train, loaded_1, nominal_1, loaded_2, nominal_2, loaded_3, nominal_3]}
phases:
  - {name: pd_nominal, controller: pd}
  - {name: pd_loaded,  controller: pd,    context: 1, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: train,      controller: pd+ff, learning: true, trials: 40}
  - {name: loaded_1,   controller: pd+ff, learning: true, trials: 15, context: 1, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: nominal_1,  controller: pd+ff, learning: true, trials: 15}
  - {name: loaded_2,   controller: pd+ff, learning: true, trials: 15, context: 1, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: nominal_2,  controller: pd+ff, learning: true, trials: 15}
  - {name: loaded_3,   controller: pd+ff, learning: true, trials: 15, context: 1, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: nominal_3,  controller: pd+ff, learning: true, trials: 15}
