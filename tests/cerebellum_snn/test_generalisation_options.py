"""The issue-13 options (docs/snn_generalisation_notes.md): one-dimensional granule cells
(``encoding.gr_1d``) and desired-acceleration fibres (``encoding.acceleration_fibres``), each
checked against a hand-built matrix or a hand formula; their defaults leave the model unchanged."""

import dataclasses
import math

import numpy as np
import pytest
import torch

from cerebellum_snn.controller import CerebellarController
from cerebellum_snn.encoding import MossyFibreEncoder
from cerebellum_snn.network import build_network
from cerebellum_snn.params import CerebellumParams, EncodingParams, ParameterError, SizeParams


def _params(mf: int, gr: int, **encoding) -> CerebellumParams:
    return CerebellumParams(sizes=SizeParams(mf=mf, gr=gr), encoding=EncodingParams(**encoding))


def _mf_gr(p: CerebellumParams) -> np.ndarray:
    return build_network(p, 1.0, torch.Generator().manual_seed(0)).mf_gr.w.numpy()


def test_one_dimensional_cells_by_hand():
    """mf 16 (4 fibres a variable), a 2 x 2 grid and 2 angle + 4 velocity cells: the matrix written out."""
    m, w1 = 2.8, 3.0
    p = _params(16, 10, gr_grid=(2, 2), gr_1d=(2, 4), gr_1d_weight=w1, measured_weight=0.5)
    got = _mf_gr(p)
    want = np.zeros((16, 10), dtype=np.float32)
    for g, (a, b) in enumerate([(0, 0), (0, 1), (1, 0), (1, 1)]):  # grid: fibres 2a, 2a+1 and 2b, 2b+1
        for group, bin_, scale in ((0, a, 1.0), (1, b, 1.0), (2, a, 0.5), (3, b, 0.5)):
            want[4 * group + 2 * bin_: 4 * group + 2 * bin_ + 2, g] = m * scale
    for a in range(2):  # angle cells 4, 5: two desired-angle fibres each, and the measured ones at 0.5
        want[2 * a: 2 * a + 2, 4 + a] = m * w1
        want[8 + 2 * a: 8 + 2 * a + 2, 4 + a] = m * w1 * 0.5
    for b in range(4):  # velocity cells 6-9: one fibre each
        want[4 + b, 6 + b] = m * w1
        want[12 + b, 6 + b] = m * w1 * 0.5
    np.testing.assert_allclose(got, want, rtol=1e-6)


def test_no_one_dimensional_cells_is_the_grid_alone():
    """Limiting case: gr_1d (0, 0) (the default) builds the same MF->GR matrix as before the option."""
    base = CerebellumParams()
    assert base.encoding.gr_1d == (0, 0) and base.encoding.acceleration_fibres is False
    w = _mf_gr(base)
    explicit = _mf_gr(dataclasses.replace(base, encoding=dataclasses.replace(base.encoding, gr_1d=(0, 0, 0))))
    np.testing.assert_array_equal(w, explicit)
    assert np.count_nonzero(w) == 100 * 4  # every grid cell: 2 angle + 2 velocity fibres


def test_acceleration_cells_read_only_the_fourth_group():
    p = _params(16, 4, gr_grid=(0, 0), gr_1d=(0, 0, 4), acceleration_fibres=True, measured_weight=1.0)
    w = _mf_gr(p)
    np.testing.assert_allclose(w[12:], 2.8 * 2.0 * np.eye(4), rtol=1e-6)
    assert (w[:12] == 0).all()
    grid = _mf_gr(_params(16, 4, gr_grid=(2, 2), acceleration_fibres=True, measured_weight=1.0))
    assert (grid[12:] == 0).all() and (grid[8:12] > 0).any()  # no grid cell reads the acceleration


@pytest.mark.parametrize("bad, field", [
    (dict(gr_grid=(10, 10), gr_1d=(0, 0, 5)), "gr_1d"),  # acceleration bins without the fibres
    (dict(gr_grid=(0, 0)), "gr_grid"),  # no cell at all
    (dict(gr_grid=(0, 5), gr_1d=(5, 5)), "gr_grid"),
    (dict(gr_1d=(1,)), "gr_1d"),
    (dict(acceleration_range_rad_s2=(1.0, -1.0)), "acceleration_range_rad_s2"),
])
def test_invalid_encodings_are_refused(bad, field):
    with pytest.raises(ParameterError) as info:
        EncodingParams(**bad)
    assert field in [name for name, _ in info.value.problems]


def test_cell_count_includes_the_one_dimensional_cells():
    _params(80, 140, gr_1d=(20, 20))  # 10 x 10 + 40
    with pytest.raises(ParameterError, match="sizes.gr"):
        _params(80, 100, gr_1d=(20, 20))
    with pytest.raises(ParameterError, match="mossy fibres per variable"):
        _params(80, 121, gr_1d=(21, 0))


def test_acceleration_fibres_code_the_backward_difference():
    """v_k = a k dt gives x = a exactly from the second step on; the first step after reset codes 0."""
    enc = EncodingParams(acceleration_fibres=True, acceleration_range_rad_s2=(-4.0, 4.0), mf_max_rate_hz=400.0)
    sizes = SizeParams(mf=20)
    coder = MossyFibreEncoder(sizes, enc, 0.5, np.random.default_rng(0))
    n, acc, dt = 5, 1.3, 0.5e-3
    centres = np.linspace(-4.0, 4.0, n)
    sigma = 1.0 * 8.0 / (n - 1)
    def expected(x):
        return 400.0 * 0.5e-3 * np.exp(-0.5 * ((x - centres) / sigma) ** 2)
    p0 = coder.probabilities((0.1, 0.0), (9.0, 9.0))
    np.testing.assert_allclose(p0[3 * n:], expected(0.0), rtol=1e-12)
    for k in range(1, 4):
        p = coder.probabilities((0.1, acc * k * dt), (9.0, 9.0))
        np.testing.assert_allclose(p[3 * n:], expected(acc), rtol=1e-9)
    coder.reset()
    np.testing.assert_allclose(coder.probabilities((0.1, 5.0), (0.0, 0.0))[3 * n:], expected(0.0), rtol=1e-12)
    # a sine's acceleration, clipped at the range: the edge fibre at its maximum
    p = coder.probabilities((0.1, 5.0 + 10.0 * dt), (0.0, 0.0))
    assert p[4 * n - 1] == pytest.approx(400.0 * 0.5e-3) and math.isclose(p[3 * n], expected(4.0)[0])


def test_controller_reset_restarts_the_backward_difference():
    p = CerebellumParams(encoding=EncodingParams(acceleration_fibres=True))
    ctl = CerebellarController(p, 1.0, seed=0)
    ctl.step((0.0, 1.0), (0.0, 0.0), 0.0)
    ctl.reset()
    probs = ctl.mf_encoder.probabilities((0.0, -1.0), (0.0, 0.0))  # without the reset: -2000 rad/s^2
    n = p.sizes.mf_per_variable
    centres = np.linspace(-8.0, 8.0, n)
    want = 400.0e-3 * np.exp(-0.5 * (centres / (16.0 / (n - 1))) ** 2)
    np.testing.assert_allclose(probs[3 * n:], want, rtol=1e-9)
