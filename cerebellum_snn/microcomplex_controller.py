"""The lock-step cerebellar controller of several joints: one microcomplex per joint, one step per call.

:class:`MicrocomplexController` is :class:`cerebellum_snn.controller.CerebellarController` for a
plant of ``J`` joints, on the network of :mod:`cerebellum_snn.microcomplexes`. Per call of
:meth:`MicrocomplexController.step`, with every argument and the result a vector of ``J``::

    (desired_j, measured_j) --MF delay--> joint j's MF block --+
                                                              +--> one network step --> joint j's DCN block --> u_j [Pa]
    teaching error e_j      --IO delay--> joint j's IO block --+

Joint ``j``'s mossy fibres are the one-joint encoder's (:class:`cerebellum_snn.encoding.MossyFibreEncoder`,
the same fields, code and clip) on joint j's four variables; its olive cells are the one-joint
olive (:class:`cerebellum_snn.encoding.OliveEncoder`, push-pull or one-sided) on ``e_j``; its
command is the one-joint decoder (:class:`cerebellum_snn.decoding.DcnDecoder`) on its DCN block.
The encoders and the decoder are one compiled call each (:func:`encode_joints`,
:func:`decode_joints`), making the staged encoders' and decoder's float64 operations in their
order; the network step is the engine's own ``step`` (any engine: ``fused``, ``bindsnet``,
``network_run``), so the fused kernel steps the joints' network as it steps one joint's. With
``fused`` the three are one compiled call on a table of addresses (:func:`step_by_table`, as the
one-joint controller's :mod:`cerebellum_snn.fused_controller`): the same functions, called from
compiled code.

One seed becomes the one-joint controller's four streams (``SeedSequence(seed).spawn(4)``: MF
draws, IO draws, initial weights, membrane noise), each drawing the whole layer's values where
the one-joint controller draws its one block's (the MF phases, then per step the MF and IO
uniforms and the PK-then-DCN noise, made 64 steps ahead, :class:`cerebellum_snn.draws.DrawAhead`).
So with ``J = 1`` every spike, weight and command is the one-joint controller's (tested).
"""

from __future__ import annotations

import math

import numba
import numpy as np
import torch

from cerebellum_snn.addresses import (
    address_table,
    b_1d,
    b_2d,
    f32_1d,
    f32_2d,
    f64_1d,
    f64_2d,
    i32_1d,
    i64_1d,
    u8_1d,
    u32_1d,
)
from cerebellum_snn.construction import controller_problems, delay_steps
from cerebellum_snn.decoding import DcnDecoder
from cerebellum_snn.draws import DrawAhead
from cerebellum_snn.encoding import MossyFibreEncoder, OliveEncoder, context_label
from cerebellum_snn.engines import FusedEngine, make_engine
from cerebellum_snn.fused import network_kernel
from cerebellum_snn.microcomplexes import MicrocomplexSizes, build_microcomplexes, joint_learning
from cerebellum_snn.network import LAYER_NAMES, learned_state_copy, load_network_state
from cerebellum_snn.params import CerebellumParams, ParameterError
from cerebellum_snn.runtime import RuntimeOptions

__all__ = ["MicrocomplexController", "decode_joints", "encode_joints", "step_by_table"]

#: ``flags`` slots: MF fibres per variable, regular MF code, push-pull olive, noise on, olive
#: cells per joint, joints
_N_PER, _REGULAR, _PUSH_PULL, _NOISE, _N_IO, _JOINTS = range(6)
#: ``rows`` slots (the draws' cursors)
_MF_ROW, _IO_ROW, _NOISE_ROW = range(3)
#: ``consts`` slots: MF p_base, p_span, olive p0, p_span, the context label
_MF_BASE, _MF_SPAN, _IO_P0, _IO_SPAN, _CONTEXT = range(5)
#: :func:`encode_joints`' results: done; an input was not finite (nothing changed); a block of
#: draws is used up (nothing changed); and :func:`step_by_table`'s: MF->GR's product is wanted
#: (encoded, network not stepped)
STATUS_OK, STATUS_NON_FINITE, STATUS_DRAWS, STATUS_MF_GR = 0, 1, 2, 3
#: :func:`step_by_table`'s table: its own arrays, then the network kernel's arguments from row
#: ``_NET`` on (``engine.begin_step``'s, the first two this step's MF and IO spikes)
_NET = 24


@numba.njit(cache=True)
def encode_joints(q_d, v_d, q, v, e, flags, consts, rows, mf_buf, mf_pos, io_buf, io_pos, mf_tab, mf_var, mf_phase,
                  mf_u, io_u, noise_z, noise_sigma, noise_mv, x, ed, mf_now, io_now):
    """This step's MF and IO spikes and membrane noise of every joint, in place; the status.

    ``q_d, v_d, q, v, e``: float64 ``[J]``, the desired and measured angles [rad] and velocities
    [rad/s] and the teaching errors. ``x`` (``[4 J + 1]``) and ``ed`` (``[J]``) are scratch: the
    delayed state, joint ``j``'s variables at ``4 j .. 4 j + 3`` and the context label last, and
    the delayed errors. Fibre ``i`` codes ``x[mf_var[i]]`` with the lower and upper clip, centre
    and ``1 / sigma`` of column ``i`` of ``mf_tab``."""
    n_j = q_d.shape[0]
    total = 0.0
    for j in range(n_j):
        total += q_d[j] + v_d[j] + q[j] + v[j] + e[j]
    if not math.isfinite(total):
        return STATUS_NON_FINITE
    regular = flags[_REGULAR] != 0
    noise = flags[_NOISE] != 0
    if (rows[_IO_ROW] >= io_u.shape[0] or (not regular and rows[_MF_ROW] >= mf_u.shape[0])
            or (noise and rows[_NOISE_ROW] >= noise_z.shape[0])):
        return STATUS_DRAWS
    # the delay lines: the oldest entry out, this step's in (no delay: pass-through)
    n = mf_buf.shape[0]
    k = mf_pos[0]
    for j in range(n_j):
        for g in range(4):
            now = q_d[j] if g == 0 else (v_d[j] if g == 1 else (q[j] if g == 2 else v[j]))
            if n > 0:
                x[4 * j + g] = mf_buf[k, 4 * j + g]
                mf_buf[k, 4 * j + g] = now
            else:
                x[4 * j + g] = now
    if n > 0:
        mf_pos[0] = (k + 1) % n
    x[4 * n_j] = consts[_CONTEXT]
    n = io_buf.shape[0]
    k = io_pos[0]
    for j in range(n_j):
        if n > 0:
            ed[j] = io_buf[k, j]
            io_buf[k, j] = e[j]
        else:
            ed[j] = e[j]
    if n > 0:
        io_pos[0] = (k + 1) % n
    # mossy fibres
    p_base, p_span = consts[_MF_BASE], consts[_MF_SPAN]
    row = rows[_MF_ROW]
    for i in range(mf_now.shape[1]):
        xi = min(max(x[mf_var[i]], mf_tab[0, i]), mf_tab[1, i])
        z = (xi - mf_tab[2, i]) * mf_tab[3, i]
        p = p_base + p_span * math.exp(-0.5 * z * z)
        if regular:
            ph = mf_phase[i] + p
            spike = ph >= 1.0
            if spike:
                ph = ph - 1.0
            mf_phase[i] = ph
            mf_now[0, i] = spike
        else:
            mf_now[0, i] = mf_u[row, i] < p
    if not regular:
        rows[_MF_ROW] = row + 1
    # the olive, joint by joint
    p0, span = consts[_IO_P0], consts[_IO_SPAN]
    n_io = flags[_N_IO]
    half = n_io // 2
    row = rows[_IO_ROW]
    for j in range(n_j):
        ej = min(max(ed[j], -1.0), 1.0)
        if flags[_PUSH_PULL]:
            p_ag = max(p0 + span * ej, 0.0)
            p_ant = max(p0 - span * ej, 0.0)
        else:
            p_ag = p0 + span * max(ej, 0.0)
            p_ant = p0 + span * max(-ej, 0.0)
        for c in range(n_io):
            cell = j * n_io + c
            io_now[0, cell] = io_u[row, cell] < (p_ag if c < half else p_ant)
    rows[_IO_ROW] = row + 1
    # membrane noise: float64 draw times sigma, rounded to float32
    if noise:
        row = rows[_NOISE_ROW]
        for c in range(noise_mv.shape[1]):
            noise_mv[0, c] = np.float32(noise_z[row, c] * noise_sigma[c])
        rows[_NOISE_ROW] = row + 1
    return STATUS_OK


@numba.njit(cache=True)
def decode_joints(dcn, rates, half, alpha, to_hz, gain, out):
    """Each joint's decoder on its DCN block (agonist half, antagonist half): the filtered rates
    ``rates[j]`` [Hz] advanced in place and ``out[j] = gain (y_ag - y_ant)`` [Pa]."""
    for j in range(rates.shape[0]):
        o = 2 * half * j
        n_ag = 0
        n_ant = 0
        for c in range(half):
            if dcn[o + c]:
                n_ag += 1
            if dcn[o + half + c]:
                n_ant += 1
        ag, ant = rates[j, 0], rates[j, 1]
        rates[j, 0] = ag + alpha * (n_ag * to_hz - ag)
        rates[j, 1] = ant + alpha * (n_ant * to_hz - ant)
        out[j] = gain * (rates[j, 0] - rates[j, 1])


@numba.njit(cache=True)
def step_by_table(q_d, v_d, q, v, e, t):
    """One whole step of the fused engine in one call: :func:`encode_joints`, the network kernel
    (:func:`cerebellum_snn.fused.network_kernel`), the input layers' spikes and
    :func:`decode_joints`, on the arrays of the address table ``t``
    (:mod:`cerebellum_snn.addresses`, rows as :meth:`MicrocomplexController._table_arrays` lists
    them); the status (``STATUS_*``). ``t[0]``'s first entry says whether this step's inputs are
    encoded already (a step that returned for MF->GR's product or a refill goes on from there)."""
    encoded = i64_1d(t, 0)
    mf_now, io_now = b_2d(t, _NET), b_2d(t, _NET + 1)
    if encoded[0] == 0:
        status = encode_joints(q_d, v_d, q, v, e, i64_1d(t, 1), f64_1d(t, 2), i64_1d(t, 3), f64_2d(t, 4),
                               i64_1d(t, 5), f64_2d(t, 6), i64_1d(t, 7), f64_2d(t, 8), i64_1d(t, 9), f64_1d(t, 10),
                               f64_2d(t, 11), f64_2d(t, 12), f64_2d(t, 13), f64_1d(t, 14), f32_2d(t, 15),
                               f64_1d(t, 16), f64_1d(t, 17), mf_now, io_now)
        if status != STATUS_OK:
            return status
        encoded[0] = 1
    S = b_1d(t, 30)
    # (the call written out from the table as the one-joint kernel writes it, rows _NET + 0..36: a
    # compiled helper shared by both cost each fresh environment's first run about 3 s more)
    if not network_kernel(mf_now, io_now, b_2d(t, 26), f32_2d(t, 27), f32_2d(t, 28), f32_2d(t, 29), S,
                          f32_1d(t, 31), f32_1d(t, 32), f32_1d(t, 33), f32_2d(t, 34), f32_1d(t, 35), f32_1d(t, 36),
                          f32_1d(t, 37), i64_1d(t, 38), f32_1d(t, 39), f32_1d(t, 40), f32_2d(t, 41), f32_2d(t, 42),
                          i64_1d(t, 43), i64_1d(t, 44), f32_1d(t, 45), i64_1d(t, 46), f32_2d(t, 47), i64_1d(t, 48),
                          t[49, 0], i32_1d(t, 50), f32_1d(t, 51), u8_1d(t, 52), f32_2d(t, 53), i64_1d(t, 54),
                          f32_2d(t, 55), u32_1d(t, 56), i64_1d(t, 57), f64_1d(t, 58), u8_1d(t, 59), f64_1d(t, 60)):
        return STATUS_MF_GR
    encoded[0] = 0
    # Input.forward (s = x) of MF and IO, in place (element loops: see fused_controller)
    mf_s, io_s = b_2d(t, 18), b_2d(t, 19)
    for i in range(mf_now.shape[1]):
        mf_s[0, i] = mf_now[0, i]
    for i in range(io_now.shape[1]):
        io_s[0, i] = io_now[0, i]
    dec, at = f64_1d(t, 22), i64_1d(t, 23)
    decode_joints(S[at[0]:], f64_2d(t, 20), at[1], dec[0], dec[1], dec[2], f64_1d(t, 21))
    return STATUS_OK


def _non_finite(desired, measured, teaching_error) -> ValueError:
    return ValueError(f"non-finite cerebellum input: desired={desired}, measured={measured}, "
                      f"teaching_error={teaching_error}")


class MicrocomplexController:
    """A BindsNET cerebellum of one microcomplex per joint as a feed-forward controller.

    Parameters
    ----------
    params : CerebellumParams
        One joint's cerebellum (each microcomplex's sizes, neurons, code, rule, decoder).
    joints : int
        The number of joints, >= 1.
    dt_ms : float
        Network step [ms].
    seed : int
        Seeds the MF and IO draws, the initial GR->PK weights and the membrane noise.
    runtime : RuntimeOptions
        How it is run (engine, torch threads); changes no result.

    Raises
    ------
    ParameterError
        With the problems of :func:`cerebellum_snn.construction.controller_problems`, or for
        ``joints``; with ``encoding.acceleration_fibres`` (a code of one joint's own reference).

    Notes
    -----
    The learner interface of :class:`cerebellum_snn.controller.CerebellarController`, each
    per-tick quantity a vector of ``J``: :meth:`step` takes ``(angles, velocities)`` twice (float64
    arrays [rad], [rad/s]) and the teaching errors and returns the commands [Pa], a float64 array
    (a buffer overwritten by the next step: copy it to keep it). Construction sets torch's threads
    to ``runtime.torch_threads`` unless that is 0.

    Attributes
    ----------
    network : bindsnet.network.Network
        The network (layers ``mf io gr pk dcn``, :func:`cerebellum_snn.microcomplexes.build_microcomplexes`).
    sizes : MicrocomplexSizes
        One joint's block of each layer, and the joints.
    last_spikes : dict of str to numpy.ndarray
        This step's spikes per layer name (views overwritten by the next step).
    """

    RANDOM_SOURCES = ("mf", "io", "noise")

    def __init__(self, params: CerebellumParams, joints: int, dt_ms: float = 1.0, seed: int = 0,
                 runtime: RuntimeOptions = RuntimeOptions()) -> None:
        size = MicrocomplexSizes.of(params, joints)
        problems = controller_problems(params, dt_ms)
        if params.encoding.acceleration_fibres:
            problems.append(("encoding.acceleration_fibres", "is a code of one joint's reference; a cerebellum of "
                                                             "several joints codes each joint's four state variables"))
        if problems:
            raise ParameterError(problems)
        self.params = params
        self.sizes = size
        self.joints = joints
        self.runtime = runtime
        if runtime.torch_threads and torch.get_num_threads() != runtime.torch_threads:
            torch.set_num_threads(runtime.torch_threads)
        self.dt_ms = float(dt_ms)
        self.seed = seed
        mf_seq, io_seq, w_seq, noise_seq = np.random.SeedSequence(seed).spawn(4)
        generator = torch.Generator().manual_seed(int(w_seq.generate_state(1, dtype=np.uint64)[0] >> 1))
        self.parts = build_microcomplexes(params, joints, self.dt_ms, generator)
        self.network = self.parts.network
        self.parts.rule.ensure_state()
        self.mf_rng = np.random.default_rng(mf_seq)
        self.io_rng = np.random.default_rng(io_seq)
        self.noise_rng = np.random.default_rng(noise_seq)
        # the one-joint encoders, one per joint on the same generator (their regular-code phases
        # drawn joint after joint, as one draw of the whole layer), give the fibres' tables
        encoders = [MossyFibreEncoder(params.sizes, params.encoding, self.dt_ms, self.mf_rng) for _ in range(joints)]
        olive = OliveEncoder(params.sizes, params.encoding, self.dt_ms, self.io_rng)
        self._decoder = DcnDecoder(params.sizes, params.decoding, self.dt_ms)
        first = encoders[0]
        self._mf_tab = np.ascontiguousarray(np.concatenate([enc.tables()[0] for enc in encoders], axis=1))
        tab, p_base, p_span = first.tables()
        group = np.arange(size.mf) // first.n_per_variable  # 0-3 the state groups, 4: the context fibres
        self._mf_var = np.concatenate([np.where(group < 4, 4 * j + group, 4 * joints) for j in range(joints)])
        self._mf_var = self._mf_var.astype(np.int64)
        self.regular = first.regular
        self._mf_phase = np.concatenate([enc.phase for enc in encoders]) if self.regular else np.zeros(0)
        self.contexts = first.contexts
        io_p0, io_span = olive.rates_per_step()
        self._io_rates = (io_p0, io_span)
        self._consts = np.array([p_base, p_span, io_p0, io_span, 0.0])
        n_mf, n_pk = joints * size.mf, joints * size.pk
        self._flags = np.array([first.n_per_variable, self.regular, olive.push_pull, params.noise.enabled, size.pk,
                                joints], dtype=np.int64)
        self._rows = np.zeros(3, dtype=np.int64)
        self._draws = {
            "mf": None if self.regular else DrawAhead(self.mf_rng, n_mf, "random", 64, self._rows, _MF_ROW),
            "io": DrawAhead(self.io_rng, n_pk, "random", 64, self._rows, _IO_ROW),
            "noise": (DrawAhead(self.noise_rng, 2 * n_pk, "standard_normal", 64, self._rows, _NOISE_ROW)
                      if params.noise.enabled else None),
        }
        scale = math.sqrt(self.dt_ms / 1.0)  # sigma per 1 ms step, so the diffusion does not depend on dt
        self._noise_sigma = np.concatenate([np.full(n_pk, params.noise.pk_sigma_mv * scale),
                                            np.full(n_pk, params.noise.dcn_sigma_mv * scale)])
        self._noise_mv = np.zeros((1, 2 * n_pk), dtype=np.float32)
        noise_t = torch.from_numpy(self._noise_mv)
        self._noise = (noise_t[:, :n_pk], noise_t[:, n_pk:]) if params.noise.enabled else ()
        #: the same noise as numpy views, made once (the fused engine keeps its arguments while
        #: the arrays it is given are the same objects)
        self._noise_np = ((self._noise_mv[:, :n_pk], self._noise_mv[:, n_pk:]) if params.noise.enabled
                          else (None, None))
        self._mf_now = np.zeros((1, n_mf), dtype=bool)
        self._io_now = np.zeros((1, n_pk), dtype=bool)
        self._mf_t, self._io_t = torch.from_numpy(self._mf_now), torch.from_numpy(self._io_now)
        mf_steps = delay_steps(params.delays.mf_delay_ms, self.dt_ms)
        io_steps = delay_steps(params.delays.io_delay_ms, self.dt_ms)
        self._mf_buf, self._mf_pos = np.zeros((mf_steps, 4 * joints)), np.zeros(1, dtype=np.int64)
        self._io_buf, self._io_pos = np.zeros((io_steps, joints)), np.zeros(1, dtype=np.int64)
        self._x, self._ed = np.zeros(4 * joints + 1), np.zeros(joints)
        self._empty = np.zeros((1, 0))
        #: the decoders' filter states, float64 ``[J, 2]`` (agonist, antagonist) [Hz]
        self.rates_hz = np.zeros((joints, 2))
        self._command = np.zeros(joints)
        #: the last commands returned by :meth:`step` [Pa]
        self.command_pa = self._command
        lp = joint_learning(params, joints)
        self._base_nu = (lp.nu0, lp.nu1)  # the rule's rates at scale 1
        self._rate_scale = 1.0
        # every array the compiled encoders and decoders work on, made once (all written in place)
        self._encoding = (self._flags, self._consts, self._rows, self._mf_buf, self._mf_pos, self._io_buf,
                          self._io_pos, self._mf_tab, self._mf_var, self._mf_phase, self._block("mf"),
                          self._draws["io"].block, self._block("noise"), self._noise_sigma, self._noise_mv, self._x,
                          self._ed, self._mf_now, self._io_now)
        d = self._decoder
        self._decoding = (self.rates_hz, size.half, d.alpha, d.hz_per_spike, d.gain_pa_per_hz, self._command)
        # the fused engine's whole step as one call (step_by_table) on a table of these arrays and
        # the engine's, made again whenever the engine hands other arrays
        self._encoded = np.zeros(1, dtype=np.int64)
        self._dec_f = np.array([d.alpha, d.hz_per_spike, d.gain_pa_per_hz])
        # the first DCN cell's index in the engine's spikes (GR, PK, DCN concatenated), DCN half
        self._dec_i = np.array([joints * (size.gr + size.pk), size.half], dtype=np.int64)
        self._net: tuple | None = None
        self._table = np.zeros((0, 3), dtype=np.int64)
        self.use_engine(runtime.engine)
        self.reset()

    # ------------------------------------------------------------------ lifecycle
    def reset(self) -> None:
        """Reset neuron state, rule traces, delay lines and the decoders' filters; keep weights."""
        self.network.reset_state_variables()
        self.parts.rule.reset_state_variables()
        self.rates_hz[:] = 0.0
        self._command[:] = 0.0
        self._mf_buf[:] = 0.0
        self._io_buf[:] = 0.0
        self._mf_pos[0] = self._io_pos[0] = 0
        self.last_spikes = {name: np.zeros(self.network.layers[name].n, dtype=bool) for name in LAYER_NAMES}

    @property
    def learning(self) -> bool:
        """Whether GR->PK plasticity is on. Switching it on restarts the rule's traces."""
        return bool(self.network.learning)

    @learning.setter
    def learning(self, on: bool) -> None:
        on = bool(on)
        if on and not self.network.learning:  # BindsNET does not call the rule while learning is off
            self.parts.rule.reset_state_variables()
        self.network.train(on)

    @property
    def learning_rate_scale(self) -> float:
        """The rule's ``nu0`` and ``nu1`` are the built ones times this (1 by default)."""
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
        if isinstance(self.engine, FusedEngine):
            self.engine.set_rule_rates()

    @property
    def context(self) -> int:
        """The context label every joint's context fibres code (``encoding.contexts`` > 1)."""
        return int(self._consts[_CONTEXT])

    @context.setter
    def context(self, label: int) -> None:
        self._consts[_CONTEXT] = context_label(label, self.contexts)

    @property
    def gr_pk_weights(self) -> torch.Tensor:
        """The live GR x PK weight tensor [mV], ``[J n_gr, J n_pk]`` (joint j's PK columns are
        ``j n_pk`` to ``(j + 1) n_pk``)."""
        return self.parts.gr_pk.w

    def use_engine(self, name: str) -> None:
        """Step the network with engine ``name`` from the next step on (same results). With
        ``fused`` the step runs the engine's kernel on this controller's arrays
        (``FusedEngine.begin_step``, ``network_kernel``, ``end_step``), as its own ``step`` does."""
        self.engine = make_engine(name, self.parts)
        self._fused = isinstance(self.engine, FusedEngine)

    # ------------------------------------------------------------------ one step
    def step(self, desired, measured, teaching_error, feedback_pa=None) -> np.ndarray:
        """Advance the network by one step; the commands of every joint [Pa].

        Parameters
        ----------
        desired, measured : (numpy.ndarray, numpy.ndarray)
            Each joint's angle [rad] and angular velocity [rad/s], float64 ``[J]`` each.
        teaching_error : numpy.ndarray
            Each joint's dimensionless teaching error (> 0: more agonist), float64 ``[J]``.
        feedback_pa : numpy.ndarray, optional
            The PD commands [Pa]: part of the learner interface, not used here.

        Returns
        -------
        numpy.ndarray
            float64 ``[J]`` pressure-difference commands [Pa], positive = agonist (this
            controller's buffer, overwritten by the next step).

        Raises
        ------
        ValueError
            If an input is not finite.
        """
        if self._fused:
            return self._fused_step(desired, measured, teaching_error)
        q_d, v_d = desired
        q, v = measured
        status = encode_joints(q_d, v_d, q, v, teaching_error, *self._encoding)
        while status == STATUS_DRAWS:
            self._refill_used_up()
            status = encode_joints(q_d, v_d, q, v, teaching_error, *self._encoding)
        if status == STATUS_NON_FINITE:
            raise _non_finite(desired, measured, teaching_error)
        engine = self.engine  # (BindsNET's Input layers keep the tensors they are given as their spikes: new ones)
        engine.step(self._mf_t.clone(), self._io_t.clone(), *self._noise)
        gr, pk, dcn = engine.spikes()
        self.last_spikes = {"mf": self._mf_now[0], "io": self._io_now[0], "gr": gr, "pk": pk, "dcn": dcn}
        decode_joints(dcn, *self._decoding)
        return self._command

    def _fused_step(self, desired, measured, teaching_error) -> np.ndarray:
        """:meth:`step` with the fused engine: the engine's step in its three parts
        (``begin_step``, the kernel, ``end_step``), the kernel run by :func:`step_by_table` with
        the encoders and decoders on this controller's own arrays."""
        (q_d, v_d), (q, v) = desired, measured
        engine = self.engine
        net = engine.begin_step(self._mf_now, self._io_now, *self._noise_np)
        if net is not self._net:  # (an array was replaced: a new table; the old arrays are let go)
            self._table = address_table(self._table_arrays(net))
            self._net = net
            gr, pk, dcn = engine.spikes()
            self._spikes = {"mf": self._mf_now[0], "io": self._io_now[0], "gr": gr, "pk": pk, "dcn": dcn}
        status = step_by_table(q_d, v_d, q, v, teaching_error, self._table)
        while status != STATUS_OK:
            if status == STATUS_NON_FINITE:
                raise _non_finite(desired, measured, teaching_error)
            if status == STATUS_DRAWS:
                self._refill_used_up()
            else:  # STATUS_MF_GR (no BLAS in the kernel)
                engine.mf_gr_product()
            status = step_by_table(q_d, v_d, q, v, teaching_error, self._table)
        engine.end_step()
        self.last_spikes = self._spikes
        return self._command

    def _table_arrays(self, net: tuple) -> list:
        """The rows of :func:`step_by_table`'s table: the encoders' arrays (``encode_joints``'
        arguments after the inputs), the input layers' spikes, the decoders' arrays, then from
        row ``_NET`` the network kernel's arguments ``net``."""
        mf_s, io_s = self.engine.input_layer_spikes()
        rows = [self._encoded, *self._encoding[:17], mf_s, io_s, self.rates_hz, self._command, self._dec_f,
                self._dec_i]
        assert len(rows) == _NET
        return [*rows, *net]

    def _refill_used_up(self) -> None:
        """Draw a new block for each stream whose block of draws is used up (in place: the same
        block arrays, which the encoders' arguments and the table hold)."""
        for draws in self._draws.values():
            if draws is not None:
                draws.refill_if_used_up()

    def _block(self, name: str) -> np.ndarray:
        draws = self._draws[name]
        return self._empty if draws is None else draws.block

    # ------------------------------------------------------------------ the learner interface
    def start_trial(self, steps: int) -> None:
        """Nothing to prepare (the controller learns online)."""

    def end_trial(self) -> None:
        """With ``learning.trial_end: rest`` and learning on, the LTD the trial's last GR spikes
        still owe at the olive's baseline rate (:meth:`CerebellarSTDP.rest`); else nothing."""
        if self.learning and self.params.learning.trial_end == "rest":
            self.parts.rule.rest(self._io_rates[0])

    def weights(self) -> dict[str, torch.Tensor]:
        """What was learned: ``{"gr_pk_weights": [J n_gr, J n_pk] tensor [mV]}`` (a copy)."""
        return {"gr_pk_weights": self.gr_pk_weights.detach().clone()}

    def state_summary(self) -> str:
        """One line on the state, for an error message about a non-finite command."""
        rates = ", ".join(f"{ag:.6g} / {ant:.6g}" for ag, ant in self.rates_hz)
        return (f"DCN rates agonist / antagonist per joint [Hz]: {rates}; GR->PK weights finite: "
                f"{bool(torch.isfinite(self.gr_pk_weights).all())}")

    # ------------------------------------------------------------------ random streams
    def random_state(self) -> dict:
        """Every stream's ``bit_generator.state`` by :data:`RANDOM_SOURCES` name (where drawing
        step by step would have left it), and ``"mf_phase"``: the regular code's phases or None."""
        for draws in self._draws.values():
            if draws is not None:
                draws.sync()
        return {"mf": self.mf_rng.bit_generator.state, "io": self.io_rng.bit_generator.state,
                "noise": self.noise_rng.bit_generator.state,
                "mf_phase": self._mf_phase.copy() if self.regular else None}

    def set_random_state(self, state: dict, sources: tuple[str, ...] = RANDOM_SOURCES) -> None:
        """Restore the streams named in ``sources`` from a :meth:`random_state` result."""
        unknown = set(sources) - set(self.RANDOM_SOURCES)
        if unknown:
            raise ValueError(f"unknown random source(s) {sorted(unknown)}; choose from {self.RANDOM_SOURCES}")
        for name in sources:
            if self._draws.get(name) is not None:
                self._draws[name].drop()
        rngs = {"mf": self.mf_rng, "io": self.io_rng, "noise": self.noise_rng}
        for name in sources:
            if name in state:
                rngs[name].bit_generator.state = state[name]
        if "mf" in sources and state.get("mf_phase") is not None and self.regular:
            self._mf_phase[:] = state["mf_phase"]

    # ------------------------------------------------------------------ persistence
    def state_dict(self) -> dict:
        """Learned weights and everything needed to resume exactly (tensors, numbers, strings:
        ``torch.load(..., weights_only=True)`` reads it)."""
        rule = self.parts.rule
        rng = self.random_state()
        phase = rng.pop("mf_phase")
        learned, network = learned_state_copy(self.network, self.gr_pk_weights)
        return {
            "gr_pk_weights": learned,
            "network": network,
            "traces": None if rule.traces is None else rule.traces.clone(),
            "decoder": torch.from_numpy(self.rates_hz.copy()),
            "delays": {"mf": (torch.from_numpy(self._mf_buf.copy()), int(self._mf_pos[0])),
                       "io": (torch.from_numpy(self._io_buf.copy()), int(self._io_pos[0]))},
            "rng": rng,
            "mf_phase": None if phase is None else torch.from_numpy(phase),
            "learning": self.learning,
        }

    def load_state_dict(self, state: dict) -> None:
        """Restore :meth:`state_dict` output; only ``gr_pk_weights`` is required."""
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
            self.rates_hz[:] = state["decoder"].numpy()
        if "delays" in state:
            for name, buf, pos in (("mf", self._mf_buf, self._mf_pos), ("io", self._io_buf, self._io_pos)):
                values, index = state["delays"][name]
                buf[:] = values.numpy()
                pos[0] = int(index)
        if "rng" in state:
            phase = state.get("mf_phase")
            self.set_random_state({**state["rng"], "mf_phase": None if phase is None else phase.numpy()})
        if "learning" in state:
            self.network.train(bool(state["learning"]))
