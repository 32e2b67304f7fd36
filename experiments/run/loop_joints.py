"""The lock-step closed loop of a plant of several joints: one network step and one plant tick per tick.

:func:`run_joint_trial` is :func:`experiments.run.loop.run_trial` for the MuJoCo plant
(:class:`plant.mujoco_system.MujocoArm`), every per-tick quantity a vector over the ``J`` muscled
joints. At tick k (t = k dt)::

    q_d, qdot_d = joint reference(t)                 every joint's (experiments.config.joints.joint_reference_of)
    q, qdot     = arm state at the start of the tick
    u_pd[j]     = PD_j(q_d[j], q[j])                 joint j's PD (pd.joints' gains); applied in pd, pd+ff
    e_teach[j]  = joint j's teaching signal          (its PD command scaled, or its error)
    u_ff        = learner.step((q_l, qdot_l), (q - theta_n, qdot), e_teach, u_pd)     modes pd+ff, ff
    arm.tick(u_fb + u_ff)                            every joint's set points, valves, chambers, muscles; MuJoCo

The learner is told each joint's angle relative to its pair's neutral angle ``theta_n`` (where
both muscles sit at their pre-contraction: the angle the muscles' contractions are linear in),
its desired one with the model's lead and clip (:class:`experiments.run.feedforward_joints.JointFeedForward`).
The PD, the teaching signal and the errors use the hinges' angles. The series a trial keeps are
:data:`experiments.config.record.TRACE_FIELDS` with one column per joint (``[steps, J]``, degrees,
kPa), ``time_s`` one-dimensional, and for a tip path ``tip_desired_m`` and ``tip_measured_m``
(``[steps, 3]``, the site's positions at the desired and measured angles of each tick).

Speed: a tick is three compiled calls and the learner's step, all on arrays made once a trial:
:func:`_tick_start` (the state logged, every joint's PD as :class:`plant.pd.PDBank`, the teaching
signal), the learner, :func:`_tick_command` (the command and its logs), the arm's tick. Written
as NumPy operations on ``[J]`` vectors, the same tick cost about 30 us more of Python a tick on two
joints (a NumPy call on two floats costs about a microsecond); the operations and their order
are those above (a test runs the loop written out with one :class:`plant.PDController` per
joint against it, value for value).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from experiments.config.config import Config, Phase
from experiments.config.joints import joint_reference_of
from experiments.config.record import TRACE_FIELDS
from experiments.run.feedforward_joints import JointFeedForward
from experiments.run.loop import TrialFailed, TrialResult
from plant import PlantDivergedError
from plant.mujoco_native import address_table, f64_1d, f64_2d
from plant.pd import PDBank, pd_commands
from plant.system import S_ANGLE, S_P1, S_P2, S_SP1, S_SP2, S_VELOCITY

__all__ = ["build_pd", "run_joint_trial"]

_DEG = 180.0 / math.pi


class _NonFinite(Exception):
    """A command of the loop stopped being finite (internal to :func:`run_joint_trial`)."""


def build_pd(cfg: Config) -> PDBank:
    """One PD per muscled joint, with its gains (``pd.joints``, or the block's own), as one bank."""
    return PDBank([cfg.pd.for_joint(k) for k in range(cfg.plant.n_joints)], dt_s=cfg.dt_s)


# rows of the address table of a trial's compiled ticks (run_joint_trial), and of its flags row
(_REF_Q, _REF_V, _STATE, _GAINS, _PD, _Q, _QDOT, _Q_TOLD, _NEUTRAL, _U_PD, _TEACH, _COMMAND, _PLANT, _LOG_FB,
 _LOG_FF, _LOG_TEACH, _FLAGS) = range(17)
_F_DT, _F_VELOCITY_GAIN, _F_ERROR_SCALE, _F_PD_SCALE, _F_BY_ERROR, _F_USE_FF, _F_USE_PD = range(7)


@numba.njit(cache=True)
def _tick_start(k, t):
    """Tick ``k`` up to the learner (module docstring): the state before the tick logged (row
    ``k`` of the plant's series), ``q``, ``qdot`` read, every joint's PD command, and where the
    learner runs the teaching signal and the angles it is told. False if a PD command is not finite."""
    state = f64_2d(t, _STATE)
    plant = f64_2d(t, _PLANT)
    ref_q = f64_2d(t, _REF_Q)
    ref_v = f64_2d(t, _REF_V)
    q = f64_1d(t, _Q)
    qdot = f64_1d(t, _QDOT)
    u_pd = f64_1d(t, _U_PD)
    flags = f64_1d(t, _FLAGS)
    width = state.shape[1]
    for j in range(state.shape[0]):
        for c in range(width):
            plant[k, j * width + c] = state[j, c]
        q[j] = state[j, S_ANGLE]
        qdot[j] = state[j, S_VELOCITY]
    pd_commands(f64_2d(t, _GAINS), f64_2d(t, _PD), flags[_F_DT], ref_q[k], q, u_pd)
    for j in range(q.shape[0]):
        if not math.isfinite(u_pd[j]):
            return False
    if flags[_F_USE_FF] != 0.0:
        teach = f64_1d(t, _TEACH)
        q_told = f64_1d(t, _Q_TOLD)
        neutral = f64_1d(t, _NEUTRAL)
        for j in range(q.shape[0]):
            if flags[_F_BY_ERROR] != 0.0:
                teach[j] = ((ref_v[k, j] - qdot[j]) * flags[_F_VELOCITY_GAIN] + (ref_q[k, j] - q[j])) \
                    / flags[_F_ERROR_SCALE]
            else:
                teach[j] = u_pd[j] / flags[_F_PD_SCALE]
            q_told[j] = q[j] - neutral[j]
    return True


@numba.njit(cache=True)
def _tick_command(k, t, u_ff):
    """Tick ``k``'s command to the arm (``u_pd + u_ff``, or ``u_ff`` alone in mode ff) and its
    ``u_fb``, ``u_ff`` and teaching signal logged. False (nothing written) if a feed-forward
    command is not finite."""
    flags = f64_1d(t, _FLAGS)
    for j in range(u_ff.shape[0]):
        if not math.isfinite(u_ff[j]):
            return False
    command = f64_1d(t, _COMMAND)
    u_pd = f64_1d(t, _U_PD)
    log_fb = f64_2d(t, _LOG_FB)
    log_ff = f64_2d(t, _LOG_FF)
    log_teach = f64_2d(t, _LOG_TEACH)
    teach = f64_1d(t, _TEACH)
    use_pd = flags[_F_USE_PD] != 0.0
    for j in range(u_ff.shape[0]):
        if use_pd:
            command[j] = u_pd[j] + u_ff[j]
            log_fb[k, j] = u_pd[j]
        else:
            command[j] = u_ff[j]
        log_ff[k, j] = u_ff[j]
        log_teach[k, j] = teach[j]
    return True


class JointTrialTrace:
    """One trial's series being written: the plant's state matrix after every tick (row 0: before
    the first), the commands and teaching signals, as float64 arrays; :meth:`series` converts."""

    def __init__(self, steps: int, joints: int, dt_s: float, reference, atmosphere_pa: float) -> None:
        self.steps, self.dt_s, self.reference, self.atmosphere_pa = steps, dt_s, reference, atmosphere_pa
        self.plant = np.zeros((steps + 1, joints, 16))  #: state before tick k (row k); last: after
        self.u_fb = np.zeros((steps, joints))  #: [Pa]
        self.u_ff = np.zeros((steps, joints))  #: [Pa]
        self.teaching = np.zeros((steps, joints))  #: dimensionless
        self.done = 0  #: ticks finished

    def series(self, n: int | None = None, tip=None) -> dict[str, np.ndarray]:
        """The first ``n`` ticks (all by default) by field name, float32 (unfinished ticks zeros);
        ``tip``: a callable of angles ``[n, J]`` [rad] giving the site's positions (a tip path)."""
        n = self.steps if n is None else n
        done = min(self.done, n)
        before, after = self.plant[:done], self.plant[1:done + 1]
        atm = self.atmosphere_pa
        values = {
            "time_s": np.arange(done) * self.dt_s,
            "desired_deg": self.reference.angles_rad[:done] * _DEG,
            "measured_deg": before[:, :, S_ANGLE] * _DEG,
            "velocity_deg_s": before[:, :, S_VELOCITY] * _DEG,
            "u_fb_kpa": self.u_fb[:done] * 1e-3,
            "u_ff_kpa": self.u_ff[:done] * 1e-3,
            "p1_kpa": (before[:, :, S_P1] - atm) * 1e-3,
            "p2_kpa": (before[:, :, S_P2] - atm) * 1e-3,
            "p1_set_kpa": after[:, :, S_SP1] * 1e-3,
            "p2_set_kpa": after[:, :, S_SP2] * 1e-3,
            "teaching": self.teaching[:done],
        }
        joints = self.plant.shape[1]
        out = {}
        for name in TRACE_FIELDS:
            a = np.zeros(n if name == "time_s" else (n, joints), dtype=np.float32)
            a[:done] = values[name]
            out[name] = a
        if tip is not None and self.reference.tip_m is not None:
            for name, angles in (("tip_desired_m", self.reference.angles_rad[:done]),
                                 ("tip_measured_m", before[:, :, S_ANGLE])):
                a = np.zeros((n, 3), dtype=np.float32)
                a[:done] = tip(angles)
                out[name] = a
        return out


def run_joint_trial(cfg: Config, phase: Phase, arm, pd: PDBank, feedforward: JointFeedForward | None,
                    trial: int = 0, *, reference=None) -> TrialResult:
    """Run trial ``trial`` of ``phase`` on its joint reference; ``arm`` a
    :class:`plant.mujoco_system.MujocoArm` of ``cfg.plant_of(phase).mujoco``, ``pd`` the
    :class:`plant.pd.PDBank` of its joints (:func:`build_pd`), ``feedforward`` the block of
    :func:`experiments.run.feedforward_joints.build_joint_feedforward` (None where the phase is PD
    alone). ``reference``: a :class:`plant.mujoco_reference.JointReference` to run instead of the
    phase's (a PD check's held step). The plant, the PDs and the learner's running state are reset
    first. Raises :class:`experiments.run.loop.TrialFailed` as :func:`experiments.run.loop.run_trial` does.
    """
    ref = joint_reference_of(cfg, phase, trial) if reference is None else reference
    steps = len(ref.angles_rad)
    dt_s = cfg.dt_s
    joints = arm.n_joints
    teach = cfg.teaching
    use_pd = phase.controller in ("pd", "pd+ff")
    use_ff = phase.controller in ("pd+ff", "ff")
    learner = feedforward.learner if use_ff else None
    arm.reset(ref.start_rad)
    pd.reset()
    ff_q = ff_v = ff_step = None
    if use_ff:
        learner.reset()
        learner.learning = phase.learning
        learner.learning_rate_scale = phase.learning_rate_scale
        learner.context = cfg.context_of(phase)
        ff_q, ff_v, ff_step = feedforward.start_trial(ref, steps)
    trace = JointTrialTrace(steps, joints, dt_s, ref, cfg.plant_of(phase).mujoco.chamber.atmospheric_pressure_pa)
    raster_steps = min(steps, round(cfg.recording.raster_window_s / dt_s)) if use_ff else 0
    raster = {name: np.zeros((raster_steps, len(s)), dtype=bool) for name, s in learner.last_spikes.items()} \
        if raster_steps else {}

    q, qdot, q_told = np.zeros(joints), np.zeros(joints), np.zeros(joints)
    u_pd, e_teach = np.zeros(joints), np.zeros(joints)
    u_ff = np.zeros(joints)
    measured = (q_told, qdot)
    state, neutral = arm.state_view, arm.neutral_angles_rad
    ref_q = np.ascontiguousarray(ref.angles_rad, dtype=np.float64)
    ref_v = np.ascontiguousarray(ref.velocities_rad_s, dtype=np.float64)
    flags = np.array([pd.dt_s, teach.velocity_gain_s, math.radians(teach.error_scale_deg), teach.pd_output_scale_pa,
                      teach.signal == "error", use_ff, use_pd])
    # (the table holds addresses only: every array in it is a local of this call, alive to its end)
    table = address_table([ref_q, ref_v, state, pd.gains, pd.state, q, qdot, q_told, neutral, u_pd, e_teach,
                           arm.commands_pa, trace.plant.reshape(steps + 1, -1), trace.u_fb, trace.u_ff, trace.teaching,
                           flags])
    arm.torques_n_m[:] = 0.0
    advance = arm.advance
    k = 0
    try:
        for k in range(steps):
            if not _tick_start(k, table):  # state logged, q, qdot, u_pd, e_teach, q_told (module docstring)
                raise _NonFinite(f"a PD command is not finite (u_fb = {u_pd.tolist()} Pa)")
            if use_ff:
                try:
                    u_ff = ff_step((ff_q[k], ff_v[k]), measured, e_teach, u_pd)
                except ValueError as err:
                    raise _NonFinite(str(err)) from None
                if k < raster_steps:
                    for name, spikes in learner.last_spikes.items():
                        raster[name][k] = spikes
            if not _tick_command(k, table, u_ff):  # the arm's command, u_fb, u_ff, e_teach logged
                raise _NonFinite(f"a feed-forward command is not finite (u_ff = {u_ff.tolist()} Pa, teaching = "
                                 f"{e_teach.tolist()}, {learner.state_summary()})")
            advance()
        trace.plant[steps] = state
    except PlantDivergedError as err:
        trace.done = k
        raise _failed(phase, trial, k, dt_s, trace, raster, str(err)) from None
    except _NonFinite as err:
        trace.done = k
        raise _failed(phase, trial, k, dt_s, trace, raster, f"{err}; plant state: {state.tolist()}") from None
    trace.done = steps
    if use_ff:
        learner.end_trial()
    tip = None if reference is not None else _tip_of(arm, cfg.trajectory_of(phase, trial))
    return TrialResult(series=trace.series(tip=tip), raster=raster)


def _tip_of(arm, traj):
    """The site positions of a tip path's angles (None for joint sines)."""
    if traj.tip is None:
        return None
    from plant.mujoco_reference import tip_positions

    return lambda angles: tip_positions(arm.built, angles, traj.tip.site)


def _failed(phase: Phase, trial: int, k: int, dt_s: float, trace: JointTrialTrace, raster: dict,
            why: str) -> TrialFailed:
    n = k + 1
    t = k * dt_s
    partial = TrialResult(series=trace.series(n), raster={name: r[:n] for name, r in raster.items()})
    message = f"phase {phase.name!r}, trial {trial + 1} of {phase.trials}, at t = {t:.4f} s into the trial: {why}"
    return TrialFailed(message, phase.name, trial, t, partial)
