"""Figures of a run (Agg backend, PNG files in ``<run>/figures/``).

- ``tracking.png``: in the manner of the paper's Fig. 4, (a) PD + learner against PD alone and
  the desired angle, (b) the learner's feed-forward alone against the desired angle.
- ``learning_curve.png``: RMSE per trial of every learning phase, with the PD baseline.
- ``raster.png``: spikes of every population over the first ``recording.raster_window_s`` (a
  spiking learner only).
- what the learner learned, drawn from what its state holds: ``weights.png``, the SNN's GR->PK
  weight matrix before and after learning; ``filter_weights.png``, the adaptive filter's weights
  per basis signal; ``ilc_command.png``, ILC's stored command over the trial after each phase.
- ``protocol.png``: a protocol's figure (:mod:`experiments.run.protocol_figure`).
- ``pressures_commands.png``: both muscle pressures (and set points) and the PD and
  feed-forward command components over a PD + learner trial.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.config.config import Config  # noqa: E402
from experiments.run import atomic  # noqa: E402
from experiments.run.feedforward import LABELS  # noqa: E402
from experiments.run.protocol_figure import protocol_figure  # noqa: E402
from experiments.run.rundir import INITIAL_KEY, RunDir  # noqa: E402


def last_trace(cfg: Config, traces: dict, controller: str) -> tuple[str, dict] | None:
    """The series of the last trial of the last learning-off phase using ``controller``."""
    found = None
    for ph in cfg.phases:
        if ph.controller == controller and not ph.learning:
            series = RunDir.trial_series(traces, ph.name, ph.trials - 1)
            if series is not None:
                found = (ph.name, series)
    return found


def save_figure(fig, path: Path) -> None:
    atomic.write_figure(path, fig, dpi=110, bbox_inches="tight")
    plt.close(fig)


def tracking(cfg: Config, traces: dict, path: Path) -> None:
    name = LABELS[cfg.feedforward]
    pd = last_trace(cfg, traces, "pd")
    both = last_trace(cfg, traces, "pd+ff")
    ff = last_trace(cfg, traces, "ff")
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ref = next((t for t in (both, pd, ff) if t is not None), None)
    for ax in axes:
        if ref is not None:
            ax.plot(ref[1]["time_s"], ref[1]["desired_deg"], "k--", lw=1.2, label="desired")
        ax.set_ylabel("angle [deg]")
        ax.grid(alpha=0.3)
    if pd is not None:
        axes[0].plot(pd[1]["time_s"], pd[1]["measured_deg"], color="tab:blue", label=f"PD alone ({pd[0]})")
    if both is not None:
        axes[0].plot(both[1]["time_s"], both[1]["measured_deg"], color="tab:red", label=f"PD + {name} ({both[0]})")
    if ff is not None:
        axes[1].plot(ff[1]["time_s"], ff[1]["measured_deg"], color="tab:green", label=f"{name} alone ({ff[0]})")
    axes[0].set_title(f"(a) PD feedback + {name} feed-forward against PD alone")
    axes[1].set_title(f"(b) {name} feed-forward alone")
    axes[1].set_xlabel("time in trial [s]")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:  # (a run without that controller leaves a panel empty)
            ax.legend(loc="upper right", fontsize=8)
    save_figure(fig, path)


def learning_curve(cfg: Config, metrics: dict, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(7, 4))
    x0 = 0
    for ph in cfg.phases:
        got = metrics["phases"].get(ph.name)
        if not got or not ph.learning:
            continue
        y = got["rmse_deg"]
        ax.plot(np.arange(x0, x0 + len(y)) + 1, y, "o-", ms=3, label=f"{ph.name} ({ph.controller})")
        x0 += len(y)
    pd = metrics["summary"].get("pd_rmse_deg")
    if pd is not None:
        ax.axhline(pd, color="tab:blue", ls="--", label="PD alone")
    ax.set_xlabel("training trial")
    ax.set_ylabel("RMSE [deg]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Learning curve")
    save_figure(fig, path)


def raster(cfg: Config, traces: dict, path: Path) -> bool:
    """Spike raster of the first phase trial that recorded one (learning-off PD+SNN preferred)."""
    found = RunDir.trials_with_raster(traces)
    if not found:
        return False
    prefer = [(ph.name, ph.trials - 1) for ph in cfg.phases if ph.controller == "pd+ff" and not ph.learning]
    phase, trial = next((p for p in prefer if p in found), found[-1])
    spikes = RunDir.trial_raster(traces, phase, trial)
    known = ("mf", "gr", "pk", "io", "dcn")
    order = [p for p in known if p in spikes] + sorted(set(spikes) - set(known))
    fig, axes = plt.subplots(len(order), 1, figsize=(8, 1.6 * len(order) + 0.5), sharex=True)
    axes = np.atleast_1d(axes)
    dt_s = cfg.dt_s
    for ax, pop in zip(axes, order):
        s = spikes[pop]
        t_idx, n_idx = np.nonzero(s)
        ax.scatter(t_idx * dt_s, n_idx, s=1.5, marker="|", color="k", linewidths=0.6)
        rate = s.mean() / dt_s if s.size else 0.0
        ax.set_ylabel(f"{pop.upper()}\n({s.shape[1]})", fontsize=8)
        ax.set_ylim(-0.5, s.shape[1] - 0.5)
        ax.text(1.0, 1.0, f"{rate:.1f} Hz mean", transform=ax.transAxes, ha="right", va="bottom", fontsize=7)
    axes[0].set_title(f"Spike raster, {phase} trial {trial}")
    axes[-1].set_xlabel("time in trial [s]")
    save_figure(fig, path)
    return True


def _array(sd: dict, key: str):
    """``sd[key]`` (a tensor or an array) as a numpy array, or None."""
    w = sd.get(key)
    return None if w is None else np.asarray(w.detach().cpu() if hasattr(w, "detach") else w)


def _before_after(weights_by_phase: dict, key: str):
    """(initial, last phase's name, last phase's) values of ``key`` in the saved states, or None."""
    if INITIAL_KEY not in weights_by_phase or len(weights_by_phase) < 2:
        return None
    after_name = list(weights_by_phase)[-1]
    before, after = _array(weights_by_phase[INITIAL_KEY], key), _array(weights_by_phase[after_name], key)
    if before is None or after is None or before.shape != after.shape or after.size == 0:
        return None
    return before, after_name, after


def weights(weights_by_phase: dict, path: Path) -> bool:
    """The SNN's GR->PK weights before and after learning, and their change."""
    found = _before_after(weights_by_phase, "gr_pk_weights")
    if found is None:
        return False
    before, after_name, after = found
    vmax = max(before.max(), after.max())
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, w, title in ((axes[0], before, "before learning"), (axes[1], after, f"after ({after_name})")):
        im = ax.imshow(w.T, aspect="auto", origin="lower", vmin=0, vmax=vmax, cmap="viridis")
        ax.set_title(f"GR->PK {title}")
        ax.set_xlabel("granule cell")
        ax.set_ylabel("Purkinje cell (agonist | antagonist)")
        ax.axhline(w.shape[1] / 2 - 0.5, color="w", lw=0.8)
        fig.colorbar(im, ax=ax)
    d = after - before
    lim = float(np.abs(d).max()) or 1.0
    im = axes[2].imshow(d.T, aspect="auto", origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim)
    axes[2].set_title("change")
    axes[2].set_xlabel("granule cell")
    axes[2].axhline(d.shape[1] / 2 - 0.5, color="k", lw=0.8)
    fig.colorbar(im, ax=axes[2])
    save_figure(fig, path)
    return True


def filter_weights(weights_by_phase: dict, path: Path) -> bool:
    """The adaptive filter's weight per basis signal, before and after learning."""
    found = _before_after(weights_by_phase, "weights_pa")
    if found is None:
        return False
    before, after_name, after = found
    fig, ax = plt.subplots(figsize=(9, 3.6))
    after, before = np.atleast_2d(after), np.atleast_2d(before)  # a row per context label (contexts > 1)
    idx = np.arange(after.shape[1])
    for k, row in enumerate(after):
        label = f"after ({after_name})" + (f", context {k}" if len(after) > 1 else "")
        ax.bar(idx, row * 1e-3, width=1.0, alpha=1.0 if len(after) == 1 else 0.6, label=label)
    ax.step(idx, before[0] * 1e-3, where="mid", color="k", lw=0.8, label="before")
    ax.set_xlabel("basis signal (RBF grid cells, then raw and filtered inputs, then the bias)")
    ax.set_ylabel("weight [kPa per unit activity]")
    ax.set_title("Adaptive filter: what it learned")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, path)
    return True


def ilc_command(cfg: Config, weights_by_phase: dict, path: Path) -> bool:
    """ILC's stored feed-forward command over the trial, after each phase that changed it."""
    commands = [(name, _array(sd, "command_pa")) for name, sd in weights_by_phase.items()]
    commands = [(name, np.atleast_2d(c)) for name, c in commands if c is not None and c.ndim in (1, 2)
                and c.shape[-1] > 1]  # (a row per context label with contexts > 1)
    if not commands:
        return False
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for name, c in commands:
        for k, row in enumerate(c):
            ax.plot(np.arange(row.size) * cfg.dt_s, row * 1e-3, lw=1,
                    label=name + (f", context {k}" if len(c) > 1 else ""))
    ax.set_xlabel("time in trial [s]")
    ax.set_ylabel("stored command u_ff [kPa]")
    ax.set_title("ILC: the stored command after each phase")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, path)
    return True


def pressures_commands(cfg: Config, traces: dict, path: Path) -> bool:
    found = last_trace(cfg, traces, "pd+ff") or last_trace(cfg, traces, "pd")
    if found is None:
        return False
    name, s = found
    fig, axes = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    t = s["time_s"]
    axes[0].plot(t, s["p1_kpa"], color="tab:red", label="p1 (agonist)")
    axes[0].plot(t, s["p1_set_kpa"], color="tab:red", ls=":", lw=1, label="p1 set point")
    axes[0].plot(t, s["p2_kpa"], color="tab:blue", label="p2 (antagonist)")
    axes[0].plot(t, s["p2_set_kpa"], color="tab:blue", ls=":", lw=1, label="p2 set point")
    axes[0].set_ylabel("gauge pressure [kPa]")
    axes[1].plot(t, s["u_fb_kpa"], color="tab:blue", label="u_fb (PD)")
    axes[1].plot(t, s["u_ff_kpa"], color="tab:green", label=f"u_ff ({LABELS[cfg.feedforward]})")
    axes[1].plot(t, s["u_fb_kpa"] + s["u_ff_kpa"], color="k", lw=0.8, label="u = u_fb + u_ff")
    axes[1].set_ylabel("pressure difference [kPa]")
    axes[1].set_xlabel("time in trial [s]")
    axes[0].set_title(f"Muscle pressures and command components ({name})")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=2)
    save_figure(fig, path)
    return True


def make_all(cfg: Config, run: RunDir, metrics: dict, traces: dict, weights_by_phase: dict) -> list[Path]:
    """Write every figure the run's data allows into ``run``'s figures; return their paths."""
    made = []
    tracking(cfg, traces, run.figure("tracking.png"))
    made.append(run.figure("tracking.png"))
    if any(ph.learning for ph in cfg.phases):
        learning_curve(cfg, metrics, run.figure("learning_curve.png"))
        made.append(run.figure("learning_curve.png"))
    for fn, name, args in (
        (raster, "raster.png", (cfg, traces)),
        (weights, "weights.png", (weights_by_phase,)),
        (filter_weights, "filter_weights.png", (weights_by_phase,)),
        (ilc_command, "ilc_command.png", (cfg, weights_by_phase)),
        (pressures_commands, "pressures_commands.png", (cfg, traces)),
        (protocol_figure, "protocol.png", (cfg, metrics, traces)),
    ):
        if fn(*args, run.figure(name)):
            made.append(run.figure(name))
    return made
