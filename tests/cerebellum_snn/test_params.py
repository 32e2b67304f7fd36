"""CerebellumParams: defaults, validation, and the torch-free import."""

import dataclasses
import subprocess
import sys

import pytest

from cerebellum_snn.params import (
    CerebellumParams,
    DecodingParams,
    EncodingParams,
    LearningParams,
    LIFParams,
    ParameterError,
    ScalingParams,
    SizeParams,
)


def test_import_does_not_load_torch_or_bindsnet():
    code = (
        "import sys, cerebellum_snn, cerebellum_snn.params as p, cerebellum_snn.runtime as r;"
        "p.CerebellumParams(); r.RuntimeOptions();"
        "bad = [m for m in ('torch', 'bindsnet') if m in sys.modules];"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_defaults_are_the_paper_sizes_and_valid():
    p = CerebellumParams()
    assert (p.sizes.mf, p.sizes.gr, p.sizes.pk, p.sizes.io, p.sizes.dcn) == (80, 100, 160, 160, 160)
    assert p.sizes.half == 80 and p.sizes.mf_per_variable == 20


def test_default_learning_is_drift_balanced():
    """nu0 = 0.75 tau nu1 r_IO0 (drift balance, ours: docs/model.md section 2): no drift at zero error."""
    p = CerebellumParams()
    assert p.learning.nu0 == pytest.approx(p.balanced_nu0, rel=1e-9)
    assert p.balanced_io_baseline_rate_hz == pytest.approx(p.encoding.io_baseline_rate_hz, rel=1e-9)
    assert 1.0 <= p.encoding.io_baseline_rate_hz < p.encoding.io_max_rate_hz <= 10.0


def test_kernel_peak_default_is_100_ms():
    import math

    assert LearningParams().tau_kernel_ms * math.log(4) / 3 == pytest.approx(100.0, abs=0.5)  # 99.8 ms


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(pk=161, io=161, dcn=161), "pk"),
        (dict(io=100), "io"),
        (dict(dcn=100), "dcn"),
        (dict(mf=81), "mf"),
    ],
)
def test_size_cross_checks(kwargs, field):
    with pytest.raises(ParameterError) as err:
        SizeParams(**kwargs)
    assert field in [name for name, _ in err.value.problems]


def test_every_problem_is_reported_at_once():
    with pytest.raises(ParameterError) as err:
        SizeParams(pk=161, io=3, dcn=7)
    names = [name for name, _ in err.value.problems]
    assert names == ["pk", "io", "dcn"]
    assert "161" in str(err.value)


def test_group_field_checks():
    with pytest.raises(ParameterError):
        LIFParams(thresh_mv=-70.0)
    with pytest.raises(ParameterError):
        LIFParams(tau_membrane_ms=0.0)
    with pytest.raises(ParameterError):
        DecodingParams(filter_tau_ms=-1.0)
    with pytest.raises(ParameterError):
        EncodingParams(angle_range_rad=(0.5, -0.5))
    with pytest.raises(ParameterError):
        EncodingParams(io_baseline_rate_hz=12.0)
    with pytest.raises(ParameterError):
        LearningParams(w_init=2.9, w_max=3.0)


def test_grid_must_match_granule_count():
    # the scaling rule builds whole copies of the grid: sizes.gr must be a multiple of its cells
    with pytest.raises(ParameterError) as err:
        CerebellumParams(encoding=EncodingParams(gr_grid=(10, 9)))
    assert err.value.problems[0][0] == "sizes.gr"
    # without the rule, the grid must be the whole layer
    with pytest.raises(ParameterError) as err:
        CerebellumParams(encoding=EncodingParams(gr_grid=(10, 9)), scaling=ScalingParams(rule="none"))
    assert [name for name, _ in err.value.problems] == ["encoding.gr_grid"]


def test_unbalanced_nu0_is_rejected_unless_allowed():
    lp = LearningParams(tau_kernel_ms=100.0)
    with pytest.raises(ParameterError) as err:
        CerebellumParams(learning=lp)
    assert err.value.problems[0][0] == "learning.nu0"
    CerebellumParams(learning=dataclasses.replace(lp, drift_tolerance=float("inf")))
    balanced = CerebellumParams(learning=dataclasses.replace(lp, drift_tolerance=float("inf"))).balanced_nu0
    CerebellumParams(learning=dataclasses.replace(lp, nu0=balanced))


def test_engine_choice_checked():
    from cerebellum_snn.runtime import RuntimeOptions

    for engine in ("network_run", "bindsnet", "fused"):
        assert RuntimeOptions(engine=engine).engine == engine
    with pytest.raises(ParameterError, match="engine"):
        RuntimeOptions(engine="brian2")
    with pytest.raises(ParameterError, match="torch_threads"):
        RuntimeOptions(torch_threads=-1)


def test_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        CerebellumParams().sizes.mf = 3


def test_lower_weight_bound_is_checked_against_the_upper_one_and_the_initial_weights():
    assert LearningParams(w_min=0.1, w_init=0.2, w_init_jitter=0.0, drift_tolerance=float("inf")).w_min == 0.1
    with pytest.raises(ParameterError, match="w_min"):
        LearningParams(w_min=3.0, w_max=3.0)
    with pytest.raises(ParameterError, match="w_init"):  # 1.2 * 0.8 = 0.96 < 1.0
        LearningParams(w_min=1.0)
