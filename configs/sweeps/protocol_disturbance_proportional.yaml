# The disturbance protocol (configs/protocols/disturbance.yaml) on the proportional pressure loop
# (plant.pressure_controller.kind: proportional, no hold band) with every feed-forward learner,
# seeds 0-4. The table:
#   python -m experiments.protocol_report runs/protocol_disturbance_proportional --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_disturbance.yaml
set:
  plant.pressure_controller.kind: proportional
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
