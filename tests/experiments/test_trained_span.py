"""``feedforward_clip: trained``: the clip is the learning phases' span, worked out by hand."""

import math

import pytest
import yaml

from experiments.configfile import ConfigError, dump_config, load_config
from helpers.runs import _run

WORLD = """\
name: span
dt_ms: 1.0
feedforward_clip: trained
trajectory: {kind: sine, amplitude_deg: 10.0, frequency_hz: 0.5, duration_s: 4.0}
"""


def _load(tmp_path, text, overrides=()):
    path = tmp_path / "c.yaml"
    path.write_text(WORLD + text)
    return load_config(path, list(overrides))


def test_span_covers_every_learning_reference_and_no_test_reference(tmp_path):
    """Learning on two sines, 10 deg at 0.5 Hz and 15 deg about +2 deg at 0.25 Hz; a test phase on
    30 deg. Angle: -13 to 17 deg; velocity: +-10 deg x 2 pi 0.5 Hz = +-31.4 deg/s (the larger)."""
    cfg = _load(tmp_path, """\
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 2,
     references: [{}, {amplitude_deg: 15.0, frequency_hz: 0.25, offset_deg: 2.0}]}
  - {name: test, controller: pd+ff, trajectory: {amplitude_deg: 30.0}}
""")
    v = math.radians(10.0) * 2 * math.pi * 0.5
    for block in (cfg.cerebellum.encoding, cfg.adaptive_filter):
        assert block.angle_clip_rad == pytest.approx((math.radians(-13.0), math.radians(17.0)), abs=2e-6)
        assert block.velocity_clip_rad_s == pytest.approx((-v, v), abs=2e-6)


def test_span_is_taken_where_the_preview_puts_the_learner(tmp_path):
    """A 0.25 s trial of a 0.5 Hz sine from phase 0, ticks at t = 0 .. 0.249 s, reaches
    A sin(pi 0.249); seen 250 ms ahead, the learner's reference runs from A sin(pi 0.25) up to
    A sin(pi 0.499)."""
    text = "phases:\n  - {name: train, controller: pd+ff, learning: true, trajectory: {duration_s: 0.25}}\n"
    a = math.radians(10.0)
    plain = _load(tmp_path, text).cerebellum.encoding.angle_clip_rad
    ahead = _load(tmp_path, text, ["feedforward_preview_ms=250"]).cerebellum.encoding.angle_clip_rad
    assert plain == pytest.approx((0.0, a * math.sin(math.pi * 0.249)), abs=1e-6)
    assert ahead == pytest.approx((a * math.sin(math.pi * 0.25), a * math.sin(math.pi * 0.499)), abs=1e-6)


def test_span_is_taken_on_the_lead_with_a_lead_preview(tmp_path):
    """A 0.5 Hz sine of 10 deg from phase 0 over a whole period, told the lead with P = 0.2 s:
    ``q + P qdot`` is a sine of amplitude A sqrt(1 + (w P)^2), ``qdot + P qddot`` one of
    A w sqrt(1 + (w P)^2); the 1 ms grid of 2 s reaches both peaks to within 1e-5."""
    text = "phases:\n  - {name: train, controller: pd+ff, learning: true, trajectory: {duration_s: 2.0}}\n"
    a, w, p = math.radians(10.0), math.pi, 0.2
    cfg = _load(tmp_path, text, ["feedforward_preview_ms=200", "feedforward_preview_kind=lead"])
    g = math.sqrt(1 + (w * p) ** 2)
    assert cfg.cerebellum.encoding.angle_clip_rad == pytest.approx((-a * g, a * g), abs=1e-5)
    assert cfg.adaptive_filter.velocity_clip_rad_s == pytest.approx((-a * w * g, a * w * g), abs=1e-5)


def test_the_resolved_config_loads_again_unchanged(tmp_path):
    cfg = _load(tmp_path, "phases:\n  - {name: train, controller: pd+ff, learning: true}\n")
    path = tmp_path / "resolved.yaml"
    path.write_text(dump_config(cfg))
    again = load_config(path)
    assert again.cerebellum.encoding == cfg.cerebellum.encoding and again.adaptive_filter == cfg.adaptive_filter
    assert yaml.safe_load(path.read_text())["cerebellum"]["encoding"]["angle_clip_rad"] == list(
        cfg.cerebellum.encoding.angle_clip_rad)


def test_without_it_the_clips_stay_unset(tmp_path):
    cfg = _load(tmp_path, "phases:\n  - {name: train, controller: pd+ff, learning: true}\n", ["feedforward_clip=none"])
    assert cfg.cerebellum.encoding.angle_clip_rad is None and cfg.adaptive_filter.velocity_clip_rad_s is None


SINE = "trajectory: {kind: sine, amplitude_deg: 10.0, frequency_hz: 0.5, duration_s: 4.0}\n"
LEARN = "phases:\n  - {name: train, controller: pd+ff, learning: true}\n"


@pytest.mark.parametrize("text, key", [
    ("feedforward_clip: trained\n" + SINE + "cerebellum: {encoding: {angle_clip_rad: [-0.1, 0.1]}}\n" + LEARN,
     "cerebellum.encoding.angle_clip_rad"),  # a clip of its own that is not the span
    ("feedforward_clip: trained\n" + SINE + "phases:\n  - {name: test, controller: pd+ff}\n",
     "feedforward_clip"),  # nothing learns
    ("feedforward_clip: trained\ntrajectory: {kind: step, amplitude_deg: 5.0, duration_s: 1.0}\n" + LEARN,
     "feedforward_clip"),  # the velocity never moves
    ("feedforward_clip: sometimes\n" + SINE + LEARN, "feedforward_clip"),
])
def test_what_cannot_be_clipped_exits_2_naming_the_key(tmp_path, capsys, text, key):
    path = tmp_path / "c.yaml"
    path.write_text("name: span\n" + text)
    with pytest.raises(ConfigError):
        load_config(path)
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and f"{key}:" in err, err
    assert not (tmp_path / "runs").exists()
