# The generalize protocol on generalize_trained_span.yaml's model (1,000 granule cells, fields 1.5
# spacings wide, the inputs clipped to the trained span) with five times the Purkinje, olive and
# DCN cells: 400 agonist-antagonist pairs instead of the paper's 80 (sizes.pk = io = dcn = 800).
# Each cell of a half sees the same granule spikes and the same coded error, so what differs
# between them is their own climbing-fibre and membrane noise, which the learning freezes into
# their weights; the decoder reads each half's mean rate, so five times the cells leave
# 1/sqrt(5) of that noise in the learned map (scripts/pk_map_noise.py). Nothing else changes:
# every PK cell's statistics do not depend on how many there are (docs/model.md, "Scaling the
# granule layer"). About 2.4 times the wall time of generalize_trained_span.yaml.
# docs/protocols.md, "More Purkinje cells"; configs/sweeps/protocol_generalize_pk.yaml runs
# 160 / 800 / 1,600 cells, seeds 0-4.
base: generalize_trained_span.yaml
set:
  cerebellum.sizes.pk: 800
  cerebellum.sizes.io: 800
  cerebellum.sizes.dcn: 800
