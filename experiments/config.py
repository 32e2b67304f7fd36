"""The experiment config: typed, validated, frozen objects, one per block of the YAML file.

:class:`Config` is the whole experiment; its blocks are the plant's and the cerebellum's own
parameter groups (``plant``, ``pd``, ``cerebellum``), the reference (:class:`plant.Trajectory`),
how the cerebellum is run (``runtime``, :class:`cerebellum_snn.runtime.RuntimeOptions`) and the
experiment's own groups below (``teaching``, ``phases``, ``recording``). Each group checks its
own fields; :class:`Config` checks what lies between groups. Reading a file and ``--set``
overrides into a :class:`Config` is :mod:`experiments.configfile`. Importing this module does not
import torch or BindsNET.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Literal

from baselines import AdaptiveFilterParams, ILCParams
from baselines import adaptive_filter as _adaptive_filter
from baselines import ilc as _ilc
from cerebellum_snn.construction import controller_problems
from cerebellum_snn.params import CerebellumParams
from cerebellum_snn.runtime import RuntimeOptions
from plant import Disturbance, PDParams, PlantParams
from plant.disturbance import disturbance_problems
from plant.errors import ParameterError, check_non_negative, check_positive
from plant.system import holding_pressure_difference_pa, tick_problems
from plant.trajectory import Trajectory

from .phase import MAX_NAME, Phase, _default_phases, _raise_if, _short
from .protocols import Protocol, protocol_problems

#: the feed-forward learners: the spiking cerebellum and the two yardsticks of :mod:`baselines`
Feedforward = Literal["snn", "adaptive_filter", "ilc"]

DT_MS_RANGE = (1e-3, 10.0)  #: [ms] the allowed tick
MAX_WARMUP_MS = 10_000.0  #: [ms] the longest ``feedforward_warmup_ms`` (more than a trial is rarely meant)
_NAME_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*")


@dataclass(frozen=True)
class Teaching:
    """The teaching (error) signal sent to the inferior olive, made dimensionless.

    ``error``:     e = (e_angle + velocity_gain_s * e_velocity) / radians(error_scale_deg),
                   the EDLUT form Kp*e + Kv*de (Luque et al. 2011; Abadia et al. 2021).
    ``pd_output``: e = u_fb / pd_output_scale_pa, feedback-error learning (Kawato 1987): the
                   feedback command itself is the error of the feed-forward one.
    |e| >= 1 drives the olive cells of that sign to their maximum rate.
    """

    signal: Literal["error", "pd_output"] = "error"
    velocity_gain_s: float = 0.1  #: [s] Kv / Kp
    error_scale_deg: float = 5.0  #: [deg]
    pd_output_scale_pa: float = 50e3  #: [Pa]

    def __post_init__(self):
        p: list[tuple[str, str]] = []
        check_non_negative(p, "velocity_gain_s", self.velocity_gain_s, "s")
        check_positive(p, "error_scale_deg", self.error_scale_deg, "deg")
        check_positive(p, "pd_output_scale_pa", self.pd_output_scale_pa, "Pa")
        _raise_if(p)


@dataclass(frozen=True)
class Recording:
    """What the run directory keeps besides metrics.

    A raster window longer than a trial records the whole trial (not an error: shortened test
    and sweep configs keep the default window).
    """

    raster_window_s: float = 1.0  #: [s] spike raster of every population, start of the trial
    trace_all_trials: bool = False  #: keep every trial's time series, not only each phase's last
    #: [MB] a run whose estimated memory (its series, rasters, network and saved states,
    #: :mod:`experiments.memory`, checked by :func:`experiments.configfile.config_from_dict`)
    #: exceeds this is refused before it starts; ``.inf``: no limit
    max_memory_mb: float = field(default=4096.0, metadata={"allow_infinite": True})

    def __post_init__(self):
        p: list[tuple[str, str]] = []
        check_non_negative(p, "raster_window_s", self.raster_window_s, "s")
        if not self.max_memory_mb > 0:
            p.append(("max_memory_mb", f"must be > 0 MB (or .inf for no limit), got {self.max_memory_mb!r}"))
        _raise_if(p)


@dataclass(frozen=True)
class Config:
    """A whole experiment. Field names follow DESIGN.md's config skeleton."""

    name: str = "experiment"
    seed: int = 0
    dt_ms: float = 1.0  #: [ms] one closed-loop tick: one BindsNET step, one plant tick
    trajectory: Trajectory = field(default_factory=Trajectory)
    plant: PlantParams = field(default_factory=PlantParams)
    #: an external torque on the joint in every trial (a phase may carry its own); kind none: no torque
    disturbance: Disturbance = field(default_factory=Disturbance)
    pd: PDParams = field(default_factory=PDParams)
    #: which learner is the feed-forward block (DESIGN.md); its parameters are the block of that name
    feedforward: Feedforward = "snn"
    #: [ms] the feed-forward block's control period: it samples its inputs and updates its command
    #: every this many ms, the learner stepping every tick on the held inputs and its command the
    #: mean over the period, applied over the next one (Zhang et al.'s code: 100 ms); None: every
    #: tick (:class:`experiments.feedforward.SampleAndHold`)
    feedforward_period_ms: float | None = None
    #: [ms] preview: the feed-forward learner's desired state at time t is the reference's at
    #: t + this (a feed-forward controller knows the reference ahead; past the trial's end the
    #: reference's formula runs on). The PD, the teaching signal and the errors stay at t. 0: none
    feedforward_preview_ms: float = 0.0
    #: how the preview P is formed. ``shift``: the reference at t + P, ``(q_d(t + P), qdot_d(t +
    #: P))``. ``lead``: the first-order lead ``(q_d + P qdot_d, qdot_d + P qddot_d)`` at t, which a
    #: first-order low-pass of time constant P (the SNN's decoder, ``cerebellum.decoding``) undoes
    #: exactly for a map linear in the desired state; the shift undoes it only to first order in
    #: P times the frequency, and the rest depends on the reference's frequencies
    #: (docs/protocols.md, "A lead instead of a shift")
    feedforward_preview_kind: Literal["shift", "lead"] = "shift"
    #: [ms] before every trial the learner runs this long on the trial's first desired state
    #: (with the preview, as the loop hands it) and the arm held at rest at its start angle,
    #: learning off and its command not applied: it starts the trial at that state's operating
    #: point (a cerebellum that keeps running while the arm is held) instead of from rest with a
    #: zero command. 0: none. A whole number of dt_ms, at most MAX_WARMUP_MS
    feedforward_warmup_ms: float = 0.0
    #: which desired state the warm-up holds. ``preview``: the learner's first input, with the
    #: preview (``(q_p(0), qdot_p(0))``, as the loop hands it every tick). ``desired``: the
    #: reference's own first state ``(q_d(0), qdot_d(0))``, without the preview. With a preview
    #: that a first-order low-pass of time constant P undoes (the SNN's decoder), a warm-up held on
    #: the previewed state leaves that low-pass at the command for the state P ahead, so the trial
    #: starts about P times the command's rate off, and the error decays with P; held on the
    #: desired state the low-pass starts where the lead's exact solution has it (for a map linear
    #: in the state; docs/protocols.md, "The warm-up and the lead")
    feedforward_warmup_state: Literal["preview", "desired"] = "preview"
    #: ``trained``: the learner's state inputs are clipped to the span its learning phases' desired
    #: states reach (their angle and velocity, minimum to maximum), written into
    #: ``cerebellum.encoding`` and ``adaptive_filter`` (``angle_clip_rad``, ``velocity_clip_rad_s``)
    #: when the config is loaded (:mod:`experiments.trained_span`); ``none``: as those keys say
    feedforward_clip: Literal["none", "trained"] = "none"
    cerebellum: CerebellumParams = field(default_factory=CerebellumParams)
    adaptive_filter: AdaptiveFilterParams = field(default_factory=AdaptiveFilterParams)
    ilc: ILCParams = field(default_factory=ILCParams)
    #: how the cerebellum is run (engine, torch threads): changes the wall time, no result
    runtime: RuntimeOptions = field(default_factory=RuntimeOptions)
    teaching: Teaching = field(default_factory=Teaching)
    phases: tuple[Phase, ...] = field(default_factory=_default_phases)
    recording: Recording = field(default_factory=Recording)
    #: what the phases measure together (:mod:`experiments.protocols`); kind none: no protocol
    protocol: Protocol = field(default_factory=Protocol)

    def __post_init__(self):
        p = []
        if not (len(self.name) <= MAX_NAME and _NAME_RE.fullmatch(self.name)):
            p.append(("name", f"must be 1 to {MAX_NAME} letters, digits, '_', '-' or '.', not starting with "
                              f"'-' or '.' (it names the run directory), got {_short(self.name)}"))
        if self.seed < 0:
            p.append(("seed", f"must be >= 0, got {self.seed}"))
        if not self._dt_valid():
            p.append(("dt_ms", f"must be in [{DT_MS_RANGE[0]:g}, {DT_MS_RANGE[1]:g}] ms, got {self.dt_ms}"))
        p.extend(self._cross_field_problems())
        if not self.phases:
            p.append(("phases", "must list at least one phase"))
        names = [ph.name for ph in self.phases]
        for i, n in enumerate(names):
            if n in names[:i]:
                p.append((f"phases.{i}.name", f"duplicate phase name {n!r}; names must be unique"))
        _raise_if(p)

    def _dt_valid(self) -> bool:
        return DT_MS_RANGE[0] <= self.dt_ms <= DT_MS_RANGE[1]

    def _component_problems(self) -> list[tuple[str, str]]:
        """What each component a run builds from this config would refuse at construction, by
        dotted key: each component's own torch-free check of its parameters and the tick, the
        function its constructor calls. A new component adds its check here.

        (``PDController`` refuses only a tick that is not > 0, which ``dt_ms``'s range excludes.)
        """
        def under(prefix: str, problems: list[tuple[str, str]]) -> list[tuple[str, str]]:
            return [("dt_ms" if name in ("dt_s", "dt_ms") else f"{prefix}.{name}", msg) for name, msg in problems]

        p = under("plant", tick_problems(self.plant, self.dt_s))  # PamArm
        if self.uses_feedforward:  # the feed-forward learner is built
            if self.feedforward == "snn":  # CerebellarController
                p += under("cerebellum", controller_problems(self.cerebellum, self.dt_ms))
            elif self.feedforward == "adaptive_filter":  # AdaptiveFilter
                p += under("adaptive_filter", _adaptive_filter.delay_problems(self.adaptive_filter, self.dt_ms))
            else:  # IterativeLearningController
                p += under("ilc", _ilc.delay_problems(self.ilc, self.dt_ms))
        return p

    def _reference_problems(self, key: str, traj: Trajectory, plant: PlantParams,
                            plant_key: str = "plant.") -> list[tuple[str, str]]:
        """The checks of one reference on a plant, its fields under ``key`` (``trajectory.``,
        ``phases.2.trajectory.``, ``phases.2.references.1.``), the plant's under ``plant_key``."""
        p = []
        if plant.start_pressures == "holding":
            try:
                holding_pressure_difference_pa(plant, traj.start_rad)
            except ParameterError:
                p.append((f"{plant_key}start_pressures",
                          f"holding: no pressure difference within the supply holds the arm at rest at the start of "
                          f"{key.rstrip('.') or 'trajectory'} ({math.degrees(traj.start_rad):.4g} deg)"))
        if not _is_whole(traj.duration_s * 1e3 / self.dt_ms):
            p.append((f"{key}duration_s", f"must be a whole number of dt_ms = {self.dt_ms} ms steps, "
                                          f"got {traj.duration_s} s"))
        if traj.highest_frequency_hz * self.dt_s > 0.5:
            field_name = "frequencies_hz" if traj.kind == "sum_of_sines" else "frequency_hz"
            p.append((f"{key}{field_name}",
                      f"must be at most half the tick rate (1 / (2 dt_ms) = {0.5 / self.dt_s:g} Hz) for the reference "
                      f"to be sampled, got {traj.highest_frequency_hz:g} Hz"))
        limit_deg = math.degrees(plant.arm.angle_limit_rad)
        if traj.reach_deg >= limit_deg:
            p.append((f"{key}amplitude_deg",
                      f"|offset_deg| + amplitude_deg must stay inside the arm's end stops "
                      f"(plant.arm.angle_limit_rad = {limit_deg:.4g} deg), got {traj.reach_deg:g} deg"))
        return p

    def _disturbance_problems(self, prefix: str, phase: Phase | None = None) -> list[tuple[str, str]]:
        """The disturbance of ``phase`` (None: the top level) against what the muscles hold over the
        largest angle its references reach, on its plant."""
        refs = (self.trajectory,) if phase is None else self.references_of(phase)
        plant = self.plant if phase is None else self.plant_of(phase)
        dist = self.disturbance if phase is None else self.disturbance_of(phase)
        reach_rad = math.radians(max(r.reach_deg for r in refs))
        return [(f"{prefix}disturbance.{k}", m) for k, m in disturbance_problems(dist, plant, reach_rad)]

    def _phase_world_problems(self) -> list[tuple[str, str]]:
        """Each phase's own references, plant and disturbance, and what must not differ between phases."""
        p = []
        for i, ph in enumerate(self.phases):
            if ph.trajectory is None and ph.plant is None and ph.disturbance is None and ph.references is None:
                continue
            prefix = f"phases.{i}."
            plant = self.plant_of(ph)
            plant_key = "plant." if ph.plant is None else f"{prefix}plant."
            if ph.references:  # the trials run these (the phase's trajectory is only what they are written over)
                first = ph.references[0].duration_s
                for j, ref in enumerate(ph.references):
                    found = self._reference_problems(f"{prefix}references.{j}.", ref, plant, plant_key)
                    if not found and ref.duration_s != first:
                        found.append((f"{prefix}references.{j}.duration_s",
                                      f"every reference of a phase must have the same duration_s: got "
                                      f"{ref.duration_s} s, the first has {first} s"))
                    p += found
            elif ph.trajectory is not None:
                p += self._reference_problems(f"{prefix}trajectory.", ph.trajectory, plant, plant_key)
            elif ph.plant is not None:  # the top-level reference, checked there: its reach on this plant
                p += [(f"{prefix}plant.arm.angle_limit_rad" if k == "amplitude_deg" else k, m)
                      for k, m in self._reference_problems("", self.trajectory, plant, plant_key)
                      if k in ("amplitude_deg", f"{plant_key}start_pressures")]
            p += self._disturbance_problems(prefix, ph)
            if ph.plant is not None:
                p += [(f"{prefix}plant.{k}" if k not in ("dt_s", "dt_ms") else "dt_ms", m)
                      for k, m in tick_problems(ph.plant, self.dt_s)]
        labels = self.learner_contexts
        for i, ph in enumerate(self.phases):
            for key in ("context", "context_from"):
                value = getattr(ph, key)
                if labels > 1 and value is not None and value >= labels:
                    p.append((f"phases.{i}.{key}", f"must be a label below {self.learner_key}.contexts = {labels} "
                                                   f"(the labels the {self.feedforward} learner is told), got {value}"))
        if self.feedforward == "ilc":  # one stored command per tick: one trial length
            ff = [(i, ph) for i, ph in enumerate(self.phases) if ph.controller != "pd"]
            lengths = {self.steps_of(ph) for _, ph in ff}
            if len(lengths) > 1:
                i = next(i for i, ph in ff if self.steps_of(ph) != self.steps_of(ff[0][1]))
                p.append((f"phases.{i}.trajectory.duration_s",
                          f"ILC stores one command per tick of one trial length: every phase that runs it must have "
                          f"the same duration_s (got {sorted(lengths)} ticks)"))
        return p

    def _cross_field_problems(self) -> list[tuple[str, str]]:
        """Checks between groups that no single group can make (dt_ms is known to be valid)."""
        if not self._dt_valid():
            return []
        p = self._reference_problems("trajectory.", self.trajectory, self.plant) + self._disturbance_problems("")
        p += self._component_problems()
        p += self._phase_world_problems()
        if not any(k.startswith("phases") for k, _ in p):
            p += protocol_problems(self)
        period = self.feedforward_period_ms
        if period is not None and not (math.isfinite(period) and period >= self.dt_ms
                                       and _is_whole(period / self.dt_ms)):
            p.append(("feedforward_period_ms", f"must be a whole number of dt_ms = {self.dt_ms} ms ticks (or null: "
                                               f"every tick), got {period}"))
        if not self.feedforward_preview_ms >= 0.0:
            p.append(("feedforward_preview_ms", f"must be >= 0 ms (0: no preview), got {self.feedforward_preview_ms}"))
        warm = self.feedforward_warmup_ms
        if not (warm == 0.0 or (0.0 < warm <= MAX_WARMUP_MS and _is_whole(warm / self.dt_ms))):
            p.append(("feedforward_warmup_ms", f"must be a whole number of dt_ms = {self.dt_ms} ms ticks in "
                                               f"[0, {MAX_WARMUP_MS:g}] ms (0: no warm-up), got {warm}"))
        if self.feedforward != "snn" and self.cerebellum.init_weights is not None:
            p.append(("cerebellum.init_weights", f"is the SNN's starting weights; feedforward is {self.feedforward!r}"))
        return p

    @property
    def uses_feedforward(self) -> bool:
        """Whether any phase runs the feed-forward learner (every controller but ``pd``)."""
        return any(ph.controller != "pd" for ph in self.phases)

    def trajectory_of(self, phase: Phase, trial: int = 0) -> Trajectory:
        """The reference of trial ``trial`` (from 0) of ``phase``: the phase's list's entry, its own,
        or the top-level one."""
        if phase.references:
            return phase.references[trial % len(phase.references)]
        return self.trajectory if phase.trajectory is None else phase.trajectory

    @property
    def learner_key(self) -> str:
        """Where the feed-forward learner's context labels are set (the dotted key's group)."""
        return {"snn": "cerebellum.encoding", "adaptive_filter": "adaptive_filter", "ilc": "ilc"}[self.feedforward]

    @property
    def learner_contexts(self) -> int:
        """Context labels the feed-forward learner is built with (1: it is told none)."""
        group = self
        for name in self.learner_key.split("."):
            group = getattr(group, name)
        return group.contexts

    def context_of(self, phase: Phase) -> int:
        """The label the learner is told in ``phase``: the phase's ``context`` when the learner has
        more than one label, else 0 (a learner of one label is blind to the phases' labels)."""
        return phase.context if self.learner_contexts > 1 else 0

    def references_of(self, phase: Phase) -> tuple[Trajectory, ...]:
        """Every reference the trials of ``phase`` run (its list, or its one reference)."""
        return phase.references or (self.trajectory_of(phase),)

    def disturbance_of(self, phase: Phase) -> Disturbance:
        """The disturbance of ``phase``: its own, or the top-level one."""
        return self.disturbance if phase.disturbance is None else phase.disturbance

    def plant_of(self, phase: Phase) -> PlantParams:
        """The plant of ``phase``: its own, or the top-level one."""
        return self.plant if phase.plant is None else phase.plant

    def steps_of(self, phase: Phase) -> int:
        """Ticks in one trial of ``phase``."""
        return round(self.trajectory_of(phase).duration_s * 1e3 / self.dt_ms)

    @property
    def dt_s(self) -> float:
        """The tick in seconds: the one place ms (network side) become s (plant side)."""
        return self.dt_ms * 1e-3

    @property
    def steps_per_trial(self) -> int:
        """Ticks in one trial of the top-level reference (a phase's own: :meth:`steps_of`)."""
        return round(self.trajectory.duration_s * 1e3 / self.dt_ms)


def _is_whole(x: float) -> bool:
    return abs(x - round(x)) < 1e-6 and round(x) >= 1
