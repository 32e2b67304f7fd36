# The granule layer grown under the scaling rule (cerebellum_snn.scaling, docs/model.md section 2,
# "Scaling the granule layer"): sizes.gr alone, every other value derived from it. 1,000 and 10,000
# cells are 10 and 100 copies of the main job's 10 x 10 grid on 4 and 10 copies of its 80 mossy
# fibres, with the GR->PK weights, w_max and both learning rates times 100 / N_GR and the MF->DCN
# weight times 1 / (MF copies). Seeds 0-4, the main job's 40 training trials; docs/ablations.md.
base: ../ff_pd.yaml
grid:
  cerebellum.sizes.gr: [100, 1000, 10000]
seeds: [0, 1, 2, 3, 4]
