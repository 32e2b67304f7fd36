"""The run command: every shipped config, shortened, writes every output (metrics agree with the
trace); bad configs and arguments exit 2 with the file, key and message, before anything runs."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from experiments.config.loader import ConfigError, load_config
from experiments.measure.metrics import trial_metrics
from experiments.run import command as run_cli
from helpers.runs import _run

REPO = Path(__file__).resolve().parents[2]
SHIPPED = sorted((REPO / "configs").glob("*.yaml")) + sorted((REPO / "configs" / "tasks").glob("*.yaml"))
#: a task whose own model takes minutes even shortened (the generalist's 3,200-cell cerebellum): its
#: end-to-end run is in the opt-in slow group, and the same task runs with the tuned model by default
SLOW = {"generalize_mixed.yaml", "generalize.yaml"}  # (and generalize's 3.2 min of held-out tests, shortened)
#: the main task: configs/ff_pd.yaml is it with the tuned model under another name (test_models checks
#: that), and runs by default
SLOW |= {"sine.yaml"}
#: the tasks of several joints (MuJoCo): tests/experiments/test_joints_run.py runs one by default
SLOW |= {p.name for p in (REPO / "configs" / "tasks").glob("*.yaml") if "kind: mujoco" in p.read_text()}
END_TO_END = ([pytest.param(p, None, marks=pytest.mark.slow) if p.name in SLOW else (p, None) for p in SHIPPED]
              + [pytest.param(REPO / "configs" / "tasks" / "generalize_mixed.yaml", "tuned", marks=pytest.mark.slow)])


def short_duration(path: Path) -> float:
    """0.6 s trials, or 2 s or 2.5 s where the task needs longer (a smooth random reference's cutoff
    must reach the trial's first harmonic, a disturbance must start within the trial)."""
    for seconds in (0.6, 2.0):
        try:
            load_config(path, [f"trajectory.duration_s={seconds}"])
        except ConfigError:
            continue
        return seconds
    return 2.5


def shortened(path: Path) -> list[str]:
    """Overrides that make a config run a few simulated seconds: short trials, <= 2 per phase."""
    cfg = load_config(path)
    out = [f"trajectory.duration_s={short_duration(path)}"]
    out += [f"phases.{i}.trials={min(ph.trials, 2)}" for i, ph in enumerate(cfg.phases)]
    return out


@pytest.mark.parametrize("path, model", END_TO_END, ids=lambda p: getattr(p, "name", p))
def test_shipped_config_runs_end_to_end(path, model, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(REPO)  # a model by name, as from the repository's root
    args = [str(path), "--out", str(tmp_path)] + ([] if model is None else ["--model", model])
    for o in shortened(path):
        args += ["--set", o]
    assert run_cli.main(args) == 0
    printed = capsys.readouterr().out
    (run_dir,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    assert f"run directory: {run_dir}" in printed

    cfg_text = (run_dir / "config.yaml").read_text()
    assert "# git_commit:" in cfg_text
    resolved = yaml.safe_load(cfg_text)
    duration = short_duration(path)
    assert resolved["seed"] == 0 and resolved["trajectory"]["duration_s"] == duration

    metrics = json.loads((run_dir / "metrics.json").read_text())
    assert metrics["status"] == "finished"
    assert set(metrics) >= {"name", "seed", "config_path", "phases", "summary", "timing"}
    cfg = load_config(path, model=model)
    assert resolved["model_name"] == cfg.model_name
    trace = np.load(run_dir / "trace.npz")
    for ph in cfg.phases:
        pm = metrics["phases"][ph.name]
        assert pm["controller"] == ph.controller and pm["learning"] == ph.learning
        assert len(pm["rmse_deg"]) == min(ph.trials, 2)
        last = len(pm["rmse_deg"]) - 1
        recomputed = trial_metrics(trace[f"{ph.name}/{last}/desired_deg"], trace[f"{ph.name}/{last}/measured_deg"])
        for key, value in recomputed.items():
            assert pm[key][last] == pytest.approx(value, rel=1e-12)
        assert len(trace[f"{ph.name}/{last}/time_s"]) == round(duration * 1000)
    s = metrics["summary"]
    if s["pd_rmse_deg"] is not None and s["pd_ff_rmse_deg"] is not None:
        assert s["ratio_pd_ff_to_pd"] == pytest.approx(s["pd_ff_rmse_deg"] / s["pd_rmse_deg"])

    figures = {p.name for p in (run_dir / "figures").glob("*.png")}
    if cfg.multi_joint:  # a figure per joint (experiments.run.figures_joints)
        assert {f"tracking_{h}.png" for h in cfg.plant.mujoco.hinges} <= figures
    else:
        assert "tracking.png" in figures
    if any(ph.controller != "pd" for ph in cfg.phases) and not cfg.multi_joint:
        weights = torch.load(run_dir / "weights.pt", weights_only=True)
        assert set(weights) == {"initial"} | {ph.name for ph in cfg.phases}
        learned = {"snn": {"raster.png", "weights.png"}, "adaptive_filter": {"filter_weights.png"},
                   "ilc": {"ilc_command.png"}}
        assert learned[cfg.feedforward] | {"pressures_commands.png"} <= figures
        others = set().union(*learned.values()) - learned[cfg.feedforward]
        assert not figures & others  # each learner gets its own picture of what it learned
    if any(ph.learning for ph in cfg.phases):
        assert "learning_curve.png" in figures


def test_a_run_of_learning_phases_only_draws_its_figures_without_a_warning(tmp_path, capsys):
    """No learning-off phase: the tracking figure has no trial to draw, and its empty panels get no
    legend (matplotlib warns on an empty one)."""
    import warnings

    ilc = Path(__file__).resolve().parents[2] / "configs" / "models" / "ilc.yaml"
    cfg = tmp_path / "train.yaml"
    cfg.write_text(f"name: train\nmodel: {ilc}\n"
                   "trajectory: {kind: sine, amplitude_deg: 10.0, frequency_hz: 1.0, duration_s: 0.2}\n"
                   "phases:\n  - {name: train, controller: pd+ff, learning: true, trials: 2}\n")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        status, _, err = _run([cfg, "--out", tmp_path / "runs"], capsys)
    assert status == 0, err
    (run_dir,) = (tmp_path / "runs").iterdir()
    assert {"tracking.png", "learning_curve.png"} <= {p.name for p in (run_dir / "figures").iterdir()}


def test_bad_config_exits_2_without_a_run_directory(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\npd: {kp: -1}\ntrajectory: {amplitude_deg: 1, duraton_s: 2}\n")
    assert run_cli.main([str(bad), "--out", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml: pd.kp" in err and "did you mean 'duration_s'" in err
    assert "Traceback" not in err
    assert not (tmp_path / "runs").exists()


@pytest.mark.slow
def test_main_job_meets_the_issue_targets(tmp_path, capsys):
    """The full main job (about 30 s): the learning curve falls, PD + SNN is at most half the
    tuned PD's RMSE and the SNN alone at most the PD's (seed 0; docs/results.md section 3 has
    the spread over seeds)."""
    assert run_cli.main([str(REPO / "configs" / "ff_pd.yaml"), "--out", str(tmp_path)]) == 0
    (run_dir,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    m = json.loads((run_dir / "metrics.json").read_text())
    curve = m["phases"]["train"]["rmse_deg"]
    assert np.mean(curve[-5:]) < 0.5 * np.mean(curve[:3])
    assert m["summary"]["ratio_pd_ff_to_pd"] <= 0.5
    assert m["summary"]["ratio_ff_to_pd"] <= 1.0


# ---------------------------------------------------------------------------- bad input
BAD_FILES = [
    ("unknown key, did-you-mean", "name: x\nsede: 3\n", "sede: unknown key; did you mean 'seed'"),
    ("wrong type", "name: x\npd: {kp: fast}\n", "pd.kp: must be a number, got str 'fast'"),
    ("wrong bool", "name: x\nrecording: {trace_all_trials: maybe}\n", "recording.trace_all_trials: must be true or "
                                                                      "false"),
    ("bad choice", "phases:\n  - {name: a, controller: pid}\n", "phases.0.controller: must be one of 'pd', 'pd+ff', "
                                                                "'ff'"),
    ("negative length", "plant: {muscle: {nominal_length_m: -0.3}}\n", "plant.muscle.nominal_length_m: must be > 0 m"),
    ("supply above the muscle's maximum", "plant: {valve: {supply_pressure_gauge_pa: 8.0e+5}}\n",
     "plant.valve.supply_pressure_gauge_pa: must be <= muscle.max_pressure_gauge_pa = 600000 Pa, the highest pressure "
     "the muscle takes"),
    ("mean pressure above supply",
     "plant: {valve: {supply_pressure_gauge_pa: 4.0e+5}, pressure_controller: {mean_pressure_gauge_pa: 5.0e+5}}\n",
     "plant.pressure_controller.mean_pressure_gauge_pa: must be <= valve.supply_pressure_gauge_pa"),
    ("odd Purkinje layer", "cerebellum: {sizes: {pk: 161, io: 161, dcn: 161}}\n",
     "cerebellum.sizes.pk: must be even (agonist and antagonist halves)"),
    ("io != pk", "cerebellum: {sizes: {io: 100}}\n", "cerebellum.sizes.io: must equal pk"),
    ("mossy fibres not in 4 groups", "cerebellum: {sizes: {mf: 81}}\n", "cerebellum.sizes.mf: must be a multiple of 4"),
    ("substep too long for the integrator", "dt_ms: 10\nplant: {integrator: {substeps: 1}}\n",
     "plant.integrator.substeps: the substep dt / substeps = 10 ms must be <= 2.785 x the valve switching time"),
    ("trial not a whole number of ticks", "dt_ms: 0.7\n", "trajectory.duration_s: must be a whole number of dt_ms"),
    ("delay not a whole number of ticks", "cerebellum: {delays: {io_delay_ms: 100.5}}\n",
     "cerebellum.delays.io_delay_ms: must be a whole number of dt_ms = 1.0 ms ticks"),
    ("PWM period not a whole number of substeps",
     "plant: {pressure_controller: {kind: pwm, pwm_period_s: 0.01005}}\n",
     "plant.pressure_controller.pwm_period_s: must be a whole number of plant substeps"),
    ("trajectory beyond the end stops", "trajectory: {amplitude_deg: 50, offset_deg: 10}\n",
     "trajectory.amplitude_deg: |offset_deg| + amplitude_deg must stay inside the arm's end stops"),
    ("dt out of range", "dt_ms: 0\n", "dt_ms: must be in [0.001, 10] ms, got 0.0"),
    ("duplicate phase", "phases:\n  - {name: a, controller: pd}\n  - {name: a, controller: ff}\n",
     "phases.1.name: duplicate phase name 'a'"),
    ("learning without the cerebellum", "phases:\n  - {name: a, controller: pd, learning: true}\n",
     "phases.0.learning: must be false with controller 'pd'"),
    ("learning rate scaled in a phase that does not learn",
     "phases:\n  - {name: a, controller: pd+ff, learning_rate_scale: 0.25}\n",
     "phases.0.learning_rate_scale: is 0.25 but the phase does not learn (learning: false)"),
    ("learning rate scale of zero",
     "phases:\n  - {name: a, controller: pd+ff, learning: true, learning_rate_scale: 0}\n",
     "phases.0.learning_rate_scale: must be a number in (0, 100]"),
    ("warm-up not a whole number of ticks", "learner_input: {warmup_ms: 0.5}\n",
     "learner_input.warmup_ms: must be a whole number of dt_ms = 1.0 ms ticks"),
    ("a model's key beside model:", "model: tuned\nteaching: {signal: error}\n",
     "teaching: is a model's key, and this file names its model"),
    ("YAML syntax error", "name: x\ntrajectory: {amplitude_deg: 3\nseed: 1\n", "YAML syntax error at line"),
    ("empty file", "# nothing here\n", "is empty"),
    ("not a mapping", "- a\n- b\n", "must be a mapping of keys, got a list"),
]


@pytest.mark.parametrize("text, expect", [(t, e) for _, t, e in BAD_FILES], ids=[i for i, _, _ in BAD_FILES])
def test_bad_config_file_exits_2_with_file_key_and_message(tmp_path, capsys, text, expect):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(text)
    out = tmp_path / "runs"
    status, _, err = _run([cfg, "--out", out], capsys)
    assert status == 2
    assert expect in err
    assert f"{cfg}" in err and "nothing was run" in err
    assert "Traceback" not in err
    assert not out.exists()


BAD_OVERRIDES = [
    ("no '='", "pd.kp", "expected dotted.key=value"),
    ("empty key part", "pd..kp=1", "expected dotted.key=value"),
    ("unknown key", "pd.kpp=1", "--set pd.kpp=1: pd.kpp: no such key in the config schema"),
    ("index out of range", "phases.9.trials=1", "index 9 is out of range (the list has 4 items)"),
    ("value not YAML", "pd.kp=[1", "the value is not valid YAML"),
    ("wrong type", "phases.1.trials=many", "phases.1.trials: must be a whole number, got str 'many'"),
    ("out of range", "trajectory.frequency_hz=-1", "trajectory.frequency_hz: must be > 0 Hz"),
    ("odd pk through --set", "cerebellum.sizes.pk=7", "cerebellum.sizes.pk: must be even"),
]


@pytest.mark.parametrize(
    "override, expect", [(o, e) for _, o, e in BAD_OVERRIDES], ids=[i for i, _, _ in BAD_OVERRIDES]
)
def test_bad_override_exits_2(short_cfg, tmp_path, capsys, override, expect):
    out = tmp_path / "runs"
    status, _, err = _run([short_cfg, "--set", override, "--out", out], capsys)
    assert status == 2
    assert expect in err
    assert "Traceback" not in err
    assert not out.exists()


def test_every_problem_at_once(tmp_path, capsys):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text("sede: 1\npd: {kp: -1}\nplant: {arm: {rod_length_m: -1}}\n")
    status, _, err = _run([cfg, "--set", "trajectory.duration_s=0", "--out", tmp_path / "runs"], capsys)
    assert status == 2
    for key in ("sede", "pd.kp", "plant.arm.rod_length_m"):
        assert f"bad.yaml: {key}:" in err
    assert "--set trajectory.duration_s=0: trajectory.duration_s:" in err  # the culprit (issue 41, 20)
    assert "4 problem(s)" in err


def test_missing_config_file(tmp_path, capsys):
    status, _, err = _run([tmp_path / "nope.yaml", "--out", tmp_path / "runs"], capsys)
    assert status == 2 and "nope.yaml: file not found" in err
    assert not (tmp_path / "runs").exists()


def test_cli_as_a_process_prints_no_traceback(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("plant: {valve: {supply_pressure_gauge_pa: -1}}\n")
    r = subprocess.run([sys.executable, "-m", "experiments.run", str(bad), "--out", str(tmp_path / "runs")],
                       capture_output=True, text=True, cwd=REPO)
    assert r.returncode == 2
    assert "plant.valve.supply_pressure_gauge_pa: must be > 0 Pa" in r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "runs").exists()


def test_resume_refuses_what_cannot_be_resumed(tmp_path, capsys):
    status, _, err = _run(["--resume", tmp_path], capsys)
    assert status == 2 and "not a run directory" in err
    with pytest.raises(SystemExit) as exc:
        run_cli.main(["cfg.yaml", "--resume", str(tmp_path)])
    assert exc.value.code == 2


def test_a_mixed_phase_is_judged_cycle_by_cycle():
    from experiments.run.command import rising_curves

    def metrics(curve):
        return {"phases": {"mix": {"learning": True, "rmse_deg": curve}}}

    # four references of different difficulty, learned: the last trial is a harder one than the first
    steady = [0.2, 0.5, 0.3, 0.6, 0.2, 0.5, 0.3, 0.55]
    assert rising_curves(metrics(steady))  # trial by trial it looks like divergence (0.2 -> 0.45)
    assert rising_curves(metrics(steady), cycles={"mix": 4}) == []  # cycle by cycle: 0.400 -> 0.388
    rising = [0.2, 0.5, 0.3, 0.6, 0.4, 0.7, 0.5, 0.8]
    (warning,) = rising_curves(metrics(rising), cycles={"mix": 4})
    assert "mean of its first 4 trials 0.400 deg, mean of its last 4 0.600 deg" in warning
    assert rising_curves(metrics(rising[:7]), cycles={"mix": 4}) == []  # under two cycles: no verdict
    assert rising_curves(metrics([0.228, 0.2, 0.2285, 0.2285, 0.2285])) == []  # converged: within 2 %
