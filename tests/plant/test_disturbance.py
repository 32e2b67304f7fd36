"""The external joint torque: its time course, its effect on the joint, and the holding bound."""
import dataclasses
import math

import numpy as np
import pytest

from plant import Disturbance, ParameterError, PlantParams, step
from plant.arm import ArmParams
from plant.disturbance import disturbance_problems, holding_torque_n_m
from plant.system import S_ANGLE, S_VELOCITY, initial_state


def test_pulse_and_step_time_courses():
    pulse = Disturbance(kind="pulse", torque_n_m=-0.8, start_s=1.0, duration_s=0.25)
    assert [pulse.torque_at(t) for t in (0.999, 1.0, 1.2, 1.25, 3.0)] == [0.0, -0.8, -0.8, 0.0, 0.0]
    held = Disturbance(kind="step", torque_n_m=0.5, start_s=2.0)
    assert [held.torque_at(t) for t in (1.999, 2.0, 100.0)] == [0.0, 0.5, 0.5]
    assert held.end_s == math.inf and pulse.end_s == 1.25
    # the loop's per-tick values: ticks 1000..1249 of 1 ms carry the pulse
    series = pulse.series(2000, 1e-3)
    assert np.flatnonzero(series).tolist() == list(range(1000, 1250))
    assert not Disturbance().series(10, 1e-3).any()


@pytest.mark.parametrize("bad, key", [
    (dict(kind="pulse", torque_n_m=1.0, duration_s=0.0), "duration_s"),
    (dict(kind="step", torque_n_m=math.nan), "torque_n_m"),
    (dict(kind="pulse", torque_n_m=0.0), "torque_n_m"),
    (dict(kind="step", torque_n_m=1.0, start_s=-1.0), "start_s"),
])
def test_bad_disturbances_name_the_field(bad, key):
    with pytest.raises(ParameterError) as info:
        Disturbance(**bad)
    assert [k for k, _ in info.value.problems] == [key]


def test_a_torque_on_a_balanced_arm_accelerates_it_by_torque_over_inertia():
    # at theta = 0 with equal pressures the muscles cancel, gravity and friction vanish at rest:
    # J theta'' = tau, so after a short tick the velocity is tau dt / J (hand formula)
    params = PlantParams()
    tau, dt = 0.3, 1e-5
    state = initial_state(params, 0.0)
    quiet = step(state, 0.0, params, dt)
    pushed = step(state, 0.0, params, dt, torque_n_m=tau)
    dv = pushed[S_VELOCITY] - quiet[S_VELOCITY]
    assert dv == pytest.approx(tau * dt / params.arm.inertia_kg_m2, rel=2e-2)
    assert pushed[S_ANGLE] > quiet[S_ANGLE]


def test_holding_torque_is_the_full_muscle_at_supply_on_a_horizontal_arm_at_rest():
    # reach 0, no gravity: the bound is r F(Ps, eps0), Tondu-Lopez written out here
    arm = ArmParams(plane_inclination_rad=0.0)
    params = PlantParams(arm=arm)
    m, ps = params.muscle, params.valve.supply_pressure_gauge_pa
    a, b = 3 / math.tan(m.braid_angle_rad) ** 2, 1 / math.sin(m.braid_angle_rad) ** 2
    force = math.pi * m.radius_m**2 * ps * (a * (1 - m.end_cap_k * arm.pre_contraction) ** 2 - b)
    assert holding_torque_n_m(params, 0.0) == pytest.approx(arm.pulley_radius_m * force, rel=1e-12)
    # a wider reach and gravity only lower it
    vertical = PlantParams()
    assert holding_torque_n_m(vertical, math.radians(30)) < holding_torque_n_m(params, math.radians(30)) \
        < holding_torque_n_m(params, 0.0)


def test_a_torque_beyond_the_holding_bound_is_refused_and_one_inside_it_is_not():
    params = PlantParams(arm=dataclasses.replace(ArmParams(), payload_mass_kg=0.12))
    reach = math.radians(20)
    limit = holding_torque_n_m(params, reach)
    assert disturbance_problems(Disturbance(kind="pulse", torque_n_m=0.99 * limit), params, reach) == []
    (key, msg), = disturbance_problems(Disturbance(kind="step", torque_n_m=-1.01 * limit), params, reach)
    assert key == "torque_n_m" and "hold" in msg
