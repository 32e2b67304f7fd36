# Feed-forward gain: pressure command per Hz of agonist-minus-antagonist DCN rate.
base: ../ff_pd.yaml
grid:
  cerebellum.decoding.gain_pa_per_hz: [250.0, 500.0, 1000.0, 2000.0, 4000.0]
seeds: [0, 1, 2]
