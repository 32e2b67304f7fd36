"""The cerebellum of several joints (cerebellum_snn/microcomplexes.py, microcomplex_controller.py):
one microcomplex per joint, against figures worked out apart from the code.

- One joint is the one-joint controller, spike for spike (the generalisation changes nothing).
- The network's blocks: the one-joint MF->GR map on the diagonal, every GR onto every PK, the olive
  and PK->DCN one-to-one, the rates and weights 1 / J of the model's (the scaling rule's reasoning).
- Each joint's olive teaches only its own microcomplex: with joint 0 told +1 and joint 1 told -1,
  the push-pull olive's rates are r0 + (r_max - r0) e, so joint 0's antagonist and joint 1's
  agonist olive cells never fire (rate max(5 - 5, 0) = 0 Hz) and their Purkinje columns take LTP
  alone; the commands move the way each joint's own error asks. Errors crossed between the
  joints would turn both around.
- The granule layer codes every joint's state, each joint's cells its own joint's.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from cerebellum_snn.controller import CerebellarController
from cerebellum_snn.microcomplex_controller import MicrocomplexController
from cerebellum_snn.microcomplexes import build_microcomplexes, joint_learning
from cerebellum_snn.network import mf_gr_weights
from cerebellum_snn.params import CerebellumParams, DecodingParams, EncodingParams, LearningParams, NoiseParams
from cerebellum_snn.runtime import RuntimeOptions

#: the tuned model's cerebellum (configs/models/tuned.yaml)
TUNED = CerebellumParams(learning=LearningParams(nu1=1.2e-2, nu0=9.72e-3, w_max=10.0),
                         encoding=EncodingParams(mf_code="regular"),
                         decoding=DecodingParams(filter_tau_ms=100.0, gain_pa_per_hz=2000.0),
                         noise=NoiseParams(pk_sigma_mv=2.0, dcn_sigma_mv=2.0))


def _inputs(k: int):
    t = k * 1e-3
    qd, vd = 0.3 * np.sin(3 * t), 0.9 * np.cos(3 * t)
    return (qd, vd), (0.9 * qd, 0.9 * vd), float(np.sin(7 * t))


@pytest.mark.parametrize("code", ["regular", "bernoulli"])
@pytest.mark.parametrize("engine", ["fused", "bindsnet"])
def test_one_joint_is_the_one_joint_controller(code, engine):
    params = dataclasses.replace(TUNED, encoding=dataclasses.replace(TUNED.encoding, mf_code=code))
    one = CerebellarController(params, seed=3, runtime=RuntimeOptions(engine=engine))
    many = MicrocomplexController(params, 1, seed=3, runtime=RuntimeOptions(engine=engine))
    one.learning = many.learning = True
    for k in range(800):
        desired, measured, e = _inputs(k)
        u = one.step(desired, measured, e)
        v = many.step((np.array([desired[0]]), np.array([desired[1]])),
                      (np.array([measured[0]]), np.array([measured[1]])), np.array([e]))
        assert v[0] == u, k
        for name in one.last_spikes:
            assert np.array_equal(one.last_spikes[name], many.last_spikes[name]), (k, name)
    assert torch.equal(one.gr_pk_weights, many.gr_pk_weights)
    assert any(np.any(one.last_spikes[n]) for n in ("gr", "pk", "dcn"))


def test_two_joints_fused_are_bindsnets_step_for_step():
    """The fused engine's one compiled call a step (step_by_table) against BindsNET's own step, two
    joints, learning on: every command, spike and weight."""
    fused = MicrocomplexController(TUNED, 2, seed=4, runtime=RuntimeOptions(engine="fused"))
    ref = MicrocomplexController(TUNED, 2, seed=4, runtime=RuntimeOptions(engine="bindsnet"))
    fused.learning = ref.learning = True
    for k in range(400):
        (qd, vd), (q, v), e = _inputs(k)
        desired, measured = (np.array([qd, -vd]), np.array([vd, qd])), (np.array([q, -v]), np.array([v, q]))
        errors = np.array([e, -0.5 * e])
        u = fused.step(desired, measured, errors).copy()
        assert np.array_equal(u, ref.step(desired, measured, errors)), k
        for name in ref.last_spikes:
            assert np.array_equal(fused.last_spikes[name], ref.last_spikes[name]), (k, name)
    assert torch.equal(fused.gr_pk_weights, ref.gr_pk_weights)
    assert not torch.equal(fused.gr_pk_weights, MicrocomplexController(TUNED, 2, seed=4).gr_pk_weights)  # it learned


def test_the_network_of_two_microcomplexes():
    p = TUNED
    cn = build_microcomplexes(p, 2, 1.0, torch.Generator().manual_seed(0))
    n_mf, n_gr, n_pk = p.sizes.mf, p.sizes.gr, p.sizes.pk
    assert (cn.mf.n, cn.gr.n, cn.pk.n, cn.io.n, cn.dcn.n) == (2 * n_mf, 2 * n_gr, 2 * n_pk, 2 * n_pk, 2 * n_pk)
    one = mf_gr_weights(p)
    w = cn.mf_gr.w
    assert torch.equal(w[:n_mf, :n_gr], one) and torch.equal(w[n_mf:, n_gr:], one)
    assert not w[:n_mf, n_gr:].any() and not w[n_mf:, :n_gr].any()  # a joint's granule cells: its own fibres only
    assert torch.equal(cn.io_pk.w, p.connectivity.io_pk_mv * torch.eye(2 * n_pk))
    assert torch.equal(cn.pk_dcn.w, -p.connectivity.pk_dcn_inhibition_mv * torch.eye(2 * n_pk))
    assert torch.allclose(cn.mf_dcn.w, torch.full((2 * n_mf, 2 * n_pk), p.connectivity.mf_dcn_mv / 2))
    # every granule cell onto every Purkinje cell, at half the model's weights, rates and bounds
    lp = p.learning
    w0 = cn.gr_pk.w
    assert w0.shape == (2 * n_gr, 2 * n_pk)
    assert float(w0.min()) >= lp.w_init / 2 * (1 - lp.w_init_jitter) - 1e-6
    assert float(w0.max()) <= lp.w_init / 2 * (1 + lp.w_init_jitter) + 1e-6
    rule = cn.rule
    assert (rule.nu0, rule.nu1) == pytest.approx((lp.nu0 / 2, lp.nu1 / 2))
    assert tuple(rule.bounds) == pytest.approx((lp.w_min / 2, lp.w_max / 2))
    assert joint_learning(p, 1) is lp
    # the drift balance nu0 = 0.75 tau nu1 r_IO0 of each synapse is the model's
    assert rule.nu0 / rule.nu1 == pytest.approx(lp.nu0 / lp.nu1)


def _told(controller, e, steps, start=0):
    joints = controller.joints
    q = np.linspace(-0.2, 0.2, joints)
    for k in range(start, start + steps):
        x = 0.3 * np.sin(2 * np.pi * 0.5 * k * 1e-3 + np.arange(joints))
        v = 0.9 * np.cos(2 * np.pi * 0.5 * k * 1e-3 + np.arange(joints))
        controller.step((x, v), (q, np.zeros(joints)), e)
        yield controller


def test_each_joints_olive_teaches_only_its_own_microcomplex():
    params = dataclasses.replace(TUNED, noise=NoiseParams(), delays=dataclasses.replace(TUNED.delays, io_delay_ms=0.0))
    c = MicrocomplexController(params, 2, seed=1)
    c.learning = True
    half, n_pk = params.sizes.half, params.sizes.pk
    w0 = c.gr_pk_weights.clone()
    e = np.array([1.0, -1.0])
    io_counts = np.zeros(2 * n_pk)
    for step in _told(c, e, 2000):
        io_counts += step.last_spikes["io"]
    silent = np.r_[half:n_pk, n_pk:n_pk + half]  # joint 0's antagonist half, joint 1's agonist half
    busy = np.r_[0:half, n_pk + half:2 * n_pk]
    assert io_counts[silent].sum() == 0  # rate max(r0 - (r_max - r0), 0) = 0 Hz
    # the others at r_max = 10 Hz: 20 spikes per cell over 2 s, 1600 over 80 cells (binomial sd 40)
    assert 1440 < io_counts[:half].sum() < 1760 and 1440 < io_counts[n_pk + half:].sum() < 1760
    dw = (c.gr_pk_weights - w0).numpy()
    assert (dw[:, silent] >= -1e-7).all() and dw[:, silent].max() > 0  # LTP alone where no olive cell fired
    assert dw[:, busy].min() < 0  # LTD where they did


def test_each_joints_command_moves_the_way_its_own_error_asks():
    params = dataclasses.replace(TUNED, noise=NoiseParams())
    c = MicrocomplexController(params, 2, seed=2)
    c.learning = False
    before = np.mean([s.command_pa.copy() for s in _told(c, np.zeros(2), 1500)], axis=0)
    c.learning = True
    for _ in _told(c, np.array([1.0, -1.0]), 4000):
        pass
    c.learning = False
    c.reset()
    after = np.mean([s.command_pa.copy() for s in _told(c, np.zeros(2), 1500)], axis=0)
    assert after[0] - before[0] > 5e3 and after[1] - before[1] < -5e3  # [Pa]: joint 0 up, joint 1 down


def test_the_granule_layer_codes_every_joints_own_state():
    params = dataclasses.replace(TUNED, noise=NoiseParams())
    a = MicrocomplexController(params, 2, seed=4)
    b = MicrocomplexController(params, 2, seed=4)
    n_gr = params.sizes.gr
    n_a, n_v = params.encoding.gr_grid
    counts_a, counts_b = np.zeros(2 * n_gr), np.zeros(2 * n_gr)
    zero = np.zeros(2)
    # joint 0 held at the middle of its angle range and velocity 0 in both; joint 1 elsewhere in b
    for _ in range(400):
        a.step((np.array([0.0, 0.0]), zero), (zero, zero), zero)
        b.step((np.array([0.0, 0.45]), np.array([0.0, 1.4])), (zero, zero), zero)
        assert np.array_equal(a.last_spikes["gr"][:n_gr], b.last_spikes["gr"][:n_gr])  # joint 0's cells: its own state
        counts_a += a.last_spikes["gr"]
        counts_b += b.last_spikes["gr"]
    assert not np.array_equal(counts_a[n_gr:], counts_b[n_gr:])
    # joint 1's most active cell in b is the grid cell of its own bins: angle 0.45 rad of (-0.5, 0.5)
    # in 10 bins is bin 9, velocity 1.4 of (-1.5, 1.5) bin 9
    cell = int(np.argmax(counts_b[n_gr:]))
    assert divmod(cell, n_v) == (n_a - 1, n_v - 1)


def test_a_state_saved_and_loaded_continues_exactly():
    a = MicrocomplexController(TUNED, 2, seed=5)
    a.learning = True
    for _ in _told(a, np.array([0.4, -0.2]), 300):
        pass
    saved = a.state_dict()
    u_a = [s.command_pa.copy() for s in _told(a, np.array([0.4, -0.2]), 300, start=300)]
    b = MicrocomplexController(TUNED, 2, seed=99)
    b.load_state_dict(saved)
    u_b = [s.command_pa.copy() for s in _told(b, np.array([0.4, -0.2]), 300, start=300)]
    assert np.array_equal(np.array(u_a), np.array(u_b))
    assert torch.equal(a.gr_pk_weights, b.gr_pk_weights)


def test_a_non_finite_input_is_refused_and_changes_nothing():
    c = MicrocomplexController(TUNED, 2, seed=0)
    c.learning = True
    before = c.state_dict()
    with pytest.raises(ValueError, match="non-finite"):
        c.step((np.array([0.0, np.nan]), np.zeros(2)), (np.zeros(2), np.zeros(2)), np.zeros(2))
    after = c.state_dict()
    assert torch.equal(before["gr_pk_weights"], after["gr_pk_weights"])
    assert torch.equal(before["delays"]["io"][0], after["delays"]["io"][0]) and before["rng"] == after["rng"]
