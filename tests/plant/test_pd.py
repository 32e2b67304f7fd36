"""The PD outer loop: proportional action, filtered derivative, saturation, reset."""
import math

import numpy as np
import pytest

from plant import PamArm, ParameterError, PDController, PDParams, PlantParams
from plant.pd import PDBank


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


# ---------------------------------------------------------------------------- PD alone on the default plant
DT = 1e-3
AMPLITUDE = math.radians(20.0)


def run(desired, duration_s):
    arm = PamArm(PlantParams(), dt_s=DT)
    pd = PDController(PDParams(), dt_s=DT)
    arm.reset(0.0)
    n = int(round(duration_s / DT))
    reference = np.array([desired((k + 1) * DT) for k in range(n)])
    angle = np.empty(n)
    for k in range(n):
        arm.tick(pd.command(desired(k * DT), arm.angle_rad))
        angle[k] = arm.angle_rad
    return reference, angle


def test_pd_tracks_a_sine_with_visible_lag_and_bounded_error():
    reference, angle = run(lambda t: AMPLITUDE * math.sin(2 * math.pi * 0.5 * t), 6.0)
    ref, y = reference[2000:], angle[2000:]  # after the first cycle
    error_deg = np.degrees(ref - y)
    rmse = math.sqrt(np.mean(error_deg**2))
    assert 1.0 < rmse < 5.0                      # a few degrees, not perfect
    assert np.max(np.abs(error_deg)) < 8.0       # bounded
    lags = np.arange(0, 300)
    correlation = [np.dot(ref[:len(ref) - lag], y[lag:]) for lag in lags]
    lag_ms = int(lags[int(np.argmax(correlation))])
    assert 8 <= lag_ms <= 150                    # visible phase lag
    assert np.ptp(y) < np.ptp(ref)               # and an amplitude deficit


def test_pd_step_response_settles():
    _, angle = run(lambda t: AMPLITUDE, 3.0)
    final = angle[-1000:].mean()
    assert np.ptp(np.degrees(angle[-1000:])) < 0.2           # at rest, no limit cycle
    outside = np.nonzero(np.abs(angle - final) > 0.05 * AMPLITUDE)[0]
    assert (outside[-1] + 1) * DT < 0.5                      # 5 % settling within 0.5 s
    assert 0.5 * AMPLITUDE < final < AMPLITUDE               # droop of a PD without integral


# ---------------------------------------------------------------------------- the integral term
def test_integral_term_ramps_by_ki_e_dt_per_tick():
    """A constant error e with kp = kd = 0: u[k] = ki e (k + 1) dt (forward rectangle)."""
    from plant.pd import PDController, PDParams

    pd = PDController(PDParams(kp=0.0, kd=0.0, ki=2.0e4, max_pressure_difference_pa=1e9), dt_s=1e-3)
    e = 0.05
    for k in range(100):
        u = pd.command(e, 0.0)
    assert u == pytest.approx(2.0e4 * e * 100 * 1e-3, rel=1e-12)
    pd.reset()
    assert pd.command(e, 0.0) == pytest.approx(2.0e4 * e * 1e-3, rel=1e-12)


def test_integral_is_held_while_saturated_in_the_errors_direction():
    """Conditional integration: at the limit the integral stops growing, so the output leaves the
    limit as soon as the error changes sign (no windup)."""
    from plant.pd import PDController, PDParams

    p = PDParams(kp=1.0e6, kd=0.0, ki=1.0e6, max_pressure_difference_pa=1.0e5)
    pd = PDController(p, dt_s=1e-3)
    for _ in range(2000):  # 0.2 rad error: kp e = 2e5 is beyond the 1e5 limit already
        assert pd.command(0.2, 0.0) == 1.0e5
    # the integral did not wind up: with a small negative error the output is kp e + ki i < 0
    u = pd.command(0.0, 0.01)
    assert u < 0


def test_ki_zero_is_the_pd_exactly():
    from plant.pd import PDController, PDParams

    a = PDController(PDParams(kp=2.5e6, kd=2e4), dt_s=1e-3)
    b = PDController(PDParams(kp=2.5e6, kd=2e4, ki=0.0), dt_s=1e-3)
    for k in range(500):
        qd = 0.3 * np.sin(k * 1e-3 * 3.0)
        assert a.command(qd, 0.1) == b.command(qd, 0.1)



def test_a_bank_of_pds_is_each_joints_pd_controller_value_for_value():
    # three joints of different laws: a PD, a PD that saturates, a PID whose integral is held
    params = [PDParams(kp=2.5e6, kd=2e4), PDParams(kp=4e7, kd=1e3, max_pressure_difference_pa=5e4),
              PDParams(kp=1e6, kd=1e4, ki=3e7, derivative_filter_time_s=0.003, max_pressure_difference_pa=8e4)]
    single = [PDController(p, dt_s=1e-3) for p in params]
    bank = PDBank(params, dt_s=1e-3)
    rng = np.random.default_rng(5)
    limits = np.array([p.max_pressure_difference_pa for p in params])
    saturated = np.zeros(3, dtype=bool)
    for episode in range(2):
        bank.reset()
        for pd in single:
            pd.reset()
        for k in range(400):
            desired = 0.2 * np.sin(np.array([1.0, 2.0, 3.0]) * k * 1e-2) + rng.normal(0, 1e-3, 3)
            measured = 0.15 * np.sin(np.array([1.1, 1.9, 2.7]) * k * 1e-2)
            expected = [pd.command(float(a), float(b)) for pd, a, b in zip(single, desired, measured)]
            assert bank.commands(desired, measured).tolist() == expected, (episode, k)
            saturated |= np.abs(expected) == limits
    assert saturated[1:].all() and not saturated[0]  # both saturating laws were reached, the PD's not


def test_a_bank_of_pds_needs_a_joint():
    with pytest.raises(ParameterError, match="pd"):
        PDBank([], dt_s=1e-3)
