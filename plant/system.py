"""The whole plant cascade as one pure step function and a stateful shell around it.

One control tick of length ``dt`` (1 ms by default)::

    u --> set points P1* = clip(P0 + u, 0, Ps), P2* = clip(P0 - u, 0, Ps)
      --> per substep h = dt / substeps:
            pressure controller (bang-bang or PWM, held over the substep) --> valve commands
            integrate (rk4) the vector field
              valve openings  y' = (command - y) / tau_switch
              chambers        p' = (n R T / V) mdot - (n p / V) dV/dt     (ISO 6358 mdot)
              muscles         F = Tondu-Lopez force (+ damping), V = Chou-Hannaford volume
              arm             J theta'' = r (F1 - F2) + tau_ext - friction - gravity + end stops

The state is a flat float64 vector (names in :data:`STATE_NAMES`); the parameters are packed
once from the frozen :class:`PlantParams` into a float64 vector (:func:`pack_params`). The tick
is one numba-compiled kernel, :func:`tick_kernel`; :func:`step` (pure) and :class:`PamArm`
(stateful) both call it, so they give identical results.
"""
from __future__ import annotations

import dataclasses
import functools
import math
import typing

import numba
import numpy as np

from plant.arm import ArmParams, joint_acceleration
from plant.chamber import ChamberParams, pressure_rate
from plant.errors import ParameterError, PlantDivergedError
from plant.integrator import STABLE_STEP_RATIO, IntegratorParams
from plant.mujoco_params import MujocoPlantParams
from plant.muscle import MuscleParams, muscle_force, muscle_volume
from plant.pressure_controller import (
    PressureControllerParams,
    bang_bang_command,
    proportional_opening,
    pwm_pulse_substeps,
)
from plant.valve import ValveParams, mass_flow

#: the values of :attr:`PlantParams.start_pressures`
START_PRESSURES = ("mean", "holding")
#: the values of :attr:`PlantParams.kind`: the compiled one-joint arm of this module, or the MuJoCo
#: plant of :mod:`plant.mujoco_system` (an MJCF body, one or more muscled hinges)
PLANT_KINDS = ("pam_arm", "mujoco")


@dataclasses.dataclass(frozen=True)
class PlantParams:
    """Every parameter of the plant (config section ``plant:``).

    The mean pressure P0 lives in ``pressure_controller.mean_pressure_gauge_pa`` (it is the
    offset of the set points the pressure controller tracks); the supply pressure in
    ``valve.supply_pressure_gauge_pa``.

    ``kind``: ``"pam_arm"`` (default), the compiled one-joint arm these fields describe
    (:class:`PamArm`); ``"mujoco"``, the MuJoCo plant of the ``mujoco`` block
    (:class:`plant.mujoco_params.MujocoPlantParams`: an MJCF file, a pair of muscles on each of
    its hinges, and its own valves, chambers and pressure loop), built by
    :class:`plant.mujoco_system.MujocoArm`. With ``"mujoco"`` every other field stays at its
    default (the block holds the whole plant); with ``"pam_arm"`` ``mujoco`` is None.
    """

    muscle: MuscleParams = dataclasses.field(default_factory=MuscleParams)
    valve: ValveParams = dataclasses.field(default_factory=ValveParams)
    chamber: ChamberParams = dataclasses.field(default_factory=ChamberParams)
    pressure_controller: PressureControllerParams = dataclasses.field(
        default_factory=PressureControllerParams)
    arm: ArmParams = dataclasses.field(default_factory=ArmParams)
    integrator: IntegratorParams = dataclasses.field(default_factory=IntegratorParams)
    #: the chamber pressures (and set points) a trial starts with, the arm at rest at its start
    #: angle: ``"mean"``, both at P0, which holds the arm only where the muscles' and gravity's
    #: torques balance at equal pressures (0 on the default arm), so a start elsewhere begins
    #: with the arm released; ``"holding"``, ``P0 +- u_hold`` with ``u_hold`` the pressure
    #: difference that holds the start angle at rest (:func:`holding_pressure_difference_pa`), as
    #: an arm held by its controller before the movement
    start_pressures: typing.Literal["mean", "holding"] = "mean"
    #: which plant (the class docstring): "pam_arm" or "mujoco"
    kind: typing.Literal["pam_arm", "mujoco"] = "pam_arm"
    #: the MuJoCo plant, with ``kind: mujoco`` (None otherwise)
    mujoco: MujocoPlantParams | None = None

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        if self.kind not in PLANT_KINDS:
            problems.append(("kind", f"must be one of {', '.join(PLANT_KINDS)}, got {self.kind!r}"))
        elif self.kind == "mujoco":
            problems += self._mujoco_problems()
        elif self.mujoco is not None:
            problems.append(("mujoco", "is the MuJoCo plant's block, and kind is 'pam_arm' (the compiled one-joint "
                                       "arm): set kind: mujoco, or leave the block out"))
        if self.start_pressures not in START_PRESSURES:
            problems.append(("start_pressures", f"must be one of {', '.join(START_PRESSURES)}, "
                                                f"got {self.start_pressures!r}"))
        supply = self.valve.supply_pressure_gauge_pa
        p0 = self.pressure_controller.mean_pressure_gauge_pa
        if p0 > supply:
            problems.append(("pressure_controller.mean_pressure_gauge_pa",
                             f"must be <= valve.supply_pressure_gauge_pa = {supply} Pa, "
                             f"got {p0!r}"))
        if supply > self.muscle.max_pressure_gauge_pa:
            problems.append(("valve.supply_pressure_gauge_pa",
                             f"must be <= muscle.max_pressure_gauge_pa = {self.muscle.max_pressure_gauge_pa:g} Pa, "
                             f"the highest pressure the muscle takes, got {supply:g}"))
        eps_max = self.muscle.max_contraction
        if self.arm.pre_contraction >= eps_max:
            problems.append(("arm.pre_contraction",
                             f"must be < the muscle's maximum contraction {eps_max:.4f} "
                             f"(else the muscles pull nothing at theta = 0), "
                             f"got {self.arm.pre_contraction!r}"))
        if problems:
            raise ParameterError(problems)

    def _mujoco_problems(self) -> list[tuple[str, str]]:
        if not isinstance(self.mujoco, MujocoPlantParams):
            return [("mujoco", "missing: kind mujoco needs the MuJoCo plant's block (mjcf, joints, valve, chamber, "
                               "pressure_controller, ...; docs/mujoco.md)")]
        default = PlantParams()
        own = {"muscle": "joints.K.muscle", "valve": "valve", "chamber": "chamber",
               "pressure_controller": "pressure_controller", "arm": "mjcf, joints", "integrator": "air_substeps",
               "start_pressures": "start_pressures"}
        return [(name, f"is the compiled arm's; with kind: mujoco the plant is the mujoco block (write it as "
                       f"plant.mujoco.{where}), so leave plant.{name} out")
                for name, where in own.items() if getattr(self, name) != getattr(default, name)]

    @property
    def n_joints(self) -> int:
        """The muscled joints: 1 for the compiled arm, the MuJoCo block's joint blocks."""
        return 1 if self.kind == "pam_arm" else len(self.mujoco.joints)


#: names of the entries of the flat state vector (pressures absolute, set points gauge)
STATE_NAMES = (
    "time_s", "angle_rad", "velocity_rad_s", "pressure1_pa", "pressure2_pa",
    "inlet1_opening", "exhaust1_opening", "inlet2_opening", "exhaust2_opening",
    "valve1_command", "valve2_command", "setpoint1_gauge_pa", "setpoint2_gauge_pa",
    "pwm_pulse1_substeps", "pwm_pulse2_substeps", "pwm_phase_substeps",
)
S_TIME, S_ANGLE, S_VELOCITY, S_P1, S_P2 = 0, 1, 2, 3, 4
S_IN1, S_EX1, S_IN2, S_EX2 = 5, 6, 7, 8
S_CMD1, S_CMD2, S_SP1, S_SP2 = 9, 10, 11, 12
S_PULSE1, S_PULSE2, S_PHASE = 13, 14, 15
#: the integrated part of the state is state[ODE_START:ODE_STOP] (angle ... exhaust2_opening)
ODE_START, ODE_STOP = 1, 9
N_ODE = ODE_STOP - ODE_START

# Indices of the packed parameter vector (see pack_params).
(P_R0, P_ALPHA0, P_K, P_L0, P_C_CON, P_C_REL,
 P_SUPPLY_ABS, P_C_SONIC, P_B, P_X_LAM, P_TAU_VALVE,
 P_V_DEAD, P_N, P_T, P_ATM,
 P_P0, P_KIND, P_DEADBAND, P_PWM_PERIOD, P_PWM_MIN, P_PWM_FULL, P_PROP_FULL,
 P_PULLEY, P_EPS0, P_J, P_GRAV, P_VISC, P_COUL, P_COUL_W, P_LIMIT, P_STOP_K, P_STOP_C,
 P_METHOD, P_SUBSTEPS, N_PARAMS) = range(35)


def pack_params(params: PlantParams) -> np.ndarray:
    """Pack the frozen parameter tree into the float64 vector the tick kernel reads."""
    m, v, c = params.muscle, params.valve, params.chamber
    pc, a, i = params.pressure_controller, params.arm, params.integrator
    values = [
        m.radius_m, m.braid_angle_rad, m.end_cap_k, m.nominal_length_m,
        m.damping_contraction_n_s_m, m.damping_relaxation_n_s_m,
        v.supply_pressure_gauge_pa + c.atmospheric_pressure_pa, v.sonic_conductance_m3_s_pa,
        v.critical_pressure_ratio, v.laminar_pressure_ratio, v.switching_time_s,
        c.dead_volume_m3, c.polytropic_index, c.air_temperature_k, c.atmospheric_pressure_pa,
        pc.mean_pressure_gauge_pa, float(pc.kind_code), pc.deadband_pa, pc.pwm_period_s,
        pc.pwm_min_pulse_s, pc.pwm_full_duty_error_pa, pc.proportional_full_opening_error_pa,
        a.pulley_radius_m, a.pre_contraction, a.inertia_kg_m2, a.gravity_torque_amplitude_n_m,
        a.viscous_friction_n_m_s_rad, a.coulomb_friction_n_m, a.coulomb_smoothing_rad_s,
        a.angle_limit_rad, a.end_stop_stiffness_n_m_rad, a.end_stop_damping_n_m_s_rad,
        float(i.method_code), float(i.substeps),
    ]
    assert len(values) == N_PARAMS
    return np.array(values, dtype=np.float64)


def static_torque_n_m(params: PlantParams, angle_rad: float, pressure_difference_pa: float) -> float:
    """Net joint torque [N m] at rest at ``angle_rad`` with the chambers at the set points of
    ``u = pressure_difference_pa`` (``P0 +- u``, clipped to [0, supply] gauge): the static
    Tondu-Lopez forces on the pulley minus gravity (friction and damping vanish at rest)."""
    m, a = params.muscle, params.arm
    p0 = params.pressure_controller.mean_pressure_gauge_pa
    supply = params.valve.supply_pressure_gauge_pa
    shift = a.pulley_radius_m * angle_rad / m.nominal_length_m
    forces = [muscle_force(min(max(p0 + sign * pressure_difference_pa, 0.0), supply), a.pre_contraction + sign * shift,
                           0.0, m.radius_m, m.braid_angle_rad, m.end_cap_k, m.nominal_length_m,
                           m.damping_contraction_n_s_m, m.damping_relaxation_n_s_m) for sign in (1.0, -1.0)]
    return a.pulley_radius_m * (forces[0] - forces[1]) - a.gravity_torque_amplitude_n_m * math.sin(angle_rad)


@functools.lru_cache(maxsize=1024)  # a pure function of frozen parameters: configs ask it again and again
def holding_pressure_difference_pa(params: PlantParams, angle_rad: float) -> float:
    """The pressure difference ``u`` [Pa] whose set points ``P0 +- u`` hold the arm at rest at
    ``angle_rad``: the root of :func:`static_torque_n_m` in ``u`` (which only grows with ``u``),
    by bisection to 1e-6 Pa. Exactly 0 where equal pressures hold the arm (``angle_rad = 0`` on
    a symmetric arm).

    Raises
    ------
    ParameterError
        (``start_pressures``) if no pressure difference within the supply holds the angle.
    """
    if static_torque_n_m(params, angle_rad, 0.0) == 0.0:
        return 0.0
    p0 = params.pressure_controller.mean_pressure_gauge_pa
    high = max(p0, params.valve.supply_pressure_gauge_pa - p0)  # beyond it both set points are clipped
    low = -high
    if static_torque_n_m(params, angle_rad, low) > 0.0 or static_torque_n_m(params, angle_rad, high) < 0.0:
        raise ParameterError([("start_pressures", f"no pressure difference within the supply holds the arm at rest "
                                                  f"at {math.degrees(angle_rad):.4g} deg (start_pressures: holding)")])
    while high - low > 1e-6:
        mid = 0.5 * (low + high)
        if static_torque_n_m(params, angle_rad, mid) < 0.0:
            low = mid
        else:
            high = mid
    return 0.5 * (low + high)


def initial_state(params: PlantParams, angle_rad: float = 0.0) -> np.ndarray:
    """State at rest at ``angle_rad``, valves closed, the chambers at the set points of
    ``params.start_pressures``: both at P0 (``"mean"``) or at ``P0 +- u_hold`` (``"holding"``,
    :func:`holding_pressure_difference_pa`)."""
    state = np.zeros(len(STATE_NAMES))
    p0 = params.pressure_controller.mean_pressure_gauge_pa
    atm = params.chamber.atmospheric_pressure_pa
    u = holding_pressure_difference_pa(params, angle_rad) if params.start_pressures == "holding" else 0.0
    state[S_ANGLE] = angle_rad
    state[S_SP1], state[S_SP2] = p0 + u, p0 - u
    state[S_P1], state[S_P2] = p0 + u + atm, p0 - u + atm
    return state


@numba.njit(cache=True)
def vector_field(x, command1, command2, p, out, torque_n_m):
    """Time derivative of the integrated state ``x`` (angle ... exhaust2_opening) into ``out``.

    ``command1``, ``command2`` are the valve commands, signed openings in [-1, 1] (+1 fill, 0 hold,
    -1 exhaust for the on/off laws; continuous for the proportional one);
    ``torque_n_m`` the external joint torque [N m].
    """
    angle = x[0]
    velocity = x[1]
    p1 = x[2]
    p2 = x[3]
    ratio = p[P_PULLEY] / p[P_L0]
    eps1 = p[P_EPS0] + ratio * angle
    eps2 = p[P_EPS0] - ratio * angle
    eps_rate1 = ratio * velocity
    eps_rate2 = -eps_rate1
    atm = p[P_ATM]
    force1 = muscle_force(p1 - atm, eps1, eps_rate1, p[P_R0], p[P_ALPHA0], p[P_K], p[P_L0],
                          p[P_C_CON], p[P_C_REL])
    force2 = muscle_force(p2 - atm, eps2, eps_rate2, p[P_R0], p[P_ALPHA0], p[P_K], p[P_L0],
                          p[P_C_CON], p[P_C_REL])
    out[0] = velocity
    out[1] = joint_acceleration(angle, velocity, force1, force2, p[P_PULLEY], p[P_J], p[P_GRAV],
                                p[P_VISC], p[P_COUL], p[P_COUL_W], p[P_LIMIT], p[P_STOP_K],
                                p[P_STOP_C], torque_n_m)
    supply = p[P_SUPPLY_ABS]
    temperature = p[P_T]
    for j in range(2):
        pressure = p1 if j == 0 else p2
        eps = eps1 if j == 0 else eps2
        eps_rate = eps_rate1 if j == 0 else eps_rate2
        inlet = x[4 + 2 * j]
        exhaust = x[5 + 2 * j]
        volume, slope = muscle_volume(eps, p[P_R0], p[P_ALPHA0], p[P_L0])
        flow = (inlet * mass_flow(supply, pressure, temperature, p[P_C_SONIC], p[P_B],
                                  p[P_X_LAM])
                - exhaust * mass_flow(pressure, atm, temperature, p[P_C_SONIC], p[P_B],
                                      p[P_X_LAM]))
        out[2 + j] = pressure_rate(pressure, flow, volume + p[P_V_DEAD], slope * eps_rate,
                                   p[P_N], temperature)
        command = command1 if j == 0 else command2
        # the command is a signed opening in [-1, 1]: +-1 or 0 for the on/off laws, continuous for
        # the proportional one
        out[4 + 2 * j] = (max(command, 0.0) - inlet) / p[P_TAU_VALVE]
        out[5 + 2 * j] = (max(-command, 0.0) - exhaust) / p[P_TAU_VALVE]


@numba.njit(cache=True)
def tick_kernel(state, command_pa, p, dt, torque_n_m):
    """Advance ``state`` in place by one control tick of ``dt`` [s] under the pressure
    difference ``command_pa`` [Pa] and the external joint torque ``torque_n_m`` [N m] (held over
    the tick); return True while every entry stays finite."""
    supply_gauge = p[P_SUPPLY_ABS] - p[P_ATM]
    sp1 = min(max(p[P_P0] + command_pa, 0.0), supply_gauge)
    sp2 = min(max(p[P_P0] - command_pa, 0.0), supply_gauge)
    if command_pa != command_pa:  # NaN passes min/max unnoticed; let it show in the state
        sp1 = command_pa
        sp2 = command_pa
    state[S_SP1] = sp1
    state[S_SP2] = sp2
    substeps = int(p[P_SUBSTEPS])
    h = dt / substeps
    atm = p[P_ATM]
    pwm = p[P_KIND] == 1.0
    proportional = p[P_KIND] == 2.0
    period_substeps = max(1.0, math.floor(p[P_PWM_PERIOD] / h + 0.5))
    min_pulse_substeps = math.ceil(p[P_PWM_MIN] / h - 1e-9)
    x = state[ODE_START:ODE_STOP].copy()
    k1 = np.empty(N_ODE)
    k2 = np.empty(N_ODE)
    k3 = np.empty(N_ODE)
    k4 = np.empty(N_ODE)
    tmp = np.empty(N_ODE)
    c1 = 0.0
    c2 = 0.0
    for _ in range(substeps):
        e1 = sp1 - (x[2] - atm)
        e2 = sp2 - (x[3] - atm)
        if pwm:
            phase = state[S_PHASE]
            if phase == 0.0:
                state[S_PULSE1] = pwm_pulse_substeps(e1, p[P_PWM_FULL], period_substeps,
                                                     min_pulse_substeps)
                state[S_PULSE2] = pwm_pulse_substeps(e2, p[P_PWM_FULL], period_substeps,
                                                     min_pulse_substeps)
            pulse1 = state[S_PULSE1]
            pulse2 = state[S_PULSE2]
            c1 = (1.0 if pulse1 > 0.0 else -1.0) if phase < abs(pulse1) else 0.0
            c2 = (1.0 if pulse2 > 0.0 else -1.0) if phase < abs(pulse2) else 0.0
            phase += 1.0
            state[S_PHASE] = 0.0 if phase >= period_substeps else phase
        elif proportional:
            c1 = proportional_opening(e1, p[P_PROP_FULL])
            c2 = proportional_opening(e2, p[P_PROP_FULL])
        else:
            c1 = bang_bang_command(e1, p[P_DEADBAND])
            c2 = bang_bang_command(e2, p[P_DEADBAND])
        if p[P_METHOD] == 0.0:
            vector_field(x, c1, c2, p, k1, torque_n_m)
            for j in range(N_ODE):
                tmp[j] = x[j] + 0.5 * h * k1[j]
            vector_field(tmp, c1, c2, p, k2, torque_n_m)
            for j in range(N_ODE):
                tmp[j] = x[j] + 0.5 * h * k2[j]
            vector_field(tmp, c1, c2, p, k3, torque_n_m)
            for j in range(N_ODE):
                tmp[j] = x[j] + h * k3[j]
            vector_field(tmp, c1, c2, p, k4, torque_n_m)
            for j in range(N_ODE):
                x[j] = x[j] + (h / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        else:
            vector_field(x, c1, c2, p, k1, torque_n_m)
            for j in range(N_ODE):
                x[j] = x[j] + h * k1[j]
    for j in range(N_ODE):  # (not a slice assignment: see cerebellum_snn/fused_controller.py)
        state[ODE_START + j] = x[j]
    state[S_CMD1] = c1
    state[S_CMD2] = c2
    state[S_TIME] += dt
    for j in range(state.shape[0]):
        if not math.isfinite(state[j]):
            return False
    return True


def _dt_problems(dt_s: float) -> list[tuple[str, str]]:
    if not (isinstance(dt_s, (int, float)) and math.isfinite(dt_s) and dt_s > 0):
        return [("dt_s", f"must be > 0 s, got {dt_s!r}")]
    return []


def _check_dt(dt_s: float) -> float:
    if _dt_problems(dt_s):
        raise ParameterError(_dt_problems(dt_s))
    return float(dt_s)


def _is_whole(x: float) -> bool:
    return abs(x - round(x)) < 1e-6 and round(x) >= 1


def tick_problems(params: PlantParams, dt_s: float) -> list[tuple[str, str]]:
    """What :class:`PamArm` refuses for these parameters and control tick ``dt_s`` [s]:
    ``(field under plant, message)`` pairs (its constructor raises them as ParameterError).

    The integrator's substep ``dt / substeps`` must be stable on the valves' opening lag
    (:data:`plant.integrator.STABLE_STEP_RATIO`), and a PWM period a whole number of substeps.
    """
    problems = _dt_problems(dt_s)
    if problems:
        return problems
    integ = params.integrator
    h_s = dt_s / integ.substeps
    tau_s = params.valve.switching_time_s
    bound = STABLE_STEP_RATIO[integ.method]
    if h_s > bound * tau_s:
        problems.append(("integrator.substeps",
                         f"the substep dt / substeps = {h_s * 1e3:g} ms must be <= {bound:g} x the valve "
                         f"switching time ({tau_s * 1e3:g} ms) for the {integ.method} integrator to be stable; "
                         f"use substeps >= {math.ceil(dt_s / (bound * tau_s))}, got {integ.substeps}"))
    pc = params.pressure_controller
    if pc.kind == "pwm" and not _is_whole(pc.pwm_period_s / h_s):
        problems.append(("pressure_controller.pwm_period_s",
                         f"must be a whole number of plant substeps (dt / substeps = {h_s * 1e3:g} ms), "
                         f"got {pc.pwm_period_s} s"))
    return problems


def _diverged(state: np.ndarray) -> PlantDivergedError:
    values = ", ".join(f"{name}={value:.6g}" for name, value in zip(STATE_NAMES, state))
    return PlantDivergedError(
        f"plant state stopped being finite at t = {state[S_TIME]:.6f} s: {values}")


def step(state: np.ndarray, command_pa: float, params: PlantParams, dt: float,
         torque_n_m: float = 0.0) -> np.ndarray:
    """Pure one-tick step: ``state`` is not modified, the next state is returned.

    Parameters
    ----------
    state : numpy.ndarray
        Flat state vector (:data:`STATE_NAMES`).
    command_pa : float
        Pressure difference u [Pa]; set points ``P0 +- u`` clipped to [0, supply] gauge.
    params : PlantParams
        Plant parameters (packed on every call: use :class:`PamArm` in loops).
    dt : float
        Control tick [s].
    torque_n_m : float
        External joint torque [N m] held over the tick (:mod:`plant.disturbance`).

    Returns
    -------
    numpy.ndarray
        The state one tick later.

    Raises
    ------
    PlantDivergedError
        If an entry of the new state is not finite.
    """
    new_state = np.array(state, dtype=np.float64, copy=True)
    if not tick_kernel(new_state, float(command_pa), pack_params(params), _check_dt(dt), float(torque_n_m)):
        raise _diverged(new_state)
    return new_state


class PamArm:
    """Stateful pneumatic-muscle arm: one :meth:`tick` per control period.

    Parameters
    ----------
    params : PlantParams, optional
        Plant parameters; defaults to ``PlantParams()``.
    dt_s : float
        Control tick [s] (1 ms by default).

    Raises
    ------
    ParameterError
        With the problems of :func:`tick_problems` (dt, the integrator's stability, the PWM
        period), if any.

    Notes
    -----
    Angles in radians, positive in the direction muscle 1 pulls; a positive pressure difference
    (``P1 > P2``) turns the arm towards positive angles. Pressures reported as gauge [Pa].
    """

    state_names = STATE_NAMES

    def __init__(self, params: PlantParams | None = None, dt_s: float = 1e-3):
        self.params = PlantParams() if params is None else params
        problems = tick_problems(self.params, dt_s)
        if problems:
            raise ParameterError(problems)
        self.dt_s = float(dt_s)
        self._packed = pack_params(self.params)
        self._atmosphere_pa = self.params.chamber.atmospheric_pressure_pa
        self._state = initial_state(self.params, 0.0)

    def reset(self, angle_rad: float = 0.0) -> None:
        """Start at rest at ``angle_rad``, time zero, the pressures those of
        ``params.start_pressures`` (:func:`initial_state`)."""
        self._state = initial_state(self.params, float(angle_rad))

    def tick(self, pressure_difference_pa: float, torque_n_m: float = 0.0) -> None:
        """Advance one control tick under the pressure difference u [Pa] and an external joint
        torque [N m] (a disturbance, :mod:`plant.disturbance`) held over the tick.

        Raises
        ------
        PlantDivergedError
            If the state stops being finite (the message names the time and the state).
        """
        if not tick_kernel(self._state, float(pressure_difference_pa), self._packed, self.dt_s, float(torque_n_m)):
            raise _diverged(self._state)

    @property
    def time_s(self) -> float:
        """Simulated time [s]."""
        return float(self._state[S_TIME])

    @property
    def angle_rad(self) -> float:
        """Joint angle [rad]."""
        return float(self._state[S_ANGLE])

    @property
    def velocity_rad_s(self) -> float:
        """Joint angular velocity [rad/s]."""
        return float(self._state[S_VELOCITY])

    @property
    def pressures_gauge_pa(self) -> tuple[float, float]:
        """Gauge pressures (p1, p2) [Pa]."""
        atm = self._atmosphere_pa
        return float(self._state[S_P1] - atm), float(self._state[S_P2] - atm)

    @property
    def setpoints_gauge_pa(self) -> tuple[float, float]:
        """Gauge pressure set points (p1*, p2*) [Pa] of the last tick."""
        return float(self._state[S_SP1]), float(self._state[S_SP2])

    @property
    def state(self) -> np.ndarray:
        """Copy of the flat state vector (names in :attr:`state_names`)."""
        return self._state.copy()

    @property
    def state_view(self) -> np.ndarray:
        """The live state vector, read-only: each :meth:`tick` updates it in place (a loop reads
        it without a copy); :meth:`reset` makes a new one, so take it again after a reset."""
        view = self._state.view()
        view.flags.writeable = False
        return view
