# The six more held-out references of protocol_generalize_mixed_rich_more.yaml (that sweep is the
# base) with the velocity fields dense near zero, as generalize_mixed_slow_velocity.yaml has them,
# for the SNN and the adaptive filter, seeds 0-4. Compare with that sweep's lead column. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_more --wide --markdown
base: protocol_generalize_mixed_rich_more.yaml
set:
  cerebellum.encoding.velocity_field_scale_rad_s: 0.3
  adaptive_filter.velocity_field_scale_rad_s: 0.3
grid:
  feedforward: [snn, adaptive_filter]
seeds: [0, 1, 2, 3, 4]
