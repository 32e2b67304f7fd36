# No LTD: the climbing-fibre-driven depression (Eqs. 2-3) off, nu1 = 0, against the main
# config's rule (null: the base's value). With nu1 = 0 the drift-balanced nu0 is 0 and the
# params skip the balance check.
base: ../ff_pd.yaml
grid:
  cerebellum.learning.nu1: [null, 0.0]
seeds: [0, 1, 2]
