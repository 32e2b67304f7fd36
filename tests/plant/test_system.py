"""The cascade as a pure step and as a stateful object; divergence; parameter cross-checks."""
import math

import numpy as np
import pytest

from plant import PamArm, ParameterError, PlantDivergedError, PlantParams, step
from plant.integrator import IntegratorParams
from plant.pressure_controller import PressureControllerParams
from plant.system import STATE_NAMES, initial_state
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
