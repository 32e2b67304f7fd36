"""Helpers shared by the tests of a run: a short config, the run command in-process, its files."""

import json
import os
import signal
import sys
import tempfile
import time
import traceback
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


class Forked:
    """``fn()`` in a child process forked from this one: a process of its own (its own signals,
    files and exit), which starts with this one's imports and compiled kernels instead of paying
    for them again as ``python -m experiments.run`` would. The child's exit status is ``fn``'s
    return value (an uncaught exception: 99, with its traceback in :attr:`stderr`).

    The child's output goes to a file, not to this process's descriptors (a pytest-xdist worker
    talks to its controller on them)."""

    def __init__(self, fn) -> None:
        self._out = tempfile.TemporaryFile()
        self.pid = os.fork()
        if self.pid == 0:  # the child: never returns to the caller
            status = 99
            try:
                os.dup2(self._out.fileno(), 1)
                os.dup2(self._out.fileno(), 2)
                sys.stdout = sys.stderr = open(1, "w", closefd=False)
                status = fn()
            except BaseException:
                traceback.print_exc()
            finally:
                sys.stdout.flush()
                os._exit(status if isinstance(status, int) else 99)
        self.returncode: int | None = None

    def poll(self) -> int | None:
        """The exit status if the child has ended (-N if signal N ended it), else None."""
        if self.returncode is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def wait(self, timeout: float) -> int:
        """The exit status, waiting up to ``timeout`` seconds (then the child is killed)."""
        deadline = time.monotonic() + timeout
        while self.poll() is None:
            if time.monotonic() > deadline:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
                raise TimeoutError(f"the child process {self.pid} ran longer than {timeout} s")
            time.sleep(0.005)
        return self.returncode

    @property
    def stderr(self) -> str:
        """What the child wrote (its stdout and stderr together)."""
        self._out.seek(0)
        return self._out.read().decode(errors="replace")


def sigterm_after_first_training_trial(args: list, out: Path, poll_s: float = 0.01):
    """Start the run command on ``ARGS --out OUT`` in a process of its own (:class:`Forked`) and
    send it SIGTERM as soon as its ``metrics.json`` shows a finished ``train`` trial.

    Returns ``(returncode, stderr, run_dir)``; ``run_dir`` is None if the run ended first."""
    proc = Forked(lambda: run_cli.main([*map(str, args), "--out", str(out)]))
    deadline = time.monotonic() + 300  # a guard against a hang, not a timing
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
                os.kill(proc.pid, signal.SIGTERM)
                break
        time.sleep(poll_s)
    proc.wait(timeout=60)
    return proc.returncode, proc.stderr, run_dir
