"""CerebellarController: the lock-step interface, persistence, delays, and learning direction."""

import dataclasses
import hashlib
import io as iolib
import math

import numpy as np
import pytest
import torch

from cerebellum_snn.controller import CerebellarController
from cerebellum_snn.decoding import DcnDecoder
from cerebellum_snn.encoding import MossyFibreEncoder, OliveEncoder
from cerebellum_snn.network import LAYER_NAMES
from cerebellum_snn.params import CerebellumParams, DecodingParams, DelayParams, NoiseParams, ParameterError
from cerebellum_snn.runtime import RuntimeOptions
from helpers.stepping import run, sine


def drive(ctrl, steps, error=0.0, start=0):
    """The commands of :func:`stepping.run` (no spikes recorded)."""
    return run(ctrl, steps, error, start=start, spikes=False)


def test_step_interface():
    ctrl = CerebellarController(CerebellumParams(), dt_ms=1.0, seed=0)
    u = ctrl.step(desired=(0.1, 0.2), measured=(0.0, 0.0), teaching_error=0.5)
    assert isinstance(u, float)
    assert set(ctrl.last_spikes) == {"mf", "io", "gr", "pk", "dcn"}
    for name, s in ctrl.last_spikes.items():
        assert s.dtype == bool and s.ndim == 1 and s.size == ctrl.network.layers[name].n
    assert ctrl.gr_pk_weights is ctrl.network.connections["gr", "pk"].w
    with pytest.raises(ValueError):
        ctrl.step((float("nan"), 0.0), (0.0, 0.0), 0.0)


def test_reset_keeps_weights_and_clears_state():
    ctrl = CerebellarController(CerebellumParams(), seed=0)
    drive(ctrl, 500, error=1.0)
    w = ctrl.gr_pk_weights.clone()
    ctrl.reset()
    assert torch.equal(ctrl.gr_pk_weights, w)
    assert (ctrl.parts.pk.v == ctrl.parts.pk.rest).all()
    assert (ctrl.parts.rule.traces == 0).all()
    assert ctrl.decoder.command_pa == 0.0


def test_learning_off_freezes_weights():
    ctrl = CerebellarController(CerebellumParams(), seed=0)
    ctrl.learning = False
    w = ctrl.gr_pk_weights.clone()
    drive(ctrl, 300, error=1.0)
    assert torch.equal(ctrl.gr_pk_weights, w)
    ctrl.learning = True
    assert ctrl.learning and (ctrl.parts.rule.traces == 0).all()
    drive(ctrl, 300, error=1.0)
    assert not torch.equal(ctrl.gr_pk_weights, w)


def _regular_mf() -> CerebellumParams:
    return CerebellumParams(encoding=dataclasses.replace(CerebellumParams().encoding, mf_code="regular"))


@pytest.mark.parametrize("mf_code", ["bernoulli", "regular"])
def test_state_dict_resumes_exactly_and_loads_weights_only(mf_code):
    params = CerebellumParams() if mf_code == "bernoulli" else _regular_mf()
    a = CerebellarController(params, seed=3)
    drive(a, 400, error=0.7)
    buffer = iolib.BytesIO()
    torch.save(a.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer, weights_only=True)
    b = CerebellarController(params, seed=99)
    b.load_state_dict(state)
    ua = drive(a, 400, error=0.7, start=400)
    ub = drive(b, 400, error=0.7, start=400)
    assert np.array_equal(ua, ub)
    assert torch.equal(a.gr_pk_weights, b.gr_pk_weights)
    c = CerebellarController(CerebellumParams(), seed=1)
    c.load_state_dict({"gr_pk_weights": a.gr_pk_weights})
    assert torch.equal(c.gr_pk_weights, a.gr_pk_weights)
    with pytest.raises(ValueError):
        c.load_state_dict({"gr_pk_weights": torch.zeros(3, 3)})


def test_state_dict_holds_the_learned_weights_once_as_a_copy_and_no_fixed_weights():
    ctrl = CerebellarController(CerebellumParams(), seed=0)
    drive(ctrl, 200, error=0.7)
    state = ctrl.state_dict()
    w = state["gr_pk_weights"]
    twins = [k for k, v in state["network"].items() if v is w]
    assert len(twins) == 1  # the network's entry of the learned weights is the same copy
    assert ctrl.network.state_dict()[twins[0]].data_ptr() == ctrl.gr_pk_weights.data_ptr()
    assert w.data_ptr() != ctrl.gr_pk_weights.data_ptr()  # a copy, not the live tensor
    before = w.clone()
    drive(ctrl, 200, error=0.7, start=200)  # learning goes on in the live weights only
    assert not torch.equal(ctrl.gr_pk_weights, before) and torch.equal(w, before)
    live = {t.data_ptr() for t in ctrl.network.state_dict().values()}
    assert not any(v.data_ptr() in live for v in state["network"].values())  # every entry a copy
    # no weight of a connection without a rule (MF->GR, IO->PK, MF->DCN, PK->DCN): built alike
    fixed = {k for k in ctrl.network.state_dict() if k.endswith(".w")} - set(twins)
    assert len(fixed) == 4 and not fixed & set(state["network"])
    buffer = iolib.BytesIO()
    torch.save(state, buffer)  # the learned weights once, and the rest is small beside them
    assert w.numel() * w.element_size() < buffer.getbuffer().nbytes < 1.5 * w.numel() * w.element_size() + 200_000
    # a state that holds every weight (as saved before) loads too, and continues alike
    whole = {**state, "network": {**{k: v.clone() for k, v in ctrl.network.state_dict().items()}, **state["network"]}}
    a, b = (CerebellarController(CerebellumParams(), seed=5) for _ in range(2))
    a.load_state_dict(state)
    b.load_state_dict(whole)
    assert np.array_equal(drive(a, 200, error=0.7, start=400), drive(b, 200, error=0.7, start=400))


def test_delays_shift_the_encoder_inputs():
    p = CerebellumParams(delays=DelayParams(mf_delay_ms=3.0, io_delay_ms=2.0))
    # the staged step (engine bindsnet) calls the encoders, so that they can be watched; the
    # compiled one (fused) is tested equal to it in test_fused.py
    ctrl = CerebellarController(p, dt_ms=0.5, seed=0, runtime=RuntimeOptions(engine="bindsnet"))
    seen = []
    ctrl.mf_encoder.encode = lambda d, m, *u, f=ctrl.mf_encoder.encode: (seen.append(d[0]), f(d, m, *u))[1]
    errors = []
    ctrl.io_encoder.encode = lambda e, *u, f=ctrl.io_encoder.encode: (errors.append(e), f(e, *u))[1]
    for n in range(10):
        ctrl.step((float(n), 0.0), (0.0, 0.0), float(n))
    assert seen == [0.0] * 6 + [0.0, 1.0, 2.0, 3.0]  # 3 ms = 6 steps at 0.5 ms
    assert errors == [0.0] * 4 + [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    with pytest.raises(ValueError):
        CerebellarController(CerebellumParams(delays=DelayParams(mf_delay_ms=0.3)), dt_ms=1.0)


def test_mossy_fibre_receptive_fields():
    p = CerebellumParams()
    enc = MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(0))
    prob = enc.probabilities((0.0, 2.0), (0.6, -2.0))
    n = 20
    assert prob.max() <= p.encoding.mf_max_rate_hz / 1000.0 + 1e-12
    # desired angle 0 -> the two central fibres; desired velocity at the top edge -> last fibre
    assert set(np.argsort(prob[:n])[-2:]) == {9, 10}
    assert prob[n : 2 * n].argmax() == n - 1 and prob[2 * n : 3 * n].argmax() == n - 1
    assert prob[3 * n :].argmax() == 0
    rng_rate = np.mean([enc.encode((0.0, 2.0), (0.6, -2.0)) for _ in range(4000)], axis=0)
    np.testing.assert_allclose(rng_rate, prob, atol=0.03)


def test_regular_mossy_fibres_fire_at_even_intervals_at_their_rate():
    p = _regular_mf()
    enc = MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(0))
    state = ((0.03, 0.4), (-0.2, 1.0))
    prob = enc.probabilities(*state).copy()
    spikes = np.array([enc.encode(*state) for _ in range(4000)])
    # the count over any window is the rate times its length, to within one spike
    assert np.all(np.abs(spikes.sum(0) - 4000 * prob) <= 1.0)
    fast = np.flatnonzero(prob > 0.05)
    assert fast.size >= 8
    for i in fast:  # a steady rate gives intervals that differ by at most one step (CV << 1)
        isi = np.diff(np.flatnonzero(spikes[:, i]))
        assert isi.max() - isi.min() <= 1
    # seeded initial phases: fibres of equal rate are not in step; the same seed repeats
    same = MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(0))
    other = MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(1))
    np.testing.assert_array_equal(
        same.phase, MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(0)).phase
    )
    assert not np.array_equal(same.phase, other.phase)
    assert np.unique(same.phase).size == same.phase.size


def test_regular_mossy_fibres_follow_a_changing_rate():
    p = _regular_mf()
    enc = MossyFibreEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(2))
    steps = 2000
    x = 0.5 * np.sin(np.linspace(0.0, 4 * np.pi, steps))
    expected = np.zeros(p.sizes.mf)
    count = np.zeros(p.sizes.mf)
    for v in x:
        expected += enc.probabilities((v, 0.0), (0.0, 0.0))
        count += enc.encode((v, 0.0), (0.0, 0.0))
    assert np.all(np.abs(count - expected) < 1.0 + 1e-9)
    with pytest.raises(ValueError, match="mf_code"):
        dataclasses.replace(CerebellumParams().encoding, mf_code="poisson")


@pytest.mark.parametrize("code, baseline_hz", [("one_sided", 1.0), ("push_pull", 5.0)])
def test_olive_code_signs_and_rates(code, baseline_hz):
    enc_p = dataclasses.replace(CerebellumParams().encoding, io_code=code, io_baseline_rate_hz=baseline_hz)
    p = CerebellumParams(
        encoding=enc_p, learning=dataclasses.replace(CerebellumParams().learning, drift_tolerance=float("inf"))
    )
    enc = OliveEncoder(p.sizes, p.encoding, 1.0, np.random.default_rng(0))
    base, top = baseline_hz / 1000.0, p.encoding.io_max_rate_hz / 1000.0
    np.testing.assert_allclose(enc.probabilities(0.0), base)  # zero error: baseline everywhere
    pr = enc.probabilities(2.0).copy()  # |e| >= 1: the agonist half at the maximum rate
    np.testing.assert_allclose(pr[:80], top)
    np.testing.assert_allclose(pr[80:], base if code == "one_sided" else max(2 * base - top, 0.0))
    pr = enc.probabilities(-0.5).copy()  # negative error: the antagonist half goes up
    np.testing.assert_allclose(pr[80:], base + 0.5 * (top - base))
    np.testing.assert_allclose(pr[:80], base if code == "one_sided" else base - 0.5 * (top - base))
    rate = np.mean([enc.encode(1.0) for _ in range(20000)], axis=0) * 1000.0
    assert rate[:80].mean() == pytest.approx(10.0, rel=0.05)
    if code == "one_sided":
        assert rate[80:].mean() == pytest.approx(baseline_hz, rel=0.15)
    else:
        # push-pull: a zero-mean error leaves the mean rate of each half at the baseline
        e = np.sin(np.linspace(0, 2 * np.pi, 1000, endpoint=False))
        mean_p = np.mean([enc.probabilities(x).copy() for x in e], axis=0)
        np.testing.assert_allclose(mean_p, base, rtol=1e-9)


def test_decoder_sign_and_steady_state():
    p = CerebellumParams()
    dec = DcnDecoder(p.sizes, DecodingParams(filter_tau_ms=10.0, gain_pa_per_hz=100.0), 1.0)
    spikes = np.zeros(160, dtype=bool)
    spikes[:8] = True  # 8 of 80 agonist cells every ms: 100 Hz per cell
    for _ in range(200):
        u = dec.decode(spikes)
    assert u == pytest.approx(100.0 * 100.0, rel=1e-6)
    dec.reset()
    assert dec.decode(np.roll(spikes, 80)) < 0


@pytest.mark.parametrize("error", [1.0, -1.0])
def test_learning_moves_the_command_the_way_the_teacher_asks(error):
    """A fixed sine and a teaching signal asking for more agonist (+1) or antagonist (-1) output:
    after 4 s of learning the decoded command has moved that way."""

    def mean_command(ctrl):
        ctrl.learning = False
        ctrl.reset()
        return drive(ctrl, 1000)[100:].mean()

    ctrl = CerebellarController(CerebellumParams(), seed=0)
    before = mean_command(ctrl)
    ctrl.learning = True
    ctrl.reset()
    drive(ctrl, 4000, error=error)
    after = mean_command(ctrl)
    gain = ctrl.params.decoding.gain_pa_per_hz
    # at least 4 Hz of agonist-minus-antagonist DCN rate per cell in the asked direction
    # (measured: +-40 kPa = 13 Hz at the default gain, seed 0)
    assert error * (after - before) > 4.0 * gain, (before, after)


@pytest.mark.parametrize("dt_ms", [1.0, 0.5])
def test_network_and_controller_agree_on_the_step(dt_ms):
    ctrl = CerebellarController(CerebellumParams(), dt_ms=dt_ms, seed=0)
    assert ctrl.network.dt == dt_ms
    for conn in ctrl.network.connections.values():
        assert conn.dt == dt_ms
    for layer in ctrl.network.layers.values():
        assert float(layer.dt) == dt_ms
    # the IO encoder's per-step probability is its rate in Hz times dt in s
    rate_hz = ctrl.params.encoding.io_baseline_rate_hz
    assert ctrl.io_encoder.probabilities(0.0)[0] == pytest.approx(rate_hz * dt_ms / 1000.0)


@pytest.mark.slow
def test_learns_a_phase_specific_command_on_a_sine():
    """Teaching error cos(2 pi f t) on a 0.5 Hz sine: after 20 s of learning the (100 ms
    smoothed) command follows the error's sign over the cycle (correlation > 0.3)."""
    period = 2000

    def error(n):
        return np.cos(2 * np.pi * n / period)

    ctrl = CerebellarController(CerebellumParams(), seed=0)
    for _ in range(10):
        ctrl.reset()
        for n in range(period):
            ctrl.step(sine(n), sine(n), error(n))
    ctrl.learning = False
    ctrl.reset()
    u = np.array([ctrl.step(sine(n), sine(n), 0.0) for n in range(2 * period)])[period:]
    smooth = np.convolve(u, np.ones(100) / 100, mode="same")
    e = np.array([error(n) for n in range(period, 2 * period)])
    assert np.corrcoef(smooth, e)[0, 1] > 0.3


# ---------------------------------------------------------------------------- background membrane noise
QUIET = CerebellumParams(noise=NoiseParams(pk_sigma_mv=0.0, dcn_sigma_mv=0.0))
NOISY = CerebellumParams(noise=NoiseParams(pk_sigma_mv=2.0, dcn_sigma_mv=2.0))  #: the tuned models' noise




def test_defaults_and_validation():
    p = CerebellumParams()
    assert (p.noise.pk_sigma_mv, p.noise.dcn_sigma_mv) == (0.0, 0.0) and not p.noise.enabled  # the paper's: none
    assert NOISY.noise.enabled and p.init_weights is None
    with pytest.raises(ParameterError) as err:
        NoiseParams(pk_sigma_mv=-1.0, dcn_sigma_mv=float("nan"))
    assert [name for name, _ in err.value.problems] == ["pk_sigma_mv", "dcn_sigma_mv"]
    with pytest.raises(ParameterError):
        NoiseParams(pk_sigma_mv=float("inf"))
    assert CerebellumParams(init_weights="runs/a/weights.pt").init_weights == "runs/a/weights.pt"
    for bad in ("", "  ", 3):
        with pytest.raises(ParameterError) as err:
            CerebellumParams(init_weights=bad)
        assert err.value.problems[0][0] == "init_weights"


def test_fourth_stream_leaves_the_first_three_unchanged():
    for seed in (0, 5, 12345):
        old = np.random.SeedSequence(seed).spawn(3)
        new = np.random.SeedSequence(seed).spawn(4)
        for a, b in zip(old, new[:3]):
            assert np.array_equal(a.generate_state(4), b.generate_state(4))
        assert not np.array_equal(new[3].generate_state(4), old[2].generate_state(4))


#: sha256 of 600 ms of spikes, commands and the final weights, recorded with the code before the
#: noise existed (commit 6fafb51), seed 7: sigma 0 must reproduce it bit for bit
GOLDEN = {
    1.0: "db1f35b4f5db72800000575414658a1a491a51d42893525bac6ebfaae381270b",
    0.5: "28518f15f6736fc6af7127e2ac04321a4a9de59ecb9e004dd13c339e42c9a51b",
}


@pytest.mark.parametrize("dt_ms", [1.0, 0.5])
def test_sigma_zero_reproduces_the_spikes_from_before_the_noise(dt_ms):
    ctrl = CerebellarController(QUIET, dt_ms=dt_ms, seed=7)
    rng_state = ctrl.noise_rng.bit_generator.state
    h = hashlib.sha256()
    for n in range(int(600 / dt_ms)):
        t = n * dt_ms / 1000
        d = (0.3 * np.sin(np.pi * t), 0.3 * np.pi * np.cos(np.pi * t))
        u = ctrl.step(d, d, float(np.sin(2 * np.pi * t / 0.7)))
        for k in LAYER_NAMES:
            h.update(np.packbits(ctrl.last_spikes[k]).tobytes())
        h.update(np.float64(u).tobytes())
    h.update(ctrl.gr_pk_weights.numpy().tobytes())
    assert h.hexdigest() == GOLDEN[dt_ms]
    assert ctrl.noise_rng.bit_generator.state == rng_state  # nothing drawn


@pytest.mark.parametrize("sigmas", [(2.0, 0.0), (0.0, 3.0)])
def test_engines_identical_with_noise_in_one_population(sigmas):
    """The full default (both populations noisy) is in test_network.py's engine test."""
    out = {}
    for engine in ("network_run", "bindsnet"):
        p = CerebellumParams(noise=NoiseParams(*sigmas))
        out[engine] = run(CerebellarController(p, seed=4, runtime=RuntimeOptions(engine=engine)), 400, error=0.5)
    (s1, u1), (s2, u2) = out["network_run"], out["bindsnet"]
    for k in LAYER_NAMES:
        assert np.array_equal(s1[k], s2[k]), k
    assert np.array_equal(u1, u2)


@pytest.mark.parametrize("dt_ms", [1.0, 0.5])
def test_noise_per_step_is_sigma_sqrt_dt(dt_ms, monkeypatch):
    ctrl = CerebellarController(CerebellumParams(noise=NoiseParams(2.0, 3.0)), dt_ms=dt_ms, seed=0)
    seen = []
    engine = ctrl.engine

    class Recording:
        """The controller's engine, recording the noise it is given."""

        spikes = engine.spikes

        def step(self, mf, io, pk=None, dcn=None):
            seen.append((pk.clone(), dcn.clone()))  # clones: the controller reuses its noise buffers
            engine.step(mf, io, pk, dcn)

    ctrl.engine = Recording()
    run(ctrl, 200)
    pk = torch.cat([a for a, _ in seen])
    dcn = torch.cat([b for _, b in seen])
    assert pk.dtype == torch.float32 and seen[0][0].shape == (1, 160) and seen[0][1].shape == (1, 160)
    assert pk.std().item() == pytest.approx(2.0 * np.sqrt(dt_ms), rel=0.02)
    assert dcn.std().item() == pytest.approx(3.0 * np.sqrt(dt_ms), rel=0.02)
    assert abs(pk.mean().item()) < 0.02 and abs(dcn.mean().item()) < 0.03
    c = np.corrcoef(torch.cat([pk, dcn], 1).numpy().T)
    assert abs(c[np.triu_indices_from(c, 1)].mean()) < 0.01  # independent per cell (1 / 200 expected)


def mean_pairwise_correlation(spikes, bin_steps=5):
    counts = spikes[: len(spikes) // bin_steps * bin_steps].reshape(-1, bin_steps, spikes.shape[1]).sum(1)
    c = np.corrcoef(counts.T)
    return np.nanmean(c[np.triu_indices_from(c, 1)])


def test_noise_desynchronises_the_purkinje_cells_of_a_half():
    """5 ms-binned PK spike counts over 2 s, learning off: measured 0.83 (sigma 0) -> 0.44 (2 mV)."""
    corr = {}
    for name, p in (("quiet", QUIET), ("noisy", NOISY)):
        ctrl = CerebellarController(p, seed=0)
        ctrl.learning = False
        pk = run(ctrl, 2200)[0]["pk"][200:]
        corr[name] = [mean_pairwise_correlation(pk[:, :80]), mean_pairwise_correlation(pk[:, 80:])]
        assert 20.0 < pk.mean() * 1000 < 150.0
    assert min(corr["quiet"]) > 0.7, corr
    assert max(corr["noisy"]) < 0.6 * min(corr["quiet"]), corr


def test_same_seed_same_noise_other_seed_differs():
    a = run(CerebellarController(NOISY, seed=3), 300)
    b = run(CerebellarController(NOISY, seed=3), 300)
    assert all(np.array_equal(a[0][k], b[0][k]) for k in LAYER_NAMES) and np.array_equal(a[1], b[1])
    # same MF/IO/weights streams, only the noise stream differs: not reachable from outside, so
    # check that the noise itself changes the spikes
    c = run(CerebellarController(QUIET, seed=3), 300)
    assert np.array_equal(a[0]["mf"], c[0]["mf"]) and not np.array_equal(a[0]["pk"], c[0]["pk"])


def test_state_dict_resumes_exactly_with_noise():
    a = CerebellarController(NOISY, seed=3)
    run(a, 300, error=0.7)
    buffer = iolib.BytesIO()
    torch.save(a.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer, weights_only=True)
    assert "noise" in state["rng"]
    b = CerebellarController(NOISY, seed=99)
    b.load_state_dict(state)
    old = dict(state, rng={k: v for k, v in state["rng"].items() if k != "noise"})
    c = CerebellarController(NOISY, seed=99)
    c.load_state_dict(old)  # a state saved before the noise existed still loads
    sa, ua = run(a, 300, error=0.7, start=300)
    sb, ub = run(b, 300, error=0.7, start=300)
    sc, uc = run(c, 300, error=0.7, start=300)
    assert np.array_equal(ua, ub) and np.array_equal(sa["pk"], sb["pk"])
    assert torch.equal(a.gr_pk_weights, b.gr_pk_weights)
    assert not np.array_equal(sa["pk"], sc["pk"])  # without the noise state it does not continue


@pytest.mark.parametrize("engine", ["fused", "bindsnet"])
def test_learning_rate_scale_scales_every_weight_change(engine):
    # GR spikes follow the mossy fibres and IO spikes the teaching error, neither the weights,
    # so from the same seed both see the same spikes: Eqs. 1-3 are linear in (nu0, nu1), and at
    # a quarter of both rates every weight moves by a quarter as far
    def learned(scale, back_to_one=False):
        ctrl = CerebellarController(CerebellumParams(), seed=3)
        ctrl.use_engine(engine)
        ctrl.learning = True
        ctrl.learning_rate_scale = scale
        if back_to_one:
            ctrl.learning_rate_scale = 1.0
        w0 = ctrl.gr_pk_weights.clone()
        drive(ctrl, 400, error=lambda n: 0.9 * np.sin(2 * np.pi * n / 250.0))
        return (ctrl.gr_pk_weights - w0).double()

    full, quarter = learned(1.0), learned(0.25)
    assert full.abs().max() > 0.05  # the rule moved the weights by a visible amount
    assert torch.allclose(quarter, 0.25 * full, rtol=0, atol=2e-6)
    assert torch.equal(learned(0.25, back_to_one=True), full)  # 1 again: the configured rates exactly
    ctrl = CerebellarController(CerebellumParams(), seed=3)
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="learning_rate_scale"):
            ctrl.learning_rate_scale = bad
    assert ctrl.learning_rate_scale == 1.0


@pytest.mark.parametrize("trial_end", ["drop", "rest"])
def test_trial_end_at_zero_error_against_the_ltd_the_olive_owes(trial_end):
    """Ten 1 s trials at zero teaching error (both olive halves at the 5 Hz baseline), the rule's
    traces restarted with every trial as the experiment loop does. From the GR spikes alone, by
    hand: each spike gets nu0 and, in expectation, nu1 p0 K(-m dt / tau) from the olive m steps
    later, while the trial lasts (``drop``) or for ever (``rest``). So ``drop`` drifts up by about
    1.25 tau / T of the LTP (the part of each kernel past the trial's end), and ``rest`` not at all
    (the drift balance nu0 = 0.75 tau nu1 r_IO0)."""
    base = CerebellumParams()
    p = dataclasses.replace(base, learning=dataclasses.replace(base.learning, trial_end=trial_end))
    ctrl = CerebellarController(p, dt_ms=1.0, seed=4)
    lp, steps, p0 = p.learning, 1000, p.encoding.io_baseline_rate_hz / 1000.0
    owed_kernel = np.array([math.exp(-m / lp.tau_kernel_ms) - math.exp(-4 * m / lp.tau_kernel_ms)
                            for m in range(1, 20 * int(lp.tau_kernel_ms))])  # K(-m dt / tau), dt = 1 ms
    tail = np.cumsum(owed_kernel)  # tail[M - 1]: the kernel summed over the M steps after a spike
    w0 = ctrl.gr_pk_weights.double().mean(1).clone()
    expected = np.zeros(p.sizes.gr)
    ltp = 0.0
    for trial in range(10):
        ctrl.reset()
        spikes, _ = run(ctrl, steps, 0.0)
        ctrl.end_trial()
        n_gr, n_k = np.nonzero(spikes["gr"].T)  # GR cell and step of every spike
        left = steps - 1 - n_k  # olive steps after each spike within the trial
        owed = np.where(left > 0, tail[np.maximum(left, 1) - 1], 0.0) if trial_end == "drop" else tail[-1]
        np.add.at(expected, n_gr, lp.nu0 - lp.nu1 * p0 * owed)
        ltp += lp.nu0 * n_gr.size / p.sizes.gr
    drift = (ctrl.gr_pk_weights.double().mean(1) - w0).numpy()  # per GR row, mean over every Purkinje cell
    assert ltp > 0.3  # the granule cells fired: 0.43 mV of LTP per synapse on average here
    assert drift.mean() == pytest.approx(expected.mean(), abs=0.03 * ltp)
    if trial_end == "drop":
        assert expected.mean() > 0.15 * ltp  # 1.25 tau / T = 0.27 of a uniform rate's LTP is not undone
    else:
        assert abs(expected.mean()) < 0.01 * ltp
