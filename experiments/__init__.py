"""Configs, the lock-step closed loop, runner, sweeps, metrics, plots and the benchmark."""
