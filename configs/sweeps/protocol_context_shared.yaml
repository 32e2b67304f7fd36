# Payload switching (configs/protocols/context_switch.yaml, the main job's PD loop) told the arm,
# each learner with a part shared by the labels beside each label's own (the SNN:
# encoding.context_shared, a third 10 x 10 sub-grid that fires in both contexts, 300 cells), seeds
# 0-4 (docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_shared --wide --markdown
name: protocol_context_shared
base: ../protocols/context_switch.yaml
set: {cerebellum.encoding.contexts: 2, cerebellum.encoding.context_shared: true, cerebellum.sizes.gr: 300,
      adaptive_filter.contexts: 2, adaptive_filter.context_shared: true, ilc.contexts: 2, ilc.context_shared: true}
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
