# Feed-forward gain: pressure command per Hz of agonist-minus-antagonist DCN rate, 0.25 to 4
# times the main config's.
base: ../ff_pd.yaml
grid:
  cerebellum.decoding.gain_pa_per_hz: [{times: 0.25}, {times: 0.5}, null, {times: 2}, {times: 4}]
seeds: [0, 1, 2]
