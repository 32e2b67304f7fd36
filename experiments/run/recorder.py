"""What a run keeps of its trials, and when it writes it: the trial loop's bookkeeper.

A :class:`Recorder` holds the run's ``metrics.json`` content, the kept trial series, the learner's
state after each phase and after the last finished trial, and writes them through the run's
:class:`~experiments.run.rundir.RunDir`:

- after every finished trial: its record appended to ``trials.jsonl``, then the resume state (the
  position, the learner's state and how many bytes of records it counts); its series when kept
  (each phase's last trial, or every trial with ``recording.trace_all_trials``) into ``trace.npz``
  or ``trace.d/`` (:mod:`experiments.run.trial_files`);
  ``weights.pt`` at the end of a phase; ``metrics.json`` after each of the first
  :data:`METRICS_EVERY_TRIAL` trials, then each time the finished trials have doubled. So what a
  trial writes does not grow with the trials before it (a rewrite of every earlier trial each
  trial grew as their square), and ``metrics.json`` still shows a short run's progress;
- on a stop (:meth:`stop`): the status and why, a failed trial's partial series, the state after
  the last finished trial (``weights.pt``'s ``last_trial``);
- at the end (:meth:`finish`): the figures, then ``weights.pt`` without ``last_trial``, then
  ``metrics.json`` with ``"status": "finished"``, last, so a run is finished only once its last
  file is written.

So a run stopped at any moment, even by SIGKILL, resumes from its last finished trial: the plant
and the PD controller need no saved state (every trial starts from their reset), the learner's
``state_dict`` holds what it learned, its internal state and its random streams, and the records
the resume state counts give back every finished trial's numbers (a record written after it, or
cut short, is dropped: that trial runs again). A resume that finds no resume state but finished
trials is refused (:func:`refuse_lost_resume`): starting again would replace them.

The saved states share their tensors (:func:`share_equal_tensors`): a large tensor whose values
a state already kept holds (the fixed connection weights in every state, the learned weights
after a phase with learning off, the network's copy of ``gr_pk_weights``) is that kept tensor,
so memory and ``weights.pt`` hold it once. Every entry still reads back with all its values.
"""

from __future__ import annotations

import hashlib
import time

import numpy as np

from experiments.config.config import Config
from experiments.config.loader import dump_config
from experiments.config.memory import SHARE_MIN_NUMEL
from experiments.measure.joints import joint_summary, joint_trial_metrics
from experiments.measure.metrics import (
    TRIAL_METRICS,
    disturbance_metrics,
    fundamental_metrics,
    high_band_rmse,
    summarize,
    trial_metrics,
)
from experiments.measure.protocols import protocol_summary
from experiments.run import atomic
from experiments.run.loop import TrialFailed, TrialResult
from experiments.run.rundir import INITIAL_KEY, LAST_TRIAL_KEY, RunDir, RunDirError
from experiments.run.trial_files import TraceWriter, has_trial_records, read_trial_records, write_trial_record

#: metrics.json is rewritten after each of a run's first this many trials (the progress of a short
#: run), then each time the finished trials have doubled since it last was, and whole at the end
METRICS_EVERY_TRIAL = 64


def share_equal_tensors(state, pool: dict):
    """``state`` (nested dicts, lists and tuples of tensors and plain values) with every tensor of
    at least :data:`SHARE_MIN_NUMEL` elements that equals one in ``pool`` (same shape, dtype and
    values) replaced by that one; the others are added to ``pool``, a dict of (shape, dtype) ->
    tensors that the caller keeps. Neither is ever written in place afterwards (a learner's
    ``load_state_dict`` copies from a state), so sharing them changes no value."""
    if type(state) is dict:
        return {k: share_equal_tensors(v, pool) for k, v in state.items()}
    if type(state) in (list, tuple):
        return type(state)(share_equal_tensors(v, pool) for v in state)
    if not (hasattr(state, "numel") and hasattr(state, "dtype")) or state.numel() < SHARE_MIN_NUMEL:
        return state
    import torch  # only a learner's state holds tensors

    same = pool.setdefault((tuple(state.shape), state.dtype), [])
    for kept in same:
        if kept is state or torch.equal(kept, state):
            return kept
    same.append(state)
    return state


class ResumeError(ValueError):
    """A run directory cannot be resumed (message says why)."""


def _has_learned_states(run: RunDir) -> bool:
    """Whether ``weights.pt`` holds more than the state before the first trial (a finished phase's,
    or the last finished trial's); an unreadable one counts as holding some."""
    if not run.file(RunDir.WEIGHTS).exists():
        return False
    try:
        saved = run.read_weights()
    except RunDirError:
        return True
    return not isinstance(saved, dict) or any(key != INITIAL_KEY for key in saved)


def refuse_lost_resume(run: RunDir, with_learner: bool) -> None:
    """:class:`ResumeError` if ``run`` has no resume state but finished trials (in ``metrics.json``,
    ``trials.jsonl``, ``trace.npz`` or ``weights.pt``), which a run started again would replace;
    nothing if it has none (a run stopped before its first trial starts afresh)."""
    try:
        metrics = run.read_metrics() or {}
        finished = sum(len(pm.get("rmse_deg") or []) for pm in (metrics.get("phases") or {}).values())
    except (RunDirError, AttributeError, TypeError):  # not the format: its trials are counted as some
        finished = 1
    if finished or has_trial_records(run) or run.file(RunDir.TRACE).exists() or _has_learned_states(run):
        raise ResumeError(f"{run.resume_file(with_learner)}: file not found, but the run directory holds finished "
                          f"trials ({RunDir.METRICS}, {RunDir.TRIALS}, {RunDir.TRACE} or {RunDir.WEIGHTS}), which "
                          "starting again would replace; restore the file, or start a new run")


def config_digest(cfg: Config) -> str:
    """A hash of the resolved config: a run directory resumes only with the config it started with."""
    return hashlib.sha256(dump_config(cfg).encode()).hexdigest()


class Recorder:
    """The bookkeeping of one run (see the module docstring).

    Parameters
    ----------
    cfg : Config
        The run's config.
    run : RunDir
        Where it is written.
    config_path : str
        The config file the run came from (``metrics.json``'s ``config_path``).
    learner
        The feed-forward learner, or None for a run of PD phases only.
    """

    def __init__(self, cfg: Config, run: RunDir, config_path: str, learner) -> None:
        self.cfg = cfg
        self.run = run
        self.learner = learner
        self.with_learner = learner is not None
        self.metrics: dict = {
            "name": cfg.name,
            "seed": cfg.seed,
            "config_path": config_path,
            "status": "running",
            "phases": {},
            "summary": summarize(cfg.phases, {}),
            **({"joints": list(cfg.plant.mujoco.hinges)} if cfg.multi_joint else {}),
            "timing": {"simulated_s": 0.0, "wall_s": 0.0, "realtime_factor": None},
        }
        self.traces: dict[str, np.ndarray] = {}
        self.weights: dict = {}
        self.position = (0, 0)  #: (phase index, trial) of the next trial to run
        self.simulated_s = 0.0
        self._wall_before = 0.0
        self._t0 = time.perf_counter()
        self._digest = config_digest(cfg)
        self.last_state = None  #: the learner's state after the last finished trial
        self._kept: dict = {}  #: the tensors of the saved states (:func:`share_equal_tensors`)
        self._records_bytes = 0  #: the end of the finished trials' records in trials.jsonl
        self._trials_done = 0  #: finished trials (records)
        self._metrics_at = 0  #: finished trials when metrics.json was last written
        self._trace = TraceWriter(run)

    # ---------------------------------------------------------------------------- start
    def start(self) -> None:
        """A new run: the initial state and an empty resume point."""
        if self.with_learner:
            self.last_state = self.learner.state_dict()
            self.weights[INITIAL_KEY] = share_equal_tensors(self.last_state, self._kept)
            self.run.write_weights(self.weights)
        atomic.write_text(self.run.file(RunDir.TRIALS), "")  # a run from its first trial: no records
        self._write_resume()

    def resume(self) -> None:
        """Continue from the run directory's resume state (:class:`ResumeError` if unusable);
        a directory without one starts afresh if it holds no finished trial (else ResumeError)."""
        resume_file = self.run.resume_file(self.with_learner)
        try:
            saved = self.run.read_resume(self.with_learner)
        except RunDirError as err:
            raise ResumeError(str(err)) from None
        if saved is None:
            refuse_lost_resume(self.run, self.with_learner)
            self.start()
            return
        if saved["config_sha256"] != self._digest:
            raise ResumeError(f"{resume_file}: was saved with a different config than "
                              f"{self.run.file(RunDir.CONFIG)} now gives (was config.yaml or a package default "
                              "changed?)")
        self.position = (int(saved["phase_index"]), int(saved["trial"]))
        self.simulated_s = float(saved["simulated_s"])
        self._wall_before = float(saved["wall_s"])
        self.metrics["config_path"] = saved["config_path"]
        try:
            records = read_trial_records(self.run, int(saved["records_bytes"]))
        except RunDirError as err:
            raise ResumeError(str(err)) from None
        self._restore_trials(records, resume_file)
        self._records_bytes = int(saved["records_bytes"])
        self._metrics_at = self._trials_done
        # only finished trials' series: not a failed trial's partial one, nor one that finished
        # after the resume state was last written (it runs again)
        finished = {name: len(pm["rmse_deg"]) for name, pm in self.metrics["phases"].items()}
        try:
            traces = self._trace.read()
            self.weights = self.run.read_weights() if self.with_learner and self.run.has_weights() else {}
        except RunDirError as err:
            raise ResumeError(str(err)) from None
        self.traces = {}
        for key, arr in traces.items():
            phase, trial = RunDir.trace_position(key)
            if trial < finished.get(phase, 0):
                self.traces[key] = arr
        self._trace.kept = len({RunDir.trace_position(key) for key in self.traces})  # trace.d/ counted as new
        self._trace.whole_at = len({RunDir.trace_position(key) for key in self.traces if key in self._trace.whole_keys})
        self.weights.pop(LAST_TRIAL_KEY, None)
        self.weights = {name: share_equal_tensors(state, self._kept) for name, state in self.weights.items()}
        self.metrics["status"] = "running"
        if self.with_learner:
            self.learner.load_state_dict(saved["learner"])
            self.last_state = self.learner.state_dict()

    def _restore_trials(self, records: list[dict], resume_file) -> None:
        """The finished trials' numbers from their records, as :meth:`record_trial` kept them; the
        records must be the trials before the resume position, in order."""
        cfg = self.cfg
        expected = [(pi, t) for pi, ph in enumerate(cfg.phases[:self.position[0] + 1]) for t in range(ph.trials)]
        expected = [(pi, t) for pi, t in expected if (pi, t) < self.position]
        try:
            got = [(int(r["phase_index"]), int(r["trial"])) for r in records]
            if got != expected:
                raise ValueError(f"its {len(got)} records are not the {len(expected)} trials before the position "
                                 f"{resume_file} holds")
            for r in records:
                self._add_trial(cfg.phases[r["phase_index"]], r["values"])
        except (KeyError, TypeError, ValueError, AttributeError) as err:
            raise ResumeError(f"{self.run.file(RunDir.TRIALS)}: cannot be read ({err})") from None
        self._trials_done = len(records)
        self.metrics["summary"] = self._summary()

    def _add_trial(self, phase, values: dict) -> None:
        """One trial's numbers (``values``: metric -> value, in the order they are kept) added to
        its phase's lists."""
        pm = self.metrics["phases"].setdefault(
            phase.name, {"controller": phase.controller, "learning": phase.learning, **{m: [] for m in TRIAL_METRICS}})
        for key, value in values.items():
            pm.setdefault(key, []).append(value)

    # ---------------------------------------------------------------------------- trials
    def timing(self) -> dict:
        wall = self._wall_before + time.perf_counter() - self._t0
        return {"simulated_s": self.simulated_s, "wall_s": wall,
                "realtime_factor": self.simulated_s / wall if wall > 0 else None}

    def restart_learner(self) -> None:
        """Put the learner back to its state at the start of the run (a phase's ``restart_learner``)."""
        self.learner.load_state_dict(self.weights[INITIAL_KEY])

    def record_trial(self, phase_index: int, trial: int, result: TrialResult,
                     undisturbed: TrialResult | None = None) -> dict:
        """Keep and write a finished trial; returns its metrics. ``undisturbed``: a disturbed trial's
        twin without the torque (its measured angle and feed-forward command are kept as the series
        ``undisturbed_deg`` and ``undisturbed_u_ff_kpa``)."""
        cfg = self.cfg
        phase = cfg.phases[phase_index]
        s = result.series
        m = trial_metrics(s["desired_deg"], s["measured_deg"])  # (several joints: over every joint and tick)
        values = {key: m[key] for key in TRIAL_METRICS}
        traj = cfg.trajectory_of(phase, trial)
        f = traj.fundamental_hz
        if cfg.multi_joint:  # per joint (experiments.measure.joints)
            values.update(joint_trial_metrics(s, cfg.plant.mujoco.hinges))
        else:
            values["high_band_rmse_deg"] = high_band_rmse(s["time_s"], s["desired_deg"], s["measured_deg"])
            if f is not None:  # a periodic reference: lag and amplitude at its fundamental
                values.update(fundamental_metrics(s["time_s"], s["desired_deg"], s["measured_deg"], f))
        if undisturbed is not None:
            dist = cfg.disturbance_of(phase)
            s["undisturbed_deg"] = undisturbed.series["measured_deg"]
            s["undisturbed_u_ff_kpa"] = undisturbed.series["u_ff_kpa"]
            values.update(disturbance_metrics(s["time_s"], s["measured_deg"], s["undisturbed_deg"], dist.start_s))
        self._add_trial(phase, values)
        end_of_phase = trial == phase.trials - 1
        self.simulated_s += traj.duration_s
        new_trace = cfg.recording.trace_all_trials or end_of_phase
        if new_trace:
            RunDir.add_trial(self.traces, phase.name, trial, result.series, result.raster)
        self.metrics["summary"] = self._summary()
        self.metrics["timing"] = self.timing()
        if self.with_learner:
            self.last_state = self.learner.state_dict()
        record = {"phase_index": phase_index, "trial": trial, "phase": phase.name, "values": values}
        self._records_bytes = write_trial_record(self.run, self._records_bytes, record)
        self._trials_done += 1
        if self._trials_done <= METRICS_EVERY_TRIAL or self._trials_done >= 2 * self._metrics_at:
            self.run.write_metrics(self.metrics)
            self._metrics_at = self._trials_done
        if new_trace:
            self._trace.add(self.traces, phase_index, trial, RunDir.trace_prefix(phase.name, trial))
        if end_of_phase and self.with_learner:
            self.weights[phase.name] = share_equal_tensors(self.last_state, self._kept)
            self.run.write_weights(self.weights)
        self.position = (phase_index, trial + 1) if not end_of_phase else (phase_index + 1, 0)
        self._write_resume()
        return m

    def _summary(self) -> dict:
        """``summary``, and on a plant of several joints each joint's beside it."""
        summary = summarize(self.cfg.phases, self.metrics["phases"])
        if self.cfg.multi_joint:
            summary.update(joint_summary(self.cfg.phases, self.metrics["phases"], self.cfg.plant.mujoco.hinges))
        return summary

    def _write_resume(self) -> None:
        state = {
            "config_sha256": self._digest,
            "phase_index": self.position[0],
            "trial": self.position[1],
            "simulated_s": self.simulated_s,
            "wall_s": self.metrics["timing"]["wall_s"],
            "config_path": self.metrics["config_path"],
            "records_bytes": self._records_bytes,  # the finished trials' records: trials.jsonl up to here
            "trials": self._trials_done,
        }
        # (the SNN's state holds its learned matrix once, under its own key and the network's:
        # torch.save writes a tensor that appears twice once)
        self.run.write_resume(self.with_learner, state, self.last_state)

    # ---------------------------------------------------------------------------- the end
    def where(self) -> str:
        """Where the run is: the trial in progress, or after the last one."""
        pi, trial = self.position
        if pi < len(self.cfg.phases):
            ph = self.cfg.phases[pi]
            return f"during phase {ph.name!r}, trial {trial + 1} of {ph.trials}"
        return "after the last trial"

    def stop(self, status: str, message: str, failed: TrialFailed | None = None) -> None:
        """Write a stopped run: what finished, the failed trial's partial series, the last good state."""
        self.metrics["status"] = status
        self.metrics["error"] = message
        self.metrics["timing"] = self.timing()
        traces = dict(self.traces)
        if failed is not None:
            self.metrics["failed_at"] = {"phase": failed.phase, "trial": failed.trial, "time_s": failed.time_s}
            RunDir.add_trial(traces, failed.phase, failed.trial, failed.partial.series, failed.partial.raster)
        self.run.write_metrics(self.metrics)
        if traces:
            self._trace.whole(traces)
        if self.last_state is not None:
            last = share_equal_tensors(self.last_state, self._kept)
            self.run.write_weights({**self.weights, LAST_TRIAL_KEY: last})

    def finish(self) -> dict:
        """The figures (unless ``recording.figures`` is off), the final weights, then ``"status":
        "finished"``; returns the metrics."""
        timing = self.timing()  # the simulation's, without the figures
        summary = protocol_summary(self.cfg, self.metrics)
        if summary is not None:
            self.metrics["protocol"] = summary
        if self._trace.pending():
            self._trace.whole(self.traces)
        if self.cfg.recording.figures:  # (matplotlib imported only then)
            if self.cfg.multi_joint:  # per joint
                from experiments.run import figures_joints as plots
            else:
                from experiments.run import figures as plots
            plots.make_all(self.cfg, self.run, self.metrics, self.traces, self.weights)
        if self.weights:
            self.run.write_weights(self.weights)  # without a stale last_trial entry
        self.metrics["status"] = "finished"
        self.metrics["timing"] = timing
        self.run.write_metrics(self.metrics)
        return self.metrics
