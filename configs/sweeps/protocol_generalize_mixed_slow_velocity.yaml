# generalize_mixed_slow_velocity.yaml (generalize_mixed_rich.yaml with the velocity fields dense
# near zero) with the SNN and the adaptive filter on its six held-out references, seeds 0-4.
# Compare with protocol_generalize_mixed_rich.yaml. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity --wide --markdown
# (docs/protocols.md, "Velocity fields dense near zero").
base: ../protocols/generalize_mixed_slow_velocity.yaml
grid:
  feedforward: [snn, adaptive_filter]
seeds: [0, 1, 2, 3, 4]
