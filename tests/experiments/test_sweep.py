"""The sweep command: local processes, identity with the single-run command, Dask, a killed sweep resumed."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from experiments.run import command as run_cli
from experiments.sweep import command as sweep_cli
from experiments.sweep import spec as sweep_spec
from helpers.sweeps import BASE, TINY_SET, metrics_of, read_csv, write_sweep

# ---------------------------------------------------------------------------------- real runs


@pytest.fixture(scope="module")
def local_sweep(tmp_path_factory):
    """A real two-run sweep on two local spawn workers: (sweep file, its sweep directory)."""
    folder = tmp_path_factory.mktemp("local")
    path = write_sweep(folder, "grid: {cerebellum.decoding.gain_pa_per_hz: [500, 2000]}\nseeds: [1]\n" + TINY_SET)
    assert sweep_cli.main([str(path), "--workers", "2", "--out", str(folder / "runs")]) == 0
    return path, folder / "runs" / "tiny"


@pytest.mark.slow  # a whole local sweep; test_sweep_exec and the hostile sweeps run its parts
def test_local_sweep_writes_every_run_and_the_summary(local_sweep):
    path, sweep_dir = local_sweep
    table = read_csv(sweep_dir / "summary.csv")
    assert [(r["cerebellum.decoding.gain_pa_per_hz"], r["seed"], r["status"]) for r in table] == [
        ("500", "1", "finished"), ("2000", "1", "finished")]
    for row in table:
        m = metrics_of(sweep_dir / row["run_dir"])
        assert m["status"] == "finished" and m["seed"] == 1
        assert float(row["pd_ff_rmse_deg"]) == m["summary"]["pd_ff_rmse_deg"]
        assert float(row["wall_s"]) == m["timing"]["wall_s"]
    assert (sweep_dir / "summary.png").stat().st_size > 0


@pytest.mark.slow  # (the local sweep above)
def test_a_sweep_run_equals_the_single_run_command(local_sweep, tmp_path, capsys):
    _, sweep_dir = local_sweep
    run_dir = sweep_dir / "cerebellum.decoding.gain_pa_per_hz=2000,seed=1"
    overrides = [line[len("# --set "):] for line in (run_dir / "config.yaml").read_text().splitlines()
                 if line.startswith("# --set ")]
    assert overrides == ["trajectory.duration_s=0.3", "phases.1.trials=1",
                         "cerebellum.decoding.gain_pa_per_hz=2000", "seed=1"]
    args = [str(BASE), "--out", str(tmp_path)]
    for o in overrides:
        args += ["--set", o]
    assert run_cli.main(args) == 0
    (single,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    a, b = metrics_of(run_dir), metrics_of(single)
    assert a["phases"] == b["phases"] and a["summary"] == b["summary"]


def _worker_facts():
    """Run on a Dask worker: its process id, and whether it has built a cerebellum (a run does).
    Sent by value (the worker cannot import this test module, which is not installed)."""
    import os
    import sys

    return os.getpid(), "cerebellum_snn.controller" in sys.modules


@pytest.mark.slow  # a Dask cluster's start-up; the local sweep's equality stays
def test_dask_local_cluster_gives_the_same_metrics(local_sweep, tmp_path):
    """A Dask cluster whose one worker is a separate process (processes=True): the runs are
    pickled to it and run there, as on a remote cluster. The sweep command is a subprocess with a
    time limit, so a worker that never answers fails the test instead of hanging it."""
    distributed = pytest.importorskip("distributed")
    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # _worker_facts goes by value
    path, local_dir = local_sweep
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, protocol="tcp",
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        before = client.run(_worker_facts)
        assert len(before) == 1
        ((worker_pid, imported_before),) = before.values()
        assert worker_pid != os.getpid() and not imported_before
        proc = subprocess.run([sys.executable, "-m", "experiments.sweep", str(path), "--scheduler",
                               cluster.scheduler_address, "--out", str(tmp_path)],
                              capture_output=True, text=True, timeout=240)
        ((pid_after, imported_after),) = client.run(_worker_facts).values()
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert pid_after == worker_pid and imported_after  # the runs went through that worker process
    remote = read_csv(tmp_path / "tiny" / "summary.csv")
    assert [r["status"] for r in remote] == ["finished", "finished"]
    for row in remote:
        a, b = metrics_of(local_dir / row["run_dir"]), metrics_of(tmp_path / "tiny" / row["run_dir"])
        assert a["phases"] == b["phases"] and a["summary"] == b["summary"]


@pytest.mark.slow  # test_hostile's SIGKILLed sweep covers a dead worker
def test_a_killed_sweep_resumes_and_finds_every_run_exactly_once(tmp_path):
    grid = "grid: {cerebellum.decoding.gain_pa_per_hz: [250, 500, 1000]}\nseeds: [0]\n"
    path = write_sweep(tmp_path, grid + TINY_SET)
    out = tmp_path / "runs"
    sweep_dir = out / "tiny"
    proc = subprocess.Popen([sys.executable, "-m", "experiments.sweep", str(path), "--workers", "1", "--out", str(out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    first = None
    killed_while_running = False
    try:
        deadline = time.monotonic() + 300  # a guard against a hang, not a timing
        while first is None and time.monotonic() < deadline and proc.poll() is None:
            for m in sweep_dir.glob("*/metrics.json"):
                try:
                    if json.loads(m.read_text())["status"] == "finished":
                        first = m
                except (OSError, ValueError):
                    pass
            time.sleep(0.05)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its worker: its own session
            killed_while_running = True
        proc.wait()
    assert first is not None, "no run finished before the deadline"
    stamp = first.stat().st_mtime_ns
    # the kill came before the sweep had finished: the process was still running, not every run
    # had finished, and the summary it last wrote (atomically, as each run ended) lists pending runs
    assert killed_while_running and proc.returncode == -signal.SIGKILL
    finished_at_kill = [m for m in sweep_dir.glob("*/metrics.json")
                        if json.loads(m.read_text())["status"] == "finished"]
    assert 1 <= len(finished_at_kill) < 3, finished_at_kill
    at_kill = read_csv(sweep_dir / "summary.csv")
    assert len(at_kill) == 3 and sum(r["status"] == "pending" for r in at_kill) >= 3 - len(finished_at_kill)

    assert sweep_cli.main([str(path), "--workers", "1", "--out", str(out)]) == 0
    table = read_csv(sweep_dir / "summary.csv")
    names = [r.name for r in sweep_spec.load_sweep(path).runs]
    assert [r["run_dir"] for r in table] == names
    assert all(r["status"] == "finished" for r in table)
    assert sorted(p.name for p in sweep_dir.iterdir() if p.is_dir()) == sorted(names)
    assert all(metrics_of(sweep_dir / n)["status"] == "finished" for n in names)
    assert first.stat().st_mtime_ns == stamp  # the run finished before the kill was not run again
