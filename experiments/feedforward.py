"""The feed-forward block beside the PD: which learner, built from the config, and its contract.

``feedforward:`` in the config chooses it: ``snn``, the spiking cerebellum
(:class:`cerebellum_snn.controller.CerebellarController`, parameters in ``cerebellum:``);
``adaptive_filter``, the classical adaptive-filter cerebellum
(:class:`baselines.adaptive_filter.AdaptiveFilter`, ``adaptive_filter:``); ``ilc``, iterative
learning control (:class:`baselines.ilc.IterativeLearningController`, ``ilc:``). Every learner
offers the loop the same interface, so that the loop, the runner, resume, sweeps and figures
never ask which one they have:

=================================  ===========================================================
``reset()``                        start-of-trial state (delay lines, filters, neuron state);
                                   never what was learned
``learning`` (settable bool)       plasticity on or off
``learning_rate_scale``            its learning rates times this, set before every trial
(settable float > 0)               from the phase (1: as configured); ValueError otherwise
``context`` (settable int)         the context label in force, set before every trial from
                                   the phase (:meth:`Config.context_of`; always 0 for a
                                   learner of one label); ValueError outside its labels
``copy_context(source, target)``   label ``target``'s map becomes label ``source``'s (a
                                   phase's ``context_from``)
``warm_up(desired, measured,       before a trial (``feedforward_warmup_ms``): run that many
steps)``                           ticks on held inputs, learning off, command not applied
``start_trial(steps)``             before the first tick of a trial of ``steps`` ticks
``step(desired, measured,          one tick: (angle [rad], velocity [rad/s]) twice, the
teaching_error, feedback_pa)``     dimensionless teaching signal, the PD command [Pa];
                                   returns u_ff [Pa]; ValueError on a non-finite input
``end_trial()``                    after the last tick of a finished trial (trial-domain
                                   learners update here)
``state_dict()`` /                 everything for an exact resume (tensors, arrays, numbers,
``load_state_dict(state)``         strings)
``weights()``                      what was learned, by name, for weights.pt and figures
``last_spikes``                    this tick's spikes by population ({} for a non-spiking learner)
``state_summary()``                one line for an error message
=================================  ===========================================================
"""

from __future__ import annotations

from pathlib import Path

from .config import Config
from .rundir import LAST_TRIAL_KEY, RunDir, RunDirError, read_torch


class InitWeightsError(ValueError):
    """``cerebellum.init_weights`` names a file that cannot give the configured GR->PK weights."""


#: how figures and tables name each learner
LABELS = {"snn": "SNN", "adaptive_filter": "adaptive filter", "ilc": "ILC"}


def build_feedforward(cfg: Config, *, load_init: bool = True):
    """The configured feed-forward learner, or None if no phase uses one.

    ``load_init``: start from ``cerebellum.init_weights`` where it is set (a resumed run restores
    its state from resume.pt instead: the source file is not needed then).
    """
    if not cfg.uses_feedforward:
        return None
    learner = _build(cfg, load_init)
    period = cfg.feedforward_period_ms
    ticks = 1 if period is None else round(period / cfg.dt_ms)
    return learner if ticks == 1 else SampleAndHold(learner, ticks)


def _build(cfg: Config, load_init: bool):
    if cfg.feedforward == "adaptive_filter":
        from baselines import AdaptiveFilter

        return AdaptiveFilter(cfg.adaptive_filter, dt_ms=cfg.dt_ms, seed=cfg.seed)
    if cfg.feedforward == "ilc":
        from baselines import IterativeLearningController

        return IterativeLearningController(cfg.ilc, dt_ms=cfg.dt_ms, seed=cfg.seed)
    # (the controller sets torch's threads from runtime.torch_threads, 1 by default)
    from cerebellum_snn.controller import CerebellarController

    learner = CerebellarController(cfg.cerebellum, dt_ms=cfg.dt_ms, seed=cfg.seed, runtime=cfg.runtime)
    if load_init and cfg.cerebellum.init_weights is not None:
        w = load_init_weights(cfg.cerebellum.init_weights, tuple(learner.gr_pk_weights.shape),
                              cfg.cerebellum.learning.w_max, cfg.cerebellum.learning.w_min)
        learner.load_state_dict({"gr_pk_weights": w})
    return learner


def _forwarded(name: str) -> property:
    """A property that reads and sets ``name`` on the wrapped ``self.learner``."""
    return property(lambda self: getattr(self.learner, name),
                    lambda self, value: setattr(self.learner, name, value),
                    doc=f"The wrapped learner's ``{name}``.")


class SampleAndHold:
    """A learner run at a control period of ``ticks`` loop ticks (``feedforward_period_ms``).

    At the first tick of each period the inputs (desired, measured, teaching signal, PD command)
    are sampled; the learner steps every tick on the held ones; the command it gives over the
    period, averaged (the spike count over the period, for the SNN), is applied over the next
    period; the first period of a trial applies 0. Everything else is the learner's own: this
    object has the learner interface and passes all other attributes through.
    """

    def __init__(self, learner, ticks: int) -> None:
        self.learner = learner
        self.ticks = int(ticks)
        self._restart()

    def _restart(self) -> None:
        self._k = 0
        self._held: tuple = ()
        self._sum = 0.0
        self.command_pa = 0.0

    def __getattr__(self, name):
        return getattr(self.learner, name)

    # the settable members of the interface: a set must reach the learner, not stop on this object
    learning = _forwarded("learning")
    learning_rate_scale = _forwarded("learning_rate_scale")
    context = _forwarded("context")

    def reset(self) -> None:
        self.learner.reset()
        self._restart()

    def warm_up(self, desired, measured, steps: int) -> None:
        self.learner.warm_up(desired, measured, steps)  # on held inputs: every tick is the same

    def start_trial(self, steps: int) -> None:
        self.learner.start_trial(steps)
        self._restart()  # every trial starts a period, whether or not the learner was reset

    def step(self, desired, measured, teaching_error: float, feedback_pa: float) -> float:
        if self._k % self.ticks == 0:
            self._held = (desired, measured, teaching_error, feedback_pa)
        self._sum += self.learner.step(*self._held)
        self._k += 1
        if self._k % self.ticks == 0:
            self.command_pa = self._sum / self.ticks
            self._sum = 0.0
        return self.command_pa


def load_init_weights(path: str | Path, shape: tuple[int, int], w_max: float | None = None,
                      w_min: float = 0.0):
    """GR->PK weights from ``path`` as a float tensor of ``shape`` (GR x PK), or :class:`InitWeightsError`.

    ``w_max``, ``w_min``: the weights must lie in [w_min, w_max] (the rule's bounds,
    ``cerebellum.learning``).

    ``path`` is a run directory's ``weights.pt`` (the last finished phase's ``gr_pk_weights``
    is taken), a single controller ``state_dict`` (its ``gr_pk_weights``), a run directory
    (its ``weights.pt``), or a file holding a bare tensor.
    """
    import torch

    path = Path(path)
    try:
        if path.is_dir():
            path = RunDir(path).file(RunDir.WEIGHTS)
        found = path.is_file()
    except OSError as err:  # a name too long for the file system
        raise InitWeightsError(f"{path}: cannot be read ({err.strerror or err})") from None
    if not found:
        raise InitWeightsError(f"{path}: file not found (give a run's weights.pt or a saved tensor)")
    try:
        obj = read_torch(path)
    except RunDirError as err:
        raise InitWeightsError(str(err)) from None
    source = str(path)
    if isinstance(obj, dict) and "gr_pk_weights" not in obj:
        phases = [k for k in obj if k != LAST_TRIAL_KEY and isinstance(obj[k], dict) and "gr_pk_weights" in obj[k]]
        if not phases:
            raise InitWeightsError(f"{path}: holds no gr_pk_weights (keys: {', '.join(map(str, obj)) or 'none'})")
        source = f"{path} [{phases[-1]!r}]"
        obj = obj[phases[-1]]
    if isinstance(obj, dict):
        obj = obj["gr_pk_weights"]
    if not isinstance(obj, torch.Tensor):
        raise InitWeightsError(f"{path}: expected a tensor of GR->PK weights, got {type(obj).__name__}")
    if tuple(obj.shape) != tuple(shape):
        raise InitWeightsError(
            f"{source}: GR->PK weights have shape {tuple(obj.shape)}, but the configured network needs "
            f"{tuple(shape)} (cerebellum.sizes.gr x cerebellum.sizes.pk)")
    w = obj.detach().to(torch.float32).clone()
    if not bool(torch.isfinite(w).all()):
        raise InitWeightsError(f"{source}: GR->PK weights contain non-finite values")
    if w_max is not None and w.numel() and not (float(w.min()) >= w_min and float(w.max()) <= w_max):
        raise InitWeightsError(f"{source}: GR->PK weights must lie in [{w_min:g}, {w_max:g}] mV "
                               f"(cerebellum.learning.w_min to w_max), got {float(w.min()):g} to {float(w.max()):g}")
    return w


def check_init_weights(cfg: Config) -> list[tuple[str, str]]:
    """Problems of ``cerebellum.init_weights`` as ``(dotted key, message)``; imports torch only if set."""
    path = cfg.cerebellum.init_weights
    if path is None or not cfg.uses_feedforward or cfg.feedforward != "snn":
        return []
    try:
        lp = cfg.cerebellum.learning
        load_init_weights(path, (cfg.cerebellum.sizes.gr, cfg.cerebellum.sizes.pk), lp.w_max, lp.w_min)
    except InitWeightsError as err:
        return [("cerebellum.init_weights", str(err))]
    return []
