# No LTP: the per-GR-spike potentiation (Eq. 1) off, nu0 = 0, against the main config's rule.
# nu0 = 0 is far from the drift-balanced value, so the balance check is switched off.
base: ../ff_pd.yaml
grid:
  cerebellum.learning.nu0: [null, 0.0]
seeds: [0, 1, 2]
set:
  cerebellum.learning.drift_tolerance: .inf
