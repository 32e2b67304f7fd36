# Payload switching told the arm (as protocol_context_signal.yaml), with the loaded arm's label
# starting from the nominal arm's map: phases.3 (loaded_1) has context_from: 0, so before its first
# trial label 1's map is set to what label 0 learned in train; later blocks carry on from where each
# label ended. Every learner, seeds 0-4, on the main job's PD loop (docs/protocols.md, "A context
# signal"). The table:
#   python -m experiments.protocol_report runs/protocol_context_from --wide --markdown
name: protocol_context_from
base: ../protocols/context_switch.yaml
set: {phases.3.context_from: 0, cerebellum.encoding.contexts: 2, cerebellum.sizes.gr: 200,
      adaptive_filter.contexts: 2, ilc.contexts: 2}
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
