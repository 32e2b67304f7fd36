"""Each joint's reference on the MuJoCo plant: per-joint sines, or a tip path by inverse kinematics.

A reference of several joints (:data:`plant.trajectory.MULTI_JOINT_KINDS`) becomes, for a plant
(:class:`plant.mujoco_params.MujocoPlantParams`) and a trial of ``steps`` ticks of ``dt``, the
desired angle, velocity and acceleration of every muscled hinge at every tick
(:func:`joint_reference`), computed once per reference and plant:

- ``joint_sines``: joint ``j``'s :class:`plant.trajectory.JointSine`, exactly.
- ``tip_circle``, ``tip_figure_eight``: the path ``p(t)`` of the site ``tip.site`` (module
  docstring of :mod:`plant.trajectory`) around ``c``, the site's position at
  ``tip.centre_posture_rad``. Inverse kinematics, tick by tick from the previous tick's solution
  (the centre posture at t = 0 first), by Newton's method on the site's position: with
  ``J(q)`` the site's translational Jacobian (MuJoCo's ``mj_jacSite``, the model's own
  kinematics), ``q <- q + J^+ (p - x(q))`` until ``|p - x(q)| < IK_TOLERANCE_M``, ``J^+`` the
  least-squares (minimum-norm) inverse; then ``qdot = J^+ pdot`` at the solution and ``qddot``
  the central difference of ``qdot`` over the ticks (second order at the ends). For an arm whose
  hinges span the path's directions (the planar two-joint arm on a path in its plane) the
  solution is exact; for a redundant arm the minimum-norm step keeps it near the last posture.

So the conversion from the tip's path to the joints' references is the task's: the learner and
the PD are given joint references and never see the path. :func:`reference_problems` says what
is wrong with a reference on a plant, naming the key under the trajectory block: a joint count
that is not the plant's, a site that is not in the file, a path the arm cannot reach or meets
at a singular posture, or a joint that leaves its range.
"""
from __future__ import annotations

import dataclasses
import functools
import math

import mujoco
import numpy as np

from plant.errors import ParameterError
from plant.mujoco_model import MujocoModel, build_model
from plant.mujoco_params import MujocoPlantParams
from plant.trajectory import Trajectory

__all__ = ["IK_TOLERANCE_M", "JointReference", "joint_reference", "reference_problems", "tip_positions"]

IK_TOLERANCE_M = 1e-10  #: [m] the inverse kinematics' residual on the site's position
IK_ITERATIONS = 50  #: Newton steps allowed per tick
#: [m/rad] the smallest singular value of the site's Jacobian a path may meet (below it the arm is
#: too close to a singular posture for joint references to follow the path smoothly)
SINGULAR_M_PER_RAD = 5e-3


@dataclasses.dataclass(frozen=True, eq=False)
class JointReference:
    """Every joint's desired state at every tick of a trial (read-only float64 arrays ``[steps, J]``)."""

    angles_rad: np.ndarray
    velocities_rad_s: np.ndarray
    accelerations_rad_s2: np.ndarray
    #: [m] ``[steps, 3]`` the site's desired positions (a tip path), None for joint sines
    tip_m: np.ndarray | None
    #: [rad] ``[J]`` the posture a trial starts at, at rest, when it is not the first tick's (a held step)
    start: np.ndarray | None = None

    @property
    def start_rad(self) -> np.ndarray:
        """The posture the arm is at, at rest, when a trial starts [rad] (the first tick's angles
        unless :attr:`start` says otherwise)."""
        return self.angles_rad[0] if self.start is None else self.start


def _read_only(*arrays):
    for a in arrays:
        if a is not None:
            a.flags.writeable = False
    return arrays


class _Kinematics:
    """A site's position and Jacobian at a posture of the muscled hinges (MuJoCo's kinematics)."""

    def __init__(self, built: MujocoModel, site: str) -> None:
        self.model = built.model
        self.data = mujoco.MjData(self.model)
        self.site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, site)
        self.qpos = built.qpos_addresses
        self.dofs = built.dof_addresses
        self._jac = np.zeros((3, self.model.nv))
        self.data.qpos[:] = self.model.qpos0

    def at(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The site's position [m] and its ``[3, J]`` Jacobian [m/rad] at hinge angles ``q``."""
        d = self.data
        d.qpos[self.qpos] = q
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_comPos(self.model, d)
        mujoco.mj_jacSite(self.model, d, self._jac, None, self.site)
        return d.site_xpos[self.site].copy(), self._jac[:, self.dofs].copy()


def _sines(traj: Trajectory, steps: int, dt_s: float) -> JointReference:
    t = np.arange(steps) * dt_s
    values = np.array([[joint.desired(tk) for joint in traj.joints] for tk in t])  # [steps, J, 3]
    q, v, a = (np.ascontiguousarray(values[:, :, i]) for i in range(3))
    return JointReference(*_read_only(q, v, a, None))


# (NumPy, not numba: a 3 x J system costs microseconds either way, and numba's solve, lstsq and
# eigvalsh took 20-36 s to compile, in every fresh environment's first validation of a tip task)
def _solve(jac, rhs):
    """The least-squares (minimum-norm) ``x`` of ``jac x = rhs``: the normal equations where the
    hinges are at most three (full column rank away from a singular posture), else ``lstsq``."""
    if jac.shape[1] <= 3:
        return np.linalg.solve(jac.T @ jac, jac.T @ rhs)
    return np.linalg.lstsq(jac, rhs, rcond=-1)[0]  # (numba's default cut-off: machine precision)


def _smallest_singular_value(jac):
    """The smallest of the site Jacobian's ``min(J, 3)`` singular values [m/rad]."""
    n = min(jac.shape[1], 3)
    gram = jac.T @ jac if jac.shape[1] <= 3 else jac @ jac.T
    values = np.linalg.eigvalsh(gram)
    return math.sqrt(max(values[values.size - n], 0.0))


def _tip(traj: Trajectory, built: MujocoModel, steps: int, dt_s: float) -> tuple[JointReference | None, list]:
    """The inverse kinematics of the module docstring; (reference, problems)."""
    kin = _Kinematics(built, traj.tip.site)
    q = np.array(traj.tip.centre_posture_rad, dtype=np.float64)
    centre, _ = kin.at(q)
    n = q.size
    qs, vs, ps = np.zeros((steps, n)), np.zeros((steps, n)), np.zeros((steps, 3))
    v = np.zeros(n)
    for k in range(steps):
        offset, rate, _ = traj.tip_offset_m(k * dt_s)
        p = centre + offset
        rate = np.asarray(rate)
        q = q + v * dt_s  # (the last tick's solution moved on at its rate: one Newton step is then enough)
        for _ in range(IK_ITERATIONS + 1):
            x, jac = kin.at(q)
            err = p - x
            if float(np.linalg.norm(err)) < IK_TOLERANCE_M:
                break
            q = q + _solve(jac, err)
        else:
            return None, [("tip.semi_axes_m",
                           f"the site {traj.tip.site!r} cannot follow the path at t = {k * dt_s:.3f} s (the inverse "
                           f"kinematics left {float(np.linalg.norm(err)):.3g} m after {IK_ITERATIONS} steps): the "
                           f"path leaves the arm's reach; make it smaller or move its centre (tip.centre_posture_rad)")]
        smallest = _smallest_singular_value(jac)
        if smallest < SINGULAR_M_PER_RAD:
            return None, [("tip.centre_posture_rad",
                           f"the path meets a singular posture of the arm at t = {k * dt_s:.3f} s (the site's Jacobian "
                           f"has a singular value of {smallest:.3g} m/rad < {SINGULAR_M_PER_RAD:g}; angles "
                           f"{np.round(q, 4).tolist()} rad): keep the elbow bent, make the path smaller or move it")]
        v = _solve(jac, rate)
        qs[k], vs[k], ps[k] = q, v, p
    acc = np.gradient(vs, dt_s, axis=0, edge_order=2) if steps > 2 else np.zeros_like(vs)
    return JointReference(*_read_only(qs, vs, acc, ps)), []


def _built(params: MujocoPlantParams, dt_s: float) -> MujocoModel | None:
    try:
        return build_model(params, dt_s)
    except ParameterError:  # the plant's own problems, reported where the plant is checked
        return None


@functools.lru_cache(maxsize=16)
def _reference(traj: Trajectory, params: MujocoPlantParams, steps: int, dt_s: float):
    problems = _count_problems(traj, params)
    if problems:
        return None, problems
    if traj.kind == "joint_sines":
        ref = _sines(traj, steps, dt_s)
        built = None
    else:
        built = _built(params, dt_s)
        if built is None:
            return None, []
        if mujoco.mj_name2id(built.model, mujoco.mjtObj.mjOBJ_SITE, traj.tip.site) < 0:
            return None, [("tip.site", f"no site {traj.tip.site!r} in {built.path} to follow the path")]
        ref, problems = _tip(traj, built, steps, dt_s)
        if problems:
            return None, problems
    return ref, _range_problems(traj, params, ref, built, dt_s)


def _count_problems(traj: Trajectory, params: MujocoPlantParams) -> list[tuple[str, str]]:
    n = len(params.joints)
    hinges = ", ".join(params.hinges)
    if traj.kind == "joint_sines" and len(traj.joints) != n:
        return [("joints", f"lists {len(traj.joints)} joint sine(s); the plant has {n} muscled joint(s) ({hinges})")]
    if traj.tip is not None and len(traj.tip.centre_posture_rad) != n:
        return [("tip.centre_posture_rad", f"gives {len(traj.tip.centre_posture_rad)} angle(s); the plant has {n} "
                                           f"muscled joint(s) ({hinges})")]
    if not traj.multi_joint:
        return [("kind", f"{traj.kind!r} is a one-joint reference; the MuJoCo plant takes joint_sines, tip_circle or "
                         "tip_figure_eight")]
    return []


def _range_problems(traj, params, ref, built, dt_s) -> list[tuple[str, str]]:
    built = built or _built(params, dt_s)
    if built is None:
        return []
    problems = []
    for k, (joint, (low, high)) in enumerate(zip(params.joints, built.ranges_rad)):
        q = ref.angles_rad[:, k]
        outside = np.flatnonzero((q < low) | (q > high))
        if outside.size:
            i = int(outside[0])
            key = f"joints.{k}.amplitude_deg" if traj.kind == "joint_sines" else "tip.semi_axes_m"
            problems.append((key, f"joint {k} ({joint.hinge}) is asked for {math.degrees(q[i]):.4g} deg at t = "
                                  f"{i * dt_s:.3f} s, outside its range [{math.degrees(low):.4g}, "
                                  f"{math.degrees(high):.4g}] "
                                  f"deg ({built.path}, or the joint block's range_rad)"))
    return problems


def _kinematic(params: MujocoPlantParams) -> MujocoPlantParams:
    """``params`` without what changes no kinematics of the hinges and sites (the payload, the
    start pressures): one reference per arm, whatever a phase loads on it."""
    return dataclasses.replace(params, payload_mass_kg=0.0, start_pressures="mean")


def reference_problems(traj: Trajectory, params: MujocoPlantParams, steps: int, dt_s: float) -> list[tuple[str, str]]:
    """What is wrong with ``traj`` on the plant ``params`` for trials of ``steps`` ticks of
    ``dt_s`` [s], as ``(key under the trajectory block, message)`` (module docstring); empty when
    :func:`joint_reference` gives it. Problems of the plant itself are the plant's
    (:func:`plant.mujoco_model.model_problems`), not repeated here."""
    return list(_reference(traj, _kinematic(params), steps, dt_s)[1])


def joint_reference(traj: Trajectory, params: MujocoPlantParams, steps: int, dt_s: float) -> JointReference:
    """Every joint's desired state at every tick of a trial of ``steps`` ticks of ``dt_s`` [s]
    (module docstring), computed once per reference, plant and trial length.

    Raises
    ------
    ParameterError
        With the problems of :func:`reference_problems`, or (``plant``) if the plant's model does
        not build.
    """
    ref, problems = _reference(traj, _kinematic(params), steps, dt_s)
    if problems:
        raise ParameterError(problems)
    if ref is None:
        raise ParameterError([("plant", f"the MuJoCo plant's model {params.mjcf!r} does not build")])
    return ref


def tip_positions(built: MujocoModel, angles_rad: np.ndarray, site: str = "tip") -> np.ndarray:
    """The site's positions [m], ``[n, 3]``, at each row of hinge angles ``angles_rad`` ``[n, J]``
    (every other coordinate of the model at its ``qpos0``)."""
    kin = _Kinematics(built, site)
    out = np.zeros((len(angles_rad), 3))
    for k, q in enumerate(np.asarray(angles_rad, dtype=np.float64)):
        kin.data.qpos[kin.qpos] = q
        mujoco.mj_kinematics(kin.model, kin.data)
        out[k] = kin.data.site_xpos[kin.site]
    return out
