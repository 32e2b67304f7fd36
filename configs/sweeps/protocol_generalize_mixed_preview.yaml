# The generalize_mixed protocol with the SNN, preview P = 0 / 150 ms (feedforward_preview_ms),
# seeds 0-4 (docs/protocols.md, "Preview"). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_preview --wide --markdown --by feedforward_preview_ms
name: protocol_generalize_mixed_preview
base: ../protocols/generalize_mixed.yaml
grid:
  feedforward_preview_ms: [0.0, 150.0]
seeds: [0, 1, 2, 3, 4]
