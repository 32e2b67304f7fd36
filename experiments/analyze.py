"""Split a run's tracking error and commands into the part locked to the trajectory and the rest.

    python -m experiments.analyze RUN_DIR [--json]

For the last trial of every phase in ``trace.npz`` with a periodic (sine) trajectory, the series
are cut into whole periods and averaged period by period: the average is the *systematic* part
(what is the same at the same phase of every period, what learning can act on) and the standard
deviation around it the *noise* (spike-count noise of the decoded command and what it causes).
Reported per phase: RMSE of the error, RMS of its systematic part, standard deviation of its
noise [deg]; amplitude (half peak-to-peak) of the systematic SNN and PD commands and the SNN
command's noise [kPa]. With fewer than two whole periods in a trial the split is not defined and
the phase is skipped.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np


def split_periodic(x: np.ndarray, period_steps: int) -> tuple[np.ndarray, float]:
    """(mean over whole periods, standard deviation of the residual) of a 1-D series."""
    n = len(x) // period_steps
    if n < 2:
        raise ValueError(f"needs at least two whole periods of {period_steps} steps, got {len(x)} steps")
    cycles = np.asarray(x[: n * period_steps], dtype=np.float64).reshape(n, period_steps)
    mean = cycles.mean(axis=0)
    return mean, float((cycles - mean).std())


def analyze(run_dir: Path) -> dict:
    """Per phase: the systematic/noise split of the error and of the commands (see module doc)."""
    from .config import load_config

    run_dir = Path(run_dir)
    cfg = load_config(run_dir / "config.yaml")
    if cfg.trajectory.kind != "sine":
        raise ValueError(f"{run_dir}: the trajectory is a {cfg.trajectory.kind!r}, not periodic")
    period = round(1.0 / (cfg.trajectory.frequency_hz * cfg.dt_s))
    trace = np.load(run_dir / "trace.npz")
    out = {}
    for ph in cfg.phases:
        key = f"{ph.name}/{ph.trials - 1}/"
        if key + "time_s" not in trace:
            continue
        err = trace[key + "desired_deg"].astype(np.float64) - trace[key + "measured_deg"]
        try:
            e_sys, e_noise = split_periodic(err, period)
        except ValueError:
            continue
        u_ff_sys, u_ff_noise = split_periodic(trace[key + "u_ff_kpa"], period)
        u_fb_sys, _ = split_periodic(trace[key + "u_fb_kpa"], period)
        out[ph.name] = {
            "controller": ph.controller,
            "rmse_deg": float(np.sqrt(np.mean(err * err))),
            "error_systematic_rms_deg": float(np.sqrt(np.mean(e_sys * e_sys))),
            "error_noise_sd_deg": e_noise,
            "u_ff_systematic_amplitude_kpa": float(np.ptp(u_ff_sys) / 2),
            "u_ff_noise_sd_kpa": u_ff_noise,
            "u_fb_systematic_amplitude_kpa": float(np.ptp(u_fb_sys) / 2),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.analyze", description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir", type=Path)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args(argv)
    if not (args.run_dir / "trace.npz").is_file() or not (args.run_dir / "config.yaml").is_file():
        print(f"error: {args.run_dir} is not a run directory (needs config.yaml and trace.npz)", file=sys.stderr)
        return 2
    try:
        res = analyze(args.run_dir)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(res, indent=2))
        return 0
    cols = ("rmse_deg", "error_systematic_rms_deg", "error_noise_sd_deg", "u_ff_systematic_amplitude_kpa",
            "u_ff_noise_sd_kpa", "u_fb_systematic_amplitude_kpa")
    heads = ("RMSE", "err sys RMS", "err noise SD", "u_ff sys amp", "u_ff noise SD", "u_fb sys amp")
    print(f"{'phase':<14}{'controller':<11}" + "".join(f"{h:>15}" for h in heads))
    print(f"{'':<25}" + "".join(f"{u:>15}" for u in ("[deg]", "[deg]", "[deg]", "[kPa]", "[kPa]", "[kPa]")))
    for name, r in res.items():
        print(f"{name:<14}{r['controller']:<11}" + "".join(f"{r[c]:>15.3f}" for c in cols))
    return 0


if __name__ == "__main__":
    sys.exit(main())
