"""Figures of a run on a plant of several joints (Agg backend, PNG files in ``<run>/figures/``).

- ``tracking_<hinge>.png``, one per joint: (a) PD + learner against PD alone and the joint's
  desired angle, (b) the learner's feed-forward alone (the paper's Fig. 4, per joint).
- ``tip_path.png`` (a tip path): the site's desired path and where PD, PD + learner and the
  learner alone took it, in the path's plane.
- ``learning_curve.png``: per trial of every learning phase, each joint's RMSE and the overall.
- ``commands.png``: each joint's PD and feed-forward commands over a PD + learner trial.
- ``raster.png`` and ``weights.png`` as for one joint (:mod:`experiments.run.figures`).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.config.config import Config  # noqa: E402
from experiments.run.feedforward import LABELS  # noqa: E402
from experiments.run.figures import raster, save_figure, weights  # noqa: E402
from experiments.run.rundir import RunDir  # noqa: E402

__all__ = ["make_all"]


def _trace(cfg: Config, traces: dict, controller: str):
    """The last trial of the last learning-off phase using ``controller`` on the task's own world
    (no plant of its own: a payload phase's PD alone is not the baseline), else on any world."""
    found = {True: None, False: None}
    for ph in cfg.phases:
        if ph.controller == controller and not ph.learning:
            series = RunDir.trial_series(traces, ph.name, ph.trials - 1)
            if series is not None:
                found[ph.plant is None] = (ph.name, series)
    return found[True] or found[False]


def tracking(cfg: Config, traces: dict, joint: int, hinge: str, path) -> None:
    name = LABELS[cfg.feedforward]
    pd, both, ff = (_trace(cfg, traces, c) for c in ("pd", "pd+ff", "ff"))
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ref = next((t for t in (both, pd, ff) if t is not None), None)
    for ax in axes:
        if ref is not None:
            ax.plot(ref[1]["time_s"], ref[1]["desired_deg"][:, joint], "k--", lw=1.2, label="desired")
        ax.set_ylabel(f"{hinge} angle [deg]")
        ax.grid(alpha=0.3)
    for ax, found, color, label in ((axes[0], pd, "tab:blue", "PD alone"), (axes[0], both, "tab:red", f"PD + {name}"),
                                    (axes[1], ff, "tab:green", f"{name} alone")):
        if found is not None:
            ax.plot(found[1]["time_s"], found[1]["measured_deg"][:, joint], color=color, label=f"{label} ({found[0]})")
    axes[0].set_title(f"{hinge}: (a) PD feedback + {name} feed-forward against PD alone")
    axes[1].set_title(f"{hinge}: (b) {name} feed-forward alone")
    axes[1].set_xlabel("time in trial [s]")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:  # (a run without that controller leaves a panel empty)
            ax.legend(loc="upper right", fontsize=8)
    save_figure(fig, path)


def tip_path(cfg: Config, traces: dict, path) -> bool:
    found = {c: _trace(cfg, traces, c) for c in ("pd", "pd+ff", "ff")}
    ref = next((t for t in found.values() if t is not None and "tip_desired_m" in t[1]), None)
    if ref is None:
        return False
    i, j = cfg.trajectory.tip.axes
    axis = "xyz"
    fig, ax = plt.subplots(figsize=(6, 5))
    d = ref[1]["tip_desired_m"] * 1e3
    ax.plot(d[:, i], d[:, j], "k--", lw=1.2, label="desired")
    name = LABELS[cfg.feedforward]
    for (controller, got), color, label in zip(found.items(), ("tab:blue", "tab:red", "tab:green"),
                                               ("PD alone", f"PD + {name}", f"{name} alone")):
        if got is not None and "tip_measured_m" in got[1]:
            m = got[1]["tip_measured_m"] * 1e3
            ax.plot(m[:, i], m[:, j], color=color, lw=1, label=f"{label} ({got[0]})")
    ax.set_xlabel(f"{axis[i]} [mm]")
    ax.set_ylabel(f"{axis[j]} [mm]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"The tip's path ({cfg.trajectory.tip.site})")
    save_figure(fig, path)
    return True


def learning_curve(cfg: Config, metrics: dict, path) -> None:
    hinges = cfg.plant.mujoco.hinges
    fig, ax = plt.subplots(figsize=(7, 4))
    x0 = 0
    for ph in cfg.phases:
        got = metrics["phases"].get(ph.name)
        if not got or not ph.learning:
            continue
        x = np.arange(x0, x0 + len(got["rmse_deg"])) + 1
        ax.plot(x, got["rmse_deg"], "k-", lw=1.5, label=f"{ph.name}: overall" if x0 == 0 else None)
        for k, h in enumerate(hinges):
            ax.plot(x, got[f"rmse_deg.{h}"], "o-", ms=2.5, lw=1, color=f"C{k}", label=h if x0 == 0 else None)
        ax.axvline(x0 + 0.5, color="0.8", lw=0.8)
        x0 += len(got["rmse_deg"])
    for k, h in enumerate(hinges):
        pd = metrics["summary"].get(f"pd_rmse_deg.{h}")
        if pd is not None:
            ax.axhline(pd, color=f"C{k}", ls="--", lw=0.8, label=f"PD alone, {h}")
    ax.set_xlabel("training trial (phases in order)")
    ax.set_ylabel("RMSE [deg]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Learning curve per joint")
    save_figure(fig, path)


def commands(cfg: Config, traces: dict, path) -> bool:
    found = _trace(cfg, traces, "pd+ff") or _trace(cfg, traces, "pd")
    if found is None:
        return False
    name, s = found
    hinges = cfg.plant.mujoco.hinges
    fig, axes = plt.subplots(len(hinges), 1, figsize=(8, 1.9 * len(hinges) + 1), sharex=True, squeeze=False)
    for k, (ax, h) in enumerate(zip(axes[:, 0], hinges)):
        ax.plot(s["time_s"], s["u_fb_kpa"][:, k], color="tab:blue", lw=1, label="u_fb (PD)")
        ax.plot(s["time_s"], s["u_ff_kpa"][:, k], color="tab:green", lw=1, label=f"u_ff ({LABELS[cfg.feedforward]})")
        ax.set_ylabel(f"{h} [kPa]", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[0, 0].set_title(f"Pressure-difference commands per joint ({name})")
    axes[-1, 0].set_xlabel("time in trial [s]")
    save_figure(fig, path)
    return True


def make_all(cfg: Config, run: RunDir, metrics: dict, traces: dict, weights_by_phase: dict) -> list:
    """Write every figure of a run of several joints the data allows; return their paths."""
    made = []
    for k, h in enumerate(cfg.plant.mujoco.hinges):
        tracking(cfg, traces, k, h, run.figure(f"tracking_{h}.png"))
        made.append(run.figure(f"tracking_{h}.png"))
    if any(ph.learning for ph in cfg.phases):
        learning_curve(cfg, metrics, run.figure("learning_curve.png"))
        made.append(run.figure("learning_curve.png"))
    for fn, name, args in ((tip_path, "tip_path.png", (cfg, traces)), (commands, "commands.png", (cfg, traces)),
                           (raster, "raster.png", (cfg, traces)), (weights, "weights.png", (weights_by_phase,))):
        if fn(*args, run.figure(name)):
            made.append(run.figure(name))
    return made
