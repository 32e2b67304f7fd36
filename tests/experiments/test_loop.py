"""The lock-step loop: the per-phase cerebellum reset, the cascade in each mode, engines in the loop."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from cerebellum_snn.controller import CerebellarController
from experiments.config import Phase
from experiments.configfile import ConfigError, config_from_dict, load_config
from experiments.loop import run_trial
from plant import PamArm, PDController

REPO = Path(__file__).resolve().parents[2]

#: the shipped main config with short 1 Hz trials
SHORT = ["trajectory.frequency_hz=1.0", "trajectory.duration_s=0.5"]


@pytest.fixture(scope="module")
def trained():
    cfg = load_config(REPO / "configs" / "ff_pd.yaml", SHORT)
    arm, pd = PamArm(cfg.plant, dt_s=cfg.dt_s), PDController(cfg.pd, dt_s=cfg.dt_s)
    ctrl = CerebellarController(cfg.cerebellum, dt_ms=cfg.dt_ms, seed=cfg.seed)
    for _ in range(8):
        run_trial(cfg, Phase("train", "pd+ff", True, 1), arm, pd, ctrl)
    return cfg, arm, pd, ctrl


def test_a_reset_trial_starts_from_rest_and_a_carried_one_continues(trained):
    cfg, arm, pd, ctrl = trained
    one_step = load_config(REPO / "configs" / "ff_pd.yaml", SHORT + ["trajectory.duration_s=0.001"])
    run_trial(cfg, Phase("a", "ff", False, 1), arm, pd, ctrl)
    end = (ctrl.decoder.rate_agonist_hz, ctrl.decoder.rate_antagonist_hz)
    assert min(end) > 20.0  # the DCN fire at tens of Hz per cell
    # carried over: one step later the decoder's filtered rates have barely moved
    run_trial(one_step, Phase("b", "ff", False, 1, reset_cerebellum=False), arm, pd, ctrl)
    carried = (ctrl.decoder.rate_agonist_hz, ctrl.decoder.rate_antagonist_hz)
    assert all(abs(c - e) < 0.05 * e for c, e in zip(carried, end))
    # reset: the filter starts from zero, so after one step it holds a small fraction of that
    run_trial(one_step, Phase("c", "ff", False, 1), arm, pd, ctrl)
    reset = (ctrl.decoder.rate_agonist_hz, ctrl.decoder.rate_antagonist_hz)
    assert all(r < 0.05 * e for r, e in zip(reset, end))


def test_reset_cerebellum_is_validated():
    data = {"name": "x", "phases": [{"name": "p", "controller": "pd", "reset_cerebellum": False}]}
    with pytest.raises(ConfigError) as info:
        config_from_dict(data, "test")
    assert "phases.0.reset_cerebellum: must be true with controller 'pd'" in str(info.value)
    assert all(ph.reset_cerebellum for ph in load_config(REPO / "configs" / "ff_pd.yaml").phases)


# ------------------------------------------------------------------------ the cascade, mode by mode


class StubLearner:
    """A feed-forward learner of the loop's interface (experiments.feedforward) whose command is a
    known function of its tick counter, recording what the loop hands it."""

    last_spikes: dict = {}

    def __init__(self):
        self.learning = False
        self.learning_rate_scale = 1.0
        self.ticks = 0
        self.calls = []  # (desired, measured, teaching_error, feedback_pa, returned u_ff)
        self.events = []

    @staticmethod
    def command(k: int) -> float:
        """u_ff of the k-th call [Pa]: 3 kPa plus a 15 kPa, 0.4 s sine, never zero by accident."""
        return 3.0e3 + 1.5e4 * math.sin(2 * math.pi * k / 400.0)

    def reset(self):
        self.events.append("reset")

    def warm_up(self, desired, measured, steps):
        self.events.append(("warm_up", desired, measured, steps))

    def start_trial(self, steps):
        self.events.append(("start_trial", steps))
        self.scale_at_start = self.learning_rate_scale

    def step(self, desired, measured, teaching_error, feedback_pa):
        u = self.command(self.ticks)
        self.ticks += 1
        self.calls.append((desired, measured, teaching_error, feedback_pa, u))
        return u

    def end_trial(self):
        self.events.append("end_trial")

    def state_summary(self):
        return f"stub after {self.ticks} ticks"


class RecordingArm:
    """A real plant.PamArm in every attribute, with the argument of every tick(u) recorded."""

    def __init__(self, arm):
        self._arm = arm
        self.ticks = []

    def __getattr__(self, name):
        return getattr(self._arm, name)

    def tick(self, u, torque_n_m=0.0):
        self.ticks.append(u)
        self._arm.tick(u, torque_n_m)


class RecordingPD:
    """A real plant.PDController with every command it returns recorded."""

    def __init__(self, pd):
        self._pd = pd
        self.commands = []

    def reset(self):
        self._pd.reset()

    def command(self, desired, measured):
        u = self._pd.command(desired, measured)
        self.commands.append(u)
        return u


@pytest.mark.parametrize("mode", ["pd+ff", "ff", "pd"])
def test_the_plant_gets_u_fb_plus_u_ff_in_pd_ff_u_ff_alone_in_ff_and_u_fb_alone_in_pd(mode):
    cfg = load_config(REPO / "configs" / "ff_pd.yaml", ["trajectory.duration_s=0.5"])
    arm = RecordingArm(PamArm(cfg.plant, dt_s=cfg.dt_s))
    pd = RecordingPD(PDController(cfg.pd, dt_s=cfg.dt_s))
    learner = StubLearner()
    series = run_trial(cfg, Phase("p", mode, False, 1), arm, pd, learner).series
    steps = cfg.steps_per_trial
    applied = np.array(arm.ticks)
    u_pd = np.array(pd.commands)  # the PD runs every tick, whatever the mode (the teacher reads it)
    assert len(applied) == len(u_pd) == steps == 500
    u_ff = np.array([StubLearner.command(k) for k in range(steps)])
    if mode == "pd":
        assert learner.calls == [] and learner.events == []  # the learner is never touched
        expected, fb, ff = u_pd, u_pd, np.zeros(steps)
    else:
        assert len(learner.calls) == steps
        assert learner.events == ["reset", ("start_trial", steps), "end_trial"]
        assert [c[3] for c in learner.calls] == list(u_pd)  # the PD command reaches the learner
        fb = u_pd if mode == "pd+ff" else np.zeros(steps)
        expected, ff = fb + u_ff, u_ff
    # exact: the plant received u_fb + u_ff of the same tick, float for float
    assert np.array_equal(applied, expected)
    # and the trace records those two parts (float32, kPa)
    assert np.array_equal(series["u_fb_kpa"], (fb * 1e-3).astype(np.float32))
    assert np.array_equal(series["u_ff_kpa"], (ff * 1e-3).astype(np.float32))
    sum_kpa = series["u_fb_kpa"].astype(np.float64) + series["u_ff_kpa"].astype(np.float64)
    np.testing.assert_allclose(sum_kpa, applied * 1e-3, rtol=0, atol=2e-5)  # float32 rounding of each
    if mode == "ff":
        assert not series["u_fb_kpa"].any() and np.abs(u_pd).max() > 1e3  # computed, not applied
    if mode == "pd":
        assert not series["u_ff_kpa"].any()
    assert np.abs(applied).max() > 1e4  # the commands are not trivially zero


# ------------------------------------------------------------------------ preview


@pytest.mark.parametrize("trajectory", [
    [],  # the main sine
    ["trajectory.phase_deg=-90", "trajectory.offset_deg=5"],
    ["trajectory.kind=sum_of_sines", "trajectory.amplitudes_deg=[12,6]", "trajectory.frequencies_hz=[0.25,0.75]",
     "trajectory.phases_deg=[0,90]"],
    ["trajectory.kind=smooth_random", "trajectory.amplitude_deg=18", "trajectory.frequency_hz=5",
     "trajectory.random_seed=1"],
    ["trajectory.kind=step"],
])
def test_the_learner_sees_the_reference_preview_ms_ahead_and_nothing_else_moves(trajectory):
    base = ["trajectory.duration_s=0.5"] + trajectory
    runs = {}
    for preview_ms in (0.0, 137.0):
        cfg = load_config(REPO / "configs" / "ff_pd.yaml", base + [f"feedforward_preview_ms={preview_ms}"])
        arm = RecordingArm(PamArm(cfg.plant, dt_s=cfg.dt_s))
        pd = RecordingPD(PDController(cfg.pd, dt_s=cfg.dt_s))
        learner = StubLearner()  # its command does not depend on what it is told: the plant runs the same
        series = run_trial(cfg, Phase("p", "pd+ff", False, 1), arm, pd, learner).series
        traj, steps = cfg.trajectory, cfg.steps_per_trial
        # the trajectory's own formula at t + P, for every tick, past the trial's end (0.5 s) too
        lead_s = preview_ms * 1e-3
        told = [c[0] for c in learner.calls]
        assert told == [traj.desired(k * cfg.dt_s + lead_s) for k in range(steps)]
        runs[preview_ms] = (told, series, pd.commands, [c[1:4] for c in learner.calls])
    (told0, series0, pd0, rest0), (told1, series1, pd1, rest1) = runs[0.0], runs[137.0]
    assert told0 == [cfg.trajectory.desired(k * cfg.dt_s) for k in range(steps)]  # P = 0: the reference at t
    if "trajectory.kind=step" not in trajectory:
        assert told1 != told0  # the preview is not a no-op
    # the PD, the teaching signal, the measured state, desired_deg and the errors stay at t
    assert pd1 == pd0 and rest1 == rest0
    assert all(np.array_equal(series0[name], series1[name]) for name in series0)
    expected_deg = np.array([cfg.trajectory.desired(k * cfg.dt_s)[0] for k in range(steps)]) * 180.0 / math.pi
    np.testing.assert_allclose(series1["desired_deg"], expected_deg.astype(np.float32), rtol=0, atol=0)


@pytest.mark.parametrize("trajectory", [
    ["trajectory.phase_deg=-90", "trajectory.offset_deg=5"],
    ["trajectory.kind=sum_of_sines", "trajectory.amplitudes_deg=[12,6]", "trajectory.frequencies_hz=[0.25,0.75]",
     "trajectory.phases_deg=[0,90]"],
    ["trajectory.kind=step"],
])
def test_a_lead_preview_tells_the_learner_the_first_order_lead_and_nothing_else_moves(trajectory):
    base = ["trajectory.duration_s=0.5", "feedforward_preview_ms=137"] + trajectory
    runs = {}
    for kind in ("shift", "lead"):
        cfg = load_config(REPO / "configs" / "ff_pd.yaml", base + [f"feedforward_preview_kind={kind}"])
        arm = RecordingArm(PamArm(cfg.plant, dt_s=cfg.dt_s))
        pd = RecordingPD(PDController(cfg.pd, dt_s=cfg.dt_s))
        learner = StubLearner()
        series = run_trial(cfg, Phase("p", "pd+ff", False, 1), arm, pd, learner).series
        runs[kind] = ([c[0] for c in learner.calls], series, pd.commands)
    traj, steps, dt = cfg.trajectory, cfg.steps_per_trial, cfg.dt_s
    told = runs["lead"][0]
    h = 1e-6  # the acceleration by a central difference of the velocity: not the code's formula
    for k in (0, 1, 211, steps - 1):
        q, v = traj.desired(k * dt)
        a = (traj.desired(k * dt + h)[1] - traj.desired(k * dt - h)[1]) / (2 * h)
        assert told[k] == (pytest.approx(q + 0.137 * v, abs=1e-12), pytest.approx(v + 0.137 * a, rel=1e-6, abs=1e-9))
    if "trajectory.kind=step" in trajectory:
        assert told == runs["shift"][0]  # a held angle: the lead and the shift are the angle itself
    else:
        assert told != runs["shift"][0]
    assert runs["lead"][2] == runs["shift"][2]  # the PD and the plant see the reference at t
    assert all(np.array_equal(runs["lead"][1][n], runs["shift"][1][n]) for n in runs["lead"][1])


@pytest.mark.parametrize("f_hz", [0.25, 0.75, 1.0])
def test_a_low_pass_of_time_constant_p_undoes_the_lead_exactly_and_the_shift_not(f_hz):
    """A map linear in the desired state, ``m = k q + b qdot``, told the lead and passed through
    the decoder's first-order low-pass of time constant P, comes out as ``m`` of the state at t
    (the lead's transfer function is 1 + i w P, the filter's its inverse). Told the shift, it comes
    out with the gain ``|e^{i w P} / (1 + i w P)|``, below 1 by (w P)^2 / 2 to leading order."""
    from experiments.loop import reference
    from plant.trajectory import Trajectory

    p_s, dt, steps = 0.1, 1e-3, 12_000
    traj = Trajectory(amplitude_deg=15.0, frequency_hz=f_hz, duration_s=12.0)
    k_gain, b_gain = 4.6, 0.47  # any linear map [kPa/rad, kPa s/rad]
    alpha = 1.0 - math.exp(-dt / p_s)
    target = np.array([k_gain * q + b_gain * v for q, v in (traj.desired(i * dt) for i in range(steps))])
    out = {}
    for kind in ("lead", "shift"):
        qs, vs = reference(traj, steps, dt, p_s, kind)
        y, ys = 0.0, np.empty(steps)
        for i, (q, v) in enumerate(zip(qs, vs)):
            y += alpha * (k_gain * q + b_gain * v - y)
            ys[i] = y
        out[kind] = ys[steps // 2:]  # six time constants and more: the start has died out
    tail = target[steps // 2:]
    amp = np.sqrt(2) * tail.std()
    # the lead: back to the map at t, up to the filter's discretisation (O(dt / P))
    assert np.abs(out["lead"] - tail).max() < 0.01 * amp
    wp = 2 * math.pi * f_hz * p_s
    gain = abs(np.exp(1j * wp) / (1 + 1j * wp))
    assert np.sqrt(2) * out["shift"].std() == pytest.approx(gain * amp, rel=2e-3)
    assert np.abs(out["shift"] - tail).max() > 0.5 * (1 - gain) * amp


# ------------------------------------------------------------------------ engines in the closed loop


def test_fused_equals_network_run_over_10_s_in_the_closed_loop():
    """The main config's cerebellum, learning on, driving the plant beside the PD for 10 s: the
    engine (a runtime option) changes nothing the loop computes: every trace series, every spike
    of every population and the learned weights are identical. About 10 s of test time."""
    base = load_config(REPO / "configs" / "ff_pd.yaml",
                       ["trajectory.duration_s=10.0", "recording.raster_window_s=10.0"])
    out, engine_types = {}, set()
    for engine in ("network_run", "fused"):
        cfg = dataclasses.replace(base, runtime=dataclasses.replace(base.runtime, engine=engine))
        arm, pd = PamArm(cfg.plant, dt_s=cfg.dt_s), PDController(cfg.pd, dt_s=cfg.dt_s)
        ctrl = CerebellarController(cfg.cerebellum, dt_ms=cfg.dt_ms, seed=cfg.seed, runtime=cfg.runtime)
        engine_types.add(type(ctrl.engine).__name__)
        w0 = ctrl.gr_pk_weights.clone()
        result = run_trial(cfg, Phase("train", "pd+ff", True, 1), arm, pd, ctrl)
        out[engine] = (result, ctrl.gr_pk_weights.clone(), w0)
    assert len(engine_types) == 2  # two different engine objects did the stepping
    (a, wa, w0), (b, wb, _) = out["network_run"], out["fused"]
    assert a.series.keys() == b.series.keys()
    for name in a.series:
        assert np.array_equal(a.series[name], b.series[name]), name
    assert a.raster.keys() == b.raster.keys() and len(a.raster) == 5
    for name in a.raster:
        assert a.raster[name].shape[0] == 10_000, name  # the whole trial
        assert np.array_equal(a.raster[name], b.raster[name]), name
    assert torch.equal(wa, wb)
    # it did run, learn and move the arm
    assert a.raster["io"].sum() > 1000 and a.raster["pk"].sum() > 10_000
    assert (wa - w0).abs().max() > 0.01
    assert np.abs(a.series["u_ff_kpa"]).max() > 1.0 and np.abs(a.series["measured_deg"]).max() > 10.0


def test_each_trial_tells_the_learner_its_phase_learning_rate_scale():
    cfg = load_config(REPO / "configs" / "ff_pd.yaml", ["trajectory.duration_s=0.1"])
    arm, pd = PamArm(cfg.plant, dt_s=cfg.dt_s), PDController(cfg.pd, dt_s=cfg.dt_s)
    learner = StubLearner()
    run_trial(cfg, Phase("slow", "pd+ff", True, 1, learning_rate_scale=0.3), arm, pd, learner)
    assert learner.scale_at_start == 0.3  # set before the trial's first tick
    run_trial(cfg, Phase("test", "ff", False, 1), arm, pd, learner)
    assert learner.scale_at_start == 1.0  # a phase without one: the configured rates again


@pytest.mark.parametrize("preview_ms", [0.0, 100.0])
def test_a_warm_up_runs_the_learner_on_the_first_desired_state_before_the_trial(preview_ms):
    cfg = load_config(REPO / "configs" / "ff_pd.yaml", ["trajectory.duration_s=0.1", "feedforward_warmup_ms=250",
                                                         f"feedforward_preview_ms={preview_ms}"])
    arm, pd = PamArm(cfg.plant, dt_s=cfg.dt_s), PDController(cfg.pd, dt_s=cfg.dt_s)
    learner = StubLearner()
    run_trial(cfg, Phase("p", "ff", False, 1), arm, pd, learner)
    traj = cfg.trajectory  # the shipped sine: q_d(t) = A sin(w t), qdot_d = A w cos(w t)
    a, w, lead = math.radians(traj.amplitude_deg), 2 * math.pi * traj.frequency_hz, preview_ms * 1e-3
    (_, desired, measured, steps), start = learner.events[1], learner.events[2]
    assert learner.events[0] == "reset" and start == ("start_trial", 100)  # then the trial's own ticks
    assert steps == 250 and measured == (traj.start_rad, 0.0)  # the arm held at rest where it starts
    assert desired == pytest.approx((a * math.sin(w * lead), a * w * math.cos(w * lead)), abs=1e-12)
    assert learner.ticks == 100  # the warm-up's ticks are not the trial's: it went through warm_up only
    run_trial(dataclasses.replace(cfg, feedforward_warmup_ms=0.0), Phase("q", "ff", False, 1), arm, pd, learner)
    assert not any(e[0] == "warm_up" for e in learner.events[3:] if isinstance(e, tuple))  # 0: none


@pytest.mark.parametrize("kind", ["shift", "lead"])
def test_a_warm_up_on_the_desired_state_holds_the_reference_without_its_preview(kind):
    # The shipped sine q_d = A sin(w t) at t = 0: the desired state is (0, A w) whatever the
    # preview; the previewed one is (A sin(w P), A w cos(w P)) shifted, and (0 + P A w, A w + P 0)
    # led, since qddot_d(0) = 0. The warm-up holds the first with `desired`, the second with
    # `preview` (the default).
    overrides = ["trajectory.duration_s=0.1", "feedforward_warmup_ms=250", "feedforward_preview_ms=100",
                 f"feedforward_preview_kind={kind}"]
    traj = load_config(REPO / "configs" / "ff_pd.yaml", overrides).trajectory
    a, w, lead = math.radians(traj.amplitude_deg), 2 * math.pi * traj.frequency_hz, 0.1
    previewed = (a * math.sin(w * lead), a * w * math.cos(w * lead)) if kind == "shift" else (a * w * lead, a * w)
    for state, expected in (("preview", previewed), ("desired", (0.0, a * w))):
        cfg = load_config(REPO / "configs" / "ff_pd.yaml", overrides + [f"feedforward_warmup_state={state}"])
        arm, pd = PamArm(cfg.plant, dt_s=cfg.dt_s), PDController(cfg.pd, dt_s=cfg.dt_s)
        learner = StubLearner()
        run_trial(cfg, Phase("p", "ff", False, 1), arm, pd, learner)
        (_, desired, measured, steps) = learner.events[1]
        assert steps == 250 and measured == (traj.start_rad, 0.0)
        assert desired == pytest.approx(expected, abs=1e-12)
