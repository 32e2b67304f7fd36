"""Spec tests of CerebellarSTDP (Zhang et al. 2021, Eqs. 1-3) inside real BindsNET networks.

The reference below is a from-scratch transcription of the equations: it stores every GR spike
time and, at every IO spike, sums the kernel over that stored history (no traces).
"""

import math

import numpy as np
import pytest
import torch
from bindsnet.network import Network
from bindsnet.network.nodes import Input
from bindsnet.network.topology import Connection

from cerebellum_snn.learning import CerebellarSTDP, kernel


def K(x: float) -> float:
    """Eq. 3, written out again."""
    return math.exp(x) - math.exp(4.0 * x)


def make_net(n_gr, n_pk, dt, nu, tau, w0, wmin=0.0, wmax=10.0):
    net = Network(dt=dt)
    gr, io, pk = Input(n=n_gr), Input(n=n_pk), Input(n=n_pk)
    net.add_layer(gr, "gr")
    net.add_layer(io, "io")
    net.add_layer(pk, "pk")
    conn = Connection(source=gr, target=pk, w=w0.clone(), wmin=wmin, wmax=wmax,
                      update_rule=CerebellarSTDP, nu=nu, teacher=io, tau_kernel=tau)
    net.add_connection(conn, "gr", "pk")
    return net, conn


def step(net, gr_spikes, io_spikes):
    net.run(inputs={"gr": gr_spikes[None], "io": io_spikes[None]}, time=net.dt)


@pytest.mark.parametrize("dt", [1.0, 0.5])
@pytest.mark.parametrize("tau", [20.0, 100.0, 216.0])
def test_matches_equations_on_every_step(dt, tau):
    rng = np.random.default_rng(int(tau * 10 + dt * 2))
    n_gr, n_pk, steps = 12, 6, int(400 / dt)
    nu0, nu1, wmin, wmax = 0.01, 0.02, 0.0, 1.5
    w0 = torch.from_numpy(rng.uniform(0.3, 1.2, (n_gr, n_pk)).astype(np.float32))
    net, conn = make_net(n_gr, n_pk, dt, (nu0, nu1), tau, w0, wmin, wmax)
    gr_p = rng.uniform(0.01, 0.08, n_gr) * dt  # 10-80 Hz
    io_p = 0.02 * dt  # 20 Hz, to exercise LTD often
    ref = w0.numpy().astype(np.float64)
    history: list[tuple[float, np.ndarray]] = []  # (time, GR spike vector)
    seen_gr = seen_io = 0
    for n in range(steps):
        t = n * dt
        gr_s = rng.random(n_gr) < gr_p
        io_s = rng.random(n_pk) < io_p
        step(net, torch.from_numpy(gr_s), torch.from_numpy(io_s))
        # what reached the rule: the layers' spikes this step
        seen_gr += int(conn.source.s.sum())
        seen_io += int(conn.update_rule.teacher.s.sum())
        history.append((t, gr_s))
        # Eq. 1: LTP per GR spike on its row
        ref += nu0 * gr_s[:, None]
        # Eqs. 2-3: LTD per IO spike j, sum over GR spikes t_k <= t
        if io_s.any():
            total = np.zeros(n_gr)
            for t_k, s_k in history:
                total += K((t_k - t) / tau) * s_k
            ref[:, io_s] -= nu1 * total[:, None]
        np.clip(ref, wmin, wmax, out=ref)
        np.testing.assert_allclose(conn.w.numpy(), ref, rtol=0, atol=2e-5, err_msg=f"step {n}")
    assert seen_gr > 50 and seen_io > 10, "no spikes reached the rule"


def test_ltp_only():
    w0 = torch.full((3, 2), 0.5)
    net, conn = make_net(3, 2, 1.0, (0.01, 0.0), 100.0, w0)
    counts = np.zeros(3)
    rng = np.random.default_rng(0)
    for _ in range(50):
        s = rng.random(3) < 0.3
        counts += s
        step(net, torch.from_numpy(s), torch.zeros(2, dtype=torch.bool))
    assert counts.sum() > 0
    expected = 0.5 + 0.01 * counts[:, None] * np.ones((1, 2))
    np.testing.assert_allclose(conn.w.numpy(), expected, atol=1e-6)


@pytest.mark.parametrize("lag_steps", [1, 5, 40])
def test_ltd_only_single_pair(lag_steps):
    tau, dt, nu1 = 50.0, 1.0, 0.1
    w0 = torch.full((2, 2), 1.0)
    net, conn = make_net(2, 2, dt, (0.0, nu1), tau, w0)
    for n in range(lag_steps + 1):
        gr = torch.tensor([n == 0, False])
        io = torch.tensor([n == lag_steps, False])
        step(net, gr, io)
    expected = np.ones((2, 2))
    expected[0, 0] -= nu1 * K(-lag_steps * dt / tau)
    np.testing.assert_allclose(conn.w.numpy(), expected, atol=1e-6)


def test_same_step_gr_spike_contributes_exactly_nothing():
    """K(0) = 0: a GR spike in the same step as the IO spike leaves w unchanged, bit for bit."""
    w0 = torch.full((1, 1), 0.7)
    net, conn = make_net(1, 1, 1.0, (0.0, 0.5), 30.0, w0)
    step(net, torch.tensor([True]), torch.tensor([True]))
    assert conn.w.item() == w0.item()
    assert kernel(torch.tensor(0.0)).item() == 0.0


def test_clamp_both_bounds():
    w0 = torch.tensor([[0.95, 0.05]])
    net, conn = make_net(1, 2, 1.0, (0.1, 5.0), 20.0, w0, wmin=0.0, wmax=1.0)
    step(net, torch.tensor([True]), torch.tensor([False, False]))  # LTP past wmax
    assert conn.w[0, 0].item() == 1.0
    step(net, torch.tensor([False]), torch.tensor([False, True]))  # strong LTD past wmin
    assert conn.w[0, 1].item() == 0.0
    assert conn.w[0, 0].item() == 1.0


def test_kernel_shape_and_peak():
    x = torch.linspace(-3, 0, 300001, dtype=torch.float64)
    k = kernel(x)
    assert k[-1].item() == 0.0 and (k[:-1] > 0).all()
    assert x[k.argmax()].item() == pytest.approx(-math.log(4) / 3, abs=1e-4)
    assert k.max().item() == pytest.approx(4 ** (-1 / 3) - 4 ** (-4 / 3), rel=1e-8)
    # integral over (-inf, 0] is 3/4 (used in the drift balance)
    xs = torch.linspace(-40, 0, 400001, dtype=torch.float64)
    assert torch.trapezoid(kernel(xs), xs).item() == pytest.approx(0.75, rel=1e-6)


def test_rule_peak_lag_is_tau_ln4_over_3():
    """Through the rule: the GR->IO lag that depresses most is tau ln(4)/3 (100 ms at 216 ms)."""
    tau, dt = 216.0, 1.0
    lags = np.arange(0, 300)
    n = len(lags)
    w0 = torch.ones(n, 1)
    net, conn = make_net(n, 1, dt, (0.0, 0.01), tau, w0)
    # GR cell i fires once, lags[i] steps before the single IO spike at step 300
    for s in range(301):
        gr = torch.from_numpy(300 - lags == s)
        step(net, gr, torch.tensor([s == 300]))
    depression = 1.0 - conn.w[:, 0].numpy()
    assert lags[depression.argmax()] * dt == pytest.approx(tau * math.log(4) / 3, abs=dt)


def test_population_depresses_gr_activity_that_precedes_io():
    """GR cells firing ~the peak lag before IO spikes lose weight relative to uncorrelated ones."""
    rng = np.random.default_rng(1)
    tau, dt = 216.0, 1.0
    lag = round(tau * math.log(4) / 3)
    n_each, n_pk, steps = 10, 4, 20000
    nu1 = 5e-3
    io_rate = 2e-3  # 2 Hz
    nu0 = 0.75 * tau * nu1 * io_rate  # drift-balanced: uncorrelated weights hold still
    w0 = torch.full((2 * n_each, n_pk), 1.0)
    net, conn = make_net(2 * n_each, n_pk, dt, (nu0, nu1), tau, w0, wmax=5.0)
    io_times = rng.random(steps) < io_rate
    io_times[: lag + 20] = False
    predict = np.zeros(steps, dtype=bool)
    for t in np.flatnonzero(io_times):
        predict[t - lag - 10 : t - lag + 10] = True  # a 20 ms burst window around the peak lag
    p_burst = 0.3
    p_uncorrelated = p_burst * predict.mean()  # same mean rate, no relation to IO
    for t in range(steps):
        gr_a = predict[t] & (rng.random(n_each) < p_burst)
        gr_b = rng.random(n_each) < p_uncorrelated
        io = np.full(n_pk, io_times[t])
        step(net, torch.from_numpy(np.concatenate([gr_a, gr_b])), torch.from_numpy(io))
    w = conn.w.numpy()
    preceding, unrelated = w[:n_each].mean(), w[n_each:].mean()
    assert preceding < unrelated - 0.2, (preceding, unrelated)
    assert abs(unrelated - 1.0) < 0.3  # the balanced drift keeps uncorrelated weights near w0


def test_unknown_or_bad_arguments_raise():
    gr, io, pk = Input(n=2), Input(n=3), Input(n=3)
    w = torch.ones(2, 3)
    with pytest.raises(TypeError):
        Connection(source=gr, target=pk, w=w, update_rule=CerebellarSTDP, nu=(1e-3, 1e-3),
                   teacher=io, tau_kernel=100.0, tau_kernal=50.0)
    with pytest.raises(ValueError):
        Connection(source=gr, target=pk, w=w, update_rule=CerebellarSTDP, nu=(1e-3, 1e-3),
                   teacher=Input(n=2), tau_kernel=100.0)
    with pytest.raises(ValueError):
        Connection(source=gr, target=pk, w=w, update_rule=CerebellarSTDP, nu=(1e-3, 1e-3), teacher=io)
    with pytest.raises(ValueError):
        Connection(source=gr, target=pk, w=w, update_rule=CerebellarSTDP, nu=(1e-3, -1e-3),
                   teacher=io, tau_kernel=100.0)
    with pytest.raises(ValueError):
        Connection(source=gr, target=pk, w=w, update_rule=CerebellarSTDP, nu=(1e-3, 1e-3),
                   teacher=io, tau_kernel=100.0, weight_decay=0.1)


def test_traces_reset():
    w0 = torch.ones(1, 1)
    net, conn = make_net(1, 1, 1.0, (0.0, 0.1), 50.0, w0)
    step(net, torch.tensor([True]), torch.tensor([False]))
    assert conn.update_rule.trace_slow.item() == 1.0
    conn.update_rule.reset_state_variables()
    step(net, torch.tensor([False]), torch.tensor([True]))
    assert conn.w.item() == 1.0  # history forgotten: no LTD


@pytest.mark.parametrize("dt", [1.0, 0.5])
def test_rest_owes_each_spike_the_baseline_olive_s_ltd_summed_from_the_equations(dt):
    """rest(p) after GR spikes: every synapse of a spiking GR row loses, in expectation over an
    olive firing with probability p a step from then on, nu1 p sum_{m>=1} K(-(m + lag) dt / tau)
    per spike (lag: steps since the spike), summed here term by term from Eq. 3; then the traces
    are empty. At the drift balance nu0 = 0.75 tau nu1 (p / dt), one spike's LTP and its owed LTD
    cancel to O(dt / tau)."""
    tau, nu1, p = 216.0, 0.02, 0.005 * dt  # p: 5 Hz
    nu0 = 0.75 * tau * nu1 * p / dt
    w0 = torch.full((3, 2), 1.0)
    net, conn = make_net(3, 2, dt, (nu0, nu1), tau, w0)
    pattern = [(0, 0), (0, 7), (1, 3)]  # (GR cell, step): GR 0 twice, GR 1 once, GR 2 never
    steps = 10
    for n in range(steps):
        gr = torch.tensor([any(c == i and s == n for c, s in pattern) for i in range(3)])
        step(net, gr, torch.zeros(2, dtype=torch.bool))
    conn.update_rule.rest(p)
    expected = np.ones(3)
    for cell, s in pattern:
        lag = steps - 1 - s
        owed = sum(K(-(m + lag) * dt / tau) for m in range(1, int(40 * tau / dt)))
        expected[cell] += nu0 - nu1 * p * owed
    np.testing.assert_allclose(conn.w.numpy(), np.repeat(expected[:, None], 2, axis=1), rtol=0, atol=2e-6)
    assert (conn.update_rule.traces == 0).all()
    full = sum(K(-m * dt / tau) for m in range(1, int(40 * tau / dt)))  # a spike's whole kernel, step by step
    assert abs(nu0 - nu1 * p * full) < 0.01 * nu0  # its LTP and its LTD at the baseline: even to O(dt / tau)
