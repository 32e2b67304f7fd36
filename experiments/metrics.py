"""Tracking metrics (errors are desired minus measured angle over the whole trial) and the summary.

``summary`` follows DESIGN.md: for each controller, the last trial of the last phase with
learning off that uses it; null where no such phase ran.
"""

from __future__ import annotations

import numpy as np

from .config import Phase

TRIAL_METRICS = ("rmse_deg", "mae_deg", "max_abs_error_deg")
_SUMMARY_KEYS = {"pd": "pd_rmse_deg", "pd+ff": "pd_ff_rmse_deg", "ff": "ff_rmse_deg"}


def trial_metrics(desired_deg: np.ndarray, measured_deg: np.ndarray) -> dict[str, float]:
    """RMSE, MAE and maximum absolute error [deg] of one trial, in float64."""
    e = np.asarray(desired_deg, dtype=np.float64) - np.asarray(measured_deg, dtype=np.float64)
    return {
        "rmse_deg": float(np.sqrt(np.mean(e * e))),
        "mae_deg": float(np.mean(np.abs(e))),
        "max_abs_error_deg": float(np.max(np.abs(e))),
    }


def summarize(phases: tuple[Phase, ...], results: dict[str, dict]) -> dict[str, float | None]:
    """DESIGN.md's ``summary`` block from the per-phase metrics in ``results`` (finished ones)."""
    out: dict[str, float | None] = {key: None for key in _SUMMARY_KEYS.values()}
    for phase in phases:
        got = results.get(phase.name)
        if phase.learning or not got or not got["rmse_deg"]:
            continue
        out[_SUMMARY_KEYS[phase.controller]] = got["rmse_deg"][-1]
    pd = out["pd_rmse_deg"]
    for key, ratio in (("pd_ff_rmse_deg", "ratio_pd_ff_to_pd"), ("ff_rmse_deg", "ratio_ff_to_pd")):
        out[ratio] = out[key] / pd if (out[key] is not None and pd) else None
    return out
