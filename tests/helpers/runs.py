"""Helpers shared by the tests of a run: a short config, the run command in-process, its files."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

from experiments.run import command as run_cli

REPO = Path(__file__).resolve().parents[2]

#: a short ff_pd experiment: PD baseline, 3 learning trials, both tests; no figures (most of a
#: short run's time; the tests of the figures turn them on)
SHORT = """\
name: short
seed: 3
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 1.0, duration_s: 0.3}
pd: {kp: 2.5e+6, kd: 2.0e+4}
recording: {raster_window_s: 0.1, figures: false}
phases:
  - {name: pd_baseline, controller: pd,    learning: false, trials: 1}
  - {name: train,       controller: pd+ff, learning: true,  trials: 3}
  - {name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}
  - {name: test_ff,     controller: ff,    learning: false, trials: 1}
"""


def _run(args, capsys):
    status = run_cli.main([str(a) for a in args])
    out = capsys.readouterr()
    return status, out.out, out.err


def _only_run_dir(out: Path) -> Path:
    (run_dir,) = [p for p in out.iterdir() if p.is_dir()]
    return run_dir


def _metrics(run_dir: Path) -> dict:
    return json.loads((run_dir / "metrics.json").read_text())


def _same_results(a: dict, b: dict) -> None:
    assert a["phases"] == b["phases"]  # every trial's numbers, exactly
    assert a["summary"] == b["summary"]


def sigterm_after_first_training_trial(args: list, out: Path, poll_s: float = 0.01):
    """Start ``python -m experiments.run ARGS --out OUT`` in its own process and send it SIGTERM
    as soon as its ``metrics.json`` shows a finished ``train`` trial.

    Returns ``(returncode, stderr, run_dir)``; ``run_dir`` is None if the run ended first."""
    proc = subprocess.Popen([sys.executable, "-m", "experiments.run", *map(str, args), "--out", str(out)],
                            cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300  # a guard against a hang: a cold compile on a loaded machine takes minutes
    run_dir = None
    while time.monotonic() < deadline and proc.poll() is None:
        found = list(out.glob("*/metrics.json")) if out.exists() else []
        if found:
            try:
                m = json.loads(found[0].read_text())
            except ValueError:  # pragma: no cover - writes are atomic; keep polling regardless
                m = {}
            if len(m.get("phases", {}).get("train", {}).get("rmse_deg", [])) >= 1:
                run_dir = found[0].parent
                proc.send_signal(signal.SIGTERM)
                break
        time.sleep(poll_s)
    _, stderr = proc.communicate(timeout=60)
    return proc.returncode, stderr, run_dir
