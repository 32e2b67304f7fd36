# protocol_generalize_mixed_slow_velocity_pk3200_fresh_proportional.yaml (3,200 Purkinje, olive
# and DCN cells on the proportional pressure loop, the first fresh six, among them the two
# references with a line at 0.17-0.18 Hz, below the slowest trained one) on seeds 5-9, which no
# choice on this loop looked at. Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk3200_fresh_proportional_heldout_seeds --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk3200_fresh_proportional.yaml
seeds: [5, 6, 7, 8, 9]
