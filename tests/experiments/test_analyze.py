"""The systematic/noise split of experiments.analyze on series whose parts are known."""

import numpy as np
import pytest

from experiments.report.analyze import split_periodic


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


# ------------------------------------------------------------------ the noise-source replay
SHORT = """\
name: short
seed: 2
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 2.0, duration_s: 1.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
cerebellum: {encoding: {mf_code: MF_CODE}}
recording: {figures: false}
phases:
  - {name: train,   controller: pd+ff, learning: true,  trials: 2}
  - {name: test_ff, controller: ff,    learning: false, trials: 1}
"""


@pytest.fixture(scope="module", params=["bernoulli", "regular"])
def short_run(request, tmp_path_factory):
    from experiments.run import command as run

    d = tmp_path_factory.mktemp(request.param)
    cfg_file = d / "short.yaml"
    cfg_file.write_text(SHORT.replace("MF_CODE", request.param))
    assert run.main([str(cfg_file), "--out", str(d / "runs")]) == 0
    (run_dir,) = (d / "runs").iterdir()
    return run_dir


def test_noise_sources_replay_is_deterministic_with_every_source_fixed(short_run):
    from experiments.report.analyze import NOISE_CONDITIONS, main, noise_sources

    res = noise_sources(short_run, repeats=2)
    assert res["phase"] == "test_ff" and set(res["conditions"]) == set(NOISE_CONDITIONS)
    c = res["conditions"]
    # every random source restarted: the replay repeats itself exactly, so no hidden randomness
    assert c["all fixed"]["u_ff_trial_sd_kpa"] == 0.0 and c["all fixed"]["error_trial_sd_deg"] == 0.0
    # each source left free does spread the command from repeat to repeat
    for name in ("none fixed", "MF fixed", "IO fixed", "membrane noise fixed", "only MF vary"):
        assert c[name]["u_ff_trial_sd_kpa"] > 0.0, name
    assert main([str(short_run), "--noise-sources", "--repeats", "1"]) == 2
    assert main([str(short_run), "--noise-sources", "--phase", "nope"]) == 2
