# nu0:nu1 ratio: LTP against LTD. nu1 stays at 3e-3; nu0 is 0.5, 0.8, 1, 1.25 and 2 times the
# drift-balanced 4.86e-4 (so nu0/nu1 = 0.081, 0.130, 0.162, 0.203, 0.324). Off balance the
# weights drift at zero error, which is the point, so the balance check is off.
base: ../ff_pd.yaml
grid:
  cerebellum.learning.nu0: [2.43e-4, 3.888e-4, 4.86e-4, 6.075e-4, 9.72e-4]
seeds: [0, 1, 2]
set:
  cerebellum.learning.drift_tolerance: .inf
