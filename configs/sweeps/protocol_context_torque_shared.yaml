# context_switch_torque.yaml told the load, each learner with a part shared by the labels beside
# each label's own (the SNN: encoding.context_shared, a fourth 10 x 10 sub-grid that fires in every
# context, 400 cells; the filter: a shared weight vector; ILC: a shared command; each half of every
# update goes to each part), seeds 0-4 (docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_torque_shared --wide --markdown
name: protocol_context_torque_shared
base: ../protocols/context_switch_torque.yaml
set: {cerebellum.encoding.contexts: 3, cerebellum.encoding.context_shared: true, cerebellum.sizes.gr: 400,
      adaptive_filter.contexts: 3, adaptive_filter.context_shared: true, ilc.contexts: 3, ilc.context_shared: true}
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
