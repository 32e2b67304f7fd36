"""One experiment: phases of trials through the closed loop, written to a run directory.

Files (DESIGN.md): ``config.yaml`` (written by the runner), ``metrics.json`` (rewritten after
every trial, so a stopped run keeps what it finished), ``trace.npz`` (each phase's last trial, or
every trial with ``recording.trace_all_trials``; plus the spike raster), ``weights.pt`` (the
cerebellum's state after each phase, and its initial state), ``figures/*.png``.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from plant import PamArm, PDController

from . import rundir
from .config import Config
from .loop import TrialResult, run_trial
from .metrics import TRIAL_METRICS, summarize, trial_metrics


def _progress(total: int, enabled: bool):
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm comes with bindsnet
        return None
    return tqdm(total=total, unit="trial", disable=not enabled, dynamic_ncols=True)


def uses_cerebellum(cfg: Config) -> bool:
    return any(ph.controller != "pd" for ph in cfg.phases)


def run_experiment(cfg: Config, run_dir: Path, config_path: str, progress: bool = False) -> dict:
    """Run every phase of ``cfg``; write the run directory; return ``metrics.json``'s content."""
    run_dir = Path(run_dir)
    arm = PamArm(cfg.plant, dt_s=cfg.dt_s)
    pd = PDController(cfg.pd, dt_s=cfg.dt_s)
    cerebellum = None
    weights = {}
    if uses_cerebellum(cfg):
        import torch

        from cerebellum_snn.controller import CerebellarController

        # the network's tensors are tiny: one thread is fastest, and it keeps parallel runs
        # (sweeps, other users of the machine) from oversubscribing the cores
        torch.set_num_threads(1)
        cerebellum = CerebellarController(cfg.cerebellum, dt_ms=cfg.dt_ms, seed=cfg.seed)
        weights["initial"] = cerebellum.state_dict()

    metrics = {
        "name": cfg.name,
        "seed": cfg.seed,
        "config_path": config_path,
        "status": "running",
        "phases": {},
        "summary": summarize(cfg.phases, {}),
        "timing": {"simulated_s": 0.0, "wall_s": 0.0, "realtime_factor": None},
    }
    traces: dict[str, np.ndarray] = {}
    bar = _progress(sum(ph.trials for ph in cfg.phases), progress)
    t0 = time.perf_counter()
    simulated = 0.0
    for phase in cfg.phases:
        pm = {"controller": phase.controller, "learning": phase.learning, **{m: [] for m in TRIAL_METRICS}}
        metrics["phases"][phase.name] = pm
        for trial in range(phase.trials):
            if bar is not None:
                bar.set_description(f"{phase.name} {trial + 1}/{phase.trials}")
            result = run_trial(cfg, phase, arm, pd, cerebellum)
            m = trial_metrics(result.series["desired_deg"], result.series["measured_deg"])
            for key in TRIAL_METRICS:
                pm[key].append(m[key])
            simulated += cfg.trajectory.duration_s
            if cfg.recording.trace_all_trials or trial == phase.trials - 1:
                _add_trace(traces, phase.name, trial, result)
            metrics["summary"] = summarize(cfg.phases, metrics["phases"])
            metrics["timing"] = _timing(simulated, time.perf_counter() - t0)
            rundir.write_json(run_dir / "metrics.json", metrics)
            if bar is not None:
                bar.set_postfix(rmse_deg=f"{m['rmse_deg']:.3f}")
                bar.update(1)
        if cerebellum is not None:
            weights[phase.name] = cerebellum.state_dict()
            rundir.write_torch(run_dir / "weights.pt", weights)
        rundir.write_npz(run_dir / "trace.npz", traces)
    if bar is not None:
        bar.close()
    metrics["status"] = "finished"
    metrics["timing"] = _timing(simulated, time.perf_counter() - t0)
    rundir.write_json(run_dir / "metrics.json", metrics)

    from . import plots

    plots.make_all(cfg, run_dir, metrics, traces, weights)
    return metrics


def _timing(simulated_s: float, wall_s: float) -> dict:
    return {
        "simulated_s": simulated_s,
        "wall_s": wall_s,
        "realtime_factor": simulated_s / wall_s if wall_s > 0 else None,
    }


def _add_trace(traces: dict, phase: str, trial: int, result: TrialResult) -> None:
    """Keys ``<phase>/<trial>/<field>`` and ``<phase>/<trial>/raster/<population>``."""
    for name, arr in result.series.items():
        traces[f"{phase}/{trial}/{name}"] = arr
    for name, arr in result.raster.items():
        traces[f"{phase}/{trial}/raster/{name}"] = arr
