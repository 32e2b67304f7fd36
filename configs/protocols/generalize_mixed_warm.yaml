# generalize_mixed_anneal.yaml (mixed training on generalize_pk800.yaml's model, the reference
# 100 ms ahead for the decoder's lag, 20 last trials at a quarter of the learning rates) with a
# warm-up before every trial: the learner runs 500 ms on the trial's first desired state, the arm
# held at rest where it starts, learning off and its command not applied
# (feedforward_warmup_ms), so that a trial starts at that state's operating point instead of
# from a network at rest and a zero command: five of the decoder filter's 100 ms time
# constants. A cerebellum that keeps running while the arm is held does not start each
# movement from rest; the SNN alone's largest error was its first half second.
# docs/protocols.md, "A warm-up before each trial"; configs/sweeps/protocol_generalize_mixed_warm.yaml
# runs every learner on seeds 0-4.
base: generalize_mixed_anneal.yaml
set:
  feedforward_warmup_ms: 500.0
