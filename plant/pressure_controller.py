"""Air pressure feedback controller: one pressure loop per muscle driving its on/off valves.

Set points from the outer loop's pressure difference ``u`` [Pa] and the mean pressure ``P0``::

    P1* = clip(P0 + u, 0, P_supply),  P2* = clip(P0 - u, 0, P_supply)   (gauge)

Two laws, chosen by ``kind``; both are evaluated at the start of every integrator substep
(10 kHz at the defaults) and held over it.

``"bang_bang"`` (default): three states with a deadband ``d`` on the error ``e = P* - P``::

    command = +1 (fill) if e > d,  -1 (exhaust) if e < -d,  0 (hold) otherwise

``"pwm"``: a proportional duty cycle ``D = clip(e / e_full, -1, 1)`` sampled at the start of
each PWM period ``T``; the valve of sign(D) opens for ``|D| T`` (rounded to substeps), pulses
shorter than the valve's minimum pulse are dropped.

``"proportional"``: a continuous opening ``y* = clip(e / e_open, -1, 1)``, the inlet opening
towards ``y*`` when it is positive and the exhaust towards ``-y*`` when it is negative, through the
same first-order valve lag as the on/off commands. It stands for a proportional valve under a
continuous pressure loop, which is what the authors' Simulink model has (a PI on the pressure
error driving a 4-way spool valve; Zhang et al.'s code, ``Para_in.m`` and the model's pressure
subsystems, Yujia-Zhang0913/bindsnet on GitHub; docs/model.md section 4, item 15). It has no
hold band: at rest the flow is zero only at ``e = 0``, so the pressure settles on its set point,
and on a moving set point it lags by the error that opens the valve enough for the flow asked.
``e_open`` (5 kPa) is ours: the authors' spool stroke is not in their parameter file. It was
chosen on the pressure loop and PD alone, as the widest opening band with which the main job's PD
loop shows no oscillation up to 0.15 kg of payload; a slower inner loop (10 kPa and up) puts
enough lag into the PD loop for it to oscillate even on the nominal arm (docs/model.md 1.6,
``scripts/pressure_step.py``).

Why bang-bang by default: it is what the paper's cascade describes ("opens and closes the
solenoid valves" on the pressure error), it needs no extra state, and with on/off valves it
reaches the set point at the valves' full flow, the fastest pressure response these valves allow.
Its deadband, 8 kPa, is ours (no source was found for a deadband range used on PAM test
benches), chosen above the pressure that keeps flowing while a valve closes (flow rate times
switching time, about 5 kPa here) for fear of chatter; counted at every substep, narrower bands
down to 0.5 kPa do not chatter in this model (``scripts/valve_switching.py``, docs/model.md 1.6).
PWM trades speed for a smoother, proportional pressure loop and remains available for
comparisons.
"""
from __future__ import annotations

import dataclasses
import math
from typing import Literal

import numba

from plant.errors import ParameterError, check_non_negative, check_positive

#: the pressure loop's laws, in the order of their numeric codes (:attr:`PressureControllerParams.kind_code`)
KINDS = ("bang_bang", "pwm", "proportional")


@dataclasses.dataclass(frozen=True)
class PressureControllerParams:
    """Set-point generation (mean pressure P0) and the per-muscle pressure loop."""

    #: [Pa] P0, gauge mean pressure of both muscles: sets the joint stiffness
    mean_pressure_gauge_pa: float = 3.0e5
    kind: Literal["bang_bang", "pwm", "proportional"] = "bang_bang"
    deadband_pa: float = 8.0e3              #: [Pa] bang-bang half width of the hold band
    pwm_period_s: float = 0.01              #: [s] PWM period (100 Hz)
    pwm_min_pulse_s: float = 0.002          #: [s] shortest pulse the valve can make
    pwm_full_duty_error_pa: float = 50.0e3  #: [Pa] pressure error that gives 100 % duty
    #: [Pa] ``proportional``: the pressure error that opens a valve fully
    proportional_full_opening_error_pa: float = 5.0e3

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        check_non_negative(problems, "mean_pressure_gauge_pa", self.mean_pressure_gauge_pa, "Pa")
        if self.kind not in KINDS:
            problems.append(("kind", f"must be one of {', '.join(map(repr, KINDS))}, got {self.kind!r}"))
        check_non_negative(problems, "deadband_pa", self.deadband_pa, "Pa")
        check_positive(problems, "pwm_period_s", self.pwm_period_s, "s")
        check_non_negative(problems, "pwm_min_pulse_s", self.pwm_min_pulse_s, "s")
        if math.isfinite(self.pwm_min_pulse_s) and self.pwm_min_pulse_s >= self.pwm_period_s:
            problems.append(("pwm_min_pulse_s", f"must be < pwm_period_s = {self.pwm_period_s} "
                             f"s, got {self.pwm_min_pulse_s!r}"))
        check_positive(problems, "pwm_full_duty_error_pa", self.pwm_full_duty_error_pa, "Pa")
        check_positive(problems, "proportional_full_opening_error_pa", self.proportional_full_opening_error_pa, "Pa")
        if problems:
            raise ParameterError(problems)

    @property
    def kind_code(self) -> int:
        """0 for bang-bang, 1 for PWM, 2 for proportional (the numeric form the tick kernel uses)."""
        return KINDS.index(self.kind)


@numba.njit(cache=True)
def bang_bang_command(error_pa, deadband_pa):
    """Three-state valve command: +1 fill, -1 exhaust, 0 hold."""
    if error_pa > deadband_pa:
        return 1.0
    if error_pa < -deadband_pa:
        return -1.0
    return 0.0


@numba.njit(cache=True)
def pwm_pulse_substeps(error_pa, full_duty_error_pa, substeps_per_period, min_pulse_substeps):
    """Signed pulse length [substeps] for one PWM period (0 if shorter than the minimum)."""
    duty = error_pa / full_duty_error_pa
    if duty > 1.0:
        duty = 1.0
    elif duty < -1.0:
        duty = -1.0
    pulse = math.floor(abs(duty) * substeps_per_period + 0.5)
    if pulse < min_pulse_substeps or pulse == 0.0:
        return 0.0
    return pulse if duty > 0.0 else -pulse


@numba.njit(cache=True)
def proportional_opening(error_pa, full_opening_error_pa):
    """Signed valve opening in [-1, 1] (+ the inlet, - the exhaust) for a pressure error."""
    opening = error_pa / full_opening_error_pa
    if opening > 1.0:
        return 1.0
    if opening < -1.0:
        return -1.0
    return opening
