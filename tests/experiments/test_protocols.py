"""Issue 13's pieces: disturbed trials against their twins, reference lists, restarting the learner,
the protocol summaries, and the bad input a protocol config can hold."""

import dataclasses
import math

import numpy as np
import pytest

from experiments.config.loader import load_config
from experiments.config.schema import to_plain
from experiments.measure.metrics import disturbance_metrics
from experiments.measure.protocols import protocol_summary
from helpers.runs import REPO, _metrics, _only_run_dir, _run

SHORT_WORLD = """\
name: proto
seed: 1
dt_ms: 1.0
trajectory: {kind: sine, amplitude_deg: 20.0, frequency_hz: 1.0, duration_s: 0.4}
pd: {kp: 2.5e+6, kd: 2.0e+4}
teaching: {signal: pd_output, pd_output_scale_pa: 1.0e+4}
recording: {raster_window_s: 0.05, trace_all_trials: true, figures: false}
"""


def _write(tmp_path, text: str):
    path = tmp_path / "p.yaml"
    path.write_text(SHORT_WORLD + text)
    return path


def _traces(run_dir):
    with np.load(run_dir / "trace.npz") as z:
        return {k: z[k] for k in z.files}


# ---------------------------------------------------------------------------- the metric itself
def test_disturbance_metrics_on_a_hand_made_deviation():
    t = np.arange(0, 2.0, 1e-3)
    base = np.sin(2 * np.pi * t) * 20
    bump = 2.0 * np.exp(-((t - 1.1) / 0.05) ** 2) * (t >= 1.0)  # peak 2 deg at t = 1.1 s
    m = disturbance_metrics(t, base + bump, base, onset_s=1.0)
    assert m["peak_deviation_deg"] == pytest.approx(2.0, abs=1e-6)
    # |bump| > 0.5 while |t - 1.1| < 0.05 sqrt(ln 4): back at 1.1 + 0.0589 s, 0.159 s after the onset
    assert m["recovery_s"] == pytest.approx(0.1 + 0.05 * math.sqrt(math.log(4.0)), abs=1.5e-3)
    # never out of the band: 0; still out at the end: None (not back)
    assert disturbance_metrics(t, base + 0.2 * (t >= 1), base, 1.0)["recovery_s"] == 0.0
    assert disturbance_metrics(t, base + 0.8 * (t >= 1), base, 1.0)["recovery_s"] is None


# ---------------------------------------------------------------------------- disturbed runs
def test_a_disturbed_trial_differs_from_its_twin_only_after_the_onset_and_pushes_the_right_way(tmp_path, capsys):
    path = _write(tmp_path, """\
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 2}
  - {name: pdff_pulse, controller: pd+ff, learning: true, trials: 1,
     disturbance: {kind: pulse, torque_n_m: 1.5, start_s: 0.2, duration_s: 0.1}}
  - {name: after, controller: pd+ff, learning: false, trials: 1}
""")
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 0, err
    run_dir = _only_run_dir(tmp_path / "runs")
    tr = _traces(run_dir)
    t = tr["pdff_pulse/0/time_s"]
    dev = tr["pdff_pulse/0/measured_deg"] - tr["pdff_pulse/0/undisturbed_deg"]
    torque = tr["pdff_pulse/0/disturbance_n_m"]
    assert np.flatnonzero(torque).tolist() == list(range(200, 300))
    # the same learner state and random streams: identical until the torque acts (one tick later)
    assert np.all(dev[t <= 0.2] == 0.0)
    # a positive torque pushes the arm towards positive angles first
    first = dev[np.flatnonzero(np.abs(dev) > 0.05)[0]]
    assert first > 0
    pm = _metrics(run_dir)["phases"]["pdff_pulse"]
    assert pm["peak_deviation_deg"][0] == pytest.approx(float(np.abs(dev[t >= 0.2]).max()), rel=1e-6)
    # the twin is put back: the run goes on from the disturbed trial's state, as without a twin
    again = _write(tmp_path, """\
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 2}
  - {name: pdff_pulse, controller: pd+ff, learning: true, trials: 1,
     disturbance: {kind: pulse, torque_n_m: 1.5, start_s: 0.2, duration_s: 0.1}}
""")
    status, _, _ = _run([again, "--out", tmp_path / "runs2"], capsys)
    assert status == 0
    other = _traces(_only_run_dir(tmp_path / "runs2"))
    np.testing.assert_array_equal(other["pdff_pulse/0/measured_deg"], tr["pdff_pulse/0/measured_deg"])


def test_pd_alone_twin_is_the_undisturbed_pd_trial(tmp_path, capsys):
    path = _write(tmp_path, """\
phases:
  - {name: pd, controller: pd}
  - {name: pd_step, controller: pd, disturbance: {kind: step, torque_n_m: -1.0, start_s: 0.1}}
protocol: {kind: disturbance}
""")
    status, out, _ = _run([path, "--out", tmp_path / "runs", "--set", "recording.figures=true"], capsys)
    assert status == 0
    run_dir = _only_run_dir(tmp_path / "runs")
    tr = _traces(run_dir)
    np.testing.assert_array_equal(tr["pd_step/0/undisturbed_deg"], tr["pd/0/measured_deg"])
    m = _metrics(run_dir)
    (row,) = m["protocol"]["phases"]
    assert row["phase"] == "pd_step" and row["torque_n_m"] == -1.0
    # a held step of -1 N m against PD's stiffness: the arm settles below its undisturbed path, by
    # about tau / (kp * d torque / d u) ... at least some tenths of a degree, and it never comes back
    dev = tr["pd_step/0/measured_deg"] - tr["pd/0/measured_deg"]
    assert dev[-50:].mean() < -0.2
    assert "protocol: disturbance" in out and (run_dir / "figures" / "protocol.png").exists()


# ---------------------------------------------------------------------------- reference lists, restart
def test_a_phase_cycles_its_trials_through_its_references(tmp_path, capsys):
    path = _write(tmp_path, """\
phases:
  - name: mixed
    controller: pd+ff
    learning: true
    trials: 3
    references: [{frequency_hz: 0.5}, {amplitude_deg: 10.0, phase_deg: 90.0}]
""")
    status, _, _ = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 0
    tr = _traces(_only_run_dir(tmp_path / "runs"))
    t = tr["mixed/0/time_s"].astype(np.float64)
    expected = [20 * np.sin(2 * np.pi * 0.5 * t), 10 * np.sin(2 * np.pi * 1.0 * t + np.pi / 2),
                20 * np.sin(2 * np.pi * 0.5 * t)]
    for trial, want in enumerate(expected):
        np.testing.assert_allclose(tr[f"mixed/{trial}/desired_deg"], want, atol=1e-4)


def test_restart_learner_gives_the_first_training_trial_again(tmp_path, capsys):
    path = _write(tmp_path, """\
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 3}
  - {name: again, controller: pd+ff, learning: true, trials: 1, restart_learner: true}
""")
    status, _, _ = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 0
    phases = _metrics(_only_run_dir(tmp_path / "runs"))["phases"]
    assert phases["again"]["rmse_deg"][0] == phases["train"]["rmse_deg"][0]
    assert phases["train"]["rmse_deg"][2] != phases["train"]["rmse_deg"][0]


# ---------------------------------------------------------------------------- summaries
def _phase_metrics(rmse: dict) -> dict:
    return {"phases": {name: {"rmse_deg": list(v)} for name, v in rmse.items()}}


def test_adaptation_summary_by_hand(tmp_path):
    cfg = load_config(_write(tmp_path, """\
protocol: {kind: adaptation, before: train, change: loaded, after: unloaded, scratch: scratch}
phases:
  - {name: pd_nominal, controller: pd}
  - {name: pd_loaded, controller: pd, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: train, controller: pd+ff, learning: true, trials: 3}
  - {name: loaded, controller: pd+ff, learning: true, trials: 4, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: unloaded, controller: pd+ff, learning: true, trials: 3}
  - {name: scratch, controller: pd+ff, learning: true, trials: 2, restart_learner: true,
     plant: {arm: {payload_mass_kg: 0.125}}}
"""))
    m = _phase_metrics({"pd_nominal": [1.0], "pd_loaded": [2.0], "train": [0.9, 0.5, 0.2],
                        "loaded": [0.8, 0.5, 0.35, 0.3], "unloaded": [0.4, 0.3, 0.22], "scratch": [1.0, 0.3]})
    s = protocol_summary(cfg, m)
    assert s["pd_change_rmse_deg"] == 2.0 and s["pd_before_rmse_deg"] == 1.0
    assert s["change_ratio_to_pd"] == [0.4, 0.25, 0.175, 0.15]
    assert s["readaptation_trials"] == 3  # first <= 1.2 * 0.3 = 0.36
    assert s["trials_to_target_ratio"] == 3  # first ratio <= 0.2
    assert s["after_effect"] == pytest.approx(2.0)  # 0.4 / 0.2
    assert s["washout_trials"] == 3  # first <= 0.24
    assert s["scratch_trials"] == 2
    assert s["pd_change_high_band_ratio"] is None  # no high-band figure in these metrics
    m["phases"]["pd_loaded"]["high_band_rmse_deg"] = [0.7]
    m["phases"]["pd_nominal"]["high_band_rmse_deg"] = [0.1]
    assert protocol_summary(cfg, m)["pd_change_high_band_ratio"] == pytest.approx(0.35)  # the loaded PD's


def test_generalize_summary_pairs_each_reference_with_pd_on_it(tmp_path):
    cfg = load_config(_write(tmp_path, """\
protocol: {kind: generalize}
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 2}
  - {name: pd_a, controller: pd}
  - {name: pdff_a, controller: pd+ff}
  - {name: pd_b, controller: pd, trajectory: {frequency_hz: 0.5}}
  - {name: ff_b, controller: ff, trajectory: {frequency_hz: 0.5}}
  - {name: pdff_b, controller: pd+ff, trajectory: {frequency_hz: 0.5}}
"""))
    m = _phase_metrics({"train": [1, 1], "pd_a": [2.0], "pdff_a": [0.5], "pd_b": [4.0], "ff_b": [6.0], "pdff_b": [1.0]})
    a, b = protocol_summary(cfg, m)["references"]
    assert a["trained"] and not b["trained"]
    assert (a["ratio_pd_ff_to_pd"], a["ratio_ff_to_pd"]) == (0.25, None)
    assert (b["ratio_pd_ff_to_pd"], b["ratio_ff_to_pd"]) == (0.25, 1.5)
    assert b["reference"] == "sine 0.5 Hz 20 deg" and b["phases"] == ["pd_b", "ff_b", "pdff_b"]


def test_generalize_summary_takes_the_mean_of_a_test_phase_of_several_trials(tmp_path):
    # learning off, the trials of a test phase are repeats that differ only in their noise: the
    # row is their mean (one trial: that trial), not the last repeat
    cfg = load_config(_write(tmp_path, """\
protocol: {kind: generalize}
phases:
  - {name: train, controller: pd+ff, learning: true, trials: 2}
  - {name: pd_b, controller: pd, trajectory: {frequency_hz: 0.5}}
  - {name: pdff_b, controller: pd+ff, trials: 2, trajectory: {frequency_hz: 0.5}}
  - {name: ff_b, controller: ff, trials: 4, trajectory: {frequency_hz: 0.5}}
"""))
    m = _phase_metrics({"train": [1, 1], "pd_b": [2.0], "pdff_b": [0.2, 0.6], "ff_b": [1.0, 3.0, 1.0, 3.0]})
    (b,) = protocol_summary(cfg, m)["references"]
    assert b["pd_ff_rmse_deg"] == pytest.approx(0.4) and b["ratio_pd_ff_to_pd"] == pytest.approx(0.2)
    assert b["ff_rmse_deg"] == pytest.approx(2.0) and b["ratio_ff_to_pd"] == pytest.approx(1.0)
    assert b["trials"] == {"pd": 1, "pd+ff": 2, "ff": 4}


# ---------------------------------------------------------------------------- bad input: exit 2, the key
@pytest.mark.parametrize("phase, key", [
    ("{name: b, controller: pd, trajectory: {frequncy_hz: 0.7}}", "phases.1.trajectory.frequncy_hz"),
    ("{name: b, controller: pd+ff, cerebellum: {sizes: {gr: 400}}}", "phases.1.cerebellum"),
    ("{name: b, controller: pd, disturbance: {kind: pulse, torque_n_m: 40.0}}", "phases.1.disturbance.torque_n_m"),
    ("{name: b, controller: pd+ff, references: []}", "phases.1.references"),
    ("{name: b, controller: pd+ff, references: [{duration_s: 0.4}, {duration_s: 0.8}]}",
     "phases.1.references.1.duration_s"),
    ("{name: b, controller: pd, disturbance: {kind: wobble, torque_n_m: 1.0}}", "phases.1.disturbance.kind"),
    ("{name: b, controller: pd+ff, feedforward_warmup_ms: 500}", "phases.1.feedforward_warmup_ms"),
    ("{name: b, controller: pd+ff, feedforward_warmup_state: desired}", "phases.1.feedforward_warmup_state"),
    ("{name: b, controller: pd+ff, learning_rate_scale: 0.5}", "phases.1.learning_rate_scale"),
])
def test_bad_phase_blocks_exit_2_naming_the_dotted_key(tmp_path, capsys, phase, key):
    path = _write(tmp_path, f"phases:\n  - {{name: a, controller: pd}}\n  - {phase}\n")
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2
    assert f"{key}:" in err, err
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())


def test_a_protocol_role_naming_no_phase_exits_2(tmp_path, capsys):
    path = _write(tmp_path, """\
protocol: {kind: adaptation, before: a, change: b, after: a, scratch: b}
phases:
  - {name: a, controller: pd+ff, learning: true}
  - {name: b, controller: pd+ff, learning: true}
""")
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and "protocol.scratch:" in err and "restart_learner" in err
    path.write_text(path.read_text().replace("scratch: b}", "scratch: c}"))
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and "protocol.scratch: names no phase: 'c'" in err


def test_alternation_summary_by_hand(tmp_path):
    """Switch cost: the first trial back on a world over the last of the latest block on it;
    recovery: the first trial within band x that level; PD alone per world."""
    cfg = load_config(_write(tmp_path, """\
protocol: {kind: alternation, blocks: [train, on_1, off_1, on_2]}
phases:
  - {name: pd_off, controller: pd}
  - {name: pd_on, controller: pd, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: train, controller: pd+ff, learning: true, trials: 3}
  - {name: on_1, controller: pd+ff, learning: true, trials: 3, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: off_1, controller: pd+ff, learning: true, trials: 2}
  - {name: on_2, controller: pd+ff, learning: true, trials: 3, plant: {arm: {payload_mass_kg: 0.125}}}
"""))
    m = _phase_metrics({"pd_off": [1.0], "pd_on": [2.0], "train": [0.9, 0.5, 0.2], "on_1": [0.8, 0.5, 0.4],
                        "off_1": [0.3, 0.2], "on_2": [0.6, 0.5, 0.45]})
    s = protocol_summary(cfg, m)
    rows = {r["phase"]: r for r in s["blocks"]}
    assert [r["phase"] for r in s["blocks"]] == ["train", "on_1", "off_1", "on_2"]
    assert rows["on_1"]["pd_rmse_deg"] == 2.0 and rows["off_1"]["pd_rmse_deg"] == 1.0
    assert rows["on_1"]["first_ratio_to_pd"] == pytest.approx(0.4) and rows["on_1"]["last_ratio_to_pd"] == 0.2
    assert rows["train"]["switch_cost"] is None and rows["on_1"]["switch_cost"] is None  # first on their worlds
    assert rows["off_1"]["switch_cost"] == pytest.approx(1.5)  # 0.3 / train's 0.2
    assert rows["off_1"]["recovery_trials"] == 2  # first <= 1.2 * 0.2 = 0.24
    assert rows["on_2"]["switch_cost"] == pytest.approx(1.5)  # 0.6 / on_1's 0.4
    assert rows["on_2"]["recovery_trials"] == 3  # 0.45 <= 0.48; 0.5 is not
    assert s["mean_switch_cost"] == pytest.approx(1.5)


def test_alternation_worlds_differ_by_their_disturbance(tmp_path):
    """Two loads that differ only in a constant torque are two worlds, each with its own PD alone
    and its own level: the switch cost of plus_2 is over plus_1's last trial, not minus_1's."""
    cfg = load_config(_write(tmp_path, """\
protocol: {kind: alternation, blocks: [plus_1, minus_1, plus_2]}
phases:
  - {name: pd_plus, controller: pd, disturbance: &plus {kind: step, torque_n_m: 1.0, start_s: 0.0}}
  - {name: pd_minus, controller: pd, disturbance: &minus {kind: step, torque_n_m: -1.0, start_s: 0.0}}
  - {name: plus_1, controller: pd+ff, learning: true, trials: 2, disturbance: *plus}
  - {name: minus_1, controller: pd+ff, learning: true, trials: 2, disturbance: *minus}
  - {name: plus_2, controller: pd+ff, learning: true, trials: 2, disturbance: *plus}
"""))
    m = _phase_metrics({"pd_plus": [1.0], "pd_minus": [2.0], "plus_1": [0.9, 0.3], "minus_1": [0.8, 0.5],
                        "plus_2": [0.6, 0.4]})
    rows = {r["phase"]: r for r in protocol_summary(cfg, m)["blocks"]}
    assert rows["plus_1"]["pd_rmse_deg"] == 1.0 and rows["minus_1"]["pd_rmse_deg"] == 2.0
    assert rows["minus_1"]["switch_cost"] is None
    assert rows["plus_2"]["switch_cost"] == pytest.approx(2.0)  # 0.6 / plus_1's 0.3
    assert "step +1 N m" in rows["plus_1"]["world"] and "step -1 N m" in rows["minus_1"]["world"]


@pytest.mark.parametrize("blocks, key, message", [
    ("[a]", "protocol.blocks:", "at least two"),
    ("[a, c]", "protocol.blocks.1:", "names no phase: 'c'"),
    ("[a, p]", "protocol.blocks.1:", "runs PD alone"),
    ("[b, a]", "protocol.blocks:", "in the order they run"),
])
def test_bad_alternation_blocks_exit_2_naming_the_key(tmp_path, capsys, blocks, key, message):
    path = _write(tmp_path, f"""\
protocol: {{kind: alternation, blocks: {blocks}}}
phases:
  - {{name: p, controller: pd}}
  - {{name: a, controller: pd+ff, learning: true}}
  - {{name: b, controller: pd+ff, learning: true}}
""")
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and key in err and message in err, err


def test_blocks_on_another_kind_exit_2(tmp_path, capsys):
    path = _write(tmp_path, """\
protocol: {kind: generalize, blocks: [a, b]}
phases:
  - {name: a, controller: pd+ff, learning: true}
  - {name: b, controller: pd+ff, learning: true}
""")
    status, _, err = _run([path, "--out", tmp_path / "runs"], capsys)
    assert status == 2 and "protocol.blocks:" in err and "alternation" in err


def test_set_reaches_a_phase_disturbance(tmp_path):
    from experiments.config.loader import load_config as load

    path = _write(tmp_path, "phases:\n  - {name: a, controller: pd,\n"
                            "     disturbance: {kind: pulse, torque_n_m: 1.0, start_s: 0.1}}\n")
    cfg = load(path, ["phases.0.disturbance.torque_n_m=-0.5"])
    assert cfg.disturbance_of(cfg.phases[0]).torque_n_m == -0.5
    assert cfg.disturbance.kind == "none"


# ---------------------------------------------------------------------------- the shipped protocol tasks
TASKS = REPO / "configs" / "tasks"


@pytest.mark.parametrize("path", sorted(TASKS.glob("*.yaml")), ids=lambda p: p.stem)
def test_a_task_changes_the_world_per_phase_only_where_its_protocol_says(path):
    """A phase's own plant differs from the task's by the payload alone (the muscles, valves and
    pressure loop are the task's), and the run directory is named after the task's file."""
    cfg = load_config(path)

    def unloaded(plant):  # (the MuJoCo plant's payload is its tip's, plant.mujoco.payload_mass_kg)
        if cfg.multi_joint:
            return dataclasses.replace(plant, mujoco=dataclasses.replace(plant.mujoco, payload_mass_kg=0.0))
        return dataclasses.replace(plant, arm=dataclasses.replace(plant.arm, payload_mass_kg=0.0))

    for ph in cfg.phases:
        assert unloaded(cfg.plant_of(ph)) == unloaded(cfg.plant)
    assert cfg.name == path.stem
    if cfg.protocol.kind == "generalize":
        untrained = [ph for ph in cfg.phases if not ph.learning and cfg.trajectory_of(ph) not in
                     {r for q in cfg.phases if q.learning for r in cfg.references_of(q)}]
        assert {ph.controller for ph in untrained} == {"pd", "pd+ff", "ff"}  # each reference under all three


def test_the_generalist_on_its_task_is_the_study_config_it_was_moved_from():
    """configs/protocols/generalize_mixed_slow_velocity_pk3200_proportional.yaml of 5757384, moved to
    studies/ with its keys renamed: the generalize_mixed task with the generalist resolves to it,
    but for the names."""
    moved = REPO / "studies" / "generalize_mixed" / "generalize_mixed_slow_velocity_pk3200_proportional.yaml"
    task = to_plain(load_config(TASKS / "generalize_mixed.yaml"))
    study = to_plain(load_config(moved))
    for cfg in (task, study):
        for key in ("name", "model_name", "adaptive_filter", "ilc"):
            cfg.pop(key)
    assert task == study


def test_payload_protocol_at_least_doubles_the_links_inertia():
    cfg = load_config(REPO / "configs" / "tasks" / "payload.yaml")
    loaded = {cfg.plant_of(ph).arm.inertia_kg_m2 for ph in cfg.phases} - {cfg.plant.arm.inertia_kg_m2}
    (j,) = loaded
    assert j >= 2 * cfg.plant.arm.inertia_kg_m2



def test_protocol_report_groups_runs_by_learner_and_gives_mean_and_range(tmp_path, capsys):
    import json

    from experiments.report import protocol_report
    from experiments.run.rundir import RunDir

    for learner, seed, peak in (("snn", 0, 1.0), ("snn", 1, 2.0), ("ilc", 0, 0.5)):
        d = tmp_path / f"feedforward={learner},seed={seed}"
        d.mkdir()
        (d / RunDir.CONFIG).write_text(f"feedforward: {learner}\nseed: {seed}\n")
        row = {"phase": "p", "controller": "pd+ff", "kind": "pulse", "torque_n_m": 2.0, "start_s": 1.0,
               "duration_s": 0.2, "reference": "r", "peak_deviation_deg": peak, "recovery_s": None if seed else 0.25,
               "rmse_deg": 1.0}
        (d / RunDir.METRICS).write_text(json.dumps({"status": "finished", "seed": seed,
                                                    "protocol": {"kind": "disturbance", "phases": [row]}}))
    assert protocol_report.main([str(tmp_path), "--wide"]) == 0
    out = capsys.readouterr().out
    peak_line = next(ln for ln in out.splitlines() if "peak deviation" in ln)
    assert "1.500 [1.000-2.000]" in peak_line and "0.500" in peak_line
    rec_line = next(ln for ln in out.splitlines() if "recovery" in ln)
    assert "0.250" in rec_line and "1 none" in rec_line
    # two keys: grouped by their combination (each seed its own group here)
    assert protocol_report.main([str(tmp_path), "--by", "feedforward, seed"]) == 0
    out = capsys.readouterr().out
    assert "feedforward=snn, seed=1 (seeds 1)" in out and "feedforward=ilc, seed=0 (seeds 0)" in out
    # keys whose last parts repeat are named by their last two
    for d in tmp_path.iterdir():
        text = (d / RunDir.CONFIG).read_text()
        (d / RunDir.CONFIG).write_text(text + "ilc: {contexts: 2}\nadaptive_filter: {contexts: 1}\n")
    assert protocol_report.main([str(tmp_path), "--by", "feedforward,adaptive_filter.contexts,ilc.contexts"]) == 0
    out = capsys.readouterr().out
    assert "feedforward=snn, adaptive_filter.contexts=1, ilc.contexts=2 (seeds 0, 1)" in out


def test_protocol_report_orders_numeric_labels_by_value(tmp_path):
    import json

    from experiments.report import protocol_report
    from experiments.run.rundir import RunDir

    for pk in (800, 160, 1600):  # as strings, and as the directories sort: 160, 1600, 800
        d = tmp_path / f"cerebellum.sizes.pk={pk},seed=0"
        d.mkdir()
        (d / RunDir.CONFIG).write_text(f"cerebellum: {{sizes: {{pk: {pk}}}}}\nseed: 0\n")
        (d / RunDir.METRICS).write_text(json.dumps({"status": "finished", "seed": 0,
                                                    "protocol": {"kind": "disturbance", "phases": []}}))
    assert list(protocol_report.collect(tmp_path, "cerebellum.sizes.pk")) == ["160", "800", "1600"]


def test_an_alternation_run_writes_its_summary_figure_and_report(tmp_path, capsys):
    """End to end on a short world (the SNN, 0.4 s trials): the summary in metrics.json matches the
    phases' own RMSEs, the figure is drawn, and protocol_report reads it."""
    from experiments.report import protocol_report

    path = _write(tmp_path, """\
protocol: {kind: alternation, blocks: [train, on_1, off_1]}
phases:
  - {name: pd_off, controller: pd}
  - {name: pd_on, controller: pd, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: train, controller: pd+ff, learning: true, trials: 2}
  - {name: on_1, controller: pd+ff, learning: true, trials: 2, plant: {arm: {payload_mass_kg: 0.125}}}
  - {name: off_1, controller: pd+ff, learning: true, trials: 2}
""")
    status, out, _ = _run([path, "--out", tmp_path / "runs", "--set", "recording.figures=true"], capsys)
    assert status == 0 and "protocol: alternation" in out and "switch cost" in out
    run_dir = _only_run_dir(tmp_path / "runs")
    m = _metrics(run_dir)
    off = m["protocol"]["blocks"][2]
    phases = m["phases"]
    assert off["switch_cost"] == pytest.approx(phases["off_1"]["rmse_deg"][0] / phases["train"]["rmse_deg"][-1])
    assert off["pd_rmse_deg"] == m["phases"]["pd_off"]["rmse_deg"][-1]
    assert (run_dir / "figures" / "protocol.png").stat().st_size > 0
    assert protocol_report.main([str(tmp_path / "runs"), "--wide"]) == 0
    report = capsys.readouterr().out
    assert "off_1 (sine 1 Hz 20 deg): switch cost" in report and "mean switch cost" in report


