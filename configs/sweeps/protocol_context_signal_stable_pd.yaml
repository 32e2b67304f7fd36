# protocol_context_signal.yaml (payload switching with and without a context signal, every
# learner, seeds 0-4) on the stable PD loop of payload_stable_pd.yaml (kp 2.25e6: no limit cycle
# with the payload; docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_signal_stable_pd --wide --markdown \
#       --by feedforward,cerebellum.encoding.contexts,adaptive_filter.contexts,ilc.contexts
name: protocol_context_signal_stable_pd
set: {pd.kp: 2.25e+6}
base: ../protocols/context_switch.yaml
grid:
  learner:
    - {feedforward: snn, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: snn, cerebellum.encoding.contexts: 2, cerebellum.sizes.gr: 200, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 2, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 2}
seeds: [0, 1, 2, 3, 4]
