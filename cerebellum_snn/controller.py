"""The lock-step cerebellar controller: one BindsNET step per call.

Per call of :meth:`CerebellarController.step` (DESIGN.md, "The way a millisecond travels")::

    (desired, measured) --MF delay--> MF encoder --+
                                                   +--> one network step --> DCN decoder --> u [Pa]
    teaching error     --IO delay--> IO encoder --+
    `---------------- encode() ----------------'    `-- advance() --'     `-- decode() --'

``step`` is the composition of the three public stages, so a benchmark or an analysis can time or
replay each one without reaching into the controller. With the ``fused`` engine ``step`` makes the
same three stages in one compiled call on the same memory
(:mod:`cerebellum_snn.fused_controller`; tested equal to the stages), and the stages stay
public: the two ways can be mixed step by step.

The delays are ring buffers of the encoder inputs (``delays.mf_delay_ms``,
``delays.io_delay_ms``, multiples of dt); before a buffer has filled it yields zero state / zero
error. One seed becomes four independent streams (``numpy.random.SeedSequence(seed).spawn(4)``):
the MF draws, the IO draws, the initial weights (a ``torch.Generator``) and the background
membrane noise of PK and DCN (``params.noise``). ``spawn`` numbers its children, so the first
three are the same as with ``spawn(3)`` before the noise existed.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from cerebellum_snn.construction import controller_problems, delay_steps
from cerebellum_snn.decoding import DcnDecoder
from cerebellum_snn.draws import DrawAhead, block_steps
from cerebellum_snn.encoding import MossyFibreEncoder, OliveEncoder
from cerebellum_snn.engines import FusedEngine, make_engine
from cerebellum_snn.fused_controller import CompiledStep
from cerebellum_snn.network import LAYER_NAMES, build_network, learned_state_copy, load_network_state
from cerebellum_snn.params import CerebellumParams, ParameterError
from cerebellum_snn.runtime import RuntimeOptions

__all__ = ["CerebellarController"]


class _Delay:
    """Fixed delay of ``n`` steps for a vector of floats (n = 0: pass-through).

    The write position lives in a one-element int64 array, ``pos``, so that the compiled step
    (:mod:`cerebellum_snn.fused_controller`) advances the same ring buffer in place."""

    def __init__(self, n_steps: int, width: int) -> None:
        self.buffer = np.zeros((n_steps, width))
        self.pos = np.zeros(1, dtype=np.int64)

    @property
    def index(self) -> int:
        return int(self.pos[0])

    @index.setter
    def index(self, value: int) -> None:
        self.pos[0] = value

    def reset(self) -> None:
        self.buffer[:] = 0.0
        self.pos[0] = 0

    def push(self, value: np.ndarray) -> np.ndarray:
        if self.buffer.shape[0] == 0:
            return value
        out = self.buffer[self.index].copy()
        self.buffer[self.index] = value
        self.index = (self.index + 1) % self.buffer.shape[0]
        return out


class CerebellarController:
    """A BindsNET cerebellum as a feed-forward controller, advanced one step per call.

    Parameters
    ----------
    params : CerebellumParams
        The whole cerebellum's configuration.
    dt_ms : float
        Network step [ms]; 1.0 or 0.5 in the experiments.
    seed : int
        Seeds the MF and IO spike draws, the initial GR->PK weights and the membrane noise.
    runtime : RuntimeOptions
        How it is run (engine, torch threads); changes no result.

    Raises
    ------
    ParameterError
        With the problems of :func:`cerebellum_snn.construction.controller_problems` (the
        step, the encoders' rates per step, the delays), if any.

    Notes
    -----
    Construction sets torch's intra-op thread count to ``runtime.torch_threads`` (default 1,
    process-wide) unless that is 0: the network's tensors are far too small to gain from threads.

    As a feed-forward learner of the experiment loop (DESIGN.md) it also has the per-trial hooks
    :meth:`start_trial` (nothing to do for an online learner), :meth:`end_trial` (the owed LTD
    with ``learning.trial_end: rest``, else nothing) and :meth:`weights` (what was learned).

    Attributes
    ----------
    network : bindsnet.network.Network
        The network (layers ``mf io gr pk dcn``), the source of truth for all neural state.
    engine
        The engine object that advances it (:mod:`cerebellum_snn.engines`); see :meth:`use_engine`.
    last_spikes : dict of str to numpy.ndarray
        This step's spikes per layer name, 1-D bool arrays (views overwritten by the next step).
    """

    #: random streams of :meth:`random_state`: MF draws (and the regular code's phases), IO
    #: draws, membrane noise
    RANDOM_SOURCES = ("mf", "io", "noise")

    def __init__(self, params: CerebellumParams, dt_ms: float = 1.0, seed: int = 0,
                 runtime: RuntimeOptions = RuntimeOptions()) -> None:
        problems = controller_problems(params, dt_ms)
        if problems:
            raise ParameterError(problems)
        self.params = params
        self.runtime = runtime
        if runtime.torch_threads and torch.get_num_threads() != runtime.torch_threads:
            torch.set_num_threads(runtime.torch_threads)
        self.dt_ms = float(dt_ms)
        self.seed = seed
        mf_seq, io_seq, w_seq, noise_seq = np.random.SeedSequence(seed).spawn(4)
        generator = torch.Generator().manual_seed(int(w_seq.generate_state(1, dtype=np.uint64)[0] >> 1))
        self.parts = build_network(params, self.dt_ms, generator)
        self.network = self.parts.network
        self.parts.rule.ensure_state()
        self.mf_encoder = MossyFibreEncoder(params.sizes, params.encoding, self.dt_ms, np.random.default_rng(mf_seq))
        self.io_encoder = OliveEncoder(params.sizes, params.encoding, self.dt_ms, np.random.default_rng(io_seq))
        self.decoder = DcnDecoder(params.sizes, params.decoding, self.dt_ms)
        self._mf_delay = _Delay(delay_steps(params.delays.mf_delay_ms, self.dt_ms), 4)
        self._io_delay = _Delay(delay_steps(params.delays.io_delay_ms, self.dt_ms), 1)
        self.noise_rng = np.random.default_rng(noise_seq)  #: the PK/DCN membrane-noise stream
        # every per-step draw has a fixed size: drawn a block of steps ahead (exact, see draws.py)
        s = params.sizes
        rows = np.zeros(3, dtype=np.int64)  # the three streams' next rows, side by side
        n_mf = self.mf_encoder.centres.size
        self._draws = {
            "mf": None if self.mf_encoder.regular else DrawAhead(self.mf_encoder.rng, n_mf, "random",
                                                                 block_steps(n_mf), rows, 0),
            "io": DrawAhead(self.io_encoder.rng, s.io, "random", block_steps(s.io), rows, 1),
            "noise": (DrawAhead(self.noise_rng, s.pk + s.dcn, "standard_normal", block_steps(s.pk + s.dcn), rows, 2)
                      if params.noise.enabled else None),
        }
        # per-step standard deviation [mV]: sigma per 1 ms step scaled by sqrt(dt / 1 ms), so the
        # variance per ms (the diffusion) does not depend on dt
        scale = math.sqrt(self.dt_ms / 1.0)
        self._noise_on = params.noise.enabled
        self._noise_sigma = np.concatenate(
            [
                np.full(params.sizes.pk, params.noise.pk_sigma_mv * scale),
                np.full(params.sizes.dcn, params.noise.dcn_sigma_mv * scale),
            ]
        )
        # the noise draw's buffers, reused every step: float64 draws scaled in place, cast into a
        # float32 [1, pk + dcn] array that two torch views (PK first, then DCN) share
        self._noise_z = np.empty(self._noise_sigma.size)
        self._noise_mv = np.empty((1, self._noise_sigma.size), dtype=np.float32)
        noise_t = torch.from_numpy(self._noise_mv)
        self._noise_pk = noise_t[:, : params.sizes.pk]
        self._noise_dcn = noise_t[:, params.sizes.pk :]
        self._state_in = np.zeros(4)
        self._error_in = np.zeros(1)
        self.command_pa = 0.0  #: last command returned by :meth:`step` [Pa]
        self._base_nu = (self.parts.rule.nu0, self.parts.rule.nu1)  # the rates at scale 1
        self._rate_scale = 1.0
        self.engine = None
        self.use_engine(runtime.engine)
        self.reset()

    # ------------------------------------------------------------------ lifecycle
    def reset(self) -> None:
        """Reset neuron state, rule traces, delay buffers and the decoder filter; keep weights."""
        self.engine.flush()  # (the LTD the last steps owe, before the traces it was owed by go)
        self.network.reset_state_variables()
        self.parts.rule.reset_state_variables()
        self.decoder.reset()
        self.mf_encoder.reset()
        self._mf_delay.reset()
        self._io_delay.reset()
        self.command_pa = 0.0
        self.last_spikes = {name: np.zeros(self.network.layers[name].n, dtype=bool) for name in LAYER_NAMES}

    @property
    def learning(self) -> bool:
        """Whether GR->PK plasticity is on. Switching it on restarts the rule's traces."""
        return bool(self.network.learning)

    @learning.setter
    def learning(self, on: bool) -> None:
        on = bool(on)
        self.engine.flush()
        if on and not self.network.learning:
            # BindsNET does not call the rule while learning is off, so its traces went stale
            self.parts.rule.reset_state_variables()
        self.network.train(on)

    @property
    def learning_rate_scale(self) -> float:
        """The rule's ``nu0`` and ``nu1`` are the configured ones times this (1 by default; a
        phase's ``learning_rate_scale``). Both scale together, so the drift balance ``nu0 = 0.75
        tau nu1 r_IO0`` holds at any scale. Not a state: :meth:`reset` and
        :meth:`load_state_dict` leave it."""
        return self._rate_scale

    @learning_rate_scale.setter
    def learning_rate_scale(self, scale: float) -> None:
        scale = float(scale)
        if not (math.isfinite(scale) and scale > 0.0):
            raise ValueError(f"learning_rate_scale must be a finite number > 0, got {scale!r}")
        if scale == self._rate_scale:
            return
        rule = self.parts.rule
        rule.nu0, rule.nu1 = self._base_nu[0] * scale, self._base_nu[1] * scale
        self._rate_scale = scale
        if isinstance(self.engine, FusedEngine):  # (it keeps its own float32 copy of the two rates)
            self.engine.set_rule_rates()

    @property
    def gr_pk_weights(self) -> torch.Tensor:
        """The live GR x PK weight tensor [mV] (``w[i, j]``: GR i -> PK j), with every LTD the
        compiled step deferred applied (``FusedEngine.flush``): read and write the weights
        through this (or :meth:`state_dict`, :meth:`weights`), not through ``parts`` or
        ``network``, while a trial runs."""
        self.engine.flush()
        return self.parts.gr_pk.w

    @property
    def context(self) -> int:
        """The context label the context mossy fibres code (``encoding.contexts`` > 1; always 0
        with one label, no context fibres). Set per phase by the experiment loop; not a state:
        :meth:`reset` and :meth:`load_state_dict` leave it."""
        return self.mf_encoder.context

    @context.setter
    def context(self, label: int) -> None:
        self.mf_encoder.context = label
        if self._compiled is not None:  # (a compiled step made later reads the encoder's)
            self._compiled.set_context(self.mf_encoder.context)

    def step(
        self,
        desired: tuple[float, float],
        measured: tuple[float, float],
        teaching_error: float,
        feedback_pa: float = 0.0,
    ) -> float:
        """Advance the network by one step and return the feed-forward command.

        Parameters
        ----------
        desired, measured : (float, float)
            Joint angle [rad] and angular velocity [rad/s].
        teaching_error : float
            Dimensionless teaching error: > 0 asks for more agonist output; ``|e| >= 1`` drives
            the IO cells of that sign at their maximum rate, 0 leaves them at baseline.
        feedback_pa : float
            This tick's feedback command [Pa]: part of the learner interface, not used here (the
            olive sees the feedback command only through ``teaching_error``).

        Returns
        -------
        float
            Pressure-difference command [Pa], positive = agonist.

        Raises
        ------
        ValueError
            If an input is not finite.
        """
        compiled = self._compiled
        if compiled is not None and compiled.engine is self.engine:
            # the three stages in one compiled call (the same numbers: fused_controller.py)
            self.command_pa = u = compiled.step(float(desired[0]), float(desired[1]), float(measured[0]),
                                                float(measured[1]), float(teaching_error))
            self.last_spikes = compiled.last_spikes
            return u
        mf, io = self.encode(desired, measured, teaching_error)
        self.advance(mf, io, self.draw_noise() if self._noise_on else None)
        return self.decode()

    def encode(self, desired: tuple[float, float], measured: tuple[float, float],
               teaching_error: float) -> tuple[np.ndarray, np.ndarray]:
        """Stage 1: the delay lines and the MF and IO encoders; this step's input spikes.

        Returns the MF and IO spikes as 1-D bool arrays (the encoders' buffers, valid until the
        next call). Raises ValueError if an input is not finite.
        """
        s = self._state_in
        s[0], s[1] = desired
        s[2], s[3] = measured
        self._error_in[0] = teaching_error
        if not math.isfinite(s[0] + s[1] + s[2] + s[3] + self._error_in[0]):
            raise ValueError(f"non-finite cerebellum input: desired={desired}, measured={measured}, "
                             f"teaching_error={teaching_error}")
        x = self._mf_delay.push(s)
        e = self._io_delay.push(self._error_in)
        mf_draws = self._draws["mf"]
        mf = self.mf_encoder.encode((x[0], x[1]), (x[2], x[3]), None if mf_draws is None else mf_draws.take())
        return mf, self.io_encoder.encode(e[0], self._draws["io"].take())

    def advance(self, mf: np.ndarray, io: np.ndarray,
                noise: tuple[torch.Tensor, torch.Tensor] | None = None) -> None:
        """Stage 2: one network step (and, with learning on, one step of the rule) by the engine.

        ``mf``, ``io``: this step's input spikes (:meth:`encode`); ``noise``: the PK and DCN
        membrane noise (:meth:`draw_noise`) or None for none. Sets :attr:`last_spikes`.
        """
        mf_t, io_t = torch.from_numpy(mf).unsqueeze(0), torch.from_numpy(io).unsqueeze(0)
        if noise is None:
            self.engine.step(mf_t, io_t)
        else:
            self.engine.step(mf_t, io_t, *noise)
        gr, pk, dcn = self.engine.spikes()
        self.last_spikes = {"mf": mf, "io": io, "gr": gr, "pk": pk, "dcn": dcn}

    def decode(self) -> float:
        """Stage 3: the DCN decoder on this step's DCN spikes; the command [Pa] (also kept as
        :attr:`command_pa`)."""
        self.command_pa = self.decoder.decode(self.last_spikes["dcn"])
        return self.command_pa

    def use_engine(self, name: str) -> None:
        """Advance the network with engine ``name`` from the next step on (same results).

        With ``fused``, :meth:`step` is one compiled call (:mod:`cerebellum_snn.fused_controller`)
        for as long as that engine object is :attr:`engine`; with the others, or an engine set
        from outside, it is :meth:`encode`, :meth:`draw_noise`, :meth:`advance`, :meth:`decode`.
        So it is too with ``encoding.acceleration_fibres``, a code the compiled step does not make
        (its fourth fibre group is the measured velocity)."""
        if self.engine is not None:
            self.engine.flush()  # (the old engine's deferred LTD, before another steps the network)
        self.engine = make_engine(name, self.parts)
        self._compiled = None
        if isinstance(self.engine, FusedEngine) and not self.params.encoding.acceleration_fibres:
            self._compiled = CompiledStep(self.engine, self.mf_encoder, self.io_encoder, self.decoder,
                                          self._mf_delay, self._io_delay, self._draws, self._noise_sigma)

    def draw_noise(self) -> tuple[torch.Tensor, torch.Tensor]:
        """This step's membrane-noise voltages [mV], float32 ``[1, pk]`` and ``[1, dcn]``.

        The values of ``(noise_rng.standard_normal(pk + dcn) * sigma).astype(float32)``, PK
        first, written into buffers reused every step: the two tensors are views of them, valid
        until the next draw (the engines only read them during the step).
        """
        draws = self._draws["noise"]  # (None: the noise is off, and this draw is a caller's own)
        z = self.noise_rng.standard_normal(out=self._noise_z) if draws is None else draws.take()
        z = np.multiply(z, self._noise_sigma, out=self._noise_z)
        self._noise_mv[0] = z
        return self._noise_pk, self._noise_dcn

    # ------------------------------------------------------------------ the learner interface
    def start_trial(self, steps: int) -> None:
        """Per-trial hook of the experiment loop: nothing to prepare (the controller learns online)."""

    def end_trial(self) -> None:
        """Per-trial hook of the experiment loop. The weights change every step; with
        ``learning.trial_end: rest`` and learning on, the LTD the trial's last GR spikes still
        owe at the olive's baseline rate is applied here (:meth:`CerebellarSTDP.rest`). Either
        way the LTD the compiled step deferred is applied, so that the BindsNET tensors hold
        the trial's weights."""
        self.engine.flush()
        if self.learning and self.params.learning.trial_end == "rest":
            self.parts.rule.rest(self.io_encoder.rates_per_step()[0])  # the olive's baseline per step

    def weights(self) -> dict[str, torch.Tensor]:
        """What was learned: ``{"gr_pk_weights": GR x PK tensor [mV]}`` (a copy)."""
        return {"gr_pk_weights": self.gr_pk_weights.detach().clone()}

    def state_summary(self) -> str:
        """One line on the state, for an error message about a non-finite command."""
        d = self.decoder
        return (f"DCN rates agonist {d.rate_agonist_hz:.6g} Hz / antagonist {d.rate_antagonist_hz:.6g} Hz, "
                f"GR->PK weights finite: {bool(torch.isfinite(self.gr_pk_weights).all())}")

    # ------------------------------------------------------------------ random streams
    def random_state(self) -> dict:
        """The state of every random stream, by :data:`RANDOM_SOURCES` name: the generators'
        ``bit_generator.state`` dicts, and under ``"mf_phase"`` a copy of the regular MF code's
        phases (None for Bernoulli fibres)."""
        for draws in self._draws.values():  # the generators where step-by-step drawing leaves them
            if draws is not None:
                draws.sync()
        phase = self.mf_encoder.phase
        return {
            "mf": self.mf_encoder.rng.bit_generator.state,
            "io": self.io_encoder.rng.bit_generator.state,
            "noise": self.noise_rng.bit_generator.state,
            "mf_phase": None if phase is None else phase.copy(),
        }

    def set_random_state(self, state: dict, sources: tuple[str, ...] = RANDOM_SOURCES) -> None:
        """Restore the streams named in ``sources`` from a :meth:`random_state` result (``"mf"``
        restores the MF phases too), leaving the others running on."""
        unknown = set(sources) - set(self.RANDOM_SOURCES)
        if unknown:
            raise ValueError(f"unknown random source(s) {sorted(unknown)}; choose from {self.RANDOM_SOURCES}")
        for name in sources:  # drawn ahead from the state being replaced: forget
            if self._draws.get(name) is not None:
                self._draws[name].drop()
        if "mf" in sources:
            self.mf_encoder.rng.bit_generator.state = state["mf"]
            if state.get("mf_phase") is not None and self.mf_encoder.phase is not None:
                self.mf_encoder.phase[:] = state["mf_phase"]
        if "io" in sources:
            self.io_encoder.rng.bit_generator.state = state["io"]
        if "noise" in sources and "noise" in state:  # states saved before the noise existed have none
            self.noise_rng.bit_generator.state = state["noise"]

    # ------------------------------------------------------------------ persistence
    def state_dict(self) -> dict:
        """Learned weights and everything needed to resume exactly.

        Keys: ``gr_pk_weights`` (the learned weights), ``network`` (BindsNET ``state_dict``:
        neuron state and weights, but not the fixed weights, which a controller built from the
        same parameters has; its GR->PK entry is ``gr_pk_weights`` itself), ``traces`` (the
        rule's, or None), ``decoder`` (filtered rates), ``delays``, ``rng`` (generator states of
        the MF and IO encoders and of the membrane noise) and ``mf_phase`` (the regular MF code's
        phases, or None). Only tensors, numbers and strings, so ``torch.load(...,
        weights_only=True)`` reads it.
        """
        self.engine.flush()
        rule = self.parts.rule
        rng = self.random_state()
        phase = rng.pop("mf_phase")
        learned, network = learned_state_copy(self.network, self.gr_pk_weights)
        return {
            "gr_pk_weights": learned,
            "network": network,
            "traces": None if rule.traces is None else rule.traces.clone(),
            "decoder": torch.tensor(
                [self.decoder.rate_agonist_hz, self.decoder.rate_antagonist_hz], dtype=torch.float64
            ),
            "delays": {
                "mf": (torch.from_numpy(self._mf_delay.buffer.copy()), self._mf_delay.index),
                "io": (torch.from_numpy(self._io_delay.buffer.copy()), self._io_delay.index),
            },
            "rng": rng,
            "mf_phase": None if phase is None else torch.from_numpy(phase),
            "learning": self.learning,
        }

    def load_state_dict(self, state: dict) -> None:
        """Restore :meth:`state_dict` output. Only ``gr_pk_weights`` is required; the other keys,
        when present, restore the full state so that a run continues exactly."""
        self.engine.flush()  # (what the replaced weights owe goes before they do)
        w = state["gr_pk_weights"]
        if tuple(w.shape) != tuple(self.gr_pk_weights.shape):
            raise ValueError(f"gr_pk_weights has shape {tuple(w.shape)}, expected {tuple(self.gr_pk_weights.shape)}")
        if "network" in state:
            load_network_state(self.network, state["network"])
        self.gr_pk_weights.copy_(w)
        rule = self.parts.rule
        if state.get("traces") is not None:
            rule.ensure_state()
            rule.traces.copy_(state["traces"])
        if "decoder" in state:
            self.decoder.rate_agonist_hz, self.decoder.rate_antagonist_hz = (float(v) for v in state["decoder"])
        if "delays" in state:
            for name, delay in (("mf", self._mf_delay), ("io", self._io_delay)):
                buf, index = state["delays"][name]
                delay.buffer[:] = buf.numpy()
                delay.index = int(index)
        if "rng" in state:
            phase = state.get("mf_phase")
            self.set_random_state({**state["rng"], "mf_phase": None if phase is None else phase.numpy()})
        if "learning" in state:
            self.network.train(bool(state["learning"]))
