# The Purkinje population: 80, 400 and 800 agonist-antagonist pairs of Purkinje, olive and DCN
# cells (sizes.pk = io = dcn = 160, 800, 1,600; the paper's is 160), nothing else changed. Each
# cell of a half sees the same granule spikes and its own climbing fibre coding the same error;
# the decoder reads each half's mean rate. Seeds 0-4, the main job's 40 training trials;
# docs/ablations.md, "Purkinje population size".
base: ../ff_pd.yaml
grid:
  pk_cells:
    - {cerebellum.sizes.pk: 160, cerebellum.sizes.io: 160, cerebellum.sizes.dcn: 160}
    - {cerebellum.sizes.pk: 800, cerebellum.sizes.io: 800, cerebellum.sizes.dcn: 800}
    - {cerebellum.sizes.pk: 1600, cerebellum.sizes.io: 1600, cerebellum.sizes.dcn: 1600}
seeds: [0, 1, 2, 3, 4]
