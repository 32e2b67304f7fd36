"""Antagonistic 1-DOF joint: two muscles on a pulley, a link of iron rods, friction, end stops.

Geometry and signs: the angle ``theta`` is positive in the direction muscle 1 (the "biceps")
pulls. Both muscles wrap a pulley of radius ``r`` and sit at the pre-contraction ``eps0`` at
``theta = 0``::

    eps1 = eps0 + r theta / L0,   eps2 = eps0 - r theta / L0,   tau_m = r (F1 - F2)

The kinematics and the sign convention are ours. With ``P1 = P0 + u`` a positive pressure
difference ``u`` turns the arm towards positive angles.

Link: ``rod_count`` parallel iron rods of length ``l`` and diameter ``d``, fixed at one end (the
joint), plus an optional point payload at the tip::

    m_rod = rho pi d^2 l / 4,   J = n m_rod l^2 / 3 + m_tip l^2,   m l_c = n m_rod l / 2 + m_tip l

Equation of motion, the plane of motion inclined by ``beta`` to the horizontal (``beta = pi/2``:
vertical plane, ``theta = 0`` hanging down; ``beta = 0``: horizontal plane, no gravity torque)::

    J theta'' = r (F1 - F2) + tau_ext - c theta' - tau_c tanh(theta' / w) - m g l_c sin(beta) sin(theta)
                + tau_stop

``tau_ext`` is an external torque on the joint (a disturbance, :mod:`plant.disturbance`; 0 by default).

End stops at ``|theta| = theta_max``: a stiff spring-damper acting only while penetrating,
``tau_stop = -k_s (theta - theta_max) - c_s theta'`` beyond the upper stop (mirrored below).

References
----------
Ours: the pulley kinematics; rod mass and inertia ``m = rho pi d^2 l / 4``, ``J = m l^2 / 3``
(elementary mechanics); viscous plus tanh-smoothed Coulomb friction and the end stops.
Tondu, B., Lopez, P. (2000), IEEE Control Systems Magazine 20(2) (antagonistic pair, stiffness
growing with the mean pressure).
"""
from __future__ import annotations

import dataclasses
import math

import numba

from plant.errors import ParameterError, check_non_negative, check_positive, check_range


@dataclasses.dataclass(frozen=True)
class ArmParams:
    """The joint and its link."""

    pulley_radius_m: float = 0.03           #: [m] r
    pre_contraction: float = 0.10           #: [-] eps0, both muscles at theta = 0
    rod_length_m: float = 0.30              #: [m] l
    rod_diameter_m: float = 0.010           #: [m] d
    rod_count: int = 2                      #: [-] parallel iron rods ("bones") in the link
    rod_density_kg_m3: float = 7870.0       #: [kg/m^3] iron
    payload_mass_kg: float = 0.0            #: [kg] point mass at the tip
    gravity_m_s2: float = 9.81              #: [m/s^2]
    plane_inclination_rad: float = math.pi / 2  #: [rad] beta; pi/2 = vertical plane
    viscous_friction_n_m_s_rad: float = 0.05    #: [N m s/rad] c
    coulomb_friction_n_m: float = 0.05          #: [N m] tau_c
    coulomb_smoothing_rad_s: float = 0.01       #: [rad/s] w, width of the tanh
    angle_limit_rad: float = 1.0                #: [rad] theta_max, symmetric end stops
    end_stop_stiffness_n_m_rad: float = 500.0   #: [N m/rad] k_s
    end_stop_damping_n_m_s_rad: float = 2.0     #: [N m s/rad] c_s

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        check_positive(problems, "pulley_radius_m", self.pulley_radius_m, "m")
        check_range(problems, "pre_contraction", self.pre_contraction, 0.0, 1.0, "")
        check_positive(problems, "rod_length_m", self.rod_length_m, "m")
        check_positive(problems, "rod_diameter_m", self.rod_diameter_m, "m")
        if not (isinstance(self.rod_count, int) and self.rod_count >= 1):
            problems.append(("rod_count", f"must be an integer >= 1, got {self.rod_count!r}"))
        check_positive(problems, "rod_density_kg_m3", self.rod_density_kg_m3, "kg/m^3")
        check_non_negative(problems, "payload_mass_kg", self.payload_mass_kg, "kg")
        check_non_negative(problems, "gravity_m_s2", self.gravity_m_s2, "m/s^2")
        if not (math.isfinite(self.plane_inclination_rad)
                and 0.0 <= self.plane_inclination_rad <= math.pi / 2):
            problems.append(("plane_inclination_rad", "must lie in [0, pi/2] rad (0 horizontal, "
                             f"pi/2 vertical plane), got {self.plane_inclination_rad!r}"))
        check_non_negative(problems, "viscous_friction_n_m_s_rad",
                           self.viscous_friction_n_m_s_rad, "N m s/rad")
        check_non_negative(problems, "coulomb_friction_n_m", self.coulomb_friction_n_m, "N m")
        check_positive(problems, "coulomb_smoothing_rad_s", self.coulomb_smoothing_rad_s,
                       "rad/s")
        check_range(problems, "angle_limit_rad", self.angle_limit_rad, 0.0, math.pi, "rad")
        check_positive(problems, "end_stop_stiffness_n_m_rad", self.end_stop_stiffness_n_m_rad,
                       "N m/rad")
        check_non_negative(problems, "end_stop_damping_n_m_s_rad",
                           self.end_stop_damping_n_m_s_rad, "N m s/rad")
        if not problems:
            derived = (self.inertia_kg_m2, self.gravity_torque_amplitude_n_m)
            if not all(math.isfinite(v) for v in derived) or not self.inertia_kg_m2 > 0:
                problems.append(("rod_length_m", "the link's inertia and gravity torque (from rod_length_m, "
                                 "rod_diameter_m, rod_count, rod_density_kg_m3, payload_mass_kg, gravity_m_s2) "
                                 f"must be finite and the inertia > 0, got {derived[0]!r} kg m^2, "
                                 f"{derived[1]!r} N m"))
        if problems:
            raise ParameterError(problems)

    @property
    def rod_mass_kg(self) -> float:
        """Mass of one rod [kg]."""
        return self.rod_density_kg_m3 * math.pi * self.rod_diameter_m**2 / 4 * self.rod_length_m

    @property
    def link_mass_kg(self) -> float:
        """Rods plus payload [kg]."""
        return self.rod_count * self.rod_mass_kg + self.payload_mass_kg

    @property
    def inertia_kg_m2(self) -> float:
        """Moment of inertia about the joint, J [kg m^2] (thin rods)."""
        length = self.rod_length_m
        return self.rod_count * self.rod_mass_kg * length**2 / 3 + self.payload_mass_kg * length**2

    @property
    def gravity_torque_amplitude_n_m(self) -> float:
        """m g l_c sin(beta) [N m]: the gravity torque at theta = 90 deg."""
        length = self.rod_length_m
        first_moment = self.rod_count * self.rod_mass_kg * length / 2 + self.payload_mass_kg * length
        return first_moment * self.gravity_m_s2 * math.sin(self.plane_inclination_rad)


@numba.njit(cache=True)
def joint_acceleration(angle_rad, velocity_rad_s, force1_n, force2_n, pulley_radius_m,
                       inertia_kg_m2, gravity_torque_amplitude_n_m, viscous_friction_n_m_s_rad,
                       coulomb_friction_n_m, coulomb_smoothing_rad_s, angle_limit_rad,
                       end_stop_stiffness_n_m_rad, end_stop_damping_n_m_s_rad, external_torque_n_m):
    """``theta''`` [rad/s^2] from the muscle forces and an external torque (see the module docstring)."""
    torque = (pulley_radius_m * (force1_n - force2_n) + external_torque_n_m
              - viscous_friction_n_m_s_rad * velocity_rad_s
              - coulomb_friction_n_m * math.tanh(velocity_rad_s / coulomb_smoothing_rad_s)
              - gravity_torque_amplitude_n_m * math.sin(angle_rad))
    if angle_rad > angle_limit_rad:
        torque -= (end_stop_stiffness_n_m_rad * (angle_rad - angle_limit_rad)
                   + end_stop_damping_n_m_s_rad * velocity_rad_s)
    elif angle_rad < -angle_limit_rad:
        torque -= (end_stop_stiffness_n_m_rad * (angle_rad + angle_limit_rad)
                   + end_stop_damping_n_m_s_rad * velocity_rad_s)
    return torque / inertia_kg_m2
