"""Helpers shared by the sweep tests: a sweep file on the shipped main config, its CSV and metrics."""

import csv
import json
import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BASE = REPO / "configs" / "ff_pd.yaml"
#: a few seconds per run: 0.3 s trials, one trial per phase, no figures
TINY_SET = "set: {trajectory.duration_s: 0.3, phases.1.trials: 1, recording.figures: false}\n"


def write_sweep(folder: Path, body: str, name: str = "tiny") -> Path:
    """A sweep file in ``folder`` whose base is the shipped ff_pd.yaml, by a relative path."""
    path = folder / f"{name}.yaml"
    base = os.path.relpath(BASE, folder)
    path.write_text(f"base: {base}\n{body}")
    return path


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def metrics_of(run_dir: Path) -> dict:
    return json.loads((run_dir / "metrics.json").read_text())
