"""PD outer loop (PID with ``ki > 0``): joint-angle error to the muscles' pressure difference.

Law (discrete, one call per control tick ``dt``)::

    e[k]  = theta_d[k] - theta[k]
    d[k]  = d[k-1] + dt / (T_f + dt) ((e[k] - e[k-1]) / dt - d[k-1])   (first-order filtered
                                                                       derivative, backward Euler)
    i[k]  = i[k-1] + dt e[k]                                          (forward rectangle; held
                                                                       while u is saturated and
                                                                       e would push it further)
    u[k]  = clip(kp e[k] + ki i[k] + kd d[k], -u_max, u_max)

The first call after :meth:`PDController.reset` has no previous error: its derivative is zero
(no derivative kick), and the integral starts at zero. Holding the integral while the output is
saturated in the error's direction is conditional integration, the simplest anti-windup
(Astrom & Hagglund 2006, Advanced PID Control, ISA, section 3.5). ``ki = 0`` (the default) is the
PD of the paper, and the package's PD exactly (the integral term is then not computed). The
pressure controller applies ``P1* = P0 + u``, ``P2* = P0 - u``.
"""
from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from plant.errors import ParameterError, check_non_negative, check_positive


@dataclasses.dataclass(frozen=True)
class JointGains:
    """One joint's gains of a multi-joint plant's PD (:attr:`PDParams.joints`)."""

    kp: float                               #: [Pa/rad] proportional gain
    kd: float                               #: [Pa s/rad] derivative gain
    ki: float = 0.0                         #: [Pa/(rad s)] integral gain (0: a PD)

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        check_non_negative(problems, "kp", self.kp, "Pa/rad")
        check_non_negative(problems, "kd", self.kd, "Pa s/rad")
        check_non_negative(problems, "ki", self.ki, "Pa/(rad s)")
        if problems:
            raise ParameterError(problems)


@dataclasses.dataclass(frozen=True)
class PDParams:
    """PD gains, derivative filter and saturation.

    ``joints``: on a plant of several joints, each joint's gains in the order of its joints
    (:meth:`for_joint`), the filter and the saturation shared; empty: ``kp``, ``kd``, ``ki`` on
    every joint (and on the one-joint arm always).
    """

    kp: float = 1.0e6                       #: [Pa/rad] proportional gain
    kd: float = 1.0e4                       #: [Pa s/rad] derivative gain
    ki: float = 0.0                         #: [Pa/(rad s)] integral gain (0: a PD)
    derivative_filter_time_s: float = 0.01  #: [s] T_f, time constant of the derivative filter
    max_pressure_difference_pa: float = 3.0e5  #: [Pa] u_max, saturation of |u|
    #: per joint of a multi-joint plant, its gains (empty: the gains above on every joint)
    joints: tuple[JointGains, ...] = ()

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        check_non_negative(problems, "kp", self.kp, "Pa/rad")
        check_non_negative(problems, "kd", self.kd, "Pa s/rad")
        check_non_negative(problems, "ki", self.ki, "Pa/(rad s)")
        check_non_negative(problems, "derivative_filter_time_s", self.derivative_filter_time_s,
                           "s")
        check_positive(problems, "max_pressure_difference_pa", self.max_pressure_difference_pa,
                       "Pa")
        for k, gains in enumerate(self.joints):
            if not isinstance(gains, JointGains):
                problems.append((f"joints.{k}", f"must be a block of kp, kd (and ki), got {gains!r}"))
        if problems:
            raise ParameterError(problems)

    def for_joint(self, k: int) -> "PDParams":
        """The PD of joint ``k``: its gains from :attr:`joints` (this block's own where empty),
        the filter and the saturation of this block."""
        if not self.joints:
            return self
        gains = self.joints[k]
        return dataclasses.replace(self, kp=gains.kp, kd=gains.kd, ki=gains.ki, joints=())


class PDController:
    """Stateful PD controller (see the module docstring for the law).

    Parameters
    ----------
    params : PDParams
        Gains, filter and saturation.
    dt_s : float
        Control tick [s].
    """

    def __init__(self, params: PDParams, dt_s: float = 1e-3):
        self.params = params
        self.dt_s = _checked_tick(dt_s)
        self._alpha = derivative_filter_alpha(params, self.dt_s)
        self.reset()

    def reset(self) -> None:
        """Forget the previous error, the filtered derivative and the integral."""
        self._previous_error = math.nan
        self._derivative = 0.0
        self._integral = 0.0  #: [rad s]

    def command(self, desired_angle_rad: float, measured_angle_rad: float) -> float:
        """Pressure difference ``u`` [Pa] for this tick, saturated to ``+-u_max``."""
        error = float(desired_angle_rad) - float(measured_angle_rad)
        if self._previous_error == self._previous_error:  # not NaN: a previous error exists
            raw = (error - self._previous_error) / self.dt_s
            self._derivative += self._alpha * (raw - self._derivative)
        self._previous_error = error
        p = self.params
        u = p.kp * error + p.kd * self._derivative
        limit = p.max_pressure_difference_pa
        if p.ki:
            integral = self._integral + self.dt_s * error
            v = u + p.ki * integral
            if not ((v > limit and error > 0) or (v < -limit and error < 0)):  # conditional integration
                self._integral = integral
            u += p.ki * self._integral
        if u > limit:
            return limit
        if u < -limit:
            return -limit
        return u


def _checked_tick(dt_s: float) -> float:
    if not (math.isfinite(dt_s) and dt_s > 0):
        raise ParameterError([("dt_s", f"must be > 0 s, got {dt_s!r}")])
    return float(dt_s)


def derivative_filter_alpha(params: PDParams, dt_s: float) -> float:
    """``dt / (T_f + dt)``: the weight of this tick's raw derivative in the filtered one (module
    docstring)."""
    return dt_s / (params.derivative_filter_time_s + dt_s)


#: columns of :attr:`PDBank.gains`
G_KP, G_KD, G_KI, G_LIMIT, G_ALPHA = range(5)
#: columns of :attr:`PDBank.state`
P_PREVIOUS_ERROR, P_DERIVATIVE, P_INTEGRAL = range(3)


class PDBank:
    """One PD per joint of a plant of several joints, each :class:`PDController`'s law with its
    own :class:`PDParams`, held as arrays and stepped for every joint by one compiled call
    (:func:`pd_commands`, which a compiled loop calls directly).

    Parameters
    ----------
    params : sequence of PDParams
        Each joint's gains, filter and saturation.
    dt_s : float
        Control tick [s].
    """

    def __init__(self, params, dt_s: float = 1e-3):
        self.dt_s = _checked_tick(dt_s)
        self.params = tuple(params)
        if not self.params:
            raise ParameterError([("pd", "a bank of PDs needs at least one joint")])
        #: float64 ``[J, 5]``: kp, kd, ki, u_max and the derivative filter's dt / (T_f + dt)
        self.gains = np.array([[p.kp, p.kd, p.ki, p.max_pressure_difference_pa,
                                derivative_filter_alpha(p, self.dt_s)] for p in self.params], dtype=np.float64)
        #: float64 ``[J, 3]``: previous error (NaN: none yet), filtered derivative, integral
        self.state = np.zeros((len(self.params), 3))
        self.reset()

    @property
    def n_joints(self) -> int:
        return self.gains.shape[0]

    def reset(self) -> None:
        """Forget every joint's previous error, filtered derivative and integral."""
        self.state[:] = 0.0
        self.state[:, P_PREVIOUS_ERROR] = np.nan

    def commands(self, desired_rad, measured_rad, out=None) -> np.ndarray:
        """Every joint's pressure difference ``u`` [Pa] for this tick (float64 ``[J]``, in ``out``
        if given), each saturated to its ``+-u_max``."""
        out = np.empty(self.n_joints) if out is None else out
        pd_commands(self.gains, self.state, self.dt_s, np.asarray(desired_rad, dtype=np.float64),
                    np.asarray(measured_rad, dtype=np.float64), out)
        return out


@numba.njit(cache=True)
def pd_commands(gains, state, dt, desired, measured, out):
    """:meth:`PDController.command` of every joint ``j`` of a :class:`PDBank` (its ``gains`` and
    ``state`` rows), written to ``out[j]``: the same float64 operations in the same order."""
    for j in range(out.shape[0]):
        error = desired[j] - measured[j]
        previous = state[j, P_PREVIOUS_ERROR]
        if previous == previous:  # not NaN: a previous error exists
            raw = (error - previous) / dt
            state[j, P_DERIVATIVE] += gains[j, G_ALPHA] * (raw - state[j, P_DERIVATIVE])
        state[j, P_PREVIOUS_ERROR] = error
        u = gains[j, G_KP] * error + gains[j, G_KD] * state[j, P_DERIVATIVE]
        limit = gains[j, G_LIMIT]
        ki = gains[j, G_KI]
        if ki != 0.0:
            integral = state[j, P_INTEGRAL] + dt * error
            v = u + ki * integral
            if not ((v > limit and error > 0) or (v < -limit and error < 0)):  # conditional integration
                state[j, P_INTEGRAL] = integral
            u += ki * state[j, P_INTEGRAL]
        if u > limit:
            u = limit
        elif u < -limit:
            u = -limit
        out[j] = u
