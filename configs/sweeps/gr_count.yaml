# Granule layer size, 100 to 10,000 cells. GR cells are an angle x velocity grid
# (encoding.gr_grid, product = sizes.gr), and every bin needs its own mossy fibre
# (bins <= mf / 4), so the MF count grows with the grid: mf = 4 x bins per side.
# A paired entry (a list of mappings) sets the three keys together.
base: ../ff_pd.yaml
grid:
  gr_count:
    - {cerebellum.sizes.gr: 100,   cerebellum.encoding.gr_grid: [10, 10],   cerebellum.sizes.mf: 80}
    - {cerebellum.sizes.gr: 400,   cerebellum.encoding.gr_grid: [20, 20],   cerebellum.sizes.mf: 80}
    - {cerebellum.sizes.gr: 1600,  cerebellum.encoding.gr_grid: [40, 40],   cerebellum.sizes.mf: 160}
    - {cerebellum.sizes.gr: 4900,  cerebellum.encoding.gr_grid: [70, 70],   cerebellum.sizes.mf: 280}
    - {cerebellum.sizes.gr: 10000, cerebellum.encoding.gr_grid: [100, 100], cerebellum.sizes.mf: 400}
seeds: [0, 1, 2]
