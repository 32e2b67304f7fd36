"""The systematic/noise split of experiments.analyze on series whose parts are known."""

import numpy as np
import pytest

from experiments.analyze import split_periodic


def test_split_recovers_the_periodic_part_and_the_noise():
    rng = np.random.default_rng(0)
    period, cycles = 200, 50
    shape = np.sin(2 * np.pi * np.arange(period) / period) * 3.0
    x = np.tile(shape, cycles) + rng.normal(0.0, 0.5, period * cycles)
    mean, sd = split_periodic(x, period)
    assert np.abs(mean - shape).max() < 0.5 * 4 / np.sqrt(cycles)
    assert sd == pytest.approx(0.5 * np.sqrt(1 - 1 / cycles), rel=0.03)


def test_a_purely_periodic_series_has_no_noise_and_partial_periods_are_dropped():
    shape = np.cos(np.linspace(0, 2 * np.pi, 100, endpoint=False))
    x = np.concatenate([np.tile(shape, 3), shape[:37]])
    mean, sd = split_periodic(x, 100)
    assert np.allclose(mean, shape) and sd == pytest.approx(0.0, abs=1e-12)


def test_fewer_than_two_periods_is_an_error():
    with pytest.raises(ValueError, match="two whole periods"):
        split_periodic(np.zeros(150), 100)
