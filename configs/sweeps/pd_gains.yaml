# PD gain grid: how much the learned feed-forward adds on top of weaker and stronger feedback,
# kp from 0.25 to 2 and kd from 0.5 to 2 times the main config's gains.
base: ../ff_pd.yaml
grid:
  pd.kp: [{times: 0.25}, {times: 0.5}, null, {times: 2}]
  pd.kd: [{times: 0.5}, null, {times: 2}]
seeds: [0, 1, 2]
