"""Hostile input (issue #16): every case ends in a clear message naming the culprit, its documented
exit status, no traceback, and no run directory that claims more than it holds.

One test (or parametrised case) per case of the issue, numbered as there. Configs are short (0.3 s
trials, one training trial) so that the file runs in about a minute.
"""

import dataclasses
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import typing
from pathlib import Path

import pytest
import torch

from experiments.config.config import Config
from experiments.config.loader import ConfigError, config_from_dict, load_config
from experiments.config.schema import ALLOW_INFINITE
from experiments.report import analyze as analyze_cli
from experiments.run import atomic
from experiments.run import command as run_cli
from experiments.sweep import command as sweep_cli
from experiments.tools import tune_pd as tune_pd_cli

REPO = Path(__file__).resolve().parents[2]
FF_PD = REPO / "configs" / "ff_pd.yaml"
PD = REPO / "configs" / "tasks" / "sine.yaml"  # tune_pd runs PD alone on the task's reference
#: the issue's S: one training trial, short trials
S = ["--set", "phases.1.trials=1", "--set", "trajectory.duration_s=0.3", "--set", "recording.figures=false"]
FIGURES = {"tracking.png", "learning_curve.png", "raster.png", "weights.png", "pressures_commands.png"}


def _run(args, capsys):
    status = run_cli.main([str(a) for a in args])
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    return status, out.err


def _refused(args, capsys, *expect, out: Path):
    """``run`` exits 2 naming each of ``expect``, prints no traceback and makes no run directory."""
    status, err = _run([*args, "--out", out], capsys)
    assert status == 2, err
    for text in expect:
        assert text in err, err
    assert not out.exists(), list(out.iterdir())
    return err


def _metrics(run_dir: Path) -> dict:
    return json.loads((run_dir / "metrics.json").read_text())


def _only_run_dir(out: Path) -> Path:
    (run_dir,) = [p for p in out.iterdir() if p.is_dir()]
    return run_dir


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """A short finished ff_pd run (made once; copy it before changing it)."""
    out = tmp_path_factory.mktemp("finished")
    assert run_cli.main([str(FF_PD), *S, "--out", str(out)]) == 0
    return _only_run_dir(out)


def _copy(run_dir: Path, tmp_path: Path, status: str | None = "interrupted") -> Path:
    """A copy of a run directory, its status set to ``status`` (so that it can be resumed)."""
    dst = tmp_path / run_dir.name
    shutil.copytree(run_dir, dst)
    if status is not None:
        m = _metrics(dst)
        m["status"] = status
        (dst / "metrics.json").write_text(json.dumps(m))
    return dst


# ---------------------------------------------------------------------------- 1. construction constraints
@pytest.mark.parametrize("overrides, key", [
    (["dt_ms=4"], "cerebellum.encoding.mf_max_rate_hz"),  # the case
    (["dt_ms=2", "cerebellum.encoding.io_max_rate_hz=800"], "cerebellum.encoding.io_max_rate_hz"),
    (["cerebellum.delays.mf_delay_ms=0.5"], "cerebellum.delays.mf_delay_ms"),
    (["dt_ms=10", "plant.integrator.substeps=1"], "plant.integrator.substeps"),
], ids=["mf-rate", "io-rate", "delay", "substeps"])
def test_1_what_a_component_refuses_is_refused_before_the_run(tmp_path, capsys, overrides, key):
    args = [FF_PD, *S] + [a for o in overrides for a in ("--set", o)]
    src = next((f"--set {o}" for o in overrides if o.split("=")[0] == key), "ff_pd.yaml")  # issue #41, 20
    _refused(args, capsys, f"{src}: {key}:", "nothing was run", out=tmp_path / "runs")


def test_1_resume_of_a_directory_with_such_a_config_exits_2(finished_run, tmp_path, capsys):
    run_dir = _copy(finished_run, tmp_path)
    cfg = run_dir / "config.yaml"
    cfg.write_text(cfg.read_text().replace("dt_ms: 1.0", "dt_ms: 4.0"))
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and "cerebellum.encoding.mf_max_rate_hz" in err


def test_1_the_constructors_raise_exactly_what_validation_reports():
    from cerebellum_snn.construction import controller_problems
    from cerebellum_snn.controller import CerebellarController
    from cerebellum_snn.params import CerebellumParams, DelayParams, ParameterError
    from plant import PamArm, PlantParams
    from plant.integrator import IntegratorParams
    from plant.system import tick_problems

    params = dataclasses.replace(CerebellumParams(), delays=DelayParams(mf_delay_ms=3.0, io_delay_ms=100.0))
    for dt_ms in (0.5, 1.0, 2.0, 4.0):
        want = controller_problems(params, dt_ms)
        if want:
            with pytest.raises(ParameterError) as info:
                CerebellarController(params, dt_ms=dt_ms)
            assert info.value.problems == want
        else:
            CerebellarController(params, dt_ms=dt_ms)
    assert [k for k, _ in controller_problems(params, 2.0)] == ["delays.mf_delay_ms"]
    slow = PlantParams(integrator=IntegratorParams(substeps=1))
    assert tick_problems(slow, 0.01) and not tick_problems(slow, 0.001)
    with pytest.raises(ValueError) as info:
        PamArm(slow, dt_s=0.01)
    assert info.value.problems == tick_problems(slow, 0.01)


# ---------------------------------------------------------------------------- 2. duplicate keys
@pytest.mark.parametrize("text, key, line", [
    ("pd: {kp: 3.0e+6}\npd: {kd: 5.0e+3}\n", "'pd'", 2),  # the case
    ("pd:\n  kp: 3.0e+6\n  kd: 1.0\n  kp: 1.0\n", "'pd.kp'", 4),
    ("phases:\n  - {name: a, controller: pd}\n  - {name: b, controller: pd, trials: 1, trials: 2}\n",
     "'phases.1.trials'", 3),
], ids=["top-level", "nested", "in-a-list"])
def test_2_a_duplicate_key_is_refused_with_its_line(tmp_path, capsys, text, key, line):
    cfg = tmp_path / "dup.yaml"
    cfg.write_text(text)
    _refused([cfg], capsys, f"dup.yaml: refused at line {line}", f"duplicate key {key}", out=tmp_path / "runs")


def test_2_duplicate_keys_in_a_set_value_and_in_a_sweep_file(tmp_path, capsys):
    _refused([FF_PD, "--set", "pd={kp: 1.0, kp: 2.0}"], capsys, "duplicate key 'kp'", out=tmp_path / "runs")
    sweep = tmp_path / "dup_sweep.yaml"
    sweep.write_text(f"base: {FF_PD}\nseeds: [0]\nseeds: [1]\n")
    assert sweep_cli.main([str(sweep), "--out", str(tmp_path / "runs")]) == 2
    assert "duplicate key 'seeds'" in capsys.readouterr().err


# ---------------------------------------------------------------------------- 3. workers and the lock
def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(entry.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"  # a zombie has ended (whoever adopted it may not reap it)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG and /proc are Linux's")
def test_3_a_sweep_worker_dies_with_its_sigkilled_parent(tmp_path):
    # PD alone: what a worker runs does not matter here, only that it is still running
    task = tmp_path / "pd_long.yaml"
    task.write_text("name: pd_long\ntrajectory: {kind: sine, amplitude_deg: 10.0, frequency_hz: 1.0, duration_s: 0.3}\n"
                    "phases:\n  - {name: pd, controller: pd, trials: 200}\n")
    sweep = tmp_path / "long.yaml"
    sweep.write_text(f"base: {task}\ngrid: {{pd.kp: [1.0e+6, 2.0e+6]}}\nseeds: [0]\n")
    out = tmp_path / "runs"
    proc = subprocess.Popen(
        [sys.executable, "-m", "experiments.sweep", str(sweep), "--workers", "1", "--out", str(out)],
        cwd=REPO,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    workers = []
    try:
        deadline = time.monotonic() + 300  # a guard against a hang, not a timing
        while time.monotonic() < deadline and proc.poll() is None and not list(out.glob("*/*/metrics.json")):
            time.sleep(0.05)
        assert list(out.glob("*/*/metrics.json")), "no run started before the deadline"
        workers = [p for p in _children(proc.pid) if _alive(p)]
        assert workers
        proc.kill()
        proc.wait(timeout=10)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and any(_alive(p) for p in workers):
            time.sleep(0.1)
        assert not any(_alive(p) for p in workers), "a worker outlived the sweep"
    finally:
        for p in [proc.pid, *workers]:
            if _alive(p):
                os.kill(p, signal.SIGKILL)
        proc.wait(timeout=10)


def _hold_lock(run_dir: Path) -> subprocess.Popen:
    code = ("import sys, time\nfrom experiments.run.rundir import RunDir\n"
            "with RunDir(sys.argv[1]).locked():\n    print('held', flush=True)\n    time.sleep(120)\n")
    holder = subprocess.Popen([sys.executable, "-c", code, str(run_dir)], cwd=REPO, stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    return holder


def test_3_a_run_directory_refuses_a_second_writer(finished_run, tmp_path, capsys):
    from experiments.sweep import execute as sweep_exec

    run_dir = _copy(finished_run, tmp_path)
    before = {p.name: p.stat().st_mtime_ns for p in run_dir.rglob("*") if p.is_file()}
    holder = _hold_lock(run_dir)
    try:
        status, err = _run(["--resume", run_dir], capsys)
        assert status == 2 and f"{run_dir}: is being written by process {holder.pid}" in err
        task = sweep_exec.RunTask("r", str(run_dir), {}, "base.yaml", ())
        outcome = sweep_exec.run_one(task)
        assert outcome.status == "failed" and "is being written by process" in outcome.error
        after = {p.name: p.stat().st_mtime_ns for p in run_dir.rglob("*") if p.is_file()}
        assert {k: v for k, v in after.items() if k != ".lock"} == {k: v for k, v in before.items() if k != ".lock"}
    finally:
        holder.kill()
        holder.wait(timeout=10)
    status, err = _run(["--resume", run_dir], capsys)  # the holder is gone: the lock went with it
    assert status == 0, err


# ---------------------------------------------------------------------------- 4. a signal while the figures are written
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_4_a_signal_among_the_figures_leaves_a_resumable_unfinished_run(tmp_path, capsys, monkeypatch, signum,
                                                                         finished_run):
    real = atomic.write_figure
    calls = {"n": 0}

    def write_figure(path, fig, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            os.kill(os.getpid(), signum)
        return real(path, fig, **kw)

    monkeypatch.setattr(atomic, "write_figure", write_figure)
    out = tmp_path / "runs"
    status, err = _run([FF_PD, *S, "--set", "recording.figures=true", "--out", out], capsys)
    assert status == 128 + signum, err
    run_dir = _only_run_dir(out)
    m = _metrics(run_dir)
    assert m["status"] == "interrupted" and "after the last trial" in m["error"]
    assert 2 <= len(list((run_dir / "figures").iterdir())) < len(FIGURES)
    assert not [p for p in run_dir.rglob("*") if p.name.endswith(".tmp")]

    monkeypatch.setattr(atomic, "write_figure", real)
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    resumed = _metrics(run_dir)
    assert resumed["status"] == "finished"
    assert {p.name for p in (run_dir / "figures").iterdir()} == FIGURES
    ref = _metrics(finished_run)
    assert resumed["phases"] == ref["phases"] and resumed["summary"] == ref["summary"]


# ---------------------------------------------------------------------------- 5. hostile YAML
def _alias_bomb() -> str:
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 12)]
    return "\n".join(lines) + "\nname: *a11\n"


@pytest.mark.parametrize("text, expect", [
    (_alias_bomb(), "values once aliases are expanded"),
    ("name: " + "[" * 20000 + "]" * 20000 + "\n", "nested deeper than 64 levels"),
    ("name: &a [*a]\n", "an alias refers to a value that contains it"),
    ("seed: " + "1" * 5000 + "\n", "cannot be read"),
    ("name: x\n" + "# padding\n" * 110_000, "is larger than 1048576 bytes"),
], ids=["alias-bomb", "deep", "recursive-alias", "5000-digit-int", "over-1-MiB"])
def test_5_hostile_yaml_is_refused_quickly(tmp_path, text, expect):
    cfg = tmp_path / "hostile.yaml"
    cfg.write_text(text)
    r = subprocess.run([sys.executable, "-m", "experiments.run", str(cfg), "--out", str(tmp_path / "runs")],
                       cwd=REPO, capture_output=True, text=True, timeout=60)  # a hang fails here
    assert r.returncode == 2, r.stderr
    assert "hostile.yaml" in r.stderr and expect in r.stderr
    assert "Traceback" not in r.stderr and max(len(line) for line in r.stderr.splitlines()) < 400
    assert not (tmp_path / "runs").exists()


def test_5_dev_zero_as_config_ends_at_once(tmp_path):
    r = subprocess.run([sys.executable, "-m", "experiments.run", "/dev/zero", "--out", str(tmp_path / "runs")],
                       cwd=REPO, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "/dev/zero: cannot be read: is not a regular file" in r.stderr  # issue #41, 9
    assert "Traceback" not in r.stderr and not (tmp_path / "runs").exists()


def test_5_messages_quote_a_huge_value_briefly(tmp_path, capsys):
    cfg = tmp_path / "long.yaml"
    cfg.write_text("name: [" + ", ".join(["abcdefgh"] * 50_000) + "]\n")
    status, err = _run([cfg, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and "long.yaml: name: must be a string, got list ['abcdefgh'" in err
    assert max(len(line) for line in err.splitlines()) < 300
    cfg.write_text("".join(f"k{i}: 1\n" for i in range(300)))  # a problem per line, up to a point
    status, err = _run([cfg, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and len(err.splitlines()) == 102
    assert "... and 200 more" in err and "300 problem(s)" in err


# ---------------------------------------------------------------------------- 6. non-finite and absurd values
@pytest.mark.parametrize("override, key", [
    ("trajectory.duration_s=.inf", "trajectory.duration_s"),
    ("trajectory.frequency_hz=.inf", "trajectory.frequency_hz"),
    ("recording.raster_window_s=.inf", "recording.raster_window_s"),
    ("teaching.velocity_gain_s=.inf", "teaching.velocity_gain_s"),
    ("dt_ms=1e-300", "dt_ms"),
    ("trajectory.duration_s=1e7", "trajectory.duration_s"),
    ("pd.kp=.nan", "pd.kp"),
    ("trajectory.frequency_hz=1e6", "trajectory.frequency_hz"),
    ("plant.arm.rod_density_kg_m3=1e308", "plant.arm.rod_length_m"),
    ("seed=100000000000000000000", "seed"),
])
def test_6_non_finite_and_absurd_values_are_refused(tmp_path, capsys, override, key):
    src = f"--set {override}" if override.split("=")[0] == key else "ff_pd.yaml"  # the culprit (issue #41, 20)
    _refused([FF_PD, *S, "--set", override], capsys, f"{src}: {key}:", out=tmp_path / "runs")


def _float_fields(cls: type, prefix: str = ""):
    """Dotted keys of every float field below dataclass ``cls`` (not inside lists), with their metadata."""
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        hint = hints[f.name]
        if dataclasses.is_dataclass(hint):
            yield from _float_fields(hint, f"{prefix}{f.name}.")
        elif hint is float:
            yield f"{prefix}{f.name}", bool(f.metadata.get(ALLOW_INFINITE))


FLOAT_FIELDS = list(_float_fields(Config))


def test_6_every_float_field_is_finite_unless_it_says_otherwise():
    assert len(FLOAT_FIELDS) > 60
    allowed = {k for k, inf in FLOAT_FIELDS if inf}
    assert allowed == {"cerebellum.learning.drift_tolerance", "recording.max_memory_mb"}
    for key, inf in FLOAT_FIELDS:
        for value in (".nan", ".inf", "-.inf"):
            try:
                config_from_dict({}, "cfg.yaml", [f"{key}={value}"])
            except ConfigError as err:
                assert any(k == key for _, k, _ in err.problems), (key, value, err.problems)
            else:
                assert inf and value == ".inf", f"{key}={value} was accepted"


def test_6_memory_is_estimated_and_the_limit_can_be_raised():
    from experiments.config.memory import memory_parts

    # the largest part's key is named: the main job's rasters (6 MB); without them its series (43 kB
    # a second: 3.2 MB) over its network; and a network of ten times the granule cells
    for sets, key in (([], "recording.raster_window_s"), (["recording.raster_window_s=0"], "trajectory.duration_s"),
                      (["recording.raster_window_s=0", "cerebellum.sizes.gr=1000"], "cerebellum.sizes")):
        with pytest.raises(ConfigError) as err:
            load_config(FF_PD, ["recording.max_memory_mb=2", *sets])
        (problem,) = err.value.problems
        assert problem[1] == key and "raise recording.max_memory_mb" in problem[2]
    assert load_config(FF_PD, ["recording.max_memory_mb=20"]).recording.max_memory_mb == 20
    cfg = load_config(FF_PD, ["recording.trace_all_trials=true", "recording.max_memory_mb=.inf"])
    series = memory_parts(cfg)["series"]
    assert series[1] == "recording.trace_all_trials" and series[0] > 43 * 11 * 4000 * 4


# ---------------------------------------------------------------------------- 7. a truncated file on resume
@pytest.mark.parametrize("name", ["trace.npz", "weights.pt", "resume.pt", "metrics.json"])
def test_7_resume_with_a_truncated_file_exits_2_naming_it(finished_run, tmp_path, capsys, name):
    run_dir = _copy(finished_run, tmp_path)
    path = run_dir / name
    path.write_bytes(path.read_bytes()[:100])
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and f"{path}: cannot be read" in err


# ---------------------------------------------------------------------------- 8. --out and name
def _unwritable(tmp_path: Path) -> Path:
    """A directory in which this process cannot make a folder (even as root: /sys)."""
    if os.geteuid() != 0:
        d = tmp_path / "readonly"
        d.mkdir()
        d.chmod(0o555)
        return d
    try:
        os.mkdir("/sys/pam-cerebellum-test")
    except OSError:
        return Path("/sys")
    os.rmdir("/sys/pam-cerebellum-test")
    pytest.skip("no unwritable directory for root here")


@pytest.mark.parametrize("where", ["a-file", "under-a-file", "unwritable"])
def test_8_an_unusable_out_exits_2_in_run_and_sweep(tmp_path, capsys, where):
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    out = {"a-file": a_file, "under-a-file": a_file / "sub", "unwritable": _unwritable(tmp_path) / "runs"}[where]
    status, err = _run([FF_PD, *S, "--out", out], capsys)
    assert status == 2 and f"--out {out}: cannot create a run directory under it" in err
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"base: {FF_PD}\nseeds: [0]\nset: {{trajectory.duration_s: 0.3}}\n")
    assert sweep_cli.main([str(sweep), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"--out {out}: cannot create or write the sweep directory" in err and "Traceback" not in err


@pytest.mark.parametrize("name", ['"a\\0b"', "a" * 300, "../up", "with space"], ids=["NUL", "300", "dots", "space"])
def test_8_a_bad_name_exits_2_in_run_and_sweep(tmp_path, capsys, name):
    _refused([FF_PD, *S, "--set", f"name={name}"], capsys, "--set name=", ": name: must be", out=tmp_path / "runs")
    base = tmp_path / "base.yaml"
    base.write_text(f"name: {name}\n")
    for body, culprit in ((f"base: {FF_PD}\nseeds: [0]\nname: {name}\n", "s.yaml"),
                          ("base: base.yaml\nseeds: [0]\n", "base.yaml")):
        sweep = tmp_path / "s.yaml"
        sweep.write_text(body)
        assert sweep_cli.main([str(sweep), "--out", str(tmp_path / "runs")]) == 2
        err = capsys.readouterr().err
        assert f"{culprit}: name: must be" in err and "Traceback" not in err
        assert not (tmp_path / "runs").exists()


# ---------------------------------------------------------------------------- 9. an oversized network
def test_9_an_oversized_network_is_refused_before_allocation(tmp_path, capsys):
    args = [FF_PD, *S, "--set", "cerebellum.sizes.gr=100000000", "--set", "cerebellum.encoding.gr_grid=[10000, 10000]",
            "--set", "cerebellum.sizes.mf=40000"]
    _refused(args, capsys, "ff_pd.yaml: cerebellum.sizes: the run would need about", "recording.max_memory_mb",
             out=tmp_path / "runs")


# ---------------------------------------------------------------------------- 10. a sweep checks init_weights
def test_10_a_sweep_checks_init_weights_before_it_starts(tmp_path, capsys):
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"base: {FF_PD}\ngrid: {{pd.kp: [1.0e+6, 2.0e+6]}}\nseeds: [0]\n"
                     f"set: {{trajectory.duration_s: 0.3, cerebellum.init_weights: {tmp_path / 'none.pt'}}}\n")
    out = tmp_path / "runs"
    assert sweep_cli.main([str(sweep), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "s.yaml: cerebellum.init_weights:" in err and "file not found" in err and "(in 2 run(s)" in err
    assert not out.exists()


# ---------------------------------------------------------------------------- 11. analyze
def test_11_analyze_on_broken_runs_exits_2(finished_run, tmp_path, capsys):
    def analyze(run_dir):
        status = analyze_cli.main([str(run_dir)])
        err = capsys.readouterr().err
        assert "Traceback" not in err
        return status, err

    assert analyze(finished_run)[0] == 0
    truncated = _copy(finished_run, tmp_path / "t", status=None)
    (truncated / "trace.npz").write_bytes(b"PK\x03\x04 not a zip")
    status, err = analyze(truncated)
    assert status == 2 and "trace.npz: cannot be read" in err

    invalid = _copy(finished_run, tmp_path / "i", status=None)
    (invalid / "config.yaml").write_text((invalid / "config.yaml").read_text() + "colour: red\n")
    status, err = analyze(invalid)
    assert status == 2 and "config.yaml: colour: unknown key" in err

    fast = _copy(finished_run, tmp_path / "f", status=None)  # a reference of period zero ticks
    (fast / "config.yaml").write_text((fast / "config.yaml").read_text().replace("frequency_hz: 0.5", "frequency_hz: "
                                                                                                      "5000.0"))
    status, err = analyze(fast)
    assert status == 2 and "trajectory.frequency_hz: must be below half the tick rate" in err
    assert analyze(tmp_path / "nowhere")[0] == 2


# ---------------------------------------------------------------------------- 12. tune_pd
@pytest.mark.parametrize("args, expect", [
    (["--kp", "nan,1e6"], "argument --kp: gains must be finite numbers >= 0, got nan"),
    (["--kp=-1e6"], "argument --kp: gains must be finite numbers >= 0, got -1000000.0"),
    (["--kd", "inf"], "argument --kd: gains must be finite numbers >= 0, got inf"),
    (["--csv", "{tmp}"], "is a directory; give a file path"),
    (["--csv", "{tmp}/a_file/sub/grid.csv"], "a_file is not a folder"),
    (["--figure", "x.xyz"], "unknown figure format '.xyz'"),
], ids=["nan", "negative", "inf", "csv-dir", "csv-under-a-file", "figure-format"])
def test_12_tune_pd_refuses_bad_arguments(tmp_path, capsys, args, expect):
    (tmp_path / "a_file").write_text("")
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    try:
        status = tune_pd_cli.main([str(PD), "--set", "trajectory.duration_s=0.3", *args])
    except SystemExit as exited:  # argparse's own error: usage and exit status 2
        status = exited.code
    err = capsys.readouterr().err
    assert status == 2 and expect in err and "Traceback" not in err


def test_12_tune_pd_takes_a_tick_that_divides_the_trial_but_not_the_step(tmp_path, capsys):
    csv = tmp_path / "grid.csv"
    status = tune_pd_cli.main([str(PD), "--set", "dt_ms=0.7", "--set", "trajectory.duration_s=0.7",
                               "--kp", "2.5e6", "--kd", "2e4", "--csv", str(csv)])
    assert status == 0, capsys.readouterr().err
    assert len(csv.read_text().splitlines()) == 2


# ---------------------------------------------------------------------------- 13. init_weights out of range
@pytest.mark.parametrize("value", [-1e30, 11.0], ids=["negative", "above-w_max"])
def test_13_init_weights_outside_the_rule_bounds_are_refused(tmp_path, capsys, value):
    path = tmp_path / "w.pt"
    w = torch.full((100, 160), 1.0)
    w[3, 4] = value
    torch.save({"gr_pk_weights": w}, path)
    _refused([FF_PD, *S, "--set", f"cerebellum.init_weights={path}"], capsys,
             f"--set cerebellum.init_weights={path}: cerebellum.init_weights:", "must lie in [0, 10] mV",
             out=tmp_path / "runs")


# ---------------------------------------------------------------------------- 14. what a failure message says is kept
def test_14_a_failure_before_any_trace_does_not_claim_one(tmp_path, capsys, monkeypatch):
    from experiments.run import experiment

    def run_trial(*args, **kwargs):
        raise RuntimeError("a bug in the first trial")

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    out = tmp_path / "runs"
    status, err = _run([FF_PD, *S, "--out", out], capsys)
    assert status == 1 and "a bug in the first trial" in err
    run_dir = _only_run_dir(out)
    assert not (run_dir / "trace.npz").exists() and "trace.npz" not in err
    assert _metrics(run_dir)["status"] == "failed" and "metrics.json, status 'failed'" in err


def test_14_a_failure_while_building_claims_nothing(tmp_path, capsys, monkeypatch):
    from experiments.run import experiment

    def build_feedforward(cfg, load_init=True):
        raise MemoryError("cannot allocate the network")

    monkeypatch.setattr(experiment, "build_feedforward", build_feedforward)
    out = tmp_path / "runs"
    status, err = _run([FF_PD, *S, "--out", out], capsys)
    assert status == 1 and "building the experiment failed before its first trial: MemoryError" in err
    assert "Nothing was run" in err and "metrics.json" not in err
    run_dir = _only_run_dir(out)
    assert not (run_dir / "metrics.json").exists() and (run_dir / "error.txt").exists()
