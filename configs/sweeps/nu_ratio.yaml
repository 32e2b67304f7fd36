# nu0:nu1 ratio, LTP against LTD: nu1 as in the main config, nu0 at 0.5, 0.8, 1, 1.25 and 2
# times its (drift-balanced) value. Off balance the weights drift at zero error, which is the
# question, so the balance check is off.
base: ../ff_pd.yaml
grid:
  cerebellum.learning.nu0: [{times: 0.5}, {times: 0.8}, null, {times: 1.25}, {times: 2}]
seeds: [0, 1, 2]
set:
  cerebellum.learning.drift_tolerance: .inf
