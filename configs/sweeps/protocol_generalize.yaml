# The generalize protocol (configs/protocols/generalize.yaml, docs/protocols.md) with every feed-forward learner,
# seeds 0-4. The table: python -m experiments.protocol_report runs/protocol_generalize --markdown
base: ../protocols/generalize.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
