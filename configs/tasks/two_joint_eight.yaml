# two_joint_eight: the two-joint arm's tip draws a figure-eight. The two-joint MuJoCo arm
# of two_joint_sines.yaml, its tip (the forearm's end) on an eight 200 mm long and 80 mm across in
# the arm's vertical plane, one eight in 4 s (0.25 Hz along it, 0.5 Hz across), centred where the
# shoulder is at 0.35 rad and the elbow at 0.9 rad (the tip 0.39 m out to the side and 0.38 m
# down) and tilted 45 deg so that its long axis runs across the arm, not along it. The joints'
# references come from the path by inverse kinematics in the task (plant/mujoco_reference.py),
# never from the learner. Each pair of muscles is mounted with its neutral angle at the eight's
# centre posture. A tip payload is put on for 10 trials with learning on, then taken off for 10.
name: two_joint_eight
model: multi_joint
seed: 0
dt_ms: 1.0
trajectory:
  kind: tip_figure_eight
  frequency_hz: 0.25
  duration_s: 4.0
  tip: {centre_posture_rad: [0.35, 0.9], semi_axes_m: [0.10, 0.04], plane: xz, tilt_deg: 45.0, site: tip}
plant:
  kind: mujoco
  mujoco:
    mjcf: two_joint_arm
    joints:
      - {hinge: shoulder, neutral_angle_rad: 0.35, range_rad: [-0.6, 1.3]}
      - {hinge: elbow, neutral_angle_rad: 0.9, range_rad: [0.1, 1.7]}
    start_pressures: holding
# per joint, the best stable gains of a PD-alone grid on this reference that also settle with the
# payload on (studies/multijoint/pd_per_joint.py, docs/mujoco.md)
pd:
  joints: [{kp: 1.775e+6, kd: 8.0e+4}, {kp: 3.525e+6, kd: 2.0e+4}]
# pd_loaded first: a run's summary ratios are over the last PD-alone phase, the nominal arm's
phases:
  - {name: pd_loaded,   controller: pd,    plant: {mujoco: {payload_mass_kg: 0.2}}}
  - {name: pd_baseline, controller: pd}
  - {name: train,       controller: pd+ff, learning: true, trials: 40}
  - {name: test_pd_ff,  controller: pd+ff}
  - {name: test_ff,     controller: ff}
  - {name: loaded,      controller: pd+ff, learning: true, trials: 10, plant: {mujoco: {payload_mass_kg: 0.2}}}
  - {name: unloaded,    controller: pd+ff, learning: true, trials: 10}
