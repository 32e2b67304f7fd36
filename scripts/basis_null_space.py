"""Why a learner trained on one sine does not generalise (issue 13, docs/snn_generalisation_notes.md).

    PYTHONPATH=. python scripts/basis_null_space.py RUN_DIR [PHASE]

RUN_DIR: a run trained on a sine about 0 (``configs/protocols/generalize.yaml``), with the SNN or
the adaptive filter; PHASE: whose weights to read (default ``train``, the weights at its end).

On the trained sine ``q = A sin(w t)``, ``qdot = A w cos(w t)`` the function

    h(q, qdot) = q^2 / A^2 + qdot^2 / (A w)^2 - 1

is 0 at every instant, and so is ``h f`` for any ``f``. Whatever the learned map adds along
``h f`` changes nothing on the trained sine (the rule cannot see it) but changes the command on
every other reference, where ``h`` is not 0. A basis of local bumps (the granule grid, the
filter's Gaussians) can represent such terms; a linear basis (``basis: filters``) cannot.

The script drives the learner (learning off, measured state = desired state) along each sine
of the config's phases for ``CYCLES`` cycles and keeps the command of the last ``CYCLES - 1``,
averaged phase by phase. It fits a linear map ``L = c + k q + b qdot`` to the command on the
trained sine and prints, on each sine, the RMS of ``d = command - L`` and the share of d's mean
square that ``h (1, q/A, qdot/(A w))`` explains (1.0: the whole deviation from the linear map
lies in what the trained sine cannot see). For the SNN every regressor first goes through the
decoder's low-pass (``decoding.filter_tau_ms``), as its command does.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from experiments.feedforward import build_feedforward
from experiments.rundir import RunDir

CYCLES = 6  #: cycles driven per sine; the first is dropped (filter and delay start-up)


def low_pass(x: np.ndarray, alpha: float) -> np.ndarray:
    """``y <- y + alpha (x - y)`` along axis 0, from 0 (the decoder's discretisation)."""
    y = np.zeros_like(x)
    acc = np.zeros(x.shape[1:])
    for k in range(x.shape[0]):
        acc += alpha * (x[k] - acc)
        y[k] = acc
    return y


def response(learner, amplitude_rad: float, omega: float, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """States ``[steps, 2]`` and commands [kPa] of ``CYCLES`` cycles of the sine (learning off)."""
    steps = round(CYCLES * 2.0 * math.pi / omega / dt_s)
    t = np.arange(steps) * dt_s
    x = np.stack([amplitude_rad * np.sin(omega * t), amplitude_rad * omega * np.cos(omega * t)], axis=1)
    learner.reset()
    learner.start_trial(steps)
    u = np.array([learner.step((a, b), (a, b), 0.0, 0.0) for a, b in x]) / 1000.0
    return x, u


def main(run_dir: str, phase: str = "train") -> None:
    run = RunDir(Path(run_dir))
    cfg = run.load_config()
    if cfg.feedforward not in ("snn", "adaptive_filter"):
        sys.exit(f"{run_dir}: needs the SNN or the adaptive filter, got feedforward: {cfg.feedforward}")
    if cfg.trajectory.kind != "sine" or cfg.trajectory.offset_deg != 0.0:
        sys.exit(f"{run_dir}: the trained reference must be a sine about 0, got {cfg.trajectory.kind}")
    weights = run.read_weights()
    if phase not in weights:
        sys.exit(f"{run_dir}: no weights saved for phase {phase!r} (have {', '.join(weights)})")
    learner = build_feedforward(cfg, load_init=False)
    learner.load_state_dict(weights[phase])
    learner.learning = False
    dt = cfg.dt_ms / 1000.0
    alpha = 1.0 - math.exp(-cfg.dt_ms / cfg.cerebellum.decoding.filter_tau_ms) if cfg.feedforward == "snn" else 1.0
    a0, w0 = math.radians(cfg.trajectory.amplitude_deg), 2.0 * math.pi * cfg.trajectory.frequency_hz

    def regressors(amplitude_rad: float, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(linear regressors, null-space regressors, command), each of the last cycles, phase-averaged."""
        x, u = response(learner, amplitude_rad, omega, dt)
        q, v = x[:, 0], x[:, 1]
        h = q * q / a0**2 + v * v / (a0 * w0) ** 2 - 1.0
        lin = low_pass(np.stack([np.ones_like(q), q, v], axis=1), alpha)
        null = low_pass(np.stack([h, h * q / a0, h * v / (a0 * w0)], axis=1), alpha)
        per = x.shape[0] // CYCLES
        fold = lambda y: y[per : per * CYCLES].reshape(CYCLES - 1, per, *y.shape[1:]).mean(axis=0)  # noqa: E731
        return fold(lin), fold(null), fold(u)

    lin, _, u = regressors(a0, w0)
    coef, *_ = np.linalg.lstsq(lin, u, rcond=None)
    print(f"{cfg.feedforward}: linear map fitted on the trained sine ({cfg.trajectory.amplitude_deg:g} deg, "
          f"{cfg.trajectory.frequency_hz:g} Hz): c {coef[0]:.2f} kPa, k {math.radians(coef[1]):.3f} kPa/deg, "
          f"b {math.radians(coef[2]):.4f} kPa s/deg; residual RMS {np.std(u - lin @ coef):.2f} kPa "
          f"of a {0.5 * (u.max() - u.min()):.1f} kPa swing")
    print(f"{'sine':>18s} {'command swing [kPa]':>20s} {'RMS u - L [kPa]':>16s} {'share in h (1, q, qdot)':>24s}")
    seen = set()
    for ph in cfg.phases:
        t = cfg.trajectory_of(ph)
        key = (t.amplitude_deg, t.frequency_hz)
        if t.kind != "sine" or t.offset_deg != 0.0 or key in seen:
            continue
        seen.add(key)
        lin, null, u = regressors(math.radians(t.amplitude_deg), 2.0 * math.pi * t.frequency_hz)
        d = u - lin @ coef
        fit, *_ = np.linalg.lstsq(null, d, rcond=None)
        share = 1.0 - np.mean((d - null @ fit) ** 2) / np.mean(d * d) if np.any(d) else float("nan")
        label = f"{t.amplitude_deg:g} deg {t.frequency_hz:g} Hz"
        print(f"{label:>18s} {0.5 * (u.max() - u.min()):20.1f} {np.sqrt(np.mean(d * d)):16.2f} {share:24.2f}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
