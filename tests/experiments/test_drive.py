"""experiments.drive: the PK drive of a run, held by the scaling rule, read back from its files."""

import json

import pytest

from experiments.run import command as run_cli
from experiments.tools import drive as drive_cli

SHORT = """\
name: short
seed: 1
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 1.0, duration_s: 1.0}
pd: {kp: 2.5e+6, kd: 2.0e+4}
cerebellum: {sizes: {gr: GR}, encoding: {mf_code: regular}}
recording: {raster_window_s: 1.0, figures: false}
phases:
  - {name: train,   controller: pd+ff, learning: true,  trials: 1}
"""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for gr in (100, 400):
        d = tmp_path_factory.mktemp(f"gr{gr}")
        (d / "short.yaml").write_text(SHORT.replace("GR", str(gr)))
        assert run_cli.main([str(d / "short.yaml"), "--out", str(d / "runs")]) == 0
        (out[gr],) = (d / "runs").iterdir()
    return out


def test_the_rule_holds_the_pk_input_the_granule_rate_and_the_balance(runs):
    a, b = drive_cli.drive(runs[100]), drive_cli.drive(runs[400])
    assert (a["gr"], a["mf"], b["gr"], b["mf"]) == (100, 80, 400, 160)
    assert b["gr_spikes_per_ms"] == pytest.approx(4 * a["gr_spikes_per_ms"], rel=0.15)  # four copies
    for key in ("gr_rate_hz", "pk_input_init_mean", "ltp_drift_mv_s"):
        assert b[key] == pytest.approx(a[key], rel=0.15), key
    assert b["pk_input_init_sd"] < a["pk_input_init_sd"]  # the copies' spikes are not in step
    assert a["balance"] == pytest.approx(1.0, abs=0.2) and b["balance"] == pytest.approx(a["balance"], rel=0.15)


def test_command_prints_a_row_per_run_and_refuses_what_is_not_a_run(runs, tmp_path, capsys):
    assert drive_cli.main([str(runs[100]), str(runs[400]), "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)) == 2
    assert drive_cli.main([str(runs[100])]) == 0
    assert str(runs[100]) in capsys.readouterr().out
    assert drive_cli.main([str(runs[100]), "--phase", "nope"]) == 2
    assert "no phase 'nope'" in capsys.readouterr().err
    assert drive_cli.main([str(tmp_path)]) == 2
