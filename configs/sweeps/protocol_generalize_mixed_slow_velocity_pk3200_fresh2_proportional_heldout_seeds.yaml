# protocol_generalize_mixed_slow_velocity_pk3200_fresh2_proportional.yaml (3,200 Purkinje, olive
# and DCN cells on the proportional pressure loop, the second fresh set) on seeds 5-9, the seeds
# on which the 1,600-cell model misses the 8 deg random reference on the mean
# (protocol_generalize_mixed_slow_velocity_pk1600_fresh2_proportional_heldout_seeds.yaml). Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_pk3200_fresh2_proportional_heldout_seeds --wide --markdown
# (docs/protocols.md, "A pressure loop without a hold band").
base: protocol_generalize_mixed_slow_velocity_pk3200_fresh2_proportional.yaml
seeds: [5, 6, 7, 8, 9]
