# The payload protocol on a PD loop without the payload's limit cycle
# (configs/protocols/payload_stable_pd.yaml, docs/protocols.md) with every feed-forward learner, seeds 0-4.
# The table: python -m experiments.protocol_report runs/protocol_payload_stable_pd --wide --markdown
base: ../protocols/payload_stable_pd.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
