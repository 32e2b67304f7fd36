# The generalize_mixed_anneal protocol (configs/protocols/generalize_mixed_anneal.yaml: mixed
# training on the 400-pair wide-field model, the reference 100 ms ahead, 20 last trials at a
# quarter of the learning rates) with every feed-forward learner, seeds 0-4
# (docs/protocols.md, "Generalisation after mixed training"). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_anneal --wide --markdown
#   (every seed: docs/yardsticks/protocol_generalize_mixed_anneal.txt)
base: ../protocols/generalize_mixed_anneal.yaml
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
