"""Models and tasks (docs/layout.md): a run is a task with a model. The shipped files keep the
layout's rules, every task composes with every model, the defaults are the paper model, and the
composition refuses what would mix the two."""

import itertools
from pathlib import Path

import pytest
import yaml

from experiments.config.config import Config
from experiments.config.loader import ConfigError, dump_config, load_config
from experiments.config.models import LEARNER_BLOCKS, MODEL_FILE_KEYS, MODEL_KEYS
from experiments.config.schema import to_plain
from experiments.sweep.spec import load_sweep

REPO = Path(__file__).resolve().parents[2]
CONFIGS = REPO / "configs"
MODELS = sorted((CONFIGS / "models").glob("*.yaml"))
TASKS = sorted((CONFIGS / "tasks").glob("*.yaml"))
NAMED = ("paper", "tuned", "generalist", "authors", "adaptive_filter", "ilc", "multi_joint")


def _yaml(path: Path) -> dict:
    return yaml.safe_load(path.read_text())


def test_the_shipped_models_and_tasks():
    assert {p.stem for p in MODELS} == set(NAMED)
    assert len(TASKS) >= 7
    assert len([p for p in CONFIGS.rglob("*") if p.is_file()]) <= 20


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_a_model_file_is_flat_and_holds_only_its_learner(path):
    data = _yaml(path)
    assert set(data) <= set(MODEL_FILE_KEYS) and "base" not in data and isinstance(data["version"], int)
    own = LEARNER_BLOCKS[data["feedforward"]]
    assert own in data and not (set(LEARNER_BLOCKS.values()) - {own}) & set(data)


@pytest.mark.parametrize("path", TASKS, ids=[p.stem for p in TASKS])
def test_a_task_names_its_model_and_holds_none_of_its_keys(path):
    data = _yaml(path)
    assert isinstance(data.get("model"), str) and (CONFIGS / "models" / f"{data['model']}.yaml").is_file()
    assert not set(data) & set(MODEL_KEYS)


def test_no_model_block_is_written_twice():
    blocks = [(key, yaml.safe_dump(value, sort_keys=True)) for p in MODELS for key, value in _yaml(p).items()
              if key in LEARNER_BLOCKS.values()]
    assert len(blocks) == len(set(blocks))
    outside = [p for p in CONFIGS.rglob("*.yaml") if p.parent.name != "models"
               and set(_yaml(p)) & (set(MODEL_KEYS) - {"model_name", "model_version"})]
    assert not outside


def test_the_defaults_are_the_paper_model():
    paper = load_config(CONFIGS / "tasks" / "sine.yaml", model=str(CONFIGS / "models" / "paper.yaml"))
    default = Config()
    for key in MODEL_KEYS:
        assert to_plain(getattr(paper, key)) == to_plain(getattr(default, key)), key


@pytest.mark.parametrize("task, model", list(itertools.product(TASKS, NAMED)),
                         ids=[f"{t.stem}-{m}" for t, m in itertools.product(TASKS, NAMED)])
def test_every_task_composes_with_every_model(task, model):
    sets = []
    if model == "generalist" and _yaml(task).get("plant", {}).get("kind") == "mujoco":
        # one generalist per joint, every PK reading every joint's granule cells: J^2 times its
        # GR->PK weights. On seven joints one copy of them is 4 B x 28,000 x 22,400 = 2.5 GB, and a
        # run holds several: refused by the memory estimate before anything is built; two joints
        # run under a raised cap
        if len(_yaml(task)["plant"]["mujoco"]["joints"]) > 2:
            with pytest.raises(ConfigError, match=r"cerebellum\.sizes: the run would need about .* GB of memory"):
                load_config(task, ["recording.max_memory_mb=8192"], model=str(CONFIGS / "models" / f"{model}.yaml"))
            return
        sets = ["recording.max_memory_mb=8192"]
    cfg = load_config(task, sets, model=str(CONFIGS / "models" / f"{model}.yaml"))
    assert cfg.model_name == model and cfg.name == _yaml(task)["name"]
    task_cfg = load_config(task)
    for key in ("trajectory", "plant", "pd", "phases", "protocol", "disturbance", "seed"):
        assert getattr(cfg, key) == getattr(task_cfg, key), key  # the world is the task's, whatever the model


def test_the_design_cards_command_is_the_main_task_with_the_tuned_model():
    cfg = load_config(CONFIGS / "ff_pd.yaml")
    assert cfg.name == "ff_pd" and cfg.model_name == "tuned"
    assert to_plain(cfg) == {**to_plain(load_config(CONFIGS / "tasks" / "sine.yaml")), "name": "ff_pd"}


def test_a_resolved_config_loads_back_to_the_same_config(tmp_path):
    for task, model in (("payload", "generalist"), ("context_switch", "adaptive_filter"), ("authors", None)):
        cfg = load_config(CONFIGS / "tasks" / f"{task}.yaml", model=model and str(CONFIGS / "models" / f"{model}.yaml"))
        path = tmp_path / f"{task}.yaml"
        path.write_text(dump_config(cfg))
        assert load_config(path) == cfg
        assert "model" not in _yaml(path) and _yaml(path)["model_name"] == cfg.model_name
        # of the three learners' blocks only the model's own is written
        assert {k for k in LEARNER_BLOCKS.values() if k in _yaml(path)} == {LEARNER_BLOCKS[cfg.feedforward]}


def test_set_reaches_the_model_and_the_task():
    cfg = load_config(CONFIGS / "ff_pd.yaml", ["cerebellum.decoding.gain_pa_per_hz=1500", "pd.kp=1e6"])
    assert cfg.cerebellum.decoding.gain_pa_per_hz == 1500 and cfg.pd.kp == 1e6 and cfg.model_name == "tuned"


def test_model_by_name_is_found_from_the_task_and_from_the_repository(monkeypatch, tmp_path):
    task = tmp_path / "mine.yaml"
    task.write_text((CONFIGS / "tasks" / "sine.yaml").read_text().replace("model: tuned", "model: ilc"))
    monkeypatch.chdir(REPO)  # the README's commands run from the repository's root
    assert load_config(task).feedforward == "ilc"
    assert load_config(task, model="generalist").model_name == "generalist"


@pytest.mark.parametrize("text, where", [
    ("name: x\nmodel: tuned\ncerebellum: {sizes: {gr: 200}}\n", "cerebellum: is a model's key"),
    ("name: x\nmodel: nosuch\n", "model: no model named 'nosuch'"),
    ("name: x\nmodel: 12\n", "model: must be a model's name"),
    ("name: x\nmodel: ./absent.yaml\n", "model: model file not found"),
])
def test_what_the_composition_refuses(tmp_path, text, where, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "task.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_config(path)
    assert f"{path}: {where}" in str(info.value)


@pytest.mark.parametrize("model_text, where", [
    ("version: 1\nfeedforward: snn\npd: {kp: 1.0}\n", "pd: is not a model's key"),
    ("base: tuned.yaml\n", "base: a model file is flat"),
    ("version: 1\nfeedforward: ilc\ncerebellum: {}\n", "cerebellum: is the block of another learner"),
])
def test_a_model_file_is_refused_naming_its_key(tmp_path, model_text, where):
    model = tmp_path / "bad.yaml"
    model.write_text(model_text)
    with pytest.raises(ConfigError) as info:
        load_config(CONFIGS / "tasks" / "sine.yaml", model=str(model))
    assert f"{model}: {where}" in str(info.value)


def test_a_sweep_takes_tasks_and_models_as_axes(tmp_path):
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"tasks: [{CONFIGS / 'tasks' / 'sine.yaml'}, {CONFIGS / 'tasks' / 'generalize.yaml'}]\n"
                     f"models: [{CONFIGS / 'models' / 'tuned.yaml'}, {CONFIGS / 'models' / 'ilc.yaml'}]\n"
                     "grid: {pd.kd: [1.0e+4, 2.0e+4]}\nseeds: [0]\n")
    s = load_sweep(sweep)
    assert len(s.runs) == 8 and s.swept_keys == ("task", "model", "pd.kd")
    names = {r.name for r in s.runs}
    assert any(n.startswith("task=generalize,model=") and "ilc" in n and "pd.kd=10000.0" in n for n in names)
    for run in s.runs:
        values = dict(run.values)
        assert run.config.name == values["task"] and run.config.feedforward == Path(values["model"]).stem.replace(
            "tuned", "snn")


def test_ilc_on_a_reference_it_never_stored_says_so():
    from experiments.measure.protocols import REPLAY_NOTE, protocol_lines, protocol_summary

    cfg = load_config(CONFIGS / "tasks" / "generalize.yaml", model=str(CONFIGS / "models" / "ilc.yaml"))
    summary = protocol_summary(cfg, {"phases": {}})
    assert summary["note"] == REPLAY_NOTE and any(REPLAY_NOTE in line for line in protocol_lines(summary))
    snn = protocol_summary(load_config(CONFIGS / "tasks" / "generalize.yaml"), {"phases": {}})
    assert "note" not in snn
