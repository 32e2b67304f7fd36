# Payload switching told the arm (as protocol_context_signal_stable_pd.yaml), the loaded arm's
# label starting from the nominal arm's map: phases.3 (loaded_1) has context_from: 0, so before its first
# trial label 1's map is set to what label 0 learned in train; later blocks carry on from where each
# label ended. Every learner, seeds 0-4, on the stable PD loop of payload_stable_pd.yaml
# (kp 2.25e6; docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_from_stable_pd --wide --markdown
name: protocol_context_from_stable_pd
base: ../protocols/context_switch.yaml
set: {phases.3.context_from: 0, cerebellum.encoding.contexts: 2, cerebellum.sizes.gr: 200,
      adaptive_filter.contexts: 2, ilc.contexts: 2, pd.kp: 2.25e+6}
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
