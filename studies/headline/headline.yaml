# README's headline table: every one-joint task with every named model, seeds 0-2 (multi_joint,
# the model for arms of several joints, is measured on them in studies/multijoint/).
# python -m experiments.sweep studies/headline/headline.yaml --workers 2
# python -m experiments.headline runs/headline --markdown
name: headline
tasks: [../../configs/tasks/sine.yaml, ../../configs/tasks/payload.yaml, ../../configs/tasks/generalize.yaml,
        ../../configs/tasks/generalize_mixed.yaml, ../../configs/tasks/disturbance.yaml,
        ../../configs/tasks/context_switch.yaml, ../../configs/tasks/authors.yaml]
models: [paper, tuned, generalist, authors, adaptive_filter, ilc]
seeds: [0, 1, 2]
