# two_joint_sines: two joints on a physics engine we did not write. The two-joint arm
# (plant/mjcf/two_joint_arm.xml: shoulder and elbow, each link the one-joint arm's two iron rods,
# in a vertical plane), simulated by MuJoCo, a pair of DMSP-20-300 muscles on each hinge under the
# one-joint task's bang-bang pressure loop (docs/mujoco.md). Each joint follows its own 20 deg /
# 0.5 Hz sine, the elbow's a quarter period ahead of the shoulder's (it starts at 20 deg, the arm
# held there at rest); the main task's phases.
name: two_joint_sines
model: multi_joint
seed: 0
dt_ms: 1.0
trajectory:
  kind: joint_sines
  duration_s: 4.0
  joints:
    - {amplitude_deg: 20.0, frequency_hz: 0.5}
    - {amplitude_deg: 20.0, frequency_hz: 0.5, phase_deg: 90.0}
plant:
  kind: mujoco
  mujoco:
    mjcf: two_joint_arm
    joints: [{hinge: shoulder}, {hinge: elbow}]
    start_pressures: holding
# per joint, the best stable gains of a PD-alone grid on this reference (docs/mujoco.md)
pd:
  joints: [{kp: 1.775e+6, kd: 2.0e+4}, {kp: 5.0e+6, kd: 1.0e+4}]
phases:
  - {name: pd_baseline, controller: pd,    learning: false, trials: 1}
  - {name: train,       controller: pd+ff, learning: true,  trials: 40}
  - {name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}
  - {name: test_ff,     controller: ff,    learning: false, trials: 1}
