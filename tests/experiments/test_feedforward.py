"""The feed-forward learners behind one interface: built from the config, run, stopped, resumed.

Every learner (the SNN, the adaptive filter, ILC) goes through the same loop, runner and resume:
a run stopped by SIGTERM (in its own process) or SIGINT (in this one) and resumed gives the
metrics and traces of the uninterrupted run exactly; bad values in a learner's block are
refused with exit 2 naming the key.
"""

import json
import math
import os
import signal
from pathlib import Path

import numpy as np
import pytest
import torch

from experiments.config.loader import config_from_dict, load_config
from experiments.run.feedforward import build_feedforward, load_init_weights
from experiments.run.rundir import LAST_TRIAL_KEY
from helpers.runs import _only_run_dir, _run, sigterm_after_first_training_trial

REPO = Path(__file__).resolve().parents[2]

SHORT = """\
name: short_{ff}
seed: 3
trajectory: {{kind: sine, amplitude_deg: 20.0, frequency_hz: 1.0, duration_s: 0.5}}
pd: {{kp: 2.5e+6, kd: 2.0e+4}}
teaching: {{signal: pd_output, pd_output_scale_pa: 1.0e+4}}
feedforward: {ff}
recording: {{raster_window_s: 0.1, figures: false}}
phases:
  - {{name: pd_baseline, controller: pd,    learning: false, trials: 1}}
  - {{name: train,       controller: pd+ff, learning: true,  trials: 4}}
  - {{name: test_pd_ff,  controller: pd+ff, learning: false, trials: 1}}
  - {{name: test_ff,     controller: ff,    learning: false, trials: 1}}
"""
LEARNERS = ("snn", "adaptive_filter", "ilc")
INTERFACE = ("reset", "start_trial", "step", "end_trial", "state_dict", "load_state_dict", "weights",
             "state_summary")


def _config_file(tmp_path: Path, ff: str) -> Path:
    path = tmp_path / f"short_{ff}.yaml"
    path.write_text(SHORT.format(ff=ff))
    return path


def _metrics(run_dir: Path) -> dict:
    return json.loads((run_dir / "metrics.json").read_text())


def _only_dir(out: Path) -> Path:
    (d,) = [p for p in out.iterdir() if p.is_dir()]
    return d


def _same_run(a: Path, b: Path) -> None:
    ma, mb = _metrics(a), _metrics(b)
    assert ma["phases"] == mb["phases"] and ma["summary"] == mb["summary"]
    ta, tb = np.load(a / "trace.npz"), np.load(b / "trace.npz")
    assert set(ta.files) == set(tb.files)
    for key in ta.files:
        np.testing.assert_array_equal(ta[key], tb[key], err_msg=key)


@pytest.mark.parametrize("ff", LEARNERS)
def test_the_config_chooses_the_learner_and_each_has_the_interface(ff, tmp_path):
    from baselines import AdaptiveFilter, IterativeLearningController
    from cerebellum_snn.controller import CerebellarController

    cfg = load_config(_config_file(tmp_path, ff))
    learner = build_feedforward(cfg).learner
    expected = {"snn": CerebellarController, "adaptive_filter": AdaptiveFilter, "ilc": IterativeLearningController}[ff]
    assert type(learner) is expected
    for name in INTERFACE:
        assert callable(getattr(learner, name)), name
    learner.learning = True
    assert learner.learning is True
    assert isinstance(learner.last_spikes, dict)
    assert (learner.last_spikes != {}) == (ff == "snn")  # only the SNN spikes


def test_no_learner_for_a_pd_only_config():
    cfg = config_from_dict({"phases": [{"name": "pd", "controller": "pd"}]}, "inline")
    assert build_feedforward(cfg) is None


@pytest.mark.parametrize("ff", [pytest.param("adaptive_filter", marks=pytest.mark.slow), "ilc"])
def test_sigterm_then_resume_is_exact(ff, tmp_path, capsys):
    config = _config_file(tmp_path, ff)
    returncode, stderr, run_dir = sigterm_after_first_training_trial([config], tmp_path / "killed", poll_s=0.005)
    if run_dir is None:  # pragma: no cover - the machine was too fast to catch a trial boundary
        pytest.skip(f"the run ended before it could be interrupted: {stderr}")
    assert returncode == 128 + signal.SIGTERM, stderr
    assert "Traceback" not in stderr
    stopped = _metrics(run_dir)
    assert stopped["status"] == "interrupted" and "test_ff" not in stopped["phases"]
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    status, _, err = _run([config, "--out", tmp_path / "ref"], capsys)
    assert status == 0, err
    _same_run(run_dir, _only_dir(tmp_path / "ref"))


def _interrupted_resumed_and_reference(config, tmp_path, capsys, monkeypatch, call, phase, done):
    """Run ``config`` with a SIGINT during its ``call``-th trial (``done`` trials of ``phase``
    finished by then), resume it, and run it again uninterrupted: (resumed run, reference run)."""
    from experiments.run import experiment

    real = experiment.run_trial
    calls = {"n": 0}

    def run_trial(cfg, phase, arm, pd, learner, trial=0):
        calls["n"] += 1
        if calls["n"] == call:
            os.kill(os.getpid(), signal.SIGINT)
        return real(cfg, phase, arm, pd, learner, trial=trial)

    monkeypatch.setattr(experiment, "run_trial", run_trial)
    status, _, err = _run([config, "--out", tmp_path / "runs"], capsys)
    assert status == 130, err
    run_dir = _only_dir(tmp_path / "runs")
    assert len(_metrics(run_dir)["phases"][phase]["rmse_deg"]) == done
    monkeypatch.undo()
    status, _, err = _run(["--resume", run_dir], capsys)
    assert status == 0, err
    status, _, err = _run([config, "--out", tmp_path / "ref"], capsys)
    assert status == 0, err
    ref = _only_dir(tmp_path / "ref")
    _same_run(run_dir, ref)
    return run_dir, ref


@pytest.mark.parametrize("ff", [pytest.param("adaptive_filter", marks=pytest.mark.slow), "ilc"])
def test_sigint_between_trials_then_resume_is_exact(ff, tmp_path, capsys, monkeypatch):
    # during train trial 3
    _interrupted_resumed_and_reference(_config_file(tmp_path, ff), tmp_path, capsys, monkeypatch, 4, "train", 2)


@pytest.mark.parametrize("override, key", [
    ("adaptive_filter.beta_pa_per_s=-1", "adaptive_filter.beta_pa_per_s"),
    ("adaptive_filter.rbf_grid=[0, 10]", "adaptive_filter.rbf_grid"),
    ("adaptive_filter.io_delay_ms=100.5", "adaptive_filter.io_delay_ms"),
    ("adaptive_filter.bassis=rbf", "adaptive_filter.bassis"),
    ("ilc.gain_p=-0.5", "ilc.gain_p"),
    ("ilc.lead_ms=20.5", "ilc.lead_ms"),
    ("ilc.q_cutoff_hz=900", "ilc.q_cutoff_hz"),
    ("ilc.error=velocity", "ilc.error"),
    ("feedforward=nest", "feedforward"),
])
def test_bad_learner_values_exit_2_naming_the_key(override, key, tmp_path, capsys):
    ff = key.split(".")[0] if key != "feedforward" else "snn"
    config = _config_file(tmp_path, ff)
    status, _, err = _run([config, "--out", tmp_path / "runs", "--set", override], capsys)
    assert status == 2
    assert key in err and "Traceback" not in err
    assert not (tmp_path / "runs").exists()


def test_a_misspelt_key_in_a_learner_block_gets_a_suggestion(tmp_path, capsys):
    status, _, err = _run([_config_file(tmp_path, "ilc"), "--out", tmp_path / "runs", "--set", "ilc.gain=0.5"], capsys)
    assert status == 2 and "ilc.gain" in err and "did you mean" in err and "gain_p" in err


def test_init_weights_is_only_for_the_snn(tmp_path, capsys):
    status, _, err = _run([_config_file(tmp_path, "ilc"), "--set", "cerebellum.init_weights=x.pt"], capsys)
    assert status == 2 and "cerebellum.init_weights" in err


# ---------------------------------------------------------------------------- the SNN's initial weights
def test_load_init_weights_from_a_weights_file_a_state_and_a_tensor(tmp_path):
    w_initial, w_last = torch.rand(100, 160), torch.rand(100, 160)
    torch.save({"initial": {"gr_pk_weights": w_initial}, "train": {"gr_pk_weights": w_last},
                LAST_TRIAL_KEY: {"gr_pk_weights": torch.zeros(100, 160)}}, tmp_path / "weights.pt")
    assert torch.equal(load_init_weights(tmp_path / "weights.pt", (100, 160)), w_last)
    assert torch.equal(load_init_weights(tmp_path, (100, 160)), w_last)  # a run directory
    torch.save(w_initial, tmp_path / "bare.pt")
    assert torch.equal(load_init_weights(tmp_path / "bare.pt", (100, 160)), w_initial)
    torch.save({"gr_pk_weights": w_initial}, tmp_path / "state.pt")
    assert torch.equal(load_init_weights(tmp_path / "state.pt", (100, 160)), w_initial)


@pytest.mark.parametrize("make, expect", [
    (lambda p: None, "file not found"),
    (lambda p: p.write_text("not torch"), "cannot be read as a torch file"),
    (lambda p: torch.save(torch.rand(50, 160), p), "have shape (50, 160), but the configured network needs (100, 160)"),
    (lambda p: torch.save({"initial": {"gr_pk_weights": torch.rand(100, 80)}}, p), "[\'initial\']: GR->PK weights "
                                                                                   "have shape (100, 80)"),
    (lambda p: torch.save({"foo": torch.rand(3)}, p), "holds no gr_pk_weights"),
    (lambda p: torch.save(torch.full((100, 160), math.nan), p), "non-finite"),
])
def test_load_init_weights_errors(tmp_path, make, expect):
    from experiments.run.feedforward import InitWeightsError

    p = tmp_path / "w.pt"
    make(p)
    with pytest.raises(InitWeightsError) as err:
        load_init_weights(p, (100, 160))
    assert expect in str(err.value)


def test_init_weights_from_another_run_and_a_shape_mismatch(short_cfg, tmp_path, capsys):
    first = tmp_path / "first"
    assert _run([short_cfg, "--out", first, "--set", "phases.1.trials=1"], capsys)[0] == 0
    weights_pt = _only_run_dir(first) / "weights.pt"
    learned = torch.load(weights_pt, weights_only=True)["test_ff"]["gr_pk_weights"]

    second = tmp_path / "second"
    status, _, err = _run([short_cfg, "--out", second, "--set", "phases.1.trials=1",
                           "--set", f"cerebellum.init_weights={weights_pt}"], capsys)
    assert status == 0, err
    run_dir = _only_run_dir(second)
    assert torch.equal(torch.load(run_dir / "weights.pt", weights_only=True)["initial"]["gr_pk_weights"], learned)
    assert f"init_weights: {weights_pt}" in (run_dir / "config.yaml").read_text()

    third = tmp_path / "third"
    status, _, err = _run([short_cfg, "--out", third, "--set", f"cerebellum.init_weights={weights_pt}",
                           "--set", "cerebellum.sizes.gr=64", "--set", "cerebellum.encoding.gr_grid=[8, 8]"], capsys)
    assert status == 2
    assert f"--set cerebellum.init_weights={weights_pt}: cerebellum.init_weights:" in err
    assert "have shape (100, 160), but the configured network needs (64, 160)" in err
    assert "Traceback" not in err and not third.exists()

    status, _, err = _run(
        [short_cfg, "--out", third, "--set", f"cerebellum.init_weights={tmp_path / 'nope.pt'}"], capsys
    )
    assert status == 2 and "nope.pt: file not found" in err and not third.exists()


# ---------------------------------------------------------------------------- a control period
class _Echo:
    """A stub learner: its command is 1000 x the desired angle it was given; counts its steps."""

    last_spikes: dict = {}
    learning = False

    def __init__(self):
        self.steps = 0

    def reset(self):
        pass

    def start_trial(self, steps):
        pass

    def end_trial(self):
        pass

    def step(self, desired, measured, teaching_error, feedback_pa):
        self.steps += 1
        return 1000.0 * desired[0]


def test_a_diverging_learner_is_reported_by_the_run(tmp_path, capsys):
    """ILC with a gain far outside the convergence condition: the error grows trial by trial, and
    the run's summary says so; a converging one says nothing."""
    config = _config_file(tmp_path, "ilc")
    status, out, _ = _run([config, "--out", tmp_path / "bad", "--set", "ilc.gain_p=40",
                           "--set", "phases.1.trials=6", "--set", "ilc.q_cutoff_hz=null"], capsys)
    assert status in (0, 1)
    metrics = json.loads((_only_dir(tmp_path / "bad") / "metrics.json").read_text())
    curve = metrics["phases"]["train"]["rmse_deg"]
    assert curve[-1] > curve[0]  # it did diverge
    assert "warning: phase 'train' ended worse than it began" in out
    status, out, _ = _run([config, "--out", tmp_path / "good", "--set", "phases.1.trials=6"], capsys)
    assert status == 0 and "ended worse" not in out


CONTEXTS = """\
name: short_ctx_{ff}
seed: 3
trajectory: {{kind: sine, amplitude_deg: 20.0, frequency_hz: 1.0, duration_s: 0.5}}
feedforward: {ff}
context_signal: true
recording: {{raster_window_s: 0.1, figures: false}}
phases:
  - {{name: pd_baseline, controller: pd}}
  - {{name: train,       controller: pd+ff, learning: true, trials: 2}}
  - {{name: loaded,      controller: pd+ff, learning: true, trials: 3, context: 1,
     plant: {{arm: {{payload_mass_kg: 0.1}}}}}}
  - {{name: back,        controller: pd+ff, learning: true, trials: 1}}
"""


@pytest.mark.parametrize("ff", ["snn", *(pytest.param(f, marks=pytest.mark.slow) for f in LEARNERS[1:])])
def test_a_run_of_two_labels_resumes_exactly_inside_the_told_phase(ff, tmp_path, capsys, monkeypatch):
    """SIGINT during the second trial of the label-1 phase and resumed: metrics, traces and the
    saved maps of both labels as the run never stopped."""
    from experiments.run.rundir import RunDir

    config = tmp_path / "ctx.yaml"
    config.write_text(CONTEXTS.format(ff=ff))
    # pd_baseline, train x2, loaded 0, then during loaded trial 1
    run_dir, ref = _interrupted_resumed_and_reference(config, tmp_path, capsys, monkeypatch, 5, "loaded", 1)
    a, b = RunDir(run_dir).read_weights(), RunDir(ref).read_weights()
    for name, value in b["back"].items():
        if isinstance(value, (torch.Tensor, np.ndarray)):
            np.testing.assert_array_equal(np.asarray(a["back"][name]), np.asarray(value), err_msg=name)
