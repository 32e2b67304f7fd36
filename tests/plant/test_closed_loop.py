"""PD alone on the default plant: a 20 deg / 0.5 Hz sine lags visibly with bounded error, and a
20 deg step settles (with the static droop a PD without integral action leaves)."""
import math

import numpy as np

from plant import PamArm, PDController, PDParams, PlantParams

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
