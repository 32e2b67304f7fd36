# Kernel time scale: tau of K((t_k - t)/tau) (Eq. 3), from 20 ms to 400 ms (216 ms is our default).
# nu0 moves with tau to stay drift-balanced (nu0 = 0.75 tau nu1 r_IO0 = tau * 2.25e-6 with
# nu1 = 3e-3 and r_IO0 = 1 Hz), so only the time scale of the LTD window changes.
base: ../ff_pd.yaml
grid:
  tau_kernel:
    - {cerebellum.learning.tau_kernel_ms: 20.0,  cerebellum.learning.nu0: 4.5e-5}
    - {cerebellum.learning.tau_kernel_ms: 50.0,  cerebellum.learning.nu0: 1.125e-4}
    - {cerebellum.learning.tau_kernel_ms: 100.0, cerebellum.learning.nu0: 2.25e-4}
    - {cerebellum.learning.tau_kernel_ms: 216.0, cerebellum.learning.nu0: 4.86e-4}
    - {cerebellum.learning.tau_kernel_ms: 400.0, cerebellum.learning.nu0: 9.0e-4}
seeds: [0, 1, 2]
