"""A task on the MuJoCo plant (``plant: {kind: mujoco, mujoco: {...}}``, experiments/config/joints.py):
what it refuses, each problem naming the file and the dotted key and all of them at once, and a
relative MJCF path taken against the task file's folder."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from experiments.config.loader import ConfigError, load_config

REPO = Path(__file__).resolve().parents[2]
SINES = REPO / "configs" / "tasks" / "two_joint_sines.yaml"
EIGHT = REPO / "configs" / "tasks" / "two_joint_eight.yaml"
ARM_XML = REPO / "plant" / "mjcf" / "two_joint_arm.xml"


def _problems(path, overrides=()) -> list[tuple[str, str, str]]:
    with pytest.raises(ConfigError) as err:
        load_config(path, list(overrides))
    return err.value.problems


def _keys(problems) -> list[str]:
    return [key for _, key, _ in problems]


def test_the_shipped_tasks_of_several_joints_load():
    for path in (SINES, EIGHT, REPO / "configs" / "tasks" / "pusher.yaml"):
        cfg = load_config(path)
        assert cfg.multi_joint and cfg.plant.kind == "mujoco" and cfg.model_name == "multi_joint"
        assert cfg.plant.n_joints == len(cfg.pd.joints)
    assert load_config(REPO / "configs" / "ff_pd.yaml").plant.kind == "pam_arm"


@pytest.mark.parametrize("override, key, words", [
    ("plant.mujoco.joints.1.hinge=wrist", "plant.mujoco.joints.1.hinge", "no joint 'wrist'"),
    ("plant.mujoco.joints=[{hinge: shoulder}]", "plant.mujoco.joints", "has no muscles"),
    ("plant.mujoco.payload_mass_kg=30", "plant.mujoco.joints.0.muscle", "cannot hold"),
    ("phases.1.plant={mujoco: {payload_mass_kg: 30}}", "phases.1.plant.mujoco.joints.0.muscle", "cannot hold"),
    ("plant.mujoco.mjcf=nothere.xml", "plant.mujoco.mjcf", "no MJCF file"),
    ("pd.joints=[{kp: 1.0e+6, kd: 1.0e+4}]", "pd.joints", "2 muscled joint"),
    ("trajectory={kind: sine}", "trajectory.kind", "one-joint reference"),
    ("plant.valve={switching_time_s: 0.004}", "plant.valve", "plant.mujoco.valve"),
    ("trajectory.tip.semi_axes_m=[0.4, 0.04]", "trajectory.tip.semi_axes_m", "cannot follow the path"),
    ("disturbance={kind: step, torque_n_m: 0.1}", "disturbance", "take none yet"),
])
def test_a_bad_task_of_several_joints_names_the_file_and_the_key(override, key, words):
    path = EIGHT if "tip" in override else SINES
    if override.startswith("phases.1."):
        path = EIGHT
    problems = _problems(path, [override])
    found = [(src, msg) for src, k, msg in problems if k == key]
    assert found, problems
    src, msg = found[0]
    assert words in msg and (src == str(path) or src == f"--set {override}")  # the file, or the --set line
    if key.startswith(("plant.mujoco.joints", "phases.1.plant")):
        assert "two_joint_arm.xml" in msg  # the message names the MJCF file


def test_every_problem_at_once():
    problems = _problems(SINES, ["plant.mujoco.joints.1.hinge=wrist", "pd.joints=[{kp: 1.0e+6, kd: 1.0e+4}]"])
    assert {"plant.mujoco.joints.1.hinge", "pd.joints"} <= set(_keys(problems))


def _task_beside(tmp_path: Path, mjcf: str, xml_text: str | None = None) -> Path:
    (tmp_path / "tasks").mkdir()
    (tmp_path / "arms").mkdir()
    if xml_text is None:
        shutil.copy(ARM_XML, tmp_path / "arms" / "arm.xml")
    else:
        (tmp_path / "arms" / "arm.xml").write_text(xml_text)
    data = yaml.safe_load(SINES.read_text())
    data["plant"]["mujoco"]["mjcf"] = mjcf
    data["model"] = str(REPO / "configs" / "models" / "tuned.yaml")
    path = tmp_path / "tasks" / "mine.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_relative_mjcf_path_is_the_task_files_folders(tmp_path, monkeypatch):
    path = _task_beside(tmp_path, "../arms/arm.xml")
    monkeypatch.chdir(REPO)  # not the task's folder
    cfg = load_config(path)
    assert cfg.plant.mujoco.mjcf == str(tmp_path / "arms" / "arm.xml")


def test_an_mjcf_that_does_not_parse_exits_2_naming_the_file_and_the_key(tmp_path):
    path = _task_beside(tmp_path, "../arms/arm.xml", "<mujoco><worldbody><body></mujoco>")
    run = subprocess.run([sys.executable, "-m", "experiments.run", str(path), "--out", str(tmp_path / "runs")],
                         cwd=REPO, capture_output=True, text=True, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin"})
    assert run.returncode == 2, run.stderr
    line = next(ln for ln in run.stderr.splitlines() if "plant.mujoco.mjcf" in ln)
    assert str(path) in line and str(tmp_path / "arms" / "arm.xml") in line and "does not parse" in line
    assert not (tmp_path / "runs").exists()  # nothing was run
