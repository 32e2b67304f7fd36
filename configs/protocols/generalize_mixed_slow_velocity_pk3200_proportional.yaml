# generalize_mixed_slow_velocity_pk1600_proportional.yaml (the proportional pressure loop, the
# warm-up held on the reference's own first state, the six held-out references) with the
# Purkinje, olive and DCN layers doubled again: 3,200 cells each (1,600 antagonistic pairs;
# 4,000 granule cells as there). Why: the 1,600-cell model's one miss of the SNN-alone target on
# this loop is the smallest held-out reference (the second fresh set's 8 deg random one, 1.047 of
# PD over seeds 0-9), and the SNN's own command noise there, which more cells average down, is
# about half its error. Measured (seeds 0-4, the 24 held-out references of the four sweeps
# configs/sweeps/protocol_generalize_mixed_slow_velocity_pk3200*_proportional.yaml, which set the
# same three sizes): the SNN alone under 1.0 of PD on every reference on every seed (at most
# 0.996), PD + SNN at most 0.144, at 1.5x the trained amplitude 0.292-0.307. On seeds 5-9 the 8 deg
# random reference is at 0.988 on the mean, two seeds of five over. A run takes about 600 s with
# two at a time on the 2-core python machine, against about 340 s with 1,600 cells, which is why
# it is not the base config (docs/protocols.md, "Seeds no choice saw (5-9), and 3,200 cells").
base: generalize_mixed_slow_velocity_pk1600_proportional.yaml
set:
  name: generalize_mixed_slow_velocity_pk3200_proportional
  cerebellum.sizes.pk: 3200
  cerebellum.sizes.io: 3200
  cerebellum.sizes.dcn: 3200
