# The disturbance protocol (configs/protocols/disturbance.yaml, docs/protocols.md) with every feed-forward learner,
# seeds 0-4. The table: python -m experiments.protocol_report runs/protocol_disturbance --markdown
base: ../protocols/disturbance.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
