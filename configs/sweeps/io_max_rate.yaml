# Inferior olive maximum rate (at |teaching error| >= 1): how strongly errors drive LTD.
# The baseline rate (1 Hz) stays, so the drift balance is unchanged.
base: ../ff_pd.yaml
grid:
  cerebellum.encoding.io_max_rate_hz: [2.0, 5.0, 10.0, 20.0, 50.0]
seeds: [0, 1, 2]
