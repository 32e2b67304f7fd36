# Inferior olive maximum rate (at |teaching error| >= 1): how strongly errors drive LTD.
# 0.6 to 4 times the main config's; the baseline rate (and so the drift balance) stays, and
# the maximum must stay above it.
base: ../ff_pd.yaml
grid:
  cerebellum.encoding.io_max_rate_hz: [{times: 0.6}, {times: 0.8}, null, {times: 2}, {times: 4}]
seeds: [0, 1, 2]
