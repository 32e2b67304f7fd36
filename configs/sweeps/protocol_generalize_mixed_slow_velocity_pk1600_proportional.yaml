# configs/protocols/generalize_mixed_slow_velocity_pk1600_proportional.yaml (1,600 cells, the
# proportional pressure loop, the warm-up held on the reference's own first state) on its six
# held-out references, the SNN, seeds 0-4. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: ../protocols/generalize_mixed_slow_velocity_pk1600_proportional.yaml
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
