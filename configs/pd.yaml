# PD feedback alone on the shipped sine: the baseline every other config is compared with.
# Gains: the best point of the grid in docs/results.md (python -m experiments.tune_pd configs/pd.yaml ...).
name: pd
seed: 0
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
phases:
  - {name: pd_baseline, controller: pd, learning: false, trials: 1}
