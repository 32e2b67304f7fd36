# The main job on the proportional pressure loop (configs/ff_pd_proportional.yaml) over seeds 0-4:
# mean and spread of the headline ratios, beside configs/sweeps/seeds.yaml's (docs/protocols.md,
# "A pressure loop without a hold band").
base: ../ff_pd_proportional.yaml
grid: {}
seeds: [0, 1, 2, 3, 4]
