# The payload-switching protocol (configs/protocols/context_switch.yaml) with and without a context
# signal, every feed-forward learner, seeds 0-4, on the main job's PD loop (docs/protocols.md,
# "A context signal"). contexts 1: the learner is blind to the phases' labels (the shipped model);
# contexts 2: it is told the label, the nominal arm 0 and the loaded arm 1 (the SNN: 4 context
# mossy fibres per label and a 10 x 10 granule sub-grid per label, 200 cells; the adaptive filter: a
# weight vector per label; ILC: a stored command per label). The table:
#   python -m experiments.protocol_report runs/protocol_context_signal --wide --markdown \
#       --by feedforward,cerebellum.encoding.contexts,adaptive_filter.contexts,ilc.contexts
name: protocol_context_signal
base: ../protocols/context_switch.yaml
grid:
  learner:
    - {feedforward: snn, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: snn, cerebellum.encoding.contexts: 2, cerebellum.sizes.gr: 200, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: adaptive_filter, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 2, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 1}
    - {feedforward: ilc, cerebellum.encoding.contexts: 1, cerebellum.sizes.gr: 100, adaptive_filter.contexts: 1, ilc.contexts: 2}
seeds: [0, 1, 2, 3, 4]
