"""The pressure loop: bang-bang states, PWM pulses, proportional openings, set points tracked by each law."""
import numpy as np
import pytest

from plant import PamArm, ParameterError, PlantParams
from plant.pressure_controller import (
    PressureControllerParams,
    bang_bang_command,
    proportional_opening,
    pwm_pulse_substeps,
)


def test_bang_bang_fills_holds_and_exhausts_around_the_deadband():
    assert bang_bang_command(9e3, 8e3) == 1.0
    assert bang_bang_command(8e3, 8e3) == 0.0
    assert bang_bang_command(-7e3, 8e3) == 0.0
    assert bang_bang_command(-9e3, 8e3) == -1.0


def test_pwm_pulse_is_proportional_and_drops_pulses_below_the_minimum():
    # 100 substeps per period, full duty at 50 kPa, minimum pulse 20 substeps
    assert pwm_pulse_substeps(25e3, 50e3, 100.0, 20.0) == 50.0
    assert pwm_pulse_substeps(-80e3, 50e3, 100.0, 20.0) == -100.0
    assert pwm_pulse_substeps(9e3, 50e3, 100.0, 20.0) == 0.0  # 18 substeps < 20
    assert pwm_pulse_substeps(10e3, 50e3, 100.0, 20.0) == 20.0


def test_proportional_opening_is_linear_inside_the_band_and_clipped_outside():
    assert proportional_opening(2.5e3, 5e3) == 0.5
    assert proportional_opening(-1e3, 5e3) == -0.2
    assert proportional_opening(0.0, 5e3) == 0.0
    assert proportional_opening(7e3, 5e3) == 1.0
    assert proportional_opening(-60e3, 5e3) == -1.0


@pytest.mark.parametrize("kind, tolerance_pa", [("bang_bang", 12e3), ("pwm", 12e3), ("proportional", 12e3)])
def test_every_law_tracks_a_pressure_step(kind, tolerance_pa):
    params = PlantParams(pressure_controller=PressureControllerParams(kind=kind))
    arm = PamArm(params)
    arm.reset(0.0)
    trace = []
    for _ in range(800):
        arm.tick(1e5)
        trace.append(arm.pressures_gauge_pa)
    trace = np.array(trace)
    assert trace[-1, 0] == pytest.approx(4e5, abs=tolerance_pa)
    assert trace[-1, 1] == pytest.approx(2e5, abs=tolerance_pa)
    # a few Hz of bandwidth: 90 % of the 1 bar step within 40-300 ms, not instantly
    rise_s = np.argmax(np.abs(trace[:, 0] - 3e5) >= 0.9e5) * 1e-3
    assert 0.04 <= rise_s <= 0.3


def test_setpoints_are_clipped_to_zero_and_supply():
    arm = PamArm(PlantParams())
    arm.tick(5e5)
    assert arm.setpoints_gauge_pa == (6e5, 0.0)
    arm.tick(-5e5)
    assert arm.setpoints_gauge_pa == (0.0, 6e5)


def _settled_pressures(kind, ticks=600, **params):
    arm = PamArm(PlantParams(pressure_controller=PressureControllerParams(kind=kind, **params)))
    arm.reset(0.0)
    for _ in range(ticks):
        arm.tick(1e5)
    return np.array(arm.pressures_gauge_pa)


def test_the_proportional_loop_settles_on_its_set_point_where_bang_bang_stops_at_its_band():
    # Set points 4 and 2 bar from 3 bar. With no hold band the flow stops only at zero error, so
    # the pressures come to the set points; the bang-bang loop stops as soon as the error is inside
    # its band, here within 1 kPa of the band's 8 kPa edge (filling to 4 bar, exhausting to 2).
    target = np.array([4e5, 2e5])
    assert np.abs(_settled_pressures("proportional") - target).max() < 0.1e3
    bang_bang = _settled_pressures("bang_bang") - target
    assert bang_bang[0] == pytest.approx(-8e3, abs=1e3) and bang_bang[1] == pytest.approx(8e3, abs=1e3)


def test_a_proportional_loop_with_a_tiny_band_is_the_bang_bang_loop_with_none():
    # Limiting case: as the error that opens a valve fully goes to 0, the opening is +-1 at any
    # error, which is bang-bang with a zero band. The pressures' paths through a 1 bar step agree.
    def path(kind, **params):
        arm = PamArm(PlantParams(pressure_controller=PressureControllerParams(kind=kind, **params)))
        arm.reset(0.0)
        trace = []
        for _ in range(150):
            arm.tick(1e5)
            trace.append(arm.pressures_gauge_pa)
        return np.array(trace)
    proportional = path("proportional", proportional_full_opening_error_pa=1.0)
    bang_bang = path("bang_bang", deadband_pa=0.0)
    assert np.abs(proportional - bang_bang).max() < 0.5e3  # of a 100 kPa swing
    # and not trivially: a proportional loop with a wide band lags the step by far more
    assert np.abs(path("proportional", proportional_full_opening_error_pa=50e3) - bang_bang).max() > 10e3


def test_invalid_controller_parameters_are_reported():
    with pytest.raises(ParameterError) as info:
        PressureControllerParams(kind="pid", deadband_pa=-1.0, pwm_min_pulse_s=0.02)
    assert [n for n, _ in info.value.problems] == ["kind", "deadband_pa", "pwm_min_pulse_s"]
    assert "'proportional'" in info.value.problems[0][1]
    with pytest.raises(ParameterError) as info:
        PressureControllerParams(kind="proportional", proportional_full_opening_error_pa=0.0)
    assert [n for n, _ in info.value.problems] == ["proportional_full_opening_error_pa"]
