# protocol_generalize_mixed_slow_velocity_fresh2.yaml (the second, drawn set of six held-out
# references, seeds 0-4, the SNN and the adaptive filter) on the proportional pressure loop
# (plant.pressure_controller.kind: proportional), the continuous loop of the authors' model,
# which has no hold band, instead of the bang-bang valves. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_fresh2_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_fresh2.yaml
set:
  plant.pressure_controller.kind: proportional
grid:
  feedforward: [snn, adaptive_filter]
seeds: [0, 1, 2, 3, 4]
