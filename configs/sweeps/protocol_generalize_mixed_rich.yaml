# The generalize_mixed_rich protocol (configs/protocols/generalize_mixed_rich.yaml: ten training
# references, 4,000 granule cells, six held-out references in range, every test repeated 3 times)
# with every feed-forward learner, seeds 0-4 (docs/protocols.md, "A richer mix, a larger granule
# layer, repeated tests"). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_rich --wide --markdown
#   (every seed: docs/yardsticks/protocol_generalize_mixed_rich.txt)
base: ../protocols/generalize_mixed_rich.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
