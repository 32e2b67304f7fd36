"""Decoder: DCN spikes -> feed-forward pressure-difference command [Pa].

Per step, the population rates per cell of the agonist (first half) and antagonist (second half)
DCN cells, ``r = spikes / (n_half dt)`` [Hz], pass through a first-order low-pass filter with
the exact discretisation ``y <- y + (1 - exp(-dt/tau)) (r - y)``; the command is::

    u = gain * (y_ag - y_ant)       [Pa], positive = agonist

EDLUT_BAXTER, the public code of Abadia et al. (2021), decodes torque as ``delta (N+ - N-)``
spike counts per step and a 15-sample mean at 500 Hz, a 30 ms window (its launch file
``eight_trajectory.launch`` at commit 6723865; docs/model.md, Bibliography, [A21-code]); an
exponential filter of similar length gives the same smoothing with O(1) state.
"""

from __future__ import annotations

import math

import numpy as np

from cerebellum_snn.params import DecodingParams, SizeParams

__all__ = ["DcnDecoder"]


class DcnDecoder:
    """Agonist-minus-antagonist DCN rate, low-pass filtered and scaled to Pa.

    Parameters
    ----------
    sizes, decoding : SizeParams, DecodingParams
        Layer sizes, filter time constant and gain.
    dt_ms : float
        Step [ms].
    """

    def __init__(self, sizes: SizeParams, decoding: DecodingParams, dt_ms: float) -> None:
        self.half = sizes.half
        self.gain_pa_per_hz = decoding.gain_pa_per_hz
        self._alpha = 1.0 - math.exp(-dt_ms / decoding.filter_tau_ms)
        self._to_hz = 1000.0 / (self.half * dt_ms)
        #: the filter state, float64 ``[agonist, antagonist]`` rates per cell [Hz] (a compiled
        #: step, :mod:`cerebellum_snn.fused_controller`, advances it in place)
        self.rates_hz = np.zeros(2)

    @property
    def alpha(self) -> float:
        """The filter's step weight ``1 - exp(-dt / tau)``."""
        return self._alpha

    @property
    def hz_per_spike(self) -> float:
        """The population rate per cell of one spike in a half this step [Hz]."""
        return self._to_hz

    @property
    def rate_agonist_hz(self) -> float:
        """Filtered agonist DCN rate per cell [Hz]."""
        return float(self.rates_hz[0])

    @rate_agonist_hz.setter
    def rate_agonist_hz(self, value: float) -> None:
        self.rates_hz[0] = value

    @property
    def rate_antagonist_hz(self) -> float:
        """Filtered antagonist DCN rate per cell [Hz]."""
        return float(self.rates_hz[1])

    @rate_antagonist_hz.setter
    def rate_antagonist_hz(self, value: float) -> None:
        self.rates_hz[1] = value

    def reset(self) -> None:
        """Filter state to zero."""
        self.rates_hz[:] = 0.0

    def decode(self, dcn_spikes: np.ndarray) -> float:
        """Advance the filter by one step and return the command [Pa]."""
        n_ag = int(np.count_nonzero(dcn_spikes[: self.half]))
        n_ant = int(np.count_nonzero(dcn_spikes[self.half :]))
        r = self.rates_hz
        ag, ant = float(r[0]), float(r[1])
        r[0] = ag + self._alpha * (n_ag * self._to_hz - ag)
        r[1] = ant + self._alpha * (n_ant * self._to_hz - ant)
        return self.command_pa

    @property
    def command_pa(self) -> float:
        """Current command: gain times filtered agonist-minus-antagonist rate [Pa]."""
        return self.gain_pa_per_hz * (float(self.rates_hz[0]) - float(self.rates_hz[1]))
