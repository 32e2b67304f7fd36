"""The reference: angle and velocity of each kind, against the formulas; validation."""

import math

import numpy as np
import pytest

from plant.errors import ParameterError
from plant.trajectory import Trajectory


def test_sine_angle_and_velocity():
    tr = Trajectory(kind="sine", amplitude_deg=10.0, frequency_hz=0.5, offset_deg=5.0, duration_s=2.0)
    q, v = tr.desired(0.5)  # a quarter period: the top, velocity zero
    assert q == pytest.approx(math.radians(15.0))
    assert v == pytest.approx(0.0, abs=1e-12)
    q, v = tr.desired(0.0)
    assert q == pytest.approx(math.radians(5.0))
    assert v == pytest.approx(math.radians(10.0) * 2 * math.pi * 0.5)
    assert tr.reach_deg == 15.0


def test_velocity_is_the_derivative_of_the_angle():
    tr = Trajectory(amplitude_deg=20.0, frequency_hz=0.7)
    h = 1e-6
    for t in (0.1, 0.33, 1.2):
        numeric = (tr.desired(t + h)[0] - tr.desired(t - h)[0]) / (2 * h)
        assert tr.desired(t)[1] == pytest.approx(numeric, rel=1e-6)


def test_step_holds_offset_plus_amplitude():
    tr = Trajectory(kind="step", amplitude_deg=20.0, offset_deg=-5.0)
    assert tr.desired(0.0) == (pytest.approx(math.radians(15.0)), 0.0)
    assert tr.desired(3.0) == (pytest.approx(math.radians(15.0)), 0.0)


@pytest.mark.parametrize("field, value", [("amplitude_deg", -1.0), ("frequency_hz", 0.0), ("frequency_hz", math.inf),
                                          ("duration_s", math.inf), ("duration_s", math.nan), ("offset_deg", math.nan)])
def test_invalid_values_name_the_field(field, value):
    with pytest.raises(ParameterError, match=field):
        Trajectory(**{field: value})


def test_a_phase_of_minus_90_deg_is_the_raised_cosine_and_the_arm_starts_at_its_value():
    """offset - A cos(2 pi f t), the reference of Zhang et al.'s code (10 - 10 cos(0.2 t) deg)."""
    f = 0.2 / (2 * math.pi)
    tr = Trajectory(amplitude_deg=10.0, frequency_hz=f, offset_deg=10.0, phase_deg=-90.0, duration_s=50.0)
    for t in (0.0, 3.0, 7.85, 20.0):
        q, v = tr.desired(t)
        assert q == pytest.approx(math.radians(10.0 - 10.0 * math.cos(0.2 * t)), abs=1e-12)
        assert v == pytest.approx(math.radians(10.0 * 0.2 * math.sin(0.2 * t)), abs=1e-12)
    assert tr.start_rad == pytest.approx(0.0, abs=1e-12)
    assert Trajectory(offset_deg=5.0).start_rad == math.radians(5.0)  # phase 0: the offset
    assert Trajectory(kind="step", offset_deg=5.0, phase_deg=30.0).start_rad == math.radians(5.0)


# ---------------------------------------------------------------------------- sums of sines
def test_sum_of_sines_is_the_sum_and_its_velocity_the_derivative():
    tr = Trajectory(kind="sum_of_sines", amplitudes_deg=(10.0, 4.0), frequencies_hz=(0.25, 1.0),
                    phases_deg=(0.0, 30.0), offset_deg=2.0)
    for t in (0.0, 0.4, 1.7, 3.9):
        q, v = tr.desired(t)
        expected = 2.0 + 10.0 * math.sin(2 * math.pi * 0.25 * t) + 4.0 * math.sin(2 * math.pi * t + math.radians(30))
        assert q == pytest.approx(math.radians(expected), abs=1e-12)
        h = 1e-6
        assert v == pytest.approx((tr.desired(t + h)[0] - tr.desired(t - h)[0]) / (2 * h), rel=1e-6)
    assert tr.reach_deg == 16.0 and tr.highest_frequency_hz == 1.0
    assert tr.start_rad == pytest.approx(tr.desired(0.0)[0])


@pytest.mark.parametrize("kwargs, field", [
    ({"amplitudes_deg": (), "frequencies_hz": ()}, "amplitudes_deg"),
    ({"amplitudes_deg": (1.0,), "frequencies_hz": (1.0, 2.0)}, "amplitudes_deg"),
    ({"amplitudes_deg": (1.0,), "frequencies_hz": (0.0,)}, "frequencies_hz.0"),
    ({"amplitudes_deg": (-1.0,), "frequencies_hz": (1.0,)}, "amplitudes_deg.0"),
])
def test_sum_of_sines_validation_names_the_field(kwargs, field):
    with pytest.raises(ParameterError, match=field.replace(".", r"\.")):
        Trajectory(kind="sum_of_sines", **kwargs)


# ---------------------------------------------------------------------------- smooth random
def _series(tr, dt=1e-3):
    n = round(tr.duration_s / dt)
    return np.array([tr.desired(k * dt)[0] for k in range(n + 1)])


def test_smooth_random_is_bounded_periodic_seeded_and_band_limited():
    tr = Trajectory(kind="smooth_random", amplitude_deg=15.0, frequency_hz=1.0, duration_s=8.0, random_seed=4)
    q = np.degrees(_series(tr))
    assert np.max(np.abs(q)) == pytest.approx(15.0, rel=1e-12)  # the peak is the amplitude
    assert q[0] == pytest.approx(q[-1], abs=1e-9)  # whole periods of the trial: starts where it ends
    same = Trajectory(kind="smooth_random", amplitude_deg=15.0, frequency_hz=1.0, duration_s=8.0, random_seed=4)
    other = Trajectory(kind="smooth_random", amplitude_deg=15.0, frequency_hz=1.0, duration_s=8.0, random_seed=5)
    assert np.array_equal(q, np.degrees(_series(same)))
    assert not np.allclose(q, np.degrees(_series(other)))
    spectrum = np.abs(np.fft.rfft(q[:-1]))  # one trial, 8000 samples: bin k is k / 8 Hz
    assert spectrum[9:].max() < 1e-9 * spectrum[1:9].max()  # nothing above the 1 Hz cutoff (bin 8)
    assert spectrum[1:9].min() > 0  # every harmonic up to the cutoff is there


def test_smooth_random_velocity_is_the_derivative():
    tr = Trajectory(kind="smooth_random", amplitude_deg=10.0, frequency_hz=2.0, duration_s=4.0, random_seed=1)
    h = 1e-6
    for t in (0.1, 1.3, 2.9):
        assert tr.desired(t)[1] == pytest.approx((tr.desired(t + h)[0] - tr.desired(t - h)[0]) / (2 * h), rel=1e-6)


def test_smooth_random_needs_a_cutoff_above_the_trials_first_harmonic():
    with pytest.raises(ParameterError, match="frequency_hz"):
        Trajectory(kind="smooth_random", frequency_hz=0.1, duration_s=4.0)


@pytest.mark.parametrize("traj", [
    Trajectory(amplitude_deg=20.0, frequency_hz=0.7, offset_deg=3.0),
    Trajectory(amplitude_deg=15.0, frequency_hz=0.4, phase_deg=-90.0),
    Trajectory(kind="sum_of_sines", amplitudes_deg=(12.0, 6.0), frequencies_hz=(0.25, 0.75), phases_deg=(0.0, 90.0)),
    Trajectory(kind="smooth_random", amplitude_deg=18.0, frequency_hz=1.0, random_seed=3),
])
def test_acceleration_is_the_derivative_of_the_velocity(traj):
    h = 1e-6
    for t in (0.1, 0.33, 1.2, 3.7):
        numeric = (traj.desired(t + h)[1] - traj.desired(t - h)[1]) / (2 * h)
        assert traj.acceleration(t) == pytest.approx(numeric, rel=1e-5, abs=1e-9)


def test_a_sines_acceleration_is_minus_omega_squared_times_its_excursion():
    tr = Trajectory(amplitude_deg=10.0, frequency_hz=0.5, offset_deg=5.0)
    w = 2 * math.pi * 0.5
    assert tr.acceleration(0.5) == pytest.approx(-w * w * math.radians(10.0))  # at the top
    assert tr.acceleration(0.0) == pytest.approx(0.0, abs=1e-15)
    assert Trajectory(kind="step").acceleration(1.0) == 0.0


def test_lines_hz_are_where_the_references_spectrum_is():
    # the FFT of one trial (4 s: a bin every 0.25 Hz) is non-zero at the lines and nowhere else
    t = np.arange(4000) * 1e-3
    for traj in (Trajectory(kind="smooth_random", amplitude_deg=15.0, frequency_hz=1.2, random_seed=4),
                 Trajectory(kind="sum_of_sines", amplitudes_deg=[6.0, 4.0], frequencies_hz=[0.25, 1.0]),
                 Trajectory(frequency_hz=0.75)):
        q = np.array([traj.desired(x)[0] for x in t])
        amp = np.abs(np.fft.rfft(q - q.mean())) / t.size
        seen = np.fft.rfftfreq(t.size, 1e-3)[amp > 1e-3 * amp.max()]
        assert np.allclose(sorted(traj.lines_hz), seen)
    assert Trajectory(kind="smooth_random", frequency_hz=1.2).lines_hz == pytest.approx((0.25, 0.5, 0.75, 1.0))
    assert Trajectory(kind="step").lines_hz == ()
