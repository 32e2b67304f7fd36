"""The PD outer loop: proportional action, filtered derivative, saturation, reset."""
import math

import pytest

from plant import ParameterError, PDController, PDParams


def test_proportional_action_and_no_derivative_kick_on_the_first_call():
    pd = PDController(PDParams(kp=1e6, kd=1e4), dt_s=1e-3)
    assert pd.command(0.1, 0.0) == pytest.approx(1e5)


def test_filtered_derivative_converges_to_the_error_slope():
    tf, dt = 0.01, 1e-3
    pd = PDController(PDParams(kp=0.0, kd=1.0, derivative_filter_time_s=tf), dt_s=dt)
    slope = 2.0  # rad/s
    outputs = [pd.command(slope * k * dt, 0.0) for k in range(200)]
    assert outputs[0] == 0.0
    # backward-Euler first-order filter: after k steps d = slope (1 - (T_f/(T_f+dt))^k)
    assert outputs[10] == pytest.approx(slope * (1 - (tf / (tf + dt)) ** 10), rel=1e-9)
    assert outputs[-1] == pytest.approx(slope, rel=1e-6)


def test_output_saturates_symmetrically():
    pd = PDController(PDParams(kp=1e7, max_pressure_difference_pa=2e5))
    assert pd.command(1.0, 0.0) == 2e5
    pd.reset()
    assert pd.command(-1.0, 0.0) == -2e5


def test_reset_forgets_the_history():
    pd = PDController(PDParams(kp=0.0, kd=1.0, derivative_filter_time_s=0.0))
    pd.command(0.0, 0.0)
    assert pd.command(0.01, 0.0) == pytest.approx(10.0)
    pd.reset()
    assert pd.command(0.5, 0.0) == 0.0


def test_invalid_pd_parameters_are_reported():
    with pytest.raises(ParameterError) as info:
        PDParams(kp=-1.0, kd=math.nan, max_pressure_difference_pa=0.0)
    assert [n for n, _ in info.value.problems] == ["kp", "kd", "max_pressure_difference_pa"]
    with pytest.raises(ParameterError):
        PDController(PDParams(), dt_s=0.0)
