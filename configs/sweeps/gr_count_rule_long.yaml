# gr_count_rule.yaml with 2.5 times the training (100 trials instead of 40), for 100 and 1,000
# cells: does either still improve after the main job's 40 trials, and does the order of the
# sizes hold with more training? (10,000 cells cost 2.6 ms a step; their learning curve is read
# from gr_count_rule's 40 trials.) docs/ablations.md.
base: ../ff_pd.yaml
grid:
  cerebellum.sizes.gr: [100, 1000]
seeds: [0, 1, 2, 3, 4]
set: {phases.1.trials: 100}
