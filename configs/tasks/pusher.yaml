# pusher: seven joints on a physics engine we did not write. Gymnasium's pusher arm
# (its MJCF file, gymnasium/envs/mujoco/assets/pusher.xml), every hinge driven by a pair of
# pneumatic muscles sized for its range, gravity put back (the file has none): the pairs of
# plant/mujoco_examples.py (pulley radii per range, a 20 mm-radius muscle on the shoulder lift),
# each pair's neutral angle at the middle of its range. Each joint follows a 12 deg / 0.5 Hz sine
# about its neutral angle, the joints a seventh of a period apart; the main task's phases.
name: pusher
model: multi_joint
seed: 0
dt_ms: 1.0
trajectory:
  kind: joint_sines
  duration_s: 4.0
  joints:
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: -16.3522, phase_deg: 0.0}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: 25.001, phase_deg: 51.43}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: 5.7296, phase_deg: 102.86}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: -66.5003, phase_deg: 154.29}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: 0.0, phase_deg: 205.71}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: -31.3408, phase_deg: 257.14}
    - {amplitude_deg: 12.0, frequency_hz: 0.5, offset_deg: 0.0, phase_deg: 308.57}
plant:
  kind: mujoco
  mujoco:
    mjcf: "gymnasium:pusher.xml"
    gravity_m_s2: [0.0, 0.0, -9.81]
    start_pressures: holding
    pressure_controller: {kind: proportional}
    joints:
      - {hinge: r_shoulder_pan_joint, pulley_radius_m: 0.015, neutral_angle_rad: -0.285399}
      - {hinge: r_shoulder_lift_joint, pulley_radius_m: 0.030, neutral_angle_rad: 0.43635, muscle: {radius_m: 0.02}}
      - {hinge: r_upper_arm_roll_joint, pulley_radius_m: 0.018, neutral_angle_rad: 0.1}
      - {hinge: r_elbow_flex_joint, pulley_radius_m: 0.025, neutral_angle_rad: -1.16065}
      - {hinge: r_forearm_roll_joint, pulley_radius_m: 0.020, neutral_angle_rad: 0.0}
      - {hinge: r_wrist_flex_joint, pulley_radius_m: 0.050, neutral_angle_rad: -0.547}
      - {hinge: r_wrist_roll_joint, pulley_radius_m: 0.020, neutral_angle_rad: 0.0}
# per joint, from PD-alone grids: the main job's gains ring on some joints; the shoulder pan (the
# arm's largest inertia) damped 5x, most of what its grid gains (studies/multijoint/notes.md)
pd:
  joints:
    - {kp: 2.5e+6, kd: 1.0e+5}
    - {kp: 1.78e+6, kd: 4.0e+4}
    - {kp: 2.5e+6, kd: 2.0e+4}
    - {kp: 2.5e+6, kd: 2.0e+4}
    - {kp: 1.78e+6, kd: 2.0e+4}
    - {kp: 2.5e+6, kd: 2.0e+4}
    - {kp: 1.78e+6, kd: 2.0e+4}
phases:
  - {name: pd_baseline, controller: pd,    learning: false, trials: 1}
  - {name: train,       controller: pd+ff, learning: true,  trials: 40}
  - {name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}
  - {name: test_ff,     controller: ff,    learning: false, trials: 1}
