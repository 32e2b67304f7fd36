"""The cascade as a pure step and as a stateful object; divergence; parameter cross-checks."""
import math

import numpy as np
import pytest

from plant import PamArm, ParameterError, PlantDivergedError, PlantParams, step
from plant.arm import ArmParams
from plant.integrator import IntegratorParams
from plant.pressure_controller import PressureControllerParams
from plant.system import S_ANGLE, S_P1, S_P2, S_VELOCITY, STATE_NAMES, holding_pressure_difference_pa, initial_state
from plant.valve import ValveParams


def commands(n):
    return [1.5e5 * math.sin(2 * math.pi * 0.5 * k * 1e-3) for k in range(n)]


def test_pure_step_and_pamarm_give_identical_results():
    params = PlantParams()
    arm = PamArm(params, dt_s=1e-3)
    arm.reset(0.05)
    state = initial_state(params, 0.05)
    for u in commands(500):
        before = state.copy()
        new = step(state, u, params, 1e-3)
        np.testing.assert_array_equal(state, before)  # pure: the input is untouched
        state = new
        arm.tick(u)
    np.testing.assert_array_equal(arm.state, state)


def test_the_same_commands_give_identical_trajectories():
    def trajectory():
        arm = PamArm(PlantParams())
        arm.reset(0.1)
        out = []
        for u in commands(1500):
            arm.tick(u)
            out.append(arm.state)
        return np.array(out)

    np.testing.assert_array_equal(trajectory(), trajectory())


def test_state_accessors():
    arm = PamArm(PlantParams())
    arm.reset(0.2)
    assert arm.angle_rad == 0.2 and arm.velocity_rad_s == 0.0 and arm.time_s == 0.0
    assert arm.pressures_gauge_pa == (3e5, 3e5)
    assert arm.setpoints_gauge_pa == (3e5, 3e5)
    assert len(arm.state) == len(arm.state_names) == len(STATE_NAMES)
    arm.tick(0.0)
    assert arm.time_s == pytest.approx(1e-3)
    s = arm.state
    s[1] = 99.0
    assert arm.angle_rad != 99.0  # a copy


def test_a_non_finite_state_raises_naming_time_and_state():
    arm = PamArm(PlantParams())
    arm.reset(0.0)
    for _ in range(5):
        arm.tick(0.0)
    with pytest.raises(PlantDivergedError, match=r"t = 0\.006000 s: .*setpoint1_gauge_pa=nan"):
        arm.tick(math.nan)
    assert issubclass(PlantDivergedError, RuntimeError)


def test_substeps_converge():
    def final_state(substeps):
        params = PlantParams(integrator=IntegratorParams(substeps=substeps))
        arm = PamArm(params)
        for u in commands(300):
            arm.tick(u)
        return arm.angle_rad

    assert final_state(10) == pytest.approx(final_state(40), abs=1e-3)


def test_cross_field_checks_name_the_dotted_field():
    with pytest.raises(ParameterError) as info:
        PlantParams(valve=ValveParams(supply_pressure_gauge_pa=2e5),
                    pressure_controller=PressureControllerParams(mean_pressure_gauge_pa=3e5))
    assert info.value.problems[0][0] == "pressure_controller.mean_pressure_gauge_pa"


def test_invalid_dt_is_rejected():
    with pytest.raises(ParameterError):
        PamArm(PlantParams(), dt_s=-1e-3)


def test_import_is_cheap():
    import subprocess
    import sys
    code = "import plant, sys; print('torch' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout.strip() == "False"


def test_holding_start_keeps_the_arm_at_rest_at_its_start_angle():
    # the full dynamics (valves, chambers, muscles, gravity) from the holding start under the
    # holding command: nothing moves. From the mean start the same command leaves the arm short
    # of the angle by the hold band's droop (the pressures rise from P0 and stop a deadband early).
    held = PlantParams(start_pressures="holding")
    for deg in (8.0, -17.0, 30.0):
        angle = math.radians(deg)
        u = holding_pressure_difference_pa(held, angle)
        arm, released = PamArm(held), PamArm(PlantParams())
        arm.reset(angle)
        released.reset(angle)
        for _ in range(1000):
            arm.tick(u)
            released.tick(u)
        assert math.degrees(abs(arm.state[S_ANGLE] - angle)) < 1e-3
        assert abs(arm.state[S_VELOCITY]) < 1e-6
        assert math.degrees(abs(released.state[S_ANGLE] - angle)) > 0.5


def test_holding_pressure_difference_against_the_linearised_stiffness():
    # docs/model.md 1.9: 0.376 rad of deflection per bar of u at the defaults, so a small angle
    # needs u = theta / 0.376 bar; the default arm is symmetric, gravity odd in theta
    params = PlantParams()
    for deg in (0.5, 1.0, 2.0):
        u = holding_pressure_difference_pa(params, math.radians(deg))
        assert u == pytest.approx(math.radians(deg) / 0.376 * 1e5, rel=0.02)
        assert holding_pressure_difference_pa(params, -math.radians(deg)) == pytest.approx(-u, rel=1e-9)
    assert holding_pressure_difference_pa(params, 0.0) == 0.0  # equal pressures hold the arm at 0 exactly


def test_start_pressures_mean_is_both_chambers_at_p0_and_holding_at_zero_is_the_same():
    params = PlantParams()
    p0 = params.pressure_controller.mean_pressure_gauge_pa
    atm = params.chamber.atmospheric_pressure_pa
    state = initial_state(params, math.radians(10.0))
    assert state[S_P1] == state[S_P2] == p0 + atm
    held_at_zero = initial_state(PlantParams(start_pressures="holding"), 0.0)
    np.testing.assert_array_equal(held_at_zero, initial_state(params, 0.0))
    held = initial_state(PlantParams(start_pressures="holding"), math.radians(10.0))
    assert held[S_P1] - atm > p0 > held[S_P2] - atm  # muscle 1 pulls towards +theta
    assert held[S_P1] - held[S_P2] == pytest.approx(2 * holding_pressure_difference_pa(params, math.radians(10.0)))


def test_an_angle_the_supply_cannot_hold_is_refused_naming_the_key():
    with pytest.raises(ParameterError, match="start_pressures"):
        holding_pressure_difference_pa(PlantParams(arm=ArmParams(payload_mass_kg=10.0)), math.radians(30.0))
    with pytest.raises(ParameterError, match="start_pressures"):
        PlantParams(start_pressures="held")
