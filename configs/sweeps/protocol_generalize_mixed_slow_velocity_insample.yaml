# Every learner trained on the slowest fresh held-out reference itself, the 0.18 Hz 10 deg sine
# (protocol_generalize_mixed_slow_velocity_fresh.yaml is the base: the same model, the same 80
# trials, tests and eighteen-reference report), instead of on the mix: the floor of each learner
# alone on a reference it was trained on, against which the same learner's miss there after the mix
# reads as part floor, part generalisation. Seeds 0-4 (the filter and ILC have no random draws).
# Then
#   python -m experiments.protocol_report runs/protocol_generalize_mixed_slow_velocity_insample --wide --markdown
# (docs/protocols.md, "What the dense code leaves on the slowest references").
base: protocol_generalize_mixed_slow_velocity_fresh.yaml
set:
  phases.0.references: [{frequency_hz: 0.18, amplitude_deg: 10.0}]
  phases.1.references: [{frequency_hz: 0.18, amplitude_deg: 10.0}]
grid:
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
