# The payload-switching protocol (configs/protocols/context_switch.yaml, docs/protocols.md) with every
# feed-forward learner, seeds 0-4, on the main job's PD loop. The table:
#   python -m experiments.protocol_report runs/protocol_context_switch --wide --markdown
base: ../protocols/context_switch.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
