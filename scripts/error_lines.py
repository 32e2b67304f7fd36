"""The tracking error of each trial split at the reference's own frequencies (issue 13).

    PYTHONPATH=. python scripts/error_lines.py RUN_DIR [PHASE ...] [--skip-s 0.5]

A reference is a sum of sines (``Trajectory.lines_hz``: a sine's one, a sum's, a smooth random
reference's harmonics). For every recorded trial of the named phases (default: every phase with
learning off; each phase's last trial, or every trial with ``recording.trace_all_trials``), after
the first ``--skip-s`` seconds, the desired angle, the measured one and the error are fitted by
least squares on ``c + sum_i a_i sin(w_i t) + b_i cos(w_i t)`` over those lines. Printed:

- ``rmse``: the error's RMS [deg] over that window;
- ``at lines``: the RMS of the fitted error, what wrong gains and lags at the reference's own
  frequencies and an offset give (a command that is a function of the reference could remove
  it);
- ``off lines``: the RMS of the rest (``rmse^2 = at^2 + off^2``), and ``>3 Hz``, its part above
  :data:`experiments.metrics.HIGH_BAND_HZ`: on a learner's trial, its noise and the plant's
  limit cycle; a command locked to the reference cannot reach it;
- per line (references of at most :data:`MAX_LINES_SHOWN` lines): the measured angle's amplitude
  over the desired one's, its lag [ms] (> 0: the arm is late; wrapped to half a period) and the
  error's amplitude there [deg].

With two or more recorded trials of one reference in a phase, a row ``mean`` splits the trials'
mean angle the same way: a part that varies from trial to trial (the learner's noise) falls by
``1/sqrt(n)`` in it, a part that repeats (a map's error, the path) does not. With ``n`` trials,
``repeat^2 = (n mean^2 - single^2) / (n - 1)`` for the mean ``single^2`` over the trials.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from experiments.metrics import HIGH_BAND_HZ
from experiments.rundir import RunDir

SKIP_S = 0.5  #: the start of each trial left out by default [s]
MAX_LINES_SHOWN = 4  #: references with more lines print only the totals


def _basis(t: np.ndarray, lines_hz) -> np.ndarray:
    cols = [np.ones_like(t)]
    for f in lines_hz:
        cols += [np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t)]
    return np.column_stack(cols)


def split_at_lines(time_s: np.ndarray, desired_deg: np.ndarray, measured_deg: np.ndarray,
                   lines_hz) -> dict:
    """The error ``desired - measured`` split into its least-squares fit on a constant and the
    sines of ``lines_hz`` and the rest, with each line's amplitude ratio and lag. Returns
    ``rmse``, ``at_lines``, ``off_lines``, ``off_lines_high`` [deg] and ``lines``, a list of
    ``(hz, amplitude_ratio, lag_ms, error_amplitude_deg)``."""
    t = np.asarray(time_s, dtype=np.float64)
    d = np.asarray(desired_deg, dtype=np.float64)
    m = np.asarray(measured_deg, dtype=np.float64)
    e = d - m
    basis = _basis(t, lines_hz)
    cd, cm, ce = (np.linalg.lstsq(basis, y, rcond=None)[0] for y in (d, m, e))
    fitted = basis @ ce
    rest = e - fitted
    spectrum = np.fft.rfft(rest)
    spectrum[np.fft.rfftfreq(t.size, t[1] - t[0]) <= HIGH_BAND_HZ] = 0.0
    lines = []
    for i, f in enumerate(lines_hz):
        zd = complex(cd[1 + 2 * i], cd[2 + 2 * i])  # a sin + b cos = |z| sin(w t + arg z)
        zm = complex(cm[1 + 2 * i], cm[2 + 2 * i])
        period_ms = 1e3 / f
        lag = (np.angle(zd) - np.angle(zm)) / (2 * np.pi * f) * 1e3
        lag = (lag + period_ms / 2) % period_ms - period_ms / 2
        lines.append((float(f), abs(zm) / abs(zd) if abs(zd) else float("nan"), float(lag),
                      float(np.hypot(ce[1 + 2 * i], ce[2 + 2 * i]))))
    return {"rmse": float(np.sqrt(np.mean(e * e))), "at_lines": float(np.sqrt(np.mean(fitted * fitted))),
            "off_lines": float(np.sqrt(np.mean(rest * rest))),
            "off_lines_high": float(np.sqrt(np.mean(np.fft.irfft(spectrum, t.size) ** 2))), "lines": lines}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("phases", nargs="*", help="phase names (default: every phase with learning off)")
    ap.add_argument("--skip-s", type=float, default=SKIP_S, help="the start of each trial left out [s]")
    args = ap.parse_args(argv)
    run = RunDir(Path(args.run_dir))
    if not (run.file(RunDir.TRACE).is_file() and run.has_config()):
        print(f"error: {args.run_dir} is not a run directory (needs config.yaml and trace.npz)", file=sys.stderr)
        return 2
    cfg = run.load_config()
    traces = run.read_traces()
    unknown = sorted(set(args.phases) - {ph.name for ph in cfg.phases})
    if unknown:
        print(f"error: no phase named {', '.join(unknown)} in {args.run_dir}", file=sys.stderr)
        return 2
    phases = [ph for ph in cfg.phases if (ph.name in args.phases if args.phases else not ph.learning)]
    skip = round(args.skip_s / cfg.dt_s)
    print(f"{'phase':16s} {'trial':>5s} {'rmse':>6s} {'at lines':>8s} {'off lines':>9s} {'>3 Hz':>6s}  "
          "per line: Hz ratio lag[ms] error[deg]")
    shown = 0

    def show(name: str, label: str, s: dict, lines_hz) -> None:
        out = split_at_lines(s["time_s"][skip:], s["desired_deg"][skip:], s["measured_deg"][skip:], lines_hz)
        per_line = "" if len(lines_hz) > MAX_LINES_SHOWN else "  " + " | ".join(
            f"{hz:g} {ratio:.3f} {lag:+.0f} {err:.3f}" for hz, ratio, lag, err in out["lines"])
        print(f"{name:16s} {label:>5s} {out['rmse']:6.3f} {out['at_lines']:8.3f} {out['off_lines']:9.3f} "
              f"{out['off_lines_high']:6.3f}{per_line}")

    for ph in phases:
        same = []  # the phase's recorded trials of its first trial's reference
        for trial in range(ph.trials):
            s = RunDir.trial_series(traces, ph.name, trial)
            traj = cfg.trajectory_of(ph, trial)
            if s is None or not traj.lines_hz:
                continue
            show(ph.name, str(trial), s, traj.lines_hz)
            shown += 1
            if not same or traj == same[0][0]:
                same.append((traj, s))
        if len(same) > 1:
            mean = dict(same[0][1], measured_deg=np.mean([s["measured_deg"] for _, s in same], axis=0))
            show(ph.name, "mean", mean, same[0][0].lines_hz)
    if not shown:
        print(f"error: no recorded trial of a periodic reference in {args.run_dir}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
