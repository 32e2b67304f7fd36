# The generalize protocol with the SNN told the reference P ms ahead (feedforward_preview_ms: the
# learner gets q_d(t + P), qdot_d(t + P); PD, teaching and errors stay at t), P = 0 / 100 / 150 / 200 ms,
# seeds 0-4: does preview take the decoder filter's lag out of the learned map
# (docs/protocols.md, "Preview")? Then
#   python -m experiments.protocol_report runs/protocol_generalize_preview --wide --markdown --by feedforward_preview_ms
name: protocol_generalize_preview
base: ../protocols/generalize.yaml
grid:
  feedforward_preview_ms: [0.0, 100.0, 150.0, 200.0]
seeds: [0, 1, 2, 3, 4]
