"""run_experiment: runtime faults, interruptions and resume; clear messages, nothing lost.

Configs are shortened (0.3-0.5 s trials, 1-3 trials per phase).
"""

import copy
import json
import math
import os
import platform
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch

import plant.system
from experiments.run.experiment import RunFailed
from experiments.run.rundir import LAST_TRIAL_KEY
from helpers.runs import REPO, _metrics, _only_run_dir, _run, _same_results, sigterm_after_first_training_trial


# ---------------------------------------------------------------------------- runtime faults
def _diverge_at(monkeypatch, tick_number: int):
    """Make the plant's state non-finite on its ``tick_number``-th tick (counted over the run)."""
    real = plant.system.tick_kernel
    count = {"n": 0}

    def tick_kernel(state, command_pa, p, dt, torque_n_m):
        count["n"] += 1
        if count["n"] == tick_number:
            state[plant.system.S_VELOCITY] = math.nan
            return False
        return real(state, command_pa, p, dt, torque_n_m)

    monkeypatch.setattr(plant.system, "tick_kernel", tick_kernel)


def test_diverging_plant_stops_with_phase_trial_time_and_state_and_keeps_what_finished(
        short_cfg, tmp_path, capsys, monkeypatch):
    # 300 ticks a trial: tick 300 (baseline) + 300 (train 1) + 123 -> train trial 2, t = 0.122 s
    _diverge_at(monkeypatch, 723)
    out = tmp_path / "runs"
    status, _, err = _run([short_cfg, "--out", out], capsys)
    assert status == 1
    assert "Traceback" not in err
    line = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(line) == 1  # one paragraph
    assert "phase 'train', trial 2 of 3, at t = 0.1220 s" in err
    assert "plant state stopped being finite" in err and "velocity_rad_s=nan" in err

    run_dir = _only_run_dir(out)
    metrics = json.loads((run_dir / "metrics.json").read_text())
    assert metrics["status"] == "failed"
    assert "phase 'train', trial 2 of 3" in metrics["error"]
    assert metrics["failed_at"] == {"phase": "train", "trial": 1, "time_s": pytest.approx(0.122)}
    assert len(metrics["phases"]["pd_baseline"]["rmse_deg"]) == 1
    assert len(metrics["phases"]["train"]["rmse_deg"]) == 1  # the finished trial only
    assert "test_ff" not in metrics["phases"]

    trace = np.load(run_dir / "trace.npz")
    assert len(trace["pd_baseline/0/time_s"]) == 300
    assert len(trace["train/1/time_s"]) == 123  # the failed trial up to its fault
    weights = torch.load(run_dir / "weights.pt", weights_only=True)
    assert set(weights) == {"initial", "pd_baseline", LAST_TRIAL_KEY}
    last = weights[LAST_TRIAL_KEY]["gr_pk_weights"]
    assert torch.isfinite(last).all()
    assert not torch.equal(last, weights["initial"]["gr_pk_weights"])  # one learning trial
    assert not list((run_dir / "figures").glob("*.png")) if (run_dir / "figures").exists() else True


def test_non_finite_cerebellum_command_is_a_fault(short_cfg, tmp_path, capsys, monkeypatch):
    from cerebellum_snn.controller import CerebellarController

    real = CerebellarController.step
    calls = {"n": 0}

    def step(self, desired, measured, teaching_error, feedback_pa):
        calls["n"] += 1
        u = real(self, desired, measured, teaching_error, feedback_pa)
        return math.inf if calls["n"] == 50 else u

    monkeypatch.setattr(CerebellarController, "step", step)
    out = tmp_path / "runs"
    status, _, err = _run([short_cfg, "--out", out], capsys)
    assert status == 1
    assert "phase 'train', trial 1 of 3, at t = 0.0490 s" in err
    assert "the feed-forward command is not finite (u_ff = inf Pa" in err and "angle_rad=" in err
    metrics = json.loads((_only_run_dir(out) / "metrics.json").read_text())
    assert metrics["status"] == "failed" and "u_ff = inf" in metrics["error"]
    assert len(metrics["phases"]["pd_baseline"]["rmse_deg"]) == 1


def test_a_failed_run_raises_run_failed_for_library_callers(short_cfg, tmp_path, monkeypatch):
    from experiments.config.loader import load_config
    from experiments.run.experiment import run_experiment

    _diverge_at(monkeypatch, 10)
    with pytest.raises(RunFailed, match="phase 'pd_baseline', trial 1 of 1, at t = 0.0090 s"):
        run_experiment(load_config(short_cfg, ["phases.1.trials=1"]), tmp_path, config_path="x")
    assert json.loads((tmp_path / "metrics.json").read_text())["status"] == "failed"


def test_recording_figures_off_is_the_same_run_without_its_figures(short_cfg, tmp_path, capsys):
    """``recording.figures: false`` (the short config's) draws none; drawn, the run's numbers and
    its other files are the same."""
    status, _, err = _run([short_cfg, "--out", tmp_path / "off"], capsys)
    assert status == 0, err
    status, _, err = _run([short_cfg, "--out", tmp_path / "on", "--set", "recording.figures=true"], capsys)
    assert status == 0, err
    off, on = _only_run_dir(tmp_path / "off"), _only_run_dir(tmp_path / "on")
    assert not (off / "figures").exists() or not any((off / "figures").iterdir())
    assert {p.name for p in (on / "figures").iterdir()} == {"tracking.png", "learning_curve.png", "raster.png",
                                                            "weights.png", "pressures_commands.png"}
    _same_results(_metrics(off), _metrics(on))
    assert sorted(p.name for p in off.iterdir()) == sorted(p.name for p in on.iterdir() if p.name != "figures")


# ---------------------------------------------------------------------------- interruption
@pytest.mark.slow  # the in-process SIGINT and the per-learner resumes cover it
def test_sigterm_then_resume_gives_the_uninterrupted_metrics(short_cfg, tmp_path, capsys):
    # the interrupted run, in its own process: SIGTERM once a learning trial has finished
    out = tmp_path / "killed"
    returncode, stderr, run_dir = sigterm_after_first_training_trial(
        [short_cfg, "--set", "trajectory.duration_s=0.5"], out)
    assert run_dir is not None, f"the run ended before it could be interrupted: {stderr}"
    assert returncode == 128 + signal.SIGTERM, stderr
    assert "Traceback" not in stderr and "--resume" in stderr
    stopped = _metrics(run_dir)
    assert stopped["status"] == "interrupted"
    n_train = len(stopped["phases"]["train"]["rmse_deg"])
    assert 1 <= n_train < 3 and "test_ff" not in stopped["phases"]
    weights = torch.load(run_dir / "weights.pt", weights_only=True)
    assert LAST_TRIAL_KEY in weights and "pd_baseline" in weights

    # resume it, in this process
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    resumed = _metrics(run_dir)
    assert resumed["status"] == "finished" and "error" not in resumed
    weights = torch.load(run_dir / "weights.pt", weights_only=True)
    assert set(weights) == {"initial", "pd_baseline", "train", "test_pd_ff", "test_ff"}

    # the same seed, uninterrupted
    ref_out = tmp_path / "ref"
    status, _, _ = _run([short_cfg, "--out", ref_out, "--set", "trajectory.duration_s=0.5"], capsys)
    assert status == 0
    ref_dir = _only_run_dir(ref_out)
    _same_results(resumed, _metrics(ref_dir))
    ref_w = torch.load(ref_dir / "weights.pt", weights_only=True)
    assert torch.equal(ref_w["test_ff"]["gr_pk_weights"], weights["test_ff"]["gr_pk_weights"])
    ref_t, t = np.load(ref_dir / "trace.npz"), np.load(run_dir / "trace.npz")
    assert set(ref_t.files) == set(t.files)
    for key in ref_t.files:
        np.testing.assert_array_equal(ref_t[key], t[key])

    # and a finished run is not resumed again
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and "already finished" in err


def test_saved_states_keep_a_tensor_once_and_every_value(short_cfg, tmp_path, capsys):
    """weights.pt keeps one state per phase; a phase with learning off holds the weights of the
    phase before it, and those (and the fixed connection weights of every state) are stored once."""
    import io

    status, _, err = _run([short_cfg, "--out", tmp_path, "--set", "trajectory.duration_s=0.3"], capsys)
    assert status == 0, err
    path = _only_run_dir(tmp_path) / "weights.pt"
    w = torch.load(path, weights_only=True)
    assert list(w) == ["initial", "pd_baseline", "train", "test_pd_ff", "test_ff"]
    g = {name: state["gr_pk_weights"] for name, state in w.items()}
    # the values: learning changed the weights in train only
    assert not torch.equal(g["initial"], g["train"])
    for name, before in (("pd_baseline", "initial"), ("test_pd_ff", "train"), ("test_ff", "train")):
        assert torch.equal(g[name], g[before]), name
    # stored once: the same storage after loading, and the network's copy of the learned weights too
    ptr = {name: t.untyped_storage().data_ptr() for name, t in g.items()}
    assert ptr["test_ff"] == ptr["test_pd_ff"] == ptr["train"] != ptr["initial"] == ptr["pd_baseline"]
    net = [k for k, v in w["train"]["network"].items() if v.shape == g["train"].shape and torch.equal(v, g["train"])]
    assert net and w["train"]["network"][net[0]].untyped_storage().data_ptr() == ptr["train"]
    # against every tensor saved on its own: the file is a fraction of it
    each = io.BytesIO()
    torch.save(_cloned(w), each)
    assert path.stat().st_size < 0.5 * each.getbuffer().nbytes
    # the resume point holds the learned weights once too, and the same values as the last state
    resume = torch.load(_only_run_dir(tmp_path) / "resume.pt", weights_only=True)["learner"]
    assert torch.equal(resume["gr_pk_weights"], g["test_ff"])
    twin = [v for v in resume["network"].values() if v.shape == g["train"].shape and torch.equal(v, g["train"])]
    assert twin and twin[0].untyped_storage().data_ptr() == resume["gr_pk_weights"].untyped_storage().data_ptr()


def test_the_memory_estimate_holds_the_saved_states_and_a_learned_tensor_per_learning_phase(short_cfg, tmp_path,
                                                                                            capsys):
    """experiments.config.memory against what a run wrote: its estimate of the learner's part covers the
    saved states held and serialised twice while written, and the learner's state after the last
    trial beside a new one; a phase with learning off adds less than one GR->PK tensor to it, a
    phase that learns at least one."""
    import yaml

    from experiments.config.loader import config_from_dict, load_config
    from experiments.config.memory import fix_mmap_threshold, memory_parts
    from helpers.runs import SHORT

    # ten grid copies: a GR->PK tensor (640 kB) larger than three states' neurons and traces
    sets = ["cerebellum.sizes.gr=1000"]
    status, _, err = _run([short_cfg, "--out", tmp_path, *(x for s in sets for x in ("--set", s))], capsys)
    assert status == 0, err
    run_dir = _only_run_dir(tmp_path)
    saved, resume = ((run_dir / name).stat().st_size for name in ("weights.pt", "resume.pt"))
    estimate = memory_parts(load_config(short_cfg, sets))["cerebellum"][0]
    assert estimate >= 3 * saved + 2 * resume

    data = yaml.safe_load(SHORT)
    sz = load_config(short_cfg, sets).cerebellum.sizes
    learned = 4 * sz.gr * sz.pk  # one float32 GR->PK tensor
    for learning, bound in ((False, lambda more: more - estimate < 20 * learned),
                            (True, lambda more: more - estimate >= 20 * learned)):
        more = copy.deepcopy(data)
        more["phases"] += [{"name": f"extra_{i}", "controller": "pd+ff", "learning": learning, "trials": 1}
                           for i in range(20)]
        assert bound(memory_parts(config_from_dict(more, "more.yaml", sets))["cerebellum"][0]), learning
    # the allocator setting run_experiment makes: taken where there is glibc, skipped elsewhere
    assert fix_mmap_threshold() == (platform.libc_ver()[0] == "glibc")


def _cloned(state):
    if isinstance(state, dict):
        return {k: _cloned(v) for k, v in state.items()}
    if isinstance(state, (list, tuple)):
        return type(state)(_cloned(v) for v in state)
    return state.clone() if isinstance(state, torch.Tensor) else state


def test_sigint_in_process_then_resume_after_a_fault_and_a_kill(short_cfg, tmp_path, capsys, monkeypatch):
    """SIGINT between trials (handled in this process), a resume that dies of a fault, and a last
    resume: the final numbers are those of one uninterrupted run."""
    from experiments.run import experiment

    real = experiment.run_trial
    calls = {"n": 0}

    def run_trial(cfg, phase, arm, pd, cerebellum, trial=0):
        calls["n"] += 1
        if calls["n"] == 3:  # during train trial 2: Ctrl-C
            os.kill(os.getpid(), signal.SIGINT)
        return real(cfg, phase, arm, pd, cerebellum, trial=trial)

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    out = tmp_path / "runs"
    status, _, err = _run([short_cfg, "--out", out], capsys)
    assert status == 130, err
    run_dir = _only_run_dir(out)
    assert _metrics(run_dir)["status"] == "interrupted"
    assert len(_metrics(run_dir)["phases"]["train"]["rmse_deg"]) == 1

    monkeypatch.setattr(experiment, "run_trial", real)
    _diverge_at(monkeypatch, 100)  # the resumed run fails in train trial 2, not the phase's last
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 1 and "phase 'train', trial 2 of 3" in err
    assert _metrics(run_dir)["status"] == "failed"
    assert "train/1/time_s" in np.load(run_dir / "trace.npz").files  # the partial series
    monkeypatch.undo()

    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    status, _, _ = _run([short_cfg, "--out", tmp_path / "ref"], capsys)
    _same_results(_metrics(run_dir), _metrics(_only_run_dir(tmp_path / "ref")))
    assert set(np.load(run_dir / "trace.npz").files) == set(
        np.load(_only_run_dir(tmp_path / "ref") / "trace.npz").files
    )


def test_resume_refuses_a_changed_config(short_cfg, tmp_path, capsys, monkeypatch):
    from experiments.run import experiment

    real = experiment.run_trial

    def run_trial(cfg, phase, arm, pd, cerebellum, trial=0):
        if phase.name == "train":
            raise KeyboardInterrupt
        return real(cfg, phase, arm, pd, cerebellum, trial=trial)

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    out = tmp_path / "runs"
    assert _run([short_cfg, "--out", out, "--set", "phases.1.trials=1"], capsys)[0] == 130
    run_dir = _only_run_dir(out)
    text = (run_dir / "config.yaml").read_text().replace("seed: 3", "seed: 4")
    (run_dir / "config.yaml").write_text(text)
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 2 and "different config" in err


@pytest.mark.slow
def test_sigkill_then_resume_gives_the_uninterrupted_metrics(short_cfg, tmp_path, capsys):
    """No handler runs on SIGKILL: the per-trial resume.pt alone must carry the run on."""
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "experiments.run", str(short_cfg), "--out", str(out)],
                            cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300  # a guard against a hang: a cold compile on a loaded machine takes minutes
    while time.monotonic() < deadline and proc.poll() is None:
        found = list(out.glob("*/metrics.json")) if out.exists() else []
        if found and len(json.loads(found[0].read_text())["phases"].get("train", {}).get("rmse_deg", [])) >= 1:
            proc.kill()
            break
        time.sleep(0.01)
    proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    run_dir = _only_run_dir(out)
    assert _metrics(run_dir)["status"] == "running"
    assert _run(["--resume", run_dir], capsys)[0] == 0
    assert _run([short_cfg, "--out", tmp_path / "ref"], capsys)[0] == 0
    _same_results(_metrics(run_dir), _metrics(_only_run_dir(tmp_path / "ref")))


def test_pd_only_run_with_every_trace_resumes_without_torch_state(tmp_path, capsys, monkeypatch):
    from experiments.run import experiment

    cfg = tmp_path / "pd.yaml"
    cfg.write_text("name: pdonly\ntrajectory: {duration_s: 0.3}\nrecording: {trace_all_trials: true}\n"
                   "phases:\n  - {name: a, controller: pd, trials: 2}\n  - {name: b, controller: pd, trials: 2}\n")
    real = experiment.run_trial
    calls = {"n": 0}

    def run_trial(cfg, phase, arm, pd, cerebellum, trial=0):
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt
        return real(cfg, phase, arm, pd, cerebellum, trial=trial)

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    assert _run([cfg, "--out", tmp_path / "runs"], capsys)[0] == 130
    run_dir = _only_run_dir(tmp_path / "runs")
    assert (run_dir / "resume.json").exists() and not (run_dir / "weights.pt").exists()
    m = _metrics(run_dir)
    assert m["status"] == "interrupted" and "during phase 'b', trial 2 of 2" in m["error"]
    assert {k.rsplit("/", 1)[0] for k in np.load(run_dir / "trace.npz").files} == {"a/0", "a/1", "b/0"}
    monkeypatch.undo()
    assert _run(["--resume", run_dir], capsys)[0] == 0
    assert _run([cfg, "--out", tmp_path / "ref"], capsys)[0] == 0
    ref = _only_run_dir(tmp_path / "ref")
    _same_results(_metrics(run_dir), _metrics(ref))
    a, b = np.load(run_dir / "trace.npz"), np.load(ref / "trace.npz")
    assert sorted(a.files) == sorted(b.files) and len(a.files) == 4 * 11
    for key in a.files:
        np.testing.assert_array_equal(a[key], b[key])


# ---------------------------------------------------------------------------- a phase's own world
def test_a_phase_runs_on_its_own_reference_and_plant(tmp_path):
    """A phase with a payload and a faster sine: its desired angle is that sine (the formula), and
    its PD-alone RMSE is that of a whole run made with the same world at the top level."""
    from experiments.config.loader import config_from_dict
    from experiments.run.experiment import run_experiment

    base = {"trajectory": {"amplitude_deg": 20.0, "frequency_hz": 1.0, "duration_s": 0.5}}
    phased = {**base, "phases": [
        {"name": "nominal", "controller": "pd"},
        {"name": "loaded", "controller": "pd", "trajectory": {"frequency_hz": 1.5},
         "plant": {"arm": {"payload_mass_kg": 0.12}}},
    ]}
    cfg = config_from_dict(phased, "phased")
    m = run_experiment(cfg, tmp_path / "a", "phased")
    traces = np.load(tmp_path / "a" / "trace.npz")
    t = traces["loaded/0/time_s"].astype(np.float64)
    expected = 20.0 * np.sin(2 * np.pi * 1.5 * t)
    np.testing.assert_allclose(traces["loaded/0/desired_deg"], expected, atol=1e-4)
    alone = config_from_dict({"trajectory": {"amplitude_deg": 20.0, "frequency_hz": 1.5, "duration_s": 0.5},
                              "plant": {"arm": {"payload_mass_kg": 0.12}},
                              "phases": [{"name": "loaded", "controller": "pd"}]}, "alone")
    ref = run_experiment(alone, tmp_path / "b", "alone")
    assert m["phases"]["loaded"]["rmse_deg"] == ref["phases"]["loaded"]["rmse_deg"]
    assert m["phases"]["nominal"]["rmse_deg"] != m["phases"]["loaded"]["rmse_deg"]
    assert m["timing"]["simulated_s"] == pytest.approx(1.0)
    # the periodic metrics: PD alone lags the sine and falls short of its amplitude (docs/model.md 1.10)
    lag, ratio = m["phases"]["loaded"]["phase_lag_ms"][0], m["phases"]["loaded"]["amplitude_ratio"][0]
    assert 0 < lag < 200 and 0.3 < ratio < 1.0


def test_each_phase_tells_the_learner_its_context(tmp_path):
    """An adaptive filter of two labels: the phase of label 1 learns into row 1 alone, so the
    labels' weight rows are those of two one-label runs, each given only its own phase."""
    from experiments.config.loader import config_from_dict
    from experiments.run.experiment import run_experiment

    def cfg(contexts, phases):
        return config_from_dict({"feedforward": "adaptive_filter", "context_signal": contexts > 1,
                                 "trajectory": {"amplitude_deg": 20.0, "frequency_hz": 1.0, "duration_s": 0.5},
                                 "phases": phases}, "ctx")
    a = {"name": "a", "controller": "pd+ff", "learning": True, "trials": 2}
    b = {"name": "b", "controller": "pd+ff", "learning": True, "trials": 1, "context": 1,
         "plant": {"arm": {"payload_mass_kg": 0.1}}}
    both = run_experiment(cfg(2, [a, b]), tmp_path / "both", "ctx")
    only_a = run_experiment(cfg(1, [a]), tmp_path / "a", "ctx")
    only_b = run_experiment(cfg(1, [{**b, "context": 0}]), tmp_path / "b", "ctx")
    assert both["phases"]["b"]["rmse_deg"] == only_b["phases"]["b"]["rmse_deg"]
    assert both["phases"]["a"]["rmse_deg"] == only_a["phases"]["a"]["rmse_deg"]
    from experiments.run.rundir import RunDir

    def weights(name, phase):
        return np.asarray(RunDir(tmp_path / name).read_weights()[phase]["weights_pa"])
    bank = weights("both", "b")
    assert bank.shape[0] == 2
    np.testing.assert_array_equal(bank[0], weights("a", "a"))
    np.testing.assert_array_equal(bank[1], weights("b", "b"))
    assert np.abs(bank[1]).max() > 0


def test_the_undisturbed_twin_is_undone_exactly(tmp_path, monkeypatch):
    """A disturbed trial's twin runs first from the same learner state, which is then put back:
    the SNN's disturbed trials (learning on, so every random stream and weight counts) give the
    same RMSEs as when no twin runs at all."""
    from experiments.config.loader import config_from_dict
    from experiments.run import experiment
    from experiments.run.experiment import run_experiment

    load = {"kind": "step", "torque_n_m": 1.0, "start_s": 0.0}
    cfg = config_from_dict({
        "trajectory": {"amplitude_deg": 20.0, "frequency_hz": 1.0, "duration_s": 0.5},
        "cerebellum": {"noise": {"pk_sigma_mv": 2.0, "dcn_sigma_mv": 2.0}},
        "phases": [{"name": "train", "controller": "pd+ff", "learning": True, "trials": 2},
                   {"name": "load", "controller": "pd+ff", "learning": True, "trials": 2, "disturbance": load}]},
        "twin")
    with_twin = run_experiment(cfg, tmp_path / "with", "twin")
    monkeypatch.setattr(experiment, "_undisturbed_twin", lambda *args: None)
    without = run_experiment(cfg, tmp_path / "without", "twin")
    assert with_twin["phases"]["load"]["rmse_deg"] == without["phases"]["load"]["rmse_deg"]
    assert "peak_deviation_deg" in with_twin["phases"]["load"] and "peak_deviation_deg" not in without["phases"]["load"]
