# context_switch_torque.yaml told the load, each load's label starting from the nominal map
# (context_from: 0 on plus_1 and minus_1, phases 4 and 5), every learner, seeds 0-4
# (docs/protocols.md, "A context signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_torque_from --wide --markdown
name: protocol_context_torque_from
base: ../protocols/context_switch_torque.yaml
set: {phases.4.context_from: 0, phases.5.context_from: 0, cerebellum.encoding.contexts: 3,
      cerebellum.sizes.gr: 300, adaptive_filter.contexts: 3, ilc.contexts: 3}
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
