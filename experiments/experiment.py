"""One experiment: phases of trials through the closed loop, written to a run directory.

Files (DESIGN.md): ``config.yaml`` (written by the runner), ``metrics.json`` (rewritten after
every trial, so a stopped run keeps what it finished), ``trace.npz`` (each phase's last trial, or
every trial with ``recording.trace_all_trials``; plus the spike raster), ``weights.pt`` (the
cerebellum's state after each phase, and its initial state), ``figures/*.png``, and
``resume.pt`` (the position and the cerebellum's full state after the last finished trial).

Every file is written atomically (:mod:`experiments.rundir`), after every finished trial for
``metrics.json`` and ``resume.pt``, and whenever their content changed for ``trace.npz`` and
``weights.pt``. So a run stopped at any moment, even by SIGKILL, can be resumed from its last
finished trial: the plant and the PD controller need no saved state (every trial starts from
their reset), and the cerebellum's ``state_dict`` holds its weights, neuron state and RNG streams.

How a run ends (``metrics.json``'s ``status``):

- ``finished``: every trial ran; figures are made.
- ``failed``: a trial produced a non-finite value (:class:`experiments.loop.TrialFailed`) or
  raised; ``error`` says why, ``failed_at`` where; the failing trial's series up to the fault
  is in ``trace.npz``; ``weights.pt`` gets ``last_trial``, the state after the last finished
  trial. :class:`RunFailed` is raised.
- ``interrupted``: SIGINT (KeyboardInterrupt) or, with ``handle_signals``, SIGTERM; the trial
  in progress is dropped, everything finished is written (``weights.pt`` gets ``last_trial``)
  and :class:`RunInterrupted` is raised. ``run_experiment(..., resume=True)`` continues.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import signal
import threading
import time
import traceback
from pathlib import Path

import numpy as np

from plant import PamArm, PDController

from . import rundir
from .config import Config, dump_config
from .loop import TrialFailed, TrialResult, run_trial
from .metrics import TRIAL_METRICS, summarize, trial_metrics

RESUME_FILE = "resume.pt"  #: position and cerebellum state after the last finished trial
RESUME_JSON = "resume.json"  #: the same for a run without the cerebellum (no torch needed)
RESUME_VERSION = 1
LAST_TRIAL_KEY = "last_trial"  #: weights.pt key of the state after the last finished trial of a stopped run


class RunFailed(RuntimeError):
    """The run stopped on a fault; ``metrics.json`` says ``"status": "failed"`` and why."""

    def __init__(self, message: str, run_dir: Path, metrics: dict):
        super().__init__(message)
        self.run_dir = Path(run_dir)
        self.metrics = metrics


class RunInterrupted(KeyboardInterrupt):
    """The run was stopped by a signal after writing what had finished (``"interrupted"``)."""

    def __init__(self, signum: int, run_dir: Path, metrics: dict):
        name = signal.Signals(signum).name
        super().__init__(f"{name}: stopped after the last finished trial; "
                         f"resume with: python -m experiments.run --resume {run_dir}")
        self.signum = signum
        self.run_dir = Path(run_dir)
        self.metrics = metrics

    @property
    def exit_status(self) -> int:
        """The shell convention for death by a signal: 128 + its number (130 SIGINT, 143 SIGTERM)."""
        return 128 + self.signum


class ResumeError(ValueError):
    """A run directory cannot be resumed (message says why)."""


class InitWeightsError(ValueError):
    """``cerebellum.init_weights`` names a file that cannot give the configured GR->PK weights."""


class _Stop(BaseException):
    """Raised by the signal handler between two trials' bookkeeping steps."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


class _Signals:
    """SIGINT/SIGTERM handlers that never stop a run in the middle of writing its files."""

    def __init__(self, install: bool):
        self.install = install and threading.current_thread() is threading.main_thread()
        self.pending: int | None = None
        self.critical = 0
        self._previous: dict = {}

    def _handler(self, signum, frame):
        if self.pending is not None:
            return  # already stopping: finish writing
        self.pending = signum
        if not self.critical:
            raise _Stop(signum)

    def __enter__(self):
        if self.install:
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handler)
        return self

    def __exit__(self, *exc):
        for sig, old in self._previous.items():
            signal.signal(sig, old)
        return False

    @contextlib.contextmanager
    def protected(self):
        """Defer a signal arriving inside the block to its end."""
        self.critical += 1
        try:
            yield
        finally:
            self.critical -= 1
        if not self.critical and self.pending is not None:
            raise _Stop(self.pending)


def _progress(total: int, enabled: bool):
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm comes with bindsnet
        return None
    return tqdm(total=total, unit="trial", disable=not enabled, dynamic_ncols=True)


def uses_cerebellum(cfg: Config) -> bool:
    return any(ph.controller != "pd" for ph in cfg.phases)


def config_digest(cfg: Config) -> str:
    """A hash of the resolved config: a run directory resumes only with the config it started with."""
    return hashlib.sha256(dump_config(cfg).encode()).hexdigest()


# ---------------------------------------------------------------------------- initial weights
def load_init_weights(path: str | Path, shape: tuple[int, int]):
    """GR->PK weights from ``path`` as a float tensor of ``shape`` (GR x PK), or :class:`InitWeightsError`.

    ``path`` is a run directory's ``weights.pt`` (the last finished phase's ``gr_pk_weights``
    is taken), a single controller ``state_dict`` (its ``gr_pk_weights``), a run directory
    (its ``weights.pt``), or a file holding a bare tensor.
    """
    import torch

    path = Path(path)
    if path.is_dir():
        path = path / "weights.pt"
    if not path.is_file():
        raise InitWeightsError(f"{path}: file not found (give a run's weights.pt or a saved tensor)")
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # not a torch file, or one holding arbitrary objects
        raise InitWeightsError(f"{path}: cannot be read as a torch file of tensors ({type(err).__name__}: {err})") from None
    source = str(path)
    if isinstance(obj, dict) and "gr_pk_weights" not in obj:
        phases = [k for k in obj if k != LAST_TRIAL_KEY and isinstance(obj[k], dict) and "gr_pk_weights" in obj[k]]
        if not phases:
            raise InitWeightsError(f"{path}: holds no gr_pk_weights (keys: {', '.join(map(str, obj)) or 'none'})")
        source = f"{path} [{phases[-1]!r}]"
        obj = obj[phases[-1]]
    if isinstance(obj, dict):
        obj = obj["gr_pk_weights"]
    if not isinstance(obj, torch.Tensor):
        raise InitWeightsError(f"{path}: expected a tensor of GR->PK weights, got {type(obj).__name__}")
    if tuple(obj.shape) != tuple(shape):
        raise InitWeightsError(
            f"{source}: GR->PK weights have shape {tuple(obj.shape)}, but the configured network needs "
            f"{tuple(shape)} (cerebellum.sizes.gr x cerebellum.sizes.pk)")
    w = obj.detach().to(torch.float32).clone()
    if not bool(torch.isfinite(w).all()):
        raise InitWeightsError(f"{source}: GR->PK weights contain non-finite values")
    return w


def check_init_weights(cfg: Config) -> list[tuple[str, str]]:
    """Problems of ``cerebellum.init_weights`` as ``(dotted key, message)``; imports torch only if set."""
    path = cfg.cerebellum.init_weights
    if path is None or not uses_cerebellum(cfg):
        return []
    try:
        load_init_weights(path, (cfg.cerebellum.sizes.gr, cfg.cerebellum.sizes.pk))
    except InitWeightsError as err:
        return [("cerebellum.init_weights", str(err))]
    return []


# ---------------------------------------------------------------------------- the run
def run_experiment(cfg: Config, run_dir: Path, config_path: str, progress: bool = False, *,
                   resume: bool = False, handle_signals: bool = False) -> dict:
    """Run every phase of ``cfg``; write the run directory; return ``metrics.json``'s content.

    ``resume``: continue the run in ``run_dir`` from its last finished trial (its ``resume.pt``;
    a directory without one starts from the beginning). ``handle_signals``: catch SIGINT and
    SIGTERM (main thread only) so that a signal never lands in the middle of writing the files;
    without it a KeyboardInterrupt is still handled. Raises :class:`RunFailed`,
    :class:`RunInterrupted` or :class:`ResumeError`.
    """
    run_dir = Path(run_dir)
    resume_file = _resume_path(run_dir, uses_cerebellum(cfg))
    arm = PamArm(cfg.plant, dt_s=cfg.dt_s)
    pd = PDController(cfg.pd, dt_s=cfg.dt_s)
    cerebellum = None
    weights: dict = {}
    if uses_cerebellum(cfg):
        # (the controller sets torch's threads from cerebellum.torch_threads, 1 by default)
        from cerebellum_snn.controller import CerebellarController

        cerebellum = CerebellarController(cfg.cerebellum, dt_ms=cfg.dt_ms, seed=cfg.seed)
        if cfg.cerebellum.init_weights is not None and not (resume and resume_file.exists()):
            # (a resumed run restores its weights from resume.pt: the source file is not needed)
            w = load_init_weights(cfg.cerebellum.init_weights, tuple(cerebellum.gr_pk_weights.shape))
            cerebellum.load_state_dict({"gr_pk_weights": w})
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
    start = (0, 0)  # (phase index, trial) of the first trial to run
    simulated = 0.0
    wall_before = 0.0
    if resume and resume_file.exists():
        saved = _read_resume(resume_file, cfg)
        metrics = json.loads(saved["metrics"])
        start = (int(saved["phase_index"]), int(saved["trial"]))
        simulated = float(saved["simulated_s"])
        wall_before = float(metrics["timing"]["wall_s"])
        # only finished trials' series: not a failed trial's partial one, nor one that finished
        # after resume.pt was last written (it runs again)
        finished = {name: len(pm["rmse_deg"]) for name, pm in metrics["phases"].items()}
        traces = {k: v for k, v in _read_traces(run_dir / "trace.npz").items()
                  if int(k.split("/")[1]) < finished.get(k.split("/")[0], 0)}
        metrics.pop("failed_at", None)
        metrics.pop("error", None)
        metrics["status"] = "running"
        if cerebellum is not None:
            import torch

            if (run_dir / "weights.pt").exists():
                weights = torch.load(run_dir / "weights.pt", map_location="cpu", weights_only=True)
                weights.pop(LAST_TRIAL_KEY, None)
            cerebellum.load_state_dict(saved["controller"])
    digest = config_digest(cfg)
    last_state = cerebellum.state_dict() if cerebellum is not None else None
    if not resume or not resume_file.exists():
        _write_resume(resume_file, digest, start, simulated, metrics, last_state)
        if cerebellum is not None:
            rundir.write_torch(run_dir / "weights.pt", weights)

    total = sum(ph.trials for ph in cfg.phases)
    done = sum(ph.trials for ph in cfg.phases[:start[0]]) + start[1]
    bar = _progress(total, progress)
    if bar is not None:
        bar.update(done)
    t0 = time.perf_counter()

    def timing():
        return _timing(simulated, wall_before + time.perf_counter() - t0)

    position = start
    signals = _Signals(handle_signals)
    try:
        with signals:
            for pi in range(start[0], len(cfg.phases)):
                phase = cfg.phases[pi]
                pm = metrics["phases"].setdefault(
                    phase.name,
                    {"controller": phase.controller, "learning": phase.learning, **{m: [] for m in TRIAL_METRICS}})
                for trial in range(start[1] if pi == start[0] else 0, phase.trials):
                    position = (pi, trial)
                    if bar is not None:
                        bar.set_description(f"{phase.name} {trial + 1}/{phase.trials}")
                    result = run_trial(cfg, phase, arm, pd, cerebellum, trial=trial)
                    m = trial_metrics(result.series["desired_deg"], result.series["measured_deg"])
                    end_of_phase = trial == phase.trials - 1
                    with signals.protected():
                        # bookkeeping of a finished trial: a signal waits until it is all written
                        for key in TRIAL_METRICS:
                            pm[key].append(m[key])
                        simulated += cfg.trajectory.duration_s
                        new_trace = cfg.recording.trace_all_trials or end_of_phase
                        if new_trace:
                            _add_trace(traces, phase.name, trial, result)
                        metrics["summary"] = summarize(cfg.phases, metrics["phases"])
                        metrics["timing"] = timing()
                        if cerebellum is not None:
                            last_state = cerebellum.state_dict()
                        rundir.write_json(run_dir / "metrics.json", metrics)
                        if new_trace:
                            rundir.write_npz(run_dir / "trace.npz", traces)
                        if end_of_phase and cerebellum is not None:
                            weights[phase.name] = last_state
                            rundir.write_torch(run_dir / "weights.pt", weights)
                        position = (pi, trial + 1) if not end_of_phase else (pi + 1, 0)
                        _write_resume(resume_file, digest, position, simulated, metrics, last_state)
                    if bar is not None:
                        bar.set_postfix(rmse_deg=f"{m['rmse_deg']:.3f}")
                        bar.update(1)
    except TrialFailed as err:
        _stop(run_dir, metrics, traces, weights, last_state, "failed", str(err), timing(), failed=err)
        raise RunFailed(str(err), run_dir, metrics) from None
    except (_Stop, KeyboardInterrupt) as err:
        signum = err.signum if isinstance(err, _Stop) else signal.SIGINT
        if position[0] < len(cfg.phases):
            ph = cfg.phases[position[0]]
            where = f"during phase {ph.name!r}, trial {position[1] + 1} of {ph.trials} (dropped; it reruns on resume)"
        else:
            where = "after the last trial"
        _stop(run_dir, metrics, traces, weights, last_state, "interrupted",
              f"stopped by {signal.Signals(signum).name} {where}", timing())
        raise RunInterrupted(signum, run_dir, metrics) from None
    except Exception as err:  # a bug or an unexpected error: keep what finished, say where the traceback is
        rundir.write_text(run_dir / "error.txt", traceback.format_exc())
        phase = cfg.phases[position[0]] if position[0] < len(cfg.phases) else None
        where = f"phase {phase.name!r}, trial {position[1] + 1} of {phase.trials}: " if phase else ""
        message = f"{where}{type(err).__name__}: {err} (traceback in {run_dir / 'error.txt'})"
        _stop(run_dir, metrics, traces, weights, last_state, "failed", message, timing())
        raise RunFailed(message, run_dir, metrics) from err
    finally:
        if bar is not None:
            bar.close()
    metrics["status"] = "finished"
    metrics["timing"] = timing()
    rundir.write_json(run_dir / "metrics.json", metrics)
    if weights:
        rundir.write_torch(run_dir / "weights.pt", weights)  # without a stale last_trial entry

    from . import plots

    plots.make_all(cfg, run_dir, metrics, traces, weights)
    return metrics


def _stop(run_dir: Path, metrics: dict, traces: dict, weights: dict, last_state, status: str,
          message: str, timing: dict, failed: TrialFailed | None = None) -> None:
    """Write a stopped run: what finished, the failed trial's partial series, the last good state."""
    metrics["status"] = status
    metrics["error"] = message
    metrics["timing"] = timing
    traces = dict(traces)
    if failed is not None:
        metrics["failed_at"] = {"phase": failed.phase, "trial": failed.trial, "time_s": failed.time_s}
        _add_trace(traces, failed.phase, failed.trial, failed.partial)
    rundir.write_json(run_dir / "metrics.json", metrics)
    if traces:
        rundir.write_npz(run_dir / "trace.npz", traces)
    if last_state is not None:
        rundir.write_torch(run_dir / "weights.pt", {**weights, LAST_TRIAL_KEY: last_state})


def _resume_path(run_dir: Path, with_controller: bool) -> Path:
    return Path(run_dir) / (RESUME_FILE if with_controller else RESUME_JSON)


def _write_resume(path: Path, digest: str, position: tuple[int, int], simulated: float, metrics: dict,
                  controller_state) -> None:
    """``resume.pt`` (torch, with the controller's state) or ``resume.json`` (PD-only runs, no torch)."""
    state = {
        "version": RESUME_VERSION,
        "config_sha256": digest,
        "phase_index": position[0],
        "trial": position[1],
        "simulated_s": simulated,
        "metrics": json.dumps(metrics, allow_nan=False),
    }
    if controller_state is None:
        rundir.write_json(path, state)
    else:
        rundir.write_torch(path, {**state, "controller": controller_state})


def _read_resume(path: Path, cfg: Config) -> dict:
    try:
        if path.suffix == ".json":
            saved = json.loads(path.read_text())
        else:
            import torch

            saved = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:
        raise ResumeError(f"{path}: cannot be read ({type(err).__name__}: {err})") from None
    if not isinstance(saved, dict) or saved.get("version") != RESUME_VERSION:
        raise ResumeError(f"{path}: not a resume file of this version ({RESUME_VERSION})")
    if saved["config_sha256"] != config_digest(cfg):
        raise ResumeError(f"{path}: was saved with a different config than {path.parent / 'config.yaml'} "
                          "now gives (was config.yaml or a package default changed?)")
    return saved


def _read_traces(path: Path) -> dict[str, np.ndarray]:
    if not path.exists():
        return {}
    with np.load(path) as f:
        return {k: f[k] for k in f.files}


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
