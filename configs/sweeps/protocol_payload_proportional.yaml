# The payload protocol on the proportional pressure loop (configs/protocols/payload_proportional.yaml,
# docs/protocols.md) with every feed-forward learner, seeds 0-4.
# The table: python -m experiments.protocol_report runs/protocol_payload_proportional --wide --markdown
base: ../protocols/payload_proportional.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
