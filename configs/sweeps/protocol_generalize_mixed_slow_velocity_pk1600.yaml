# generalize_mixed_slow_velocity_pk1600.yaml (1,600 Purkinje, olive and DCN cells) with the SNN on
# its six held-out references, seeds 0-4 (the adaptive filter does not depend on those sizes: its
# runs are protocol_generalize_mixed_slow_velocity.yaml's). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600 --wide --markdown
# (docs/protocols.md, "What the dense code leaves on the slowest references").
base: ../protocols/generalize_mixed_slow_velocity_pk1600.yaml
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
