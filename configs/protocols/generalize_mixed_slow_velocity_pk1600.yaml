# generalize_mixed_slow_velocity.yaml with twice the Purkinje, olive and DCN cells (1,600 each, 800
# antagonistic pairs). Why: on that config the SNN alone's seed spread on slow held-out references
# is climbing-fibre noise frozen into the learned weights (a replay with every test-trial noise
# source fixed moves it little), and each Purkinje cell has its own olive cell, so more of them
# average it down (docs/protocols.md, "What the dense code leaves on the slowest references").
# Measured (seeds 0-4, the eighteen held-out references of the three sweeps below, run with the
# same sizes as --set lines): the SNN alone at 0.587-0.884 of PD on the means of sixteen, against
# 0.619-0.931 with 800 cells, and 10 of 90 seed values over 1.0, against 14; the two references
# with a 0.17-0.18 Hz line, below the slowest trained one, stay over 1.0 (1.137 and 1.055). PD + SNN
# at or below 0.189 of PD on all eighteen. It costs twice the run time (about 500 s against 270 s
# on the 2-core python machine), which is why it is not the base config.
# configs/sweeps/protocol_generalize_mixed_slow_velocity_pk1600*.yaml run it on seeds 0-4.
base: generalize_mixed_slow_velocity.yaml
set:
  cerebellum.sizes.pk: 1600
  cerebellum.sizes.io: 1600
  cerebellum.sizes.dcn: 1600
