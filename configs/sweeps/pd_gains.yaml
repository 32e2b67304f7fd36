# PD gain grid: how much the learned feed-forward adds on top of weaker and stronger feedback.
# ff_pd.yaml's gains are kp = 1e6 Pa/rad, kd = 1e4 Pa s/rad.
base: ../ff_pd.yaml
grid:
  pd.kp: [2.5e+5, 5.0e+5, 1.0e+6, 2.0e+6]
  pd.kd: [5.0e+3, 1.0e+4, 2.0e+4]
seeds: [0, 1, 2]
