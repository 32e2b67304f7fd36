# gr_count_rule.yaml with 2.5 times the training (100 trials instead of 40), every size alike:
# does any size still improve after the main job's 40 trials? docs/ablations.md.
base: ../ff_pd.yaml
grid:
  cerebellum.sizes.gr: [100, 1000, 10000]
seeds: [0, 1, 2, 3, 4]
set: {phases.1.trials: 100}
