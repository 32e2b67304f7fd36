# gr_count.yaml with the granule cells' drive held: a 10 x 10 grid gives each granule cell two
# mossy fibres of each desired variable, the finer grids one, so there the MF->GR weight is
# doubled (2.8 -> 5.6 mV) to give the same mean depolarisation. Tests docs/ablations.md's reading
# that the finer grids fail because their granule cells stay below threshold. Every grid here is
# the whole layer (one copy), so the scaling rule (cerebellum.scaling) changes nothing; the rule's
# own sweep is gr_count_rule.yaml.
base: ../ff_pd.yaml
grid:
  gr_count:
    - {cerebellum.sizes.gr: 100,   cerebellum.encoding.gr_grid: [10, 10],   cerebellum.sizes.mf: 80,  cerebellum.connectivity.mf_gr_mv: 2.8}
    - {cerebellum.sizes.gr: 400,   cerebellum.encoding.gr_grid: [20, 20],   cerebellum.sizes.mf: 80,  cerebellum.connectivity.mf_gr_mv: 5.6}
    - {cerebellum.sizes.gr: 1600,  cerebellum.encoding.gr_grid: [40, 40],   cerebellum.sizes.mf: 160, cerebellum.connectivity.mf_gr_mv: 5.6}
    - {cerebellum.sizes.gr: 4900,  cerebellum.encoding.gr_grid: [70, 70],   cerebellum.sizes.mf: 280, cerebellum.connectivity.mf_gr_mv: 5.6}
    - {cerebellum.sizes.gr: 10000, cerebellum.encoding.gr_grid: [100, 100], cerebellum.sizes.mf: 400, cerebellum.connectivity.mf_gr_mv: 5.6}
seeds: [0, 1, 2]
