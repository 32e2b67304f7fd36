# Load switching with a constant torque, +2 N m and -2 N m in alternate blocks
# (configs/protocols/context_switch_torque.yaml), each learner blind and told the load (labels:
# nominal 0, +2 N m 1, -2 N m 2; the SNN: a 10 x 10 granule sub-grid per label, 300 cells),
# seeds 0-4 (docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_torque --wide --markdown \
#       --by feedforward,cerebellum.encoding.contexts,adaptive_filter.contexts,ilc.contexts
name: protocol_context_torque
base: ../protocols/context_switch_torque.yaml
grid:
  learner:
    - {feedforward: snn, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: snn, cerebellum.encoding.contexts: 3, cerebellum.sizes.gr: 300, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 3, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 3}
seeds: [0, 1, 2, 3, 4]
