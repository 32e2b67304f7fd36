# Kernel time scale: tau of K((t_k - t)/tau) (Eq. 3), from 0.1 to 2 times the main config's.
# nu1 moves inversely (tau * nu1 constant), which keeps both the drift-balanced nu0
# (0.75 tau nu1 r_IO0) and the total LTD per unit of error (the kernel's integral is
# 0.75 tau) unchanged: only the time scale of the LTD window changes.
base: ../ff_pd.yaml
grid:
  tau_kernel:
    - {cerebellum.learning.tau_kernel_ms: {times: 0.1},  cerebellum.learning.nu1: {times: 10}}
    - {cerebellum.learning.tau_kernel_ms: {times: 0.25}, cerebellum.learning.nu1: {times: 4}}
    - {cerebellum.learning.tau_kernel_ms: {times: 0.5},  cerebellum.learning.nu1: {times: 2}}
    - {cerebellum.learning.tau_kernel_ms: null,          cerebellum.learning.nu1: null}
    - {cerebellum.learning.tau_kernel_ms: {times: 2},    cerebellum.learning.nu1: {times: 0.5}}
seeds: [0, 1, 2]
