# The payload protocol (configs/protocols/payload.yaml, the same phases and model) on a PD loop
# that does not limit-cycle with the payload: kp 2.25e6 Pa/rad instead of the main job's 2.5e6.
# With the main job's PD, PD alone on the arm oscillates at 7-16 Hz with any tip payload from
# 0.05 kg on (the relay pressure loop with more inertia), and at 0.125 kg that oscillation is 0.34
# of PD's error, which no learner whose command is a smooth function of the reference removes
# (docs/protocols.md, "Payload adaptation"). kp 2.25e6 is the largest kp on a 0.25e6 grid below
# 2.5e6 (kd kept at 2e4) whose loop shows no such line at any payload up to 0.25 kg:
#   python -m experiments.run scripts/payload_limit_cycle.yaml --set pd.kp=2.25e+6
#   PYTHONPATH=. python scripts/limit_cycle.py RUN_DIR
# It is not tuned on any learner's result. It costs the main job's yardstick: PD alone is 1.559 deg
# on the nominal arm here against 1.415, so ratios to PD are not comparable with payload.yaml's.
# Another learner:
#   python -m experiments.run configs/protocols/payload_stable_pd.yaml --set feedforward=adaptive_filter   (or ilc)
base: payload.yaml
set:
  pd.kp: 2.25e+6
