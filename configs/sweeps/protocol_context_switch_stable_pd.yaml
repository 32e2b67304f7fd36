# The payload-switching protocol (configs/protocols/context_switch.yaml) on the stable PD loop of
# configs/protocols/payload_stable_pd.yaml (kp 2.25e6: no limit cycle with the payload), every
# feed-forward learner, seeds 0-4 (docs/protocols.md). The table:
#   python -m experiments.protocol_report runs/protocol_context_switch_stable_pd --wide --markdown
name: protocol_context_switch_stable_pd
base: ../protocols/context_switch.yaml
grid:
  pd.kp: [2.25e+6]
  feedforward: [snn, adaptive_filter, ilc]
seeds: [0, 1, 2, 3, 4]
