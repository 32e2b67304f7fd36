"""Running a sweep: a failing run is recorded and the others go on, a restart reruns only those;
stale run directories are refused."""

import concurrent.futures as cf
import json
from pathlib import Path

from experiments.run import experiment as experiment_mod
from experiments.sweep import command as sweep_cli
from experiments.sweep import execute as sweep_exec
from experiments.sweep import spec as sweep_spec
from helpers.sweeps import TINY_SET, read_csv, write_sweep

# ---------------------------------------------------------------------------------- faults


def _fake_run(fail_gain: float):
    """A stand-in for run_experiment: raises for one gain, else writes a finished metrics.json."""

    def fake(cfg, run_dir, config_path, progress=False, resume=False):
        if cfg.cerebellum.decoding.gain_pa_per_hz == fail_gain:
            raise RuntimeError("plant state not finite at t = 0.1 s")
        metrics = {"name": cfg.name, "seed": cfg.seed, "status": "finished", "phases": {},
                   "summary": {"pd_rmse_deg": 1.0, "pd_ff_rmse_deg": 0.5, "ff_rmse_deg": 2.0,
                               "ratio_pd_ff_to_pd": 0.5, "ratio_ff_to_pd": 2.0},
                   "timing": {"simulated_s": 1.0, "wall_s": 0.01, "realtime_factor": 100.0}}
        (Path(run_dir) / "metrics.json").write_text(json.dumps(metrics))
        return metrics

    return fake


def test_a_failing_run_is_recorded_and_the_others_go_on(tmp_path, monkeypatch):
    monkeypatch.setattr(experiment_mod, "run_experiment", _fake_run(fail_gain=500.0))
    path = write_sweep(
        tmp_path, "grid: {cerebellum.decoding.gain_pa_per_hz: [250, 500, 1000]}\nseeds: [0, 1]\n" + TINY_SET
    )
    sweep = sweep_spec.load_sweep(path)
    with cf.ThreadPoolExecutor(1) as pool:
        rows = sweep_exec.run_sweep(sweep, tmp_path / "runs", pool)
    table = read_csv(tmp_path / "runs" / "tiny" / "summary.csv")
    assert list(table[0]) == ["cerebellum.decoding.gain_pa_per_hz", "seed", "pd_rmse_deg", "pd_ff_rmse_deg",
                              "ff_rmse_deg", "ratio_pd_ff_to_pd", "ratio_ff_to_pd", "wall_s", "status",
                              "error", "run_dir"]
    assert [r["status"] for r in table] == ["finished", "finished", "failed", "failed", "finished", "finished"]
    assert [r["status"] for r in rows] == [r["status"] for r in table]
    failed = [r for r in table if r["status"] == "failed"]
    assert all(r["error"] == "RuntimeError: plant state not finite at t = 0.1 s" and r["pd_rmse_deg"] == ""
               for r in failed)
    assert "Traceback" in (tmp_path / "runs" / "tiny" / failed[0]["run_dir"] / "error.txt").read_text()
    assert (tmp_path / "runs" / "tiny" / "summary.png").is_file()

    # a restart runs the failed ones again, and only those
    calls = []
    def rerun(cfg, run_dir, config_path, progress=False, resume=False):
        calls.append(run_dir)
        return _fake_run(-1.0)(cfg, run_dir, config_path)

    monkeypatch.setattr(experiment_mod, "run_experiment", rerun)
    with cf.ThreadPoolExecutor(1) as pool:
        rows = sweep_exec.run_sweep(sweep, tmp_path / "runs", pool)
    assert sorted(Path(c).name for c in calls) == sorted(r["run_dir"] for r in failed)
    assert all(r["status"] == "finished" for r in rows)
    assert not (tmp_path / "runs" / "tiny" / failed[0]["run_dir"] / "error.txt").exists()


def test_a_finished_run_of_another_config_is_refused(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(experiment_mod, "run_experiment", _fake_run(fail_gain=-1.0))
    path = write_sweep(tmp_path, "grid: {cerebellum.decoding.gain_pa_per_hz: [250]}\nseeds: [0]\n" + TINY_SET)
    with cf.ThreadPoolExecutor(1) as pool:
        sweep_exec.run_sweep(sweep_spec.load_sweep(path), tmp_path / "runs", pool)
    path.write_text(path.read_text().replace("duration_s: 0.3", "duration_s: 0.4"))
    assert sweep_cli.main([str(path), "--out", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "holds a finished run of another config (differs in trajectory.duration_s)" in err


def test_a_finished_run_from_before_a_new_key_is_kept_if_the_sweep_leaves_the_key_at_its_default(
        tmp_path, monkeypatch, capsys):
    """A run directory written before a key existed holds no value for it; read by today's loader
    the key takes its default, so the run is the sweep's run while the sweep leaves the key there,
    and of another config once the sweep sets it."""
    import yaml

    monkeypatch.setattr(experiment_mod, "run_experiment", _fake_run(fail_gain=-1.0))
    path = write_sweep(tmp_path, "grid: {cerebellum.decoding.gain_pa_per_hz: [250]}\nseeds: [0]\n" + TINY_SET)
    with cf.ThreadPoolExecutor(1) as pool:
        sweep_exec.run_sweep(sweep_spec.load_sweep(path), tmp_path / "runs", pool)
    (run_dir,) = [p for p in (tmp_path / "runs" / "tiny").iterdir() if p.is_dir()]
    config = run_dir / "config.yaml"
    data = yaml.safe_load(config.read_text())
    assert data["cerebellum"]["encoding"].pop("velocity_field_scale_rad_s", "absent") is None
    config.write_text(yaml.safe_dump(data))  # as a run from before the key wrote it
    monkeypatch.setattr(experiment_mod, "run_experiment", _fake_run(fail_gain=250.0))  # a rerun would fail
    assert sweep_cli.main([str(path), "--out", str(tmp_path / "runs")]) == 0
    assert json.loads((run_dir / "metrics.json").read_text())["status"] == "finished"

    text = path.read_text()
    assert TINY_SET in text
    new_key = ", cerebellum.encoding.velocity_field_scale_rad_s: 0.3}\n"
    path.write_text(text.replace(TINY_SET, TINY_SET.rstrip()[:-1] + new_key))
    assert sweep_cli.main([str(path), "--out", str(tmp_path / "runs")]) == 2
    assert "differs in cerebellum.encoding.velocity_field_scale_rad_s" in capsys.readouterr().err
