# The two-joint arm's figure-eight (configs/tasks/two_joint_eight.yaml: PD, PD loaded, 40 training
# trials, tests, then a 0.2 kg tip payload on for 10 learning trials and off for 10) with the
# spiking cerebellum, seeds 0-4 (issue 42); the yardsticks beside it are eight_yardsticks.yaml.
# notes.md's figures: PYTHONPATH=. python studies/multijoint/report.py <out>/eight_learners
tasks: [../../configs/tasks/two_joint_eight.yaml]
models: [tuned, multi_joint]
seeds: [0, 1, 2, 3, 4]
