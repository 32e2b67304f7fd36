"""The event-driven synaptic sum (cerebellum_snn.synapses) against hand figures."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from bindsnet.network.nodes import Input, LIFNodes

from cerebellum_snn.network import build_network
from cerebellum_snn.params import CerebellumParams, ConnectivityParams, ParameterError, SizeParams
from cerebellum_snn.synapses import EventSumConnection, event_sum


def test_event_sum_is_the_exact_sum_rounded_once():
    """Every output equals f32(math.fsum of the spiking rows): the correctly rounded sum, an
    independent figure (BLAS's float32 product misses it on a good share of outputs)."""
    rng = np.random.default_rng(1)
    misses_blas = 0
    for n_src, density in ((200, 0.05), (3000, 0.2), (10000, 0.02)):
        w = torch.from_numpy((rng.random((n_src, 160)) * 10.0).astype(np.float32))
        s = torch.from_numpy(rng.random((1, n_src)) < density)
        got = event_sum(s, w)[0].numpy()
        rows = w.numpy()[s[0].numpy()].astype(np.float64)
        exact = np.array([np.float32(math.fsum(rows[:, j])) for j in range(160)])
        assert np.array_equal(got, exact)
        misses_blas += int((exact != (s.float() @ w)[0].numpy()).sum())
    assert misses_blas > 0  # the test tells the two sums apart


def test_event_sum_limiting_cases():
    w = torch.tensor([[1.0, -2.0], [3.0, 4.0], [0.5, 0.25]])
    assert torch.equal(event_sum(torch.zeros(1, 3, dtype=torch.bool), w), torch.zeros(1, 2))  # no spike
    assert torch.equal(event_sum(torch.tensor([[False, True, False]]), w), w[1:2])  # one spike: its row
    assert torch.equal(event_sum(torch.tensor([[1.0, 0.0, 1.0]]), w), torch.tensor([[1.5, -1.75]]))
    # a batch: each row its own sum
    both = event_sum(torch.tensor([[True, True, True], [False, False, True]]), w)
    assert torch.equal(both, torch.tensor([[4.5, 2.25], [0.5, 0.25]]))
    # f32(1 + 2^-24 + 2^-24): float32 left to right loses both halves (1.0); the float64 sum keeps them
    tiny = torch.tensor([[1.0], [2.0**-24], [2.0**-24]])
    assert float((torch.ones(1, 3) @ tiny)[0, 0]) in (1.0, 1.0 + 2.0**-23)
    assert float(event_sum(torch.ones(1, 3, dtype=torch.bool), tiny)[0, 0]) == 1.0 + 2.0**-23


def test_event_sum_refuses_graded_input_and_a_bias():
    with pytest.raises(ValueError, match="0 or 1"):
        event_sum(torch.tensor([[0.5, 1.0]]), torch.ones(2, 2))
    with pytest.raises(ValueError, match="bias"):
        EventSumConnection(source=Input(n=2), target=LIFNodes(n=2), w=torch.ones(2, 2), b=torch.zeros(2))


def test_compute_keeps_the_connection_contract():
    """Shape [batch, *target.shape], and the same values as the dense product where that is
    exact (small integers: every order of float32 additions is exact)."""
    src, tgt = Input(n=50), LIFNodes(n=20, shape=[4, 5])
    w = torch.randint(0, 8, (50, 20)).float()
    conn = EventSumConnection(source=src, target=tgt, w=w)
    s = torch.rand(1, 50) < 0.4
    out = conn.compute(s)
    assert out.shape == (1, 4, 5)
    assert torch.equal(out.view(1, -1), s.float() @ w)


def test_auto_is_event_for_a_replicated_layer_only():
    p = CerebellumParams()
    cn = build_network(p, 1.0, torch.Generator().manual_seed(0))
    assert type(cn.gr_pk) is not EventSumConnection and type(cn.mf_dcn) is not EventSumConnection
    big = CerebellumParams(sizes=SizeParams(gr=400))
    cn = build_network(big, 1.0, torch.Generator().manual_seed(0))
    assert type(cn.gr_pk) is EventSumConnection and type(cn.mf_dcn) is EventSumConnection
    dense = CerebellumParams(sizes=SizeParams(gr=400), connectivity=ConnectivityParams(synaptic_sum="dense"))
    cn = build_network(dense, 1.0, torch.Generator().manual_seed(0))
    assert type(cn.gr_pk) is not EventSumConnection
    with pytest.raises(ParameterError, match="synaptic_sum"):
        ConnectivityParams(synaptic_sum="blas")
