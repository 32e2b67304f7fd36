# The payload protocol (configs/protocols/payload.yaml, docs/protocols.md) with every feed-forward learner,
# seeds 0-4. The table: python -m experiments.protocol_report runs/protocol_payload --markdown
base: ../protocols/payload.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
