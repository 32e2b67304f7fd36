# The payload protocol on the proportional pressure loop (protocol_payload_proportional.yaml),
# the SNN on seeds 5-9, which no choice of that config saw (it was fixed on seeds 0-4). Then
#   python -m experiments.protocol_report runs/protocol_payload_proportional_heldout_seeds --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_payload_proportional.yaml
grid:
  feedforward: [snn]
seeds: [5, 6, 7, 8, 9]
