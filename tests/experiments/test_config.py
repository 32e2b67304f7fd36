"""Experiment configs: shipped files load, overrides apply, bad input is reported precisely."""

import math
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from experiments.config.config import Config
from experiments.config.loader import ConfigError, config_from_dict, dump_config, load_config
from experiments.config.yamlfile import read_yaml
from plant.trajectory import Trajectory

REPO = Path(__file__).resolve().parents[2]
#: the runnable configs: the design card's and the tasks (each with its own model)
SHIPPED = sorted((REPO / "configs").glob("*.yaml")) + sorted((REPO / "configs" / "tasks").glob("*.yaml"))


def test_there_are_shipped_configs():
    names = {p.name for p in SHIPPED}
    assert {"ff_pd.yaml", "sine.yaml", "payload.yaml", "generalize_mixed.yaml"} <= names


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_config_loads_and_round_trips(path):
    cfg = load_config(path)
    again = config_from_dict(read_yaml_text(dump_config(cfg)), "resolved")
    assert again == cfg


def read_yaml_text(text):
    import yaml

    return yaml.safe_load(text)


def test_resolved_config_has_every_default(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("name: x\n")
    text = dump_config(load_config(p))
    for key in ("supply_pressure_gauge_pa", "tau_kernel_ms", "nu0", "kp", "duration_s", "engine"):
        assert key in text


def test_overrides_apply_to_nested_keys_and_list_items(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("name: x\n")
    cfg = load_config(p, ["pd.kp=2.5e5", "phases.1.trials=4", "cerebellum.sizes.gr=100",
                          "trajectory.frequency_hz=1"])
    assert cfg.pd.kp == 2.5e5
    assert cfg.phases[1].trials == 4
    assert cfg.trajectory.frequency_hz == 1.0


def test_trajectory_is_a_sine_with_its_derivative():
    tr = Trajectory(amplitude_deg=10.0, frequency_hz=0.5, offset_deg=5.0, duration_s=2.0)
    q, v = tr.desired(0.5)
    assert q == pytest.approx(math.radians(15.0))
    assert v == pytest.approx(0.0, abs=1e-12)
    q, v = tr.desired(0.0)
    assert q == pytest.approx(math.radians(5.0))
    assert v == pytest.approx(math.radians(10.0) * math.pi)


def test_dt_conversion_is_in_one_place():
    cfg = Config(dt_ms=0.5)
    assert cfg.dt_s == 0.5e-3
    assert cfg.steps_per_trial == round(cfg.trajectory.duration_s / cfg.dt_s)


def _problems(tmp_path, text, overrides=()):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_config(p, overrides)
    return err.value.lines()


def test_many_problems_at_once_each_with_file_and_key(tmp_path):
    lines = _problems(tmp_path, """
name: x
sede: 3
trajectory: {frequency_hz: -1, duration_s: 0}
plant: {arm: {rod_length_m: -0.3}}
pd: {kp: fast}
phases:
  - {name: a, controller: pid}
""")
    text = "\n".join(lines)
    assert "bad.yaml: sede: unknown key; did you mean 'seed'" in text
    assert "trajectory.frequency_hz: must be > 0 Hz" in text
    assert "trajectory.duration_s: must be > 0 s" in text
    assert "plant.arm.rod_length_m" in text
    assert "pd.kp: must be a number" in text
    assert "phases.0.controller: must be one of 'pd', 'pd+ff', 'ff'" in text
    assert len(lines) >= 6


def test_yaml_syntax_error_names_the_line(tmp_path):
    lines = _problems(tmp_path, "name: x\ntrajectory: {amplitude_deg: 3\nseed: 1\n")
    assert len(lines) == 1 and "YAML syntax error at line" in lines[0]


@pytest.mark.parametrize("text", ["", "# only a comment\n"])
def test_empty_file(tmp_path, text):
    assert "is empty" in _problems(tmp_path, text)[0]


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError) as err:
        read_yaml(tmp_path / "nope.yaml")
    assert "file not found" in str(err.value)


def test_a_file_read_again_is_read_anew_and_its_value_is_the_callers(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("pd: {kp: 1.0}\nphases: [{name: a}]\n")
    first = read_yaml(path)
    first["pd"]["kp"] = 9.0  # a caller changing what it was given (the loader merges in place)
    first["phases"].append({"name": "b"})
    assert read_yaml(path) == {"pd": {"kp": 1.0}, "phases": [{"name": "a"}]}
    path.write_text("pd: {kp: 2.0}\n")
    assert read_yaml(path) == {"pd": {"kp": 2.0}}


@pytest.mark.parametrize("override, expect", [
    ("pd.kp", "expected dotted.key=value"),
    ("pd.kpp=1", "no such key"),
    ("phases.9.trials=1", "out of range"),
    ("pd.kp=[1", "not valid YAML"),
])
def test_bad_overrides(tmp_path, override, expect):
    lines = _problems(tmp_path, "name: x\n", [override])
    assert expect in "\n".join(lines)


def test_duplicate_phase_names_and_learning_without_cerebellum(tmp_path):
    text = "\n".join(_problems(tmp_path, """
phases:
  - {name: a, controller: pd, learning: true}
  - {name: a, controller: ff}
"""))
    assert "phases.0.learning: must be false with controller 'pd'" in text


def test_config_validation_does_not_import_torch():
    code = ("import sys, experiments.config.config as c; c.Config(); "
            "sys.exit(1 if 'torch' in sys.modules or 'bindsnet' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_help_is_fast_and_imports_no_torch():
    code = ("import sys, runpy\nsys.argv=['run','--help']\n"
            "try:\n    runpy.run_module('experiments.run', run_name='__main__')\n"
            "except SystemExit:\n    pass\n"
            "sys.exit(1 if 'torch' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code], capture_output=True).returncode == 0


def test_bad_override_and_bad_file_are_reported_together(tmp_path):
    lines = _problems(tmp_path, "name: x\nsede: 1\n", ["pd.kq=1"])
    text = "\n".join(lines)
    assert "--set pd.kq=1: pd.kq: no such key" in text and "sede: unknown key" in text


# ---------------------------------------------------------------------------- a phase's own world
def _phased(tmp_path, phase_text: str, top: str = "") -> Path:
    path = tmp_path / "phased.yaml"
    path.write_text(f"""\
trajectory: {{kind: sine, amplitude_deg: 20.0, frequency_hz: 0.5, duration_s: 2.0}}
plant: {{arm: {{payload_mass_kg: 0.0}}}}
{top}phases:
  - {{name: pd_nominal, controller: pd}}
  - {phase_text}
""")
    return path


def test_a_phase_block_overrides_only_what_it_writes(tmp_path):
    cfg = load_config(_phased(tmp_path, "{name: loaded, controller: pd, plant: {arm: {payload_mass_kg: 0.12}}, "
                                        "trajectory: {frequency_hz: 0.7}}"))
    nominal, loaded = cfg.phases
    assert nominal.trajectory is None and nominal.plant is None
    assert cfg.trajectory_of(nominal) == cfg.trajectory and cfg.plant_of(nominal) == cfg.plant
    t = cfg.trajectory_of(loaded)
    assert (t.frequency_hz, t.amplitude_deg, t.duration_s) == (0.7, 20.0, 2.0)  # the rest from the top level
    p = cfg.plant_of(loaded)
    assert p.arm.payload_mass_kg == 0.12 and p.arm.rod_length_m == cfg.plant.arm.rod_length_m
    assert p.valve == cfg.plant.valve
    # the resolved config shows the whole block, and loads back to the same config
    again = config_from_dict(yaml.safe_load(dump_config(cfg)), "dumped")
    assert again == cfg


def test_set_reaches_a_phase_block(tmp_path):
    path = _phased(tmp_path, "{name: other, controller: pd}")
    cfg = load_config(path, ["phases.1.trajectory.frequency_hz=0.7", "phases.1.plant.arm.payload_mass_kg=0.05"])
    assert cfg.trajectory_of(cfg.phases[1]).frequency_hz == 0.7
    assert cfg.plant_of(cfg.phases[1]).arm.payload_mass_kg == 0.05
    assert cfg.phases[0].trajectory is None


@pytest.mark.parametrize("phase, key", [
    ("{name: x, controller: pd, trajectory: {frequncy_hz: 0.7}}", "phases.1.trajectory.frequncy_hz"),
    ("{name: x, controller: pd+ff, cerebellum: {sizes: {gr: 400}}}", "phases.1.cerebellum"),
    ("{name: x, controller: pd+ff, feedforward: ilc}", "phases.1.feedforward"),
    ("{name: x, controller: pd, trajectory: {duration_s: 0.0005}}", "phases.1.trajectory.duration_s"),
    ("{name: x, controller: pd, trajectory: {amplitude_deg: 80.0}}", "phases.1.trajectory.amplitude_deg"),
    # a start angle (30 deg) the supply cannot hold at rest on a 10 kg payload
    ("{name: x, controller: pd, trajectory: {offset_deg: 30.0, amplitude_deg: 5.0}, "
     "plant: {start_pressures: holding, arm: {payload_mass_kg: 10.0}}}", "phases.1.plant.start_pressures"),
    ("{name: x, controller: pd, plant: {start_pressures: held}}", "phases.1.plant.start_pressures"),
])
def test_a_bad_phase_block_names_the_dotted_key(tmp_path, phase, key):
    with pytest.raises(ConfigError) as err:
        load_config(_phased(tmp_path, phase))
    assert any(k == key for _, k, _ in err.value.problems), err.value.problems


def test_how_the_learner_meets_the_reference_is_the_same_in_every_phase(tmp_path):
    with pytest.raises(ConfigError) as err:
        load_config(_phased(tmp_path, "{name: x, controller: pd+ff, learner_input: {lead_ms: 50.0}}"))
    assert any(k == "phases.1.learner_input" for _, k, _ in err.value.problems), err.value.problems


def test_ilc_refuses_phases_of_different_lengths(tmp_path):
    path = _phased(tmp_path, "{name: x, controller: pd+ff, learning: true, trajectory: {duration_s: 3.0}}",
                   top="feedforward: ilc\n")
    text = path.read_text().replace("{name: pd_nominal, controller: pd}", "{name: first, controller: pd+ff}")
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_config(path)
    assert any(k == "phases.1.trajectory.duration_s" and "ILC" in m for _, k, m in err.value.problems)


@pytest.mark.parametrize("top, key, gr", [
    ("feedforward: adaptive_filter\n", "adaptive_filter.contexts", None),
    ("feedforward: ilc\n", "ilc.contexts", None),
    ("", "cerebellum.encoding.contexts", 300),
])
def test_a_context_signal_builds_the_learner_for_the_phases_labels(tmp_path, top, key, gr):
    """The phases use labels 0, 1 and 2: the learner gets three (the SNN a granule sub-grid per
    label, so three times its 100 cells); the resolved config shows them and loads back."""
    cfg = load_config(_phased(tmp_path, "{name: x, controller: pd+ff, context: 2}", top=top + "context_signal: true\n"))
    assert cfg.learner_contexts == 3 and cfg.context_of(cfg.phases[1]) == 2 and cfg.context_of(cfg.phases[0]) == 0
    if gr is not None:
        assert cfg.cerebellum.sizes.gr == gr
    again = tmp_path / "again.yaml"
    again.write_text(dump_config(cfg))
    assert load_config(again) == cfg
    with pytest.raises(ConfigError) as err:  # set by hand, it must be what the task says
        load_config(_phased(tmp_path, "{name: x, controller: pd+ff, context: 1}", top=top),
                    [f"{key}=2"] + ([f"cerebellum.sizes.gr={2 * 100}"] if gr else []))
    assert any(k == key and "is set by the task" in m for _, k, m in err.value.problems), err.value.problems


def test_without_a_context_signal_the_learner_is_told_no_context(tmp_path):
    cfg = load_config(_phased(tmp_path, "{name: x, controller: pd+ff, context: 3}"))
    assert cfg.learner_contexts == 1 and cfg.phases[1].context == 3 and cfg.context_of(cfg.phases[1]) == 0
    for bad in ("-1", "1.5", "true"):
        with pytest.raises(ConfigError) as err:
            load_config(_phased(tmp_path, f"{{name: x, controller: pd+ff, context: {bad}}}"))
        assert any(k == "phases.1.context" for _, k, _ in err.value.problems), err.value.problems


# --- a config built on another: base: and set: ---------------------------------------------------

_BASE_TEXT = ("name: parent\npd: {kp: 2.0e+6, kd: 2.0e+4}\ntrajectory: {amplitude_deg: 15.0}\n"
              "phases:\n  - {name: pd_only, controller: pd}\n  - {name: train, controller: pd+ff, learning: true, "
              "trials: 3}\n")


def test_a_config_on_a_base_is_the_base_with_set_lines(tmp_path):
    """The derived file gives what the base with the same --set lines gives, named after its file,
    through a chain of two; the command line's --set comes after the file's set:."""
    (tmp_path / "parent.yaml").write_text(_BASE_TEXT)
    sub = tmp_path / "sub"
    sub.mkdir()
    child = sub / "child.yaml"
    child.write_text("base: ../parent.yaml\nset:\n  pd.kp: 1.5e+6\n  phases.1.trials: 5\n"
                     "  phases.1.trajectory.frequency_hz: 0.7\n")
    expect = load_config(tmp_path / "parent.yaml", ["pd.kp=1.5e+6", "phases.1.trials=5",
                                                    "phases.1.trajectory.frequency_hz=0.7", "name=child"])
    cfg = load_config(child)
    assert cfg == expect
    assert (cfg.name, cfg.pd.kp, cfg.pd.kd, cfg.phases[1].trials) == ("child", 1.5e6, 2.0e4, 5)
    # a phase block set through the derived file is merged over the top level, as from --set
    assert cfg.trajectory_of(cfg.phases[1]).amplitude_deg == 15.0
    assert cfg.trajectory_of(cfg.phases[1]).frequency_hz == 0.7
    grand = tmp_path / "grand.yaml"
    grand.write_text("base: sub/child.yaml\nset: {name: g2, pd.kd: 3.0e+4}\n")
    cfg2 = load_config(grand, ["pd.kp=1.0e+6"])
    assert (cfg2.name, cfg2.pd.kp, cfg2.pd.kd, cfg2.phases[1].trials) == ("g2", 1.0e6, 3.0e4, 5)
    # the resolved dump is a plain config again: it loads by itself to the same config
    assert config_from_dict(read_yaml_text(dump_config(cfg2)), "resolved") == cfg2


@pytest.mark.parametrize("text, key, message", [
    ("base: parent.yaml\npd: {kp: 1.0}\n", "pd", "holds only base, set, model"),
    ("base: parent.yaml\nset: {pd.kq: 1.0}\n", "set.pd.kq", "no such key"),
    ("base: parent.yaml\nset: {phases.7.trials: 1}\n", "set.phases.7.trials", "index 7 is out of range"),
    ("base: parent.yaml\nset: [pd.kp]\n", "set", "must be a mapping"),
    ("base: parent.yaml\nset: {pd.kp: -1.0}\n", "pd.kp", ""),
    ("base: 3\n", "base", "must be the path of the base config"),
    ("base: nowhere.yaml\n", "base", "nowhere.yaml: file not found"),
    ("base: sweep.yaml\n", "base", "is a sweep file"),
    ("base: broken.yaml\n", "base", "broken.yaml: pd.kd: "),
    ("base: child.yaml\n", "base", "configs name each other as base in a loop"),
])
def test_a_bad_base_or_set_names_the_file_and_key(tmp_path, text, key, message):
    (tmp_path / "parent.yaml").write_text(_BASE_TEXT)
    (tmp_path / "sweep.yaml").write_text("base: parent.yaml\ngrid: {pd.kp: [1.0e+6]}\nseeds: [0]\n")
    (tmp_path / "broken.yaml").write_text("name: b\npd: {kd: -5.0}\n")
    child = tmp_path / "child.yaml"
    child.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_config(child)
    assert [(src, k) for src, k, _ in err.value.problems] == [(str(child), key)], err.value.problems
    assert message in err.value.problems[0][2]


def test_a_looping_base_exits_2_naming_the_chain_and_runs_nothing(tmp_path, capsys):
    from experiments.run import command as run

    (tmp_path / "a.yaml").write_text("base: b.yaml\n")
    (tmp_path / "b.yaml").write_text("base: a.yaml\nset: {pd.kp: 1.0e+6}\n")
    assert run.main([str(tmp_path / "a.yaml"), "--out", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "name each other as base in a loop" in err and "b.yaml" in err
    assert not (tmp_path / "runs").exists()


def test_a_sweep_on_a_derived_config_runs_what_it_would_on_the_flat_one(tmp_path):
    from experiments.sweep.spec import load_sweep

    (tmp_path / "parent.yaml").write_text(_BASE_TEXT)
    (tmp_path / "child.yaml").write_text("base: parent.yaml\nset: {pd.kd: 3.0e+4}\n")
    (tmp_path / "flat.yaml").write_text(_BASE_TEXT.replace("name: parent", "name: child")
                                        .replace("kd: 2.0e+4", "kd: 3.0e+4"))
    runs = {}
    for base in ("child", "flat"):
        sweep = tmp_path / f"sweep_{base}.yaml"
        sweep.write_text(f"base: {base}.yaml\ngrid: {{pd.kp: [1.0e+6, 2.0e+6]}}\nseeds: [0, 1]\n")
        runs[base] = [(r.name, r.overrides, r.config) for r in load_sweep(sweep).runs]
    assert runs["child"] == runs["flat"] and len(runs["child"]) == 4
    assert {cfg.pd.kd for _, _, cfg in runs["child"]} == {3.0e4}


def test_the_shipped_derived_configs_hold_only_base_set_and_model():
    derived = [p for p in SHIPPED if "base" in read_yaml(p)]
    assert {p.stem for p in derived} >= {"ff_pd"}
    for path in derived:
        assert set(read_yaml(path)) <= {"base", "set", "model"}, path
        assert load_config(path).name == path.stem
