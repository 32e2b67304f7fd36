"""An event-driven synaptic sum for the dense spiking connections of a large network.

BindsNET's ``Connection.compute`` is ``s.float() @ w``: a dense float32 product whose summation
order is BLAS's (MKL's ``sgemm_``), an order that is neither a plain loop nor the same for every
thread count and operand alignment (docs/performance.md). With few spiking sources the product
is almost all zeros, and its cost is the whole weight matrix read every step: at 10,000 granule
cells, 6.4 MB a step.

:class:`EventSumConnection` is a BindsNET ``Connection`` whose input to the target is the sum
an event-driven simulator makes (NEST accumulates each spike's weight into its target's buffer in
double precision): for every target ``j``,

    x_j = f32( sum over the spiking sources i, in ascending i, of f64(w_ij) )

that is, the float64 sum of the spiking rows taken in index order, rounded once to float32. It
costs O(spiking sources x targets), is defined independently of BLAS (so of thread count and
alignment), and is the exact sum rounded to float32 but for a rare tie: for n terms of one sign
the float64 running sum is off by at most (n - 1) 2^-53 of the sum, far below float32's half ulp
of 2^-24 for any n under a million. Learning, bounds and every other behaviour are the
``Connection``'s.

The fused engine (:mod:`cerebellum_snn.fused`) makes the same sum in compiled code, bit for bit.
Which connections use it is ``connectivity.synaptic_sum`` (:class:`cerebellum_snn.params.ConnectivityParams`):
GR->PK and MF->DCN, the two dense all-to-all products from spiking layers.
"""

from __future__ import annotations

import torch
from bindsnet.network.topology import Connection

__all__ = ["EventSumConnection", "event_sum"]


def event_sum(spikes: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """``f32(sum_{i: spikes[b, i]} f64(w[i]))`` in ascending ``i`` for each row ``b`` of ``spikes``
    (``[batch, n_source]``, bool or 0/1) and ``w`` (``[n_source, n_target]``); float32
    ``[batch, n_target]``. ``torch.cumsum`` along a dimension is a sequential running sum, so its
    last row is the sum in index order (tested against a plain loop)."""
    if spikes.dtype != torch.bool:
        if bool(((spikes != 0) & (spikes != 1)).any()):
            raise ValueError("event_sum: spikes must be 0 or 1 (an event-driven sum adds whole weights)")
        spikes = spikes != 0
    out = torch.zeros(spikes.size(0), w.size(1), dtype=torch.float64)
    for b in range(spikes.size(0)):
        idx = spikes[b].nonzero().view(-1)
        if idx.numel():
            out[b] = torch.cumsum(w.index_select(0, idx).to(torch.float64), 0)[-1]
    return out.to(torch.float32)


class EventSumConnection(Connection):
    """A ``Connection`` whose ``compute`` is :func:`event_sum` (see the module docstring).

    Parameters are ``Connection``'s; a bias is refused (the sum is of spike-borne weights only).
    """

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        if self.b is not None:
            raise ValueError("EventSumConnection: a bias is not supported (the input is the spiking rows' sum)")

    def compute(self, s: torch.Tensor) -> torch.Tensor:
        """The target's input from the source spikes ``s`` (``[batch, *source.shape]``)."""
        flat = s.view(s.size(0), -1)
        return event_sum(flat, self.w).view(s.size(0), *self.target.shape)
