"""An external torque on the joint: the disturbance a trial may carry (config ``disturbance:``).

Kinds, with ``tau = torque_n_m`` (positive in the direction muscle 1 pulls, as the angle)::

    none:   tau_ext(t) = 0
    pulse:  tau_ext(t) = tau  for start_s <= t < start_s + duration_s, else 0
    step:   tau_ext(t) = tau  for t >= start_s

It enters the equation of motion beside the muscles' torque (:mod:`plant.arm`)::

    J theta'' = r (F1 - F2) + tau_ext - friction - gravity + end stops

and is held over each control tick (its value at the tick's start), as the command is.

What the muscles can hold: a torque pushing towards +theta is resisted by muscle 2 alone, at
best with P2 at the supply pressure and P1 at zero (static force, no velocity), against gravity
too; towards -theta by muscle 1. The largest torque the pair holds over the angles a reference
visits (:func:`holding_torque_n_m`) is the smaller of the two margins at the worst angle; a
disturbance beyond it would push the arm into its end stops whatever the controller does, so a
config asking for one is refused (:func:`disturbance_problems`). Friction, which would help, is
left out: the bound is conservative.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from typing import Literal

import numpy as np

from plant.errors import ParameterError, check_non_negative
from plant.system import static_torque_n_m

__all__ = ["Disturbance", "disturbance_problems", "holding_torque_n_m"]


@dataclasses.dataclass(frozen=True)
class Disturbance:
    """External joint torque over one trial (see the module docstring)."""

    kind: Literal["none", "pulse", "step"] = "none"
    torque_n_m: float = 0.0  #: [N m] tau, positive towards +theta
    start_s: float = 1.0  #: [s] onset, from the trial's start
    duration_s: float = 0.2  #: [s] length of a pulse (not used by a step)

    def __post_init__(self):
        problems: list[tuple[str, str]] = []
        if not math.isfinite(self.torque_n_m):
            problems.append(("torque_n_m", f"must be finite, got {self.torque_n_m!r}"))
        check_non_negative(problems, "start_s", self.start_s, "s")
        if self.kind == "pulse" and not (math.isfinite(self.duration_s) and self.duration_s > 0):
            problems.append(("duration_s", f"must be > 0 s for a pulse, got {self.duration_s!r}"))
        if self.kind != "none" and self.torque_n_m == 0.0 and not problems:
            problems.append(("torque_n_m", f"must not be 0 for a {self.kind} (use kind: none for no disturbance)"))
        if problems:
            raise ParameterError(problems)

    @property
    def active(self) -> bool:
        """Whether the trial is disturbed at all."""
        return self.kind != "none"

    @property
    def end_s(self) -> float:
        """When the torque stops [s]: a pulse's end, inf for a step, 0 for none."""
        if self.kind == "pulse":
            return self.start_s + self.duration_s
        return math.inf if self.kind == "step" else 0.0

    def torque_at(self, t_s: float) -> float:
        """tau_ext(t) [N m]."""
        if self.kind == "none" or t_s < self.start_s or t_s >= self.end_s:
            return 0.0
        return self.torque_n_m

    def series(self, steps: int, dt_s: float) -> np.ndarray:
        """tau_ext at the start of each of ``steps`` ticks of ``dt_s`` [N m] (the loop's values).

        Tick k is on when ``start_s <= k dt < end_s`` with both ends rounded to the nearest tick
        (so 1 s to 1.2 s at 1 ms is ticks 1000 to 1199, whatever the floating-point sums give).
        """
        out = np.zeros(steps)
        if self.active:
            first = round(self.start_s / dt_s)
            last = steps if self.kind == "step" else round(self.end_s / dt_s)
            out[min(first, steps):min(last, steps)] = self.torque_n_m
        return out


@functools.lru_cache(maxsize=1024)  # a pure function of frozen parameters, asked once per phase
def holding_torque_n_m(plant, reach_rad: float, samples: int = 201) -> float:
    """The largest external torque [N m] the muscles hold at every angle in [-reach, reach].

    ``plant``: a :class:`plant.system.PlantParams`. Static forces (Tondu-Lopez, no velocity) at
    the supply pressure for the resisting muscle and zero for the other, minus the gravity torque
    the resisting muscle must also carry; the minimum over the angles and both directions.
    """
    ps = plant.valve.supply_pressure_gauge_pa
    best = math.inf
    for theta in np.linspace(-reach_rad, reach_rad, samples):
        # u = +Ps: muscle 1 at the supply, muscle 2 empty, resisting a push towards -theta; u = -Ps:
        # muscle 2 resisting a push towards +theta (the set points P0 +- u clipped to [0, Ps])
        best = min(best, static_torque_n_m(plant, theta, ps), -static_torque_n_m(plant, theta, -ps))
    return max(best, 0.0)


def disturbance_problems(disturbance: Disturbance, plant, reach_rad: float) -> list[tuple[str, str]]:
    """``(field, message)`` pairs: a torque beyond :func:`holding_torque_n_m` over the reference's
    angles [-reach, reach] (``reach_rad``: the largest |desired angle|)."""
    if not disturbance.active:
        return []
    limit = holding_torque_n_m(plant, reach_rad)
    if abs(disturbance.torque_n_m) > limit:
        return [("torque_n_m", f"|{disturbance.torque_n_m:g}| N m is beyond what the muscles can hold on this arm over "
                               f"the reference's angles (+-{math.degrees(reach_rad):.4g} deg): at most {limit:.4g} N m "
                               f"(the resisting muscle at the supply pressure, the other empty, against gravity)")]
    return []
