# The generalize protocol on the wide-field, trained-span model (configs/protocols/
# generalize_trained_span.yaml) with 80, 400 and 800 Purkinje-olive-DCN pairs (sizes.pk = io = dcn
# = 160, 800, 1,600; the paper's is 160), seeds 0-4: does averaging more Purkinje cells, each
# learning from its own climbing fibre, carry the learned map to references never trained
# (docs/protocols.md, "More Purkinje cells")? Then
#   python -m experiments.protocol_report runs/protocol_generalize_pk --wide --markdown --by cerebellum.sizes.pk
#   (every seed: docs/yardsticks/protocol_generalize_pk.txt)
#   PYTHONPATH=. python scripts/pk_map_noise.py runs/protocol_generalize_pk/*
name: protocol_generalize_pk
base: ../protocols/generalize_trained_span.yaml
grid:
  pk_cells:
    - {cerebellum.sizes.pk: 160, cerebellum.sizes.io: 160, cerebellum.sizes.dcn: 160}
    - {cerebellum.sizes.pk: 800, cerebellum.sizes.io: 800, cerebellum.sizes.dcn: 800}
    - {cerebellum.sizes.pk: 1600, cerebellum.sizes.io: 1600, cerebellum.sizes.dcn: 1600}
seeds: [0, 1, 2, 3, 4]
