# The generalize protocol with the wide-field granule code and the mossy-fibre inputs clipped to
# the trained sine's span (configs/protocols/generalize_trained_span.yaml), the SNN and the
# adaptive filter, seeds 0-4 (docs/protocols.md, "Clipping the code at the trained span"). Then
#   python -m experiments.protocol_report runs/protocol_generalize_trained_span --wide --markdown
#   (every seed: docs/yardsticks/protocol_generalize_trained_span.txt)
name: protocol_generalize_trained_span
base: ../protocols/generalize_trained_span.yaml
grid:
  feedforward: [snn, adaptive_filter]
seeds: [0, 1, 2, 3, 4]
