# protocol_generalize_mixed_slow_velocity_pk1600_fresh.yaml (the first six fresh held-out references, 1,600 cells,
# the SNN, seeds 0-4) with the settings of
# configs/protocols/generalize_mixed_slow_velocity_pk1600_proportional.yaml: the proportional
# pressure loop and the warm-up held on the reference's own first state. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk1600_fresh_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk1600_fresh.yaml
set:
  plant.pressure_controller.kind: proportional
  feedforward_warmup_state: desired
grid:
  feedforward: [snn]
seeds: [0, 1, 2, 3, 4]
