"""The lock-step closed loop: one BindsNET step and one plant tick per millisecond.

At tick k (time t = k * dt into the trial)::

    q_d, qdot_d = trajectory.desired(t)               desired state
    q, qdot     = arm state at the start of the tick  measured state
    u_pd        = PD(q_d, q)                          (computed every tick; applied in pd, pd+ff)
    e_teach     = teaching signal (dimensionless)     (when the learner runs)
    u_ff        = learner.step((q_d, qdot_d), (q, qdot), e_teach, u_pd)   (modes pd+ff, ff)
    arm.tick(u_fb + u_ff, tau_ext(t))                 valves, chambers, muscles, joint

with u_fb = u_pd in modes pd and pd+ff and 0 in ff, and tau_ext the phase's disturbance
(:class:`plant.Disturbance`, an external joint torque; 0 for none). The tracking error of tick k is
q_d(t) - q(t). The learner is any feed-forward learner of :mod:`experiments.feedforward`; the loop
calls ``start_trial`` before the first tick and ``end_trial`` after the last one of a finished
trial, and never asks which learner it has. Sensorimotor delays live in the learner (ring
buffers), never in the plant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plant import PlantDivergedError

from .config import Config, Phase, Teaching

#: time series kept per trial, in this order (angles in degrees, pressures in kPa gauge); the
#: attributes of :class:`TrialTrace`
TRACE_FIELDS = (
    "time_s",
    "desired_deg",
    "measured_deg",
    "velocity_deg_s",
    "u_fb_kpa",
    "u_ff_kpa",
    "p1_kpa",
    "p2_kpa",
    "p1_set_kpa",
    "p2_set_kpa",
    "teaching",
)


class TrialFailed(RuntimeError):
    """A trial stopped because the plant or a controller produced a non-finite value.

    The message names the phase, the trial, the time into the trial and the state; ``partial``
    holds the trial's time series up to and including the failing tick.
    """

    def __init__(self, message: str, phase: str, trial: int, time_s: float, partial: "TrialResult"):
        super().__init__(message)
        self.phase = phase
        self.trial = trial
        self.time_s = time_s
        self.partial = partial


class TrialTrace:
    """One trial's series being written, one float64 array per :data:`TRACE_FIELDS` name."""

    __slots__ = TRACE_FIELDS

    def __init__(self, steps: int) -> None:
        for name in TRACE_FIELDS:
            setattr(self, name, np.zeros(steps))

    def record(self, k: int, t: float, qd: float, q: float, qdot: float, u_fb: float, u_ff: float,
               pressures: tuple[float, float], setpoints: tuple[float, float], teaching: float) -> None:
        """Tick ``k``: SI values in (rad, rad/s, Pa), stored in degrees and kPa."""
        deg = _DEG
        self.time_s[k] = t
        self.desired_deg[k] = qd * deg
        self.measured_deg[k] = q * deg
        self.velocity_deg_s[k] = qdot * deg
        self.u_fb_kpa[k] = u_fb * 1e-3
        self.u_ff_kpa[k] = u_ff * 1e-3
        self.p1_kpa[k] = pressures[0] * 1e-3
        self.p2_kpa[k] = pressures[1] * 1e-3
        self.p1_set_kpa[k] = setpoints[0] * 1e-3
        self.p2_set_kpa[k] = setpoints[1] * 1e-3
        self.teaching[k] = teaching

    def series(self, n: int | None = None) -> dict[str, np.ndarray]:
        """The first ``n`` ticks (all by default) as float32 arrays by field name."""
        return {name: getattr(self, name)[:n].astype(np.float32) for name in TRACE_FIELDS}


_DEG = 180.0 / math.pi


@dataclass
class TrialResult:
    """One trial's time series (``TRACE_FIELDS`` -> float32 arrays) and spike raster."""

    series: dict[str, np.ndarray]
    raster: dict[str, np.ndarray]  #: population -> bool [steps, neurons] for the raster window


def teaching_signal(teaching: Teaching, e_angle: float, e_velocity: float, u_fb: float) -> float:
    """The dimensionless teaching error (see :class:`experiments.config.Teaching`)."""
    if teaching.signal == "error":
        return (e_angle + teaching.velocity_gain_s * e_velocity) / math.radians(teaching.error_scale_deg)
    return u_fb / teaching.pd_output_scale_pa


def run_trial(cfg: Config, phase: Phase, arm, pd, learner, trial: int = 0, *,
              undisturbed: bool = False) -> TrialResult:
    """Run trial ``trial`` of ``phase`` on its reference (``cfg.trajectory_of(phase, trial)``) under
    its disturbance (``cfg.disturbance_of(phase)``, none if ``undisturbed``); ``arm`` must be a
    plant of ``cfg.plant_of(phase)``. The plant and PD are reset first, and the learner (not
    what it learned) unless ``phase.reset_cerebellum`` is false. A disturbed trial's series also
    hold ``disturbance_n_m``, the torque of each tick.

    ``learner``: the feed-forward learner (:mod:`experiments.feedforward`), or None where the
    phase's controller is ``pd``. Raises :class:`TrialFailed` (naming the phase, trial number
    ``trial`` counted from 0, time and state) when the plant diverges or the PD or feed-forward
    command is not finite; ``end_trial`` is then not called.
    """
    steps = cfg.steps_of(phase)
    dt_s = cfg.dt_s
    traj = cfg.trajectory_of(phase, trial)
    disturbance = cfg.disturbance_of(phase)
    disturbed = disturbance.active and not undisturbed
    torques = disturbance.series(steps, dt_s) if disturbed else np.zeros(steps)
    teach = cfg.teaching
    use_pd = phase.controller in ("pd", "pd+ff")
    use_ff = phase.controller in ("pd+ff", "ff")

    arm.reset(angle_rad=traj.start_rad)
    pd.reset()
    if use_ff:
        if phase.reset_cerebellum:
            learner.reset()
        learner.learning = phase.learning
        learner.start_trial(steps)

    trace = TrialTrace(steps)
    raster_steps = min(steps, round(cfg.recording.raster_window_s / dt_s)) if use_ff else 0
    raster = {}
    if raster_steps:
        raster = {name: np.zeros((raster_steps, len(s)), dtype=bool) for name, s in learner.last_spikes.items()}

    desired = traj.desired
    pd_command = pd.command
    ff_step = learner.step if use_ff else None
    record = trace.record
    tick = arm.tick
    u_ff = 0.0
    e_teach = 0.0
    k = 0
    t = 0.0
    try:
        for k in range(steps):
            t = k * dt_s
            qd, qd_dot = desired(t)
            q = arm.angle_rad
            qdot = arm.velocity_rad_s
            u_pd = pd_command(qd, q)
            if not math.isfinite(u_pd):
                raise _NonFinite(f"the PD command is not finite (u_fb = {u_pd} Pa)")
            if use_ff:
                e_teach = teaching_signal(teach, qd - q, qd_dot - qdot, u_pd)
                try:
                    u_ff = ff_step((qd, qd_dot), (q, qdot), e_teach, u_pd)
                except ValueError as err:  # non-finite input to the learner
                    raise _NonFinite(str(err)) from None
                if not math.isfinite(u_ff):
                    raise _NonFinite(f"the feed-forward command is not finite (u_ff = {u_ff} Pa, "
                                     f"teaching = {e_teach}, {learner.state_summary()})")
                if k < raster_steps:
                    for name, spikes in learner.last_spikes.items():
                        raster[name][k] = spikes
            u_fb = u_pd if use_pd else 0.0
            pressures = arm.pressures_gauge_pa
            tick(u_fb + u_ff, torques[k])
            # set points are those the tick just used: stored with this tick's command
            record(k, t, qd, q, qdot, u_fb, u_ff, pressures, arm.setpoints_gauge_pa, e_teach)
    except PlantDivergedError as err:
        raise _failed(phase, trial, t, k, trace, raster, f"{err}") from None
    except _NonFinite as err:
        raise _failed(phase, trial, t, k, trace, raster, f"{err}; plant state: {_plant_state(arm)}") from None
    if use_ff:
        learner.end_trial()
    series = trace.series()
    if disturbed:
        series["disturbance_n_m"] = torques.astype(np.float32)
    return TrialResult(series=series, raster=raster)


class _NonFinite(Exception):
    """A command of the loop stopped being finite (internal to :func:`run_trial`)."""


def _plant_state(arm) -> str:
    return ", ".join(f"{n}={v:.6g}" for n, v in zip(arm.state_names, arm.state))


def _failed(phase: Phase, trial: int, t: float, k: int, trace: TrialTrace, raster: dict, why: str) -> TrialFailed:
    """The :class:`TrialFailed` of tick ``k``, with the series up to that tick."""
    n = k + 1
    partial = TrialResult(series=trace.series(n), raster={name: r[:n] for name, r in raster.items()})
    message = (f"phase {phase.name!r}, trial {trial + 1} of {phase.trials}, at t = {t:.4f} s into the trial: {why}")
    return TrialFailed(message, phase.name, trial, t, partial)
