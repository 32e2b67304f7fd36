# No LTD: the climbing-fibre-driven depression (Eqs. 2-3) off, nu1 = 0, against the full rule.
# With nu1 = 0 the drift-balanced nu0 is 0, and the params skip the balance check.
base: ../ff_pd.yaml
grid:
  cerebellum.learning.nu1: [3.0e-3, 0.0]
seeds: [0, 1, 2]
