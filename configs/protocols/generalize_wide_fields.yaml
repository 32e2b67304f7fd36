# The generalize protocol (configs/protocols/generalize.yaml, the same phases) with a larger and
# broader granule code: sizes.gr 1,000 under the scaling rule (10 copies of the 10 x 10 grid) and
# mossy-fibre receptive fields 1.5 centre spacings wide instead of 1.0, so that more granule cells
# are driven at every point and a trained ellipse reaches further into the state space. Not the
# main job's model: on the trained sine it gives PD + SNN / PD 0.142 and SNN alone / PD 0.867
# (seeds 0-4) against the main job's 0.154 and 0.841. docs/protocols.md, "Wider fields on a larger
# granule layer" (configs/sweeps/protocol_generalize_rf_width.yaml measured 1.25 and 1.5 at 1,000
# and 10,000 cells). Another learner: --set feedforward=adaptive_filter (its own rf_width applies).
base: generalize.yaml
set:
  cerebellum.sizes.gr: 1000
  cerebellum.encoding.rf_width: 1.5
