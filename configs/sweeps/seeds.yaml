# The main config over seeds 0-4: mean and spread of the headline ratios (README, docs/results.md).
base: ../ff_pd.yaml
grid: {}
seeds: [0, 1, 2, 3, 4]
