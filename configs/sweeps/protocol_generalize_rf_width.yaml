# The generalize protocol with the SNN under the scaling rule (sizes.gr 1,000 and 10,000) and wider
# mossy-fibre receptive fields (encoding.rf_width 1.25 and 1.5 centre spacings; 1.0 is the main
# job's), seeds 0-4: do broader, more numerous granule cells carry the learned map to references
# never trained (docs/protocols.md, "Wider fields on a larger granule layer")? Then
#   python -m experiments.protocol_report runs/protocol_generalize_rf_width --wide --markdown
#     --by cerebellum.sizes.gr,cerebellum.encoding.rf_width   (every seed:
#   docs/yardsticks/protocol_generalize_rf_width.txt)
name: protocol_generalize_rf_width
base: ../protocols/generalize.yaml
grid:
  cerebellum.sizes.gr: [1000, 10000]
  cerebellum.encoding.rf_width: [1.25, 1.5]
seeds: [0, 1, 2, 3, 4]
