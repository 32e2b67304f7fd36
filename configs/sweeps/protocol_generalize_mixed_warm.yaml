# The generalize_mixed_warm protocol (configs/protocols/generalize_mixed_warm.yaml:
# generalize_mixed_anneal.yaml with a 500 ms warm-up of the learner before every trial) with
# every feed-forward learner, seeds 0-4 (docs/protocols.md, "A warm-up before each trial"). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_warm --wide --markdown
#   (every seed: docs/yardsticks/protocol_generalize_mixed_warm.txt)
base: ../protocols/generalize_mixed_warm.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
