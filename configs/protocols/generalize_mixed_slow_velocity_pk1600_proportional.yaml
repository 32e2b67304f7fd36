# generalize_mixed_slow_velocity_pk1600.yaml (the same training, the 1,600-cell model and the six
# held-out references) on the proportional pressure loop (plant.pressure_controller.kind:
# proportional), which has no hold band, as the authors' model has none, and with the warm-up
# held on the reference's own first state (feedforward_warmup_state: desired) instead of the
# previewed one. Why:
# - the SNN alone misses 1.0 of PD on small held-out references on the bang-bang loop, and what
#   every learner alone lacks there is the step the hold band asks for at each reversal
#   (docs/protocols.md, "What a learner alone lacks on the small references"); without the band
#   the noise-free filter alone meets 1.0 on all six of the second fresh set;
# - what is then left of the SNN's miss on the smallest reference is partly the start of each
#   trial: a warm-up held on the previewed state leaves the decoder's 100 ms low-pass at the
#   command for the state 100 ms ahead, which the lead preview does not undo at t = 0, and partly
#   the SNN's precision, which the 1,600 cells improve (docs/protocols.md, "A pressure loop
#   without a hold band").
# Ratios to PD are against PD on the same loop (PD is better on it: 1.384 deg against 1.415 on
# the main job's sine, 0.329 against 0.405 on the smallest fresh reference).
# configs/sweeps/protocol_generalize_mixed_slow_velocity_pk1600*_proportional.yaml run it on the
# eighteen held-out references and the second fresh set, seeds 0-4.
base: generalize_mixed_slow_velocity_pk1600.yaml
set:
  name: generalize_mixed_slow_velocity_pk1600_proportional
  plant.pressure_controller.kind: proportional
  feedforward_warmup_state: desired
