"""Iterative learning control on a discrete first-order plant, against the lifted-system
prediction written from scratch (Q from scipy), plus trial bookkeeping, persistence and
validation."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.signal

from baselines import ILCParams, IterativeLearningController, ParameterError
from baselines.ilc import delay_problems

A, B = 0.9, 0.1  #: the plant y(k+1) = A y(k) + B u(k), unit DC gain
N = 1000  #: steps per trial (dt = 1 ms: a 1 s trial)
K = np.arange(N)
REFERENCE = 0.5 * (1 - np.cos(2 * np.pi * K / N)) + 0.2 * np.sin(6 * np.pi * K / N)  # starts at y(0) = 0


def run_trial(ilc, kp=0.0, steps=N):
    """One trial: e(k) = r(k) - y(k) is measured before tick k's command; u = u_ff + kp e."""
    ilc.reset()
    ilc.start_trial(steps)
    y = 0.0
    error, command = np.zeros(steps), np.zeros(steps)
    for k in range(steps):
        error[k] = REFERENCE[k] - y
        u_fb = kp * error[k]
        command[k] = ilc.step((REFERENCE[k], 0.0), (y, 0.0), 0.0, u_fb)
        y = A * y + B * (command[k] + u_fb)
    ilc.end_trial()
    return error, command


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def angle_ilc(gain_p, q_cutoff_hz=None, learning=True):
    ilc = IterativeLearningController(
        ILCParams(error="angle", gain_p=gain_p, lead_ms=1.0, q_cutoff_hz=q_cutoff_hz), 1.0
    )
    ilc.learning = learning
    return ilc


def lifted_errors(gain_p, trials, q_cutoff_hz=None):
    """The same ILC in lifted form: e = r - M u, M[k, i] = B A^(k-1-i) (i < k); the update
    u <- Q(u + L e(min(i + 1, N - 1))), Q = scipy.signal.filtfilt of butter(2) or the identity."""
    i, k = np.meshgrid(np.arange(N), np.arange(N))
    lifted = np.where(i < k, B * A ** np.clip(k - 1 - i, 0, None), 0.0)
    shift = np.minimum(np.arange(N) + 1, N - 1)
    q = (lambda v: v) if q_cutoff_hz is None else (
        lambda v: scipy.signal.filtfilt(*scipy.signal.butter(2, q_cutoff_hz / 500.0), v))
    u, errors = np.zeros(N), []
    for _ in range(trials):
        e = REFERENCE - lifted @ u
        errors.append(e)
        u = q(u + gain_p * e[shift])
    return errors


def test_converges_monotonically_to_zero_inside_the_condition():
    """|1 - L B| = 0.9 < 1 (Arimoto et al. 1984) and, for monotone convergence of the whole trial,
    L B = 0.1 < 2 (1 - A) = 0.2 (the lead-shifted plant B / (1 - A e^{-jw}) stays inside the disc
    |1 - L G| < 1 at every frequency)."""
    ilc = angle_ilc(gain_p=1.0)
    expected = lifted_errors(1.0, 60)
    errors = [run_trial(ilc)[0] for _ in range(60)]
    for got, want in zip(errors, expected):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    rmss = [rms(e) for e in errors]
    assert all(b < a for a, b in zip(rmss, rmss[1:]))
    assert rmss[-1] < 1e-4 * rmss[0]
    assert ilc.last_error_rms == pytest.approx(rmss[-1], rel=1e-12)


def test_q_filter_converges_to_the_q_filtered_limit_and_stays():
    """With Q (20 Hz) the fixed point u = Q(u + L e(u)) leaves a non-zero error; every trial matches
    the lifted iteration with scipy's filtfilt, the distance to the limit never grows, and the RMS
    after the first trials does not rise (tolerance: 1e-9 of the limit, rounding)."""
    ilc = angle_ilc(gain_p=1.0, q_cutoff_hz=20.0)
    trials = 80
    expected = lifted_errors(1.0, trials, q_cutoff_hz=20.0)
    errors = [run_trial(ilc)[0] for _ in range(trials)]
    for got, want in zip(errors, expected):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    rmss = np.array([rms(e) for e in errors])
    limit = rmss[-1]
    assert 1e-4 < limit < 1e-2 * rmss[0]  # far better than no feed-forward, but not zero
    distance = [rms(e - errors[-1]) for e in errors]
    assert all(b <= a for a, b in zip(distance[:-1], distance[1:-1]))
    assert np.all(np.diff(rmss[3:]) <= 1e-9 * limit)
    assert np.ptp(rmss[-10:]) < 1e-3 * limit  # it stays


def test_diverges_outside_the_condition():
    """|1 - L B| = 1.5 > 1: the error grows from trial to trial."""
    ilc = angle_ilc(gain_p=25.0)
    rmss = [rms(run_trial(ilc)[0]) for _ in range(12)]
    assert all(b > a for a, b in zip(rmss, rmss[1:]))
    assert rmss[-1] > 1e3 * rmss[0]
    assert ilc.last_error_rms == pytest.approx(rmss[-1]) and ilc.last_update_rms_pa > 1e3


@pytest.mark.parametrize("q_cutoff_hz", [None, 20.0])
def test_zero_gain_repeats_the_first_trial_exactly(q_cutoff_hz):
    ilc = angle_ilc(gain_p=0.0, q_cutoff_hz=q_cutoff_hz)
    first_error, first_command = run_trial(ilc)
    for _ in range(5):
        error, command = run_trial(ilc)
        np.testing.assert_array_equal(error, first_error)
        np.testing.assert_array_equal(command, first_command)


def test_feedback_error_ilc_converges_with_a_p_controller():
    """error pd_output: e = u_fb = kp (r - y); the closed loop y(k+1) = (A - B kp) y + B u_ff + B kp r
    and L kp B = 0.1 < 2 (1 - (A - B kp)) = 0.6: the feedback command and the tracking error vanish."""
    kp = 2.0
    ilc = IterativeLearningController(ILCParams(error="pd_output", gain_p=0.5, lead_ms=1.0, q_cutoff_hz=None), 1.0)
    ilc.learning = True
    rmss = [rms(run_trial(ilc, kp=kp)[0]) for _ in range(60)]
    assert all(b < a for a, b in zip(rmss, rmss[1:]))
    assert rmss[-1] < 1e-4 * rmss[0]
    assert ilc.last_error_rms == pytest.approx(kp * rmss[-1], rel=1e-9)  # the error recorded is u_fb [Pa]
    # the learned command is the plant's inverse on the reference: u(k) = (r(k+1) - A r(k)) / B
    inverse = (REFERENCE[1:] - A * REFERENCE[:-1]) / B
    np.testing.assert_allclose(ilc.weights()["command_pa"][:-1], inverse, atol=1e-3 * np.abs(inverse).max())


def test_derivative_gain_and_lead_follow_the_update_equation():
    """u_new = Q[u + L_p e(k + l) + L_d de/dt(k + l)] for a known e, written with numpy.gradient."""
    p = ILCParams(error="angle", gain_p=3.0, gain_d_s=0.02, lead_ms=4.0, q_cutoff_hz=None, command_limit_pa=50.0)
    ilc = IterativeLearningController(p, dt_ms=2.0)
    e = np.sin(np.linspace(0, 7, 300)) * 20
    u = np.random.default_rng(0).normal(0, 10, 300)
    lead = 2  # 4 ms at 2 ms per step
    shifted = np.concatenate([e[lead:], np.full(lead, e[-1])])
    expected = np.clip(u + 3.0 * shifted + 0.02 * np.gradient(shifted, 2e-3), -50.0, 50.0)
    np.testing.assert_allclose(ilc.updated_command(u, e), expected, rtol=1e-12)


# ---------------------------------------------------------------- trial bookkeeping
def test_learning_off_replays_the_command():
    ilc = angle_ilc(gain_p=1.0)
    run_trial(ilc)
    run_trial(ilc)
    command = ilc.weights()["command_pa"].copy()
    ilc.learning = False
    for _ in range(3):
        _, replayed = run_trial(ilc)
        np.testing.assert_array_equal(replayed, command)
        assert ilc.last_update_rms_pa == 0.0
    np.testing.assert_array_equal(ilc.weights()["command_pa"], command)


def test_a_trial_of_another_length_is_refused_naming_both():
    ilc = angle_ilc(gain_p=1.0)
    run_trial(ilc)
    with pytest.raises(ValueError, match=r"1000 steps.*999 steps"):
        ilc.start_trial(999)
    ilc.reset()  # reset keeps the command and its length
    with pytest.raises(ValueError, match=r"1000.*1001"):
        ilc.start_trial(1001)
    run_trial(ilc)  # the stored length still works


def test_steps_past_the_trial_and_incomplete_trials_are_refused():
    ilc = angle_ilc(gain_p=1.0)
    with pytest.raises(ValueError, match="start_trial"):
        ilc.step((0.0, 0.0), (0.0, 0.0), 0.0, 0.0)
    ilc.start_trial(3)
    for _ in range(2):
        ilc.step((1.0, 0.0), (0.0, 0.0), 0.0, 0.0)
    with pytest.raises(ValueError, match="2 of 3 steps"):
        ilc.end_trial()
    ilc.step((1.0, 0.0), (0.0, 0.0), 0.0, 0.0)
    with pytest.raises(ValueError, match="step 4 of a trial of 3 steps"):
        ilc.step((1.0, 0.0), (0.0, 0.0), 0.0, 0.0)
    ilc.end_trial()
    with pytest.raises(ValueError, match="without start_trial"):
        ilc.end_trial()
    for bad in (0, -4, 2.5, True):
        with pytest.raises(ValueError, match="integer > 0"):
            ilc.start_trial(bad)


def test_an_aborted_trial_leaves_the_command_alone():
    ilc = angle_ilc(gain_p=1.0)
    run_trial(ilc)
    command = ilc.weights()["command_pa"].copy()
    ilc.reset()
    ilc.start_trial(N)
    for k in range(10):
        ilc.step((5.0, 0.0), (0.0, 0.0), 0.0, 0.0)
    # the loop drops the trial: no end_trial; the next trial starts clean
    error, _ = run_trial(ilc)
    np.testing.assert_array_equal(ilc.weights()["command_pa"], ilc.updated_command(command, error))


def test_non_finite_input_is_refused():
    ilc = angle_ilc(gain_p=1.0)
    ilc.start_trial(5)
    with pytest.raises(ValueError, match="non-finite"):
        ilc.step((0.0, 0.0), (0.0, 0.0), 0.0, math.nan)


# ---------------------------------------------------------------- persistence
def test_state_dict_resumes_bit_identically_mid_trial():
    p = ILCParams(gain_p=0.5, gain_d_s=1e-3, lead_ms=3.0, q_cutoff_hz=30.0)
    ilc = IterativeLearningController(p, 1.0)
    ilc.learning = True
    run_trial(ilc, kp=2.0)
    run_trial(ilc, kp=2.0)

    def finish(learner, k0, y0):  # the rest of a trial from tick k0 and plant state y0, then one more trial
        y, out = y0, []
        for k in range(k0, N):
            u_fb = 2.0 * (REFERENCE[k] - y)
            u = learner.step((REFERENCE[k], 0.0), (y, 0.0), 0.0, u_fb)
            out.append(u)
            y = A * y + B * (u + u_fb)
        learner.end_trial()
        return np.concatenate([out, *run_trial(learner, kp=2.0)])

    ilc.reset()
    ilc.start_trial(N)
    y = 0.0
    for k in range(400):
        u_fb = 2.0 * (REFERENCE[k] - y)
        y = A * y + B * (ilc.step((REFERENCE[k], 0.0), (y, 0.0), 0.0, u_fb) + u_fb)
    state = ilc.state_dict()
    continued = finish(ilc, 400, y)
    restored = IterativeLearningController(p, 1.0)
    restored.load_state_dict(state)
    np.testing.assert_array_equal(finish(restored, 400, y), continued)
    assert restored.state_dict()["trials_completed"] == ilc.trials_completed == 4
    np.testing.assert_array_equal(restored.weights()["command_pa"], ilc.weights()["command_pa"])


# ---------------------------------------------------------------- validation
def test_defaults():
    p = ILCParams()
    assert (p.error, p.gain_p, p.gain_d_s, p.lead_ms, p.q_cutoff_hz, p.command_limit_pa) == (
        "pd_output", 0.5, 0.0, 20.0, 10.0, None)


@pytest.mark.parametrize("change, field", [
    (dict(error="velocity"), "error"),
    (dict(gain_p=math.nan), "gain_p"),
    (dict(gain_d_s=math.inf), "gain_d_s"),
    (dict(lead_ms=-1.0), "lead_ms"),
    (dict(q_cutoff_hz=0.0), "q_cutoff_hz"),
    (dict(q_cutoff_hz=math.inf), "q_cutoff_hz"),
    (dict(command_limit_pa=-5.0), "command_limit_pa"),
])
def test_bad_params_name_the_field(change, field):
    with pytest.raises(ParameterError) as info:
        ILCParams(**change)
    assert field in [name for name, _ in info.value.problems], info.value.problems


def test_step_dependent_problems():
    p = ILCParams(lead_ms=2.5, q_cutoff_hz=600.0)
    assert [name for name, _ in delay_problems(p, 1.0)] == ["lead_ms", "q_cutoff_hz"]
    assert delay_problems(p, 0.5) == []
    with pytest.raises(ValueError, match="lead_ms"):
        IterativeLearningController(p, 1.0)
    with pytest.raises(ValueError, match="Nyquist"):
        IterativeLearningController(dataclasses.replace(p, lead_ms=2.0), 1.0)
    IterativeLearningController(p, 0.5)


def test_the_context_cannot_change_during_a_trial():
    ilc = IterativeLearningController(ILCParams(contexts=2), 1.0)
    ilc.start_trial(10)
    ilc.step((0.0, 0.0), (0.0, 0.0), 0.0, 1.0)
    with pytest.raises(ValueError, match="context changed from 0 to 1 during a trial"):
        ilc.context = 1
    ilc.context = 0  # the same label is no change
