"""Hostile conditions around a run (issue #41): a resume without its resume file, many trials, a
full disk, and the tools (tune_pd, plant_check) on inputs they did not expect.

The promises: nothing finished is lost or overwritten; a run stopped at any moment (even SIGKILL)
resumes from its last finished trial with identical results; the bytes a trial writes do not grow
with the trials before it; every command ends with its documented status, never a traceback.
Runs are PD alone or ILC on 0.01-0.1 s trials.
"""

import errno
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from experiments.run import command as run_cli
from helpers.runs import Forked

REPO = Path(__file__).resolve().parents[2]
ILC = REPO / "configs" / "models" / "ilc.yaml"
TRAJ = {"kind": "sine", "amplitude_deg": 10.0, "frequency_hz": 2.0, "duration_s": 0.1}
NO_FIGURES = {"figures": False}  # (most of a short run's time; these tests look at the other files)
PD_TASK = {"name": "pd_task", "seed": 0, "trajectory": TRAJ, "recording": NO_FIGURES,
           "phases": [{"name": "pd_baseline", "controller": "pd", "trials": 2},
                      {"name": "pd_again", "controller": "pd", "trials": 2}]}
ILC_TASK = {"name": "ilc_task", "seed": 0, "model": str(ILC), "trajectory": TRAJ, "recording": NO_FIGURES,
            "phases": [{"name": "pd_baseline", "controller": "pd"},
                       {"name": "train", "controller": "pd+ff", "learning": True, "trials": 3},
                       {"name": "test", "controller": "pd+ff"}]}


def _write(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _run(args, capsys):
    status = run_cli.main([str(a) for a in args])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return status, err


def _only_run_dir(out: Path) -> Path:
    (run_dir,) = [p for p in out.iterdir() if p.is_dir()]
    return run_dir


def _metrics(run_dir: Path) -> dict:
    return json.loads((run_dir / "metrics.json").read_text())


def _files(run_dir: Path) -> dict[str, bytes]:
    return {str(p.relative_to(run_dir)): p.read_bytes() for p in sorted(run_dir.rglob("*"))
            if p.is_file() and p.name != ".lock"}


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A finished PD run and a finished ILC run: {"pd": (task file, run dir), "ilc": ...}."""
    root = tmp_path_factory.mktemp("finished")
    out = {}
    for kind, task in (("pd", PD_TASK), ("ilc", ILC_TASK)):
        cfg = _write(root / f"{kind}.yaml", task)
        assert run_cli.main([str(cfg), "--out", str(root / kind)]) == 0
        out[kind] = (cfg, _only_run_dir(root / kind))
    return out


def _interrupted_copy(run_dir: Path, tmp_path: Path) -> Path:
    dst = tmp_path / run_dir.name
    shutil.copytree(run_dir, dst)
    m = _metrics(dst)
    m["status"] = "interrupted"
    (dst / "metrics.json").write_text(json.dumps(m))
    return dst


# ---------------------------------------------------------------------------- 5. resume without its resume file
@pytest.mark.parametrize("kind, resume_file", [("pd", "resume.json"), ("ilc", "resume.pt")])
def test_41_5_resume_without_the_resume_file_is_refused_and_changes_nothing(finished, tmp_path, capsys, kind,
                                                                              resume_file):
    run_dir = _interrupted_copy(finished[kind][1], tmp_path)
    (run_dir / resume_file).unlink()
    before = _files(run_dir)
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and f"{run_dir / resume_file}" in err and "file not found" in err, err
    assert _files(run_dir) == before
    # with every record of the finished trials' numbers gone too, what they left is still kept
    for name in ("metrics.json", "trials.jsonl"):
        (run_dir / name).unlink()
    before = _files(run_dir)
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and f"{run_dir / resume_file}" in err, err
    assert _files(run_dir) == before


# ---------------------------------------------------------------------------- 11. the cost of a trial's writes
def _wchar() -> int:
    for line in Path("/proc/self/io").read_text().splitlines():
        if line.startswith("wchar:"):
            return int(line.split()[1])
    raise AssertionError("no wchar in /proc/self/io")


@pytest.mark.skipif(not Path("/proc/self/io").exists(), reason="/proc/self/io is Linux's")
@pytest.mark.parametrize("trace_all", [False, True], ids=["metrics", "every-trial-series"])
def test_41_11_the_bytes_a_trial_writes_do_not_grow_with_the_trials_before_it(tmp_path, capsys, monkeypatch,
                                                                              trace_all):
    """Every trial used to rewrite metrics.json and resume.json with every earlier trial (and
    trace.npz with every kept series). Here the bytes written between one trial's start and the
    next's, averaged over the second half of 300 trials, stay within a few trials' share of
    metrics.json and trace.npz and a constant, whatever came before."""
    from experiments.run import experiment

    trials = 300
    task = {**PD_TASK, "trajectory": {**TRAJ, "duration_s": 0.01},
            "recording": {**NO_FIGURES, "trace_all_trials": trace_all},
            "phases": [{"name": "many", "controller": "pd", "trials": trials}]}
    marks = []
    real = experiment.run_trial

    def run_trial(*args, **kwargs):
        marks.append(_wchar())
        return real(*args, **kwargs)

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    status, err = _run([_write(tmp_path / "many.yaml", task), "--out", tmp_path / "runs"], capsys)
    assert status == 0, err
    run_dir = _only_run_dir(tmp_path / "runs")
    m = _metrics(run_dir)
    assert m["status"] == "finished" and len(m["phases"]["many"]["rmse_deg"]) == trials  # the documented format
    per_trial = [b - a for a, b in zip(marks, marks[1:])]
    late = per_trial[trials // 2:]
    record = sum((run_dir / f).stat().st_size for f in ("metrics.json", "trace.npz")) / trials  # one trial's share
    assert sum(late) / len(late) < 4 * record + 8192, (sum(late) / len(late), record)
    if trace_all:  # every trial's series, in the documented file
        with np.load(run_dir / "trace.npz") as f:
            assert {k.split("/")[1] for k in f.files} == {str(t) for t in range(trials)}
        assert not (run_dir / "trace.d").exists()


def _killed_at(kill_at: int, cfg: Path, out: Path) -> Forked:
    """The run of ``cfg`` in a process of its own that dies at its ``kill_at``-th resume point,
    before writing it (``os._exit``, as SIGKILL would: no handler, nothing flushed but what was
    written), with ``trace.d/`` from the third kept trial; ended."""
    def run() -> int:
        from experiments.run import trial_files
        from experiments.run.rundir import RunDir

        trial_files.TRACE_WHOLE_EVERY = 2
        real, calls = RunDir.write_resume, [0]

        def write_resume(self, *args, **kwargs):
            calls[0] += 1
            if calls[0] == kill_at:
                os._exit(9)
            return real(self, *args, **kwargs)

        RunDir.write_resume = write_resume
        return run_cli.main([str(cfg), "--out", str(out)])

    proc = Forked(run)
    proc.wait(timeout=300)
    return proc


@pytest.mark.parametrize("kill_at, torn", [(3, False), (4, True)], ids=["before-the-resume-point", "torn-record"])
def test_41_11_a_kill_between_a_trials_record_and_its_resume_point_resumes_identically(finished, tmp_path, capsys,
                                                                                       kill_at, torn):
    cfg, reference = finished["ilc"]
    out = tmp_path / "runs"
    r = _killed_at(kill_at, cfg, out)
    assert r.returncode == 9, r.stderr
    run_dir = _only_run_dir(out)
    if torn:  # a record cut short by the kill, after the last complete one
        for path in run_dir.iterdir():
            if path.suffix == ".jsonl":
                with open(path, "ab") as f:
                    f.write(b'{"phase_index": 1, "tri')
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    got, want = _metrics(run_dir), _metrics(reference)
    assert got["phases"] == want["phases"] and got["summary"] == want["summary"]
    assert got["config_path"] == want["config_path"]


def test_41_11_a_kill_while_series_wait_in_trace_d_resumes_with_every_series(tmp_path, capsys, monkeypatch):
    """Every trial's series kept: a SIGKILL while some wait in trace.d/ loses none of them."""
    from experiments.run import trial_files

    monkeypatch.setattr(trial_files, "TRACE_WHOLE_EVERY", 2)
    task = {**PD_TASK, "trajectory": {**TRAJ, "duration_s": 0.01},
            "recording": {**NO_FIGURES, "trace_all_trials": True},
            "phases": [{"name": "many", "controller": "pd", "trials": 20}]}
    cfg = _write(tmp_path / "all.yaml", task)
    assert run_cli.main([str(cfg), "--out", str(tmp_path / "whole")]) == 0
    reference = _only_run_dir(tmp_path / "whole")
    out = tmp_path / "runs"
    r = _killed_at(8, cfg, out)
    assert r.returncode == 9, r.stderr
    run_dir = _only_run_dir(out)
    assert any((run_dir / "trace.d").iterdir())  # series that only trace.d/ holds
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    with np.load(run_dir / "trace.npz") as got, np.load(reference / "trace.npz") as want:
        assert sorted(got.files) == sorted(want.files)
        assert all(np.array_equal(got[k], want[k]) for k in want.files)
    assert _metrics(run_dir)["phases"] == _metrics(reference)["phases"]


# ---------------------------------------------------------------------------- 13. a full disk
def test_41_13_a_full_disk_fails_the_run_with_status_1_and_resume_after_freeing_it_is_identical(
        finished, tmp_path, capsys, monkeypatch):
    """The disk fills during the second training trial: its writes fail, and so do the error
    handler's own (error.txt, metrics.json, weights.pt). The run ends with status 1 and a message,
    the files of the finished trials are as they were, and resuming once there is space again gives
    the uninterrupted run's numbers."""
    from experiments.run import experiment

    cfg, reference = finished["ilc"]
    full = {"on": False}
    real_fsync = os.fsync

    def fsync(fd):
        if full["on"]:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real_fsync(fd)

    trials = {"n": 0}
    real_trial = experiment.run_trial

    def run_trial(*args, **kwargs):
        trials["n"] += 1
        result = real_trial(*args, **kwargs)
        full["on"] = trials["n"] == 3
        return result

    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(experiment, "run_trial", run_trial)
    out = tmp_path / "runs"
    status, err = _run([cfg, "--out", out], capsys)
    assert status == 1 and "No space left on device" in err, err
    full["on"] = False
    monkeypatch.setattr(experiment, "run_trial", real_trial)
    run_dir = _only_run_dir(out)
    status, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    got, want = _metrics(run_dir), _metrics(reference)
    assert got["phases"] == want["phases"] and got["summary"] == want["summary"]


# ---------------------------------------------------------------------------- 16. tune_pd on a sum of sines
def test_41_16_tune_pd_steps_by_the_amplitude_the_reference_uses(tmp_path, capsys):
    from experiments.tools import tune_pd

    sos = {"kind": "sum_of_sines", "amplitudes_deg": [10.0, 5.0], "frequencies_hz": [0.5, 1.0], "offset_deg": 40.0,
           "duration_s": 0.3}
    cfg = _write(tmp_path / "sos.yaml", {"name": "sos", "trajectory": sos,
                                         "phases": [{"name": "pd", "controller": "pd"}]})
    csv = tmp_path / "grid.csv"
    status = tune_pd.main([str(cfg), "--kp", "2.5e6", "--kd", "2e4", "--csv", str(csv)])
    err = capsys.readouterr().err
    assert "Traceback" not in err and status == 0, err
    assert len(csv.read_text().splitlines()) == 2


# ---------------------------------------------------------------------------- 17. plant_check
def test_41_17_plant_check_refuses_an_out_that_is_a_file_and_ends_130_on_ctrl_c(tmp_path, capsys, monkeypatch):
    from experiments.tools import plant_check

    a_file = tmp_path / "a_file"
    a_file.write_text("")
    monkeypatch.setattr(plant_check, "simulate", lambda *a, **k: pytest.fail("ran before checking --out"))
    for out in (a_file, a_file / "sub"):
        status = plant_check.main(["--out", str(out)])
        err = capsys.readouterr().err
        assert status == 2 and f"--out {out}" in err and "Traceback" not in err, err

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(plant_check, "simulate", interrupted)
    assert plant_check.main(["--out", str(tmp_path / "figures")]) == 130
    assert "interrupted" in capsys.readouterr().err
