"""A run on the MuJoCo plant of several joints, end to end (shortened: 0.3 s trials), and the
named models built for a task of several joints unchanged."""

from __future__ import annotations

import json

import numpy as np
import pytest

from experiments.config.loader import load_config
from experiments.run.feedforward_joints import build_joint_feedforward
from experiments.run.loop_joints import build_pd, run_joint_trial
from experiments.run.rundir import RunDir
from helpers.runs import REPO, _only_run_dir, _run
from plant.mujoco_system import MujocoArm

SINES = REPO / "configs" / "tasks" / "two_joint_sines.yaml"
EIGHT = REPO / "configs" / "tasks" / "two_joint_eight.yaml"
NAMED = ("paper", "tuned", "generalist", "authors", "adaptive_filter", "ilc", "multi_joint")
SHORT = ["trajectory.duration_s=0.3", "phases.1.trials=2", "recording.raster_window_s=0.1"]


def test_a_short_two_joint_run_end_to_end(tmp_path, capsys):
    status, out, err = _run([SINES, *(a for s in SHORT for a in ("--set", s)), "--out", tmp_path], capsys)
    assert status == 0, err
    run = _only_run_dir(tmp_path)
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["status"] == "finished" and metrics["joints"] == ["shoulder", "elbow"]
    pm = metrics["phases"]["train"]
    assert len(pm["rmse_deg"]) == 2 and len(pm["rmse_deg.shoulder"]) == 2 and len(pm["rmse_deg.elbow"]) == 2
    for phase in metrics["phases"].values():  # the overall RMSE is the root mean square of the joints'
        overall = np.sqrt((np.array(phase["rmse_deg.shoulder"]) ** 2 + np.array(phase["rmse_deg.elbow"]) ** 2) / 2)
        assert np.allclose(phase["rmse_deg"], overall, rtol=1e-6)
    s = metrics["summary"]
    for h in ("shoulder", "elbow"):
        assert s[f"ratio_pd_ff_to_pd.{h}"] == pytest.approx(s[f"pd_ff_rmse_deg.{h}"] / s[f"pd_rmse_deg.{h}"])
    assert "ratio_pd_ff_to_pd per joint: shoulder" in out and "elbow [deg]" in out
    traces = RunDir(run).read_traces()
    series = RunDir.trial_series(traces, "test_pd_ff", 0)
    assert series["desired_deg"].shape == (300, 2) and series["time_s"].shape == (300,)
    for name in ("tracking_shoulder.png", "tracking_elbow.png", "learning_curve.png", "raster.png", "commands.png"):
        assert (run / "figures" / name).is_file(), name


@pytest.mark.parametrize("model", [pytest.param(m, marks=pytest.mark.slow) if m == "generalist" else m for m in NAMED])
def test_every_named_model_is_built_for_the_task_of_two_joints(model):
    # (the generalist's two microcomplexes of 4,000 granule and 3,200 Purkinje cells: 51 M GR->PK
    # weights, estimated at 6.9 GB with their saved states, above the default 4 GB limit)
    memory = ["recording.max_memory_mb=8192"] if model == "generalist" else []
    cfg = load_config(EIGHT, ["trajectory.duration_s=0.2", "phases.5.trials=1", "phases.6.trials=1", *memory],
                      model=str(REPO / "configs" / "models" / f"{model}.yaml"))
    ff = build_joint_feedforward(cfg)
    arm = MujocoArm(cfg.plant.mujoco, dt_s=cfg.dt_s)
    train = cfg.phases[2]
    series = run_joint_trial(cfg, train, arm, build_pd(cfg), ff).series
    assert series["u_ff_kpa"].shape == (200, 2) and np.isfinite(series["u_ff_kpa"]).all()
    assert series["tip_measured_m"].shape == (200, 3)
    if cfg.feedforward == "snn":
        one = cfg.cerebellum.sizes
        assert tuple(ff.learner.gr_pk_weights.shape) == (2 * one.gr, 2 * one.pk)


def _plain_loop(cfg, phase, feedforward):
    """The tick of loop_joints' docstring written out with one PDController per joint and the arm's
    own tick: the PD command, the teaching signal and the learner's step of every tick."""
    from experiments.config.joints import joint_reference_of
    from plant import PDController

    ref = joint_reference_of(cfg, phase, 0)
    arm = MujocoArm(cfg.plant_of(phase).mujoco, dt_s=cfg.dt_s)
    arm.reset(ref.start_rad)
    joints = arm.n_joints
    pds = [PDController(cfg.pd.for_joint(j), dt_s=cfg.dt_s) for j in range(joints)]
    use_pd, use_ff = phase.controller in ("pd", "pd+ff"), phase.controller in ("pd+ff", "ff")
    teach = cfg.teaching
    steps = len(ref.angles_rad)
    if use_ff:
        learner = feedforward.learner
        learner.reset()
        learner.learning = phase.learning
        ff_q, ff_v, ff_step = feedforward.start_trial(ref, steps)
    measured, u_fb, u_ff, teaching = [], [], [], []
    for k in range(steps):
        q, v = arm.angles_rad, arm.velocities_rad_s
        u = np.array([pd.command(ref.angles_rad[k, j], q[j]) for j, pd in enumerate(pds)])
        if teach.signal == "error":
            e = ((ref.velocities_rad_s[k] - v) * teach.velocity_gain_s + (ref.angles_rad[k] - q)) \
                / np.radians(teach.error_scale_deg)
        else:
            e = u / teach.pd_output_scale_pa
        ff = np.zeros(joints)
        if use_ff:
            ff = np.array(ff_step((ff_q[k], ff_v[k]), (q - arm.neutral_angles_rad, v), e, u))
        arm.tick(u + ff if use_pd else ff)
        measured.append(q)
        u_fb.append(u if use_pd else np.zeros(joints))
        u_ff.append(ff)
        teaching.append(e if use_ff else np.zeros(joints))
    return arm, {"measured_deg": np.degrees(measured), "u_fb_kpa": np.array(u_fb) * 1e-3,
                 "u_ff_kpa": np.array(u_ff) * 1e-3, "teaching": np.array(teaching)}


@pytest.mark.parametrize("signal", ["error", "pd_output"])
def test_the_compiled_tick_is_the_loop_of_pds_teaching_and_learner_written_out(signal):
    # the adaptive filter (no random draws: two copies built alike learn alike), PD alone, PD +
    # learner learning, the learner alone; every series of the trial exactly
    cfg = load_config(SINES, ["trajectory.duration_s=0.25", f"teaching.signal={signal}"],
                      model=str(REPO / "configs" / "models" / "adaptive_filter.yaml"))
    compiled, plain = build_joint_feedforward(cfg), build_joint_feedforward(cfg)
    arm = MujocoArm(cfg.plant.mujoco, dt_s=cfg.dt_s)
    for phase in (cfg.phases[0], cfg.phases[1], cfg.phases[1], cfg.phases[3]):
        assert phase.controller == {"pd_baseline": "pd", "train": "pd+ff", "test_ff": "ff"}[phase.name]
        series = run_joint_trial(cfg, phase, arm, build_pd(cfg), compiled).series
        plain_arm, plain_series = _plain_loop(cfg, phase, plain)
        for name, expected in plain_series.items():
            assert np.array_equal(series[name], expected.astype(np.float32)), (phase.name, name)
        assert np.array_equal(arm.state, plain_arm.state), phase.name
        for name, w in compiled.learner.weights().items():
            assert np.array_equal(w, plain.learner.weights()[name]), (phase.name, name)
        acted = np.abs(series["u_ff_kpa"]).max() > 1e-3, np.abs(series["u_fb_kpa"]).max() > 1e-3
        assert acted == (phase.controller != "pd", phase.controller != "ff"), phase.name
