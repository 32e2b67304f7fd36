# The main job: PD alone, then PD + SNN feed-forward with learning, then both tested with
# learning off, and the SNN feed-forward alone (the paper's Fig. 4 a and b).
name: ff_pd
seed: 0
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, offset_deg: 0.0, duration_s: 4.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
phases:
  - {name: pd_baseline, controller: pd,    learning: false, trials: 1}
  - {name: train,       controller: pd+ff, learning: true,  trials: 30}
  - {name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}
  - {name: test_ff,     controller: ff,    learning: false, trials: 1}
