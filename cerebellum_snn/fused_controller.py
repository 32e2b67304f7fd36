"""The controller's whole step as one compiled call: delays, encoders, noise, network, decoder.

:class:`CompiledStep` is what :meth:`cerebellum_snn.controller.CerebellarController.step` runs
when its engine is ``fused``: one numba function, :func:`controller_kernel_by_table`, does per step what
the controller's three public stages do (``encode``, ``draw_noise`` + ``advance``, ``decode``),
in the same order and with the same float64 / float32 operations, in place on the memory those
stages use: the delay lines' ring buffers, the regular MF code's phases
(``MossyFibreEncoder.phase``), the decoder's filter state (``DcnDecoder.rates_hz``) and, through
:class:`cerebellum_snn.fused.FusedEngine`, the BindsNET tensors. So the two ways give the same
spikes, weights and commands bit for bit, and can be mixed step by step (a test checks both).

The random draws come from the same generators: each stream's per-step draws have a fixed size,
and :class:`cerebellum_snn.draws.DrawAhead` draws a block of steps at once, of which the kernel
takes one row a step (the staged path takes its rows from the same blocks). BLAS products that
exactness needs (:mod:`cerebellum_snn.fused`) are made before the kernel runs, from the previous
step's spikes, as the engine's own step makes them.

Numbers handled per step, as the stages do::

    x  = MF delay line(desired, measured);  e = IO delay line(teaching error)
    MF: p_i = p_base + p_span exp((-0.5 z_i) z_i),  z_i = (clip(x_g(i), lo_i, hi_i) - c_i) / sigma_i
        (x_g: the four delayed state variables, then the context label for the context fibres)
        regular: phase_i += p_i, spike and phase_i -= 1 when phase_i >= 1;  bernoulli: u_i < p_i
    IO: p = p0 + span max(+-e, 0) (one_sided) or max(p0 +- span e, 0) (push_pull), e in [-1, 1];
        spike when u_j < p_j
    noise (float32) = f32(z_k sigma_k);  the network step;  the decoder's filter, u = gain (y_ag - y_ant)
"""

from __future__ import annotations

import math

import numba
import numpy as np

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
from cerebellum_snn.fused import network_kernel

__all__ = ["CompiledStep", "controller_kernel_by_table"]

#: ``ci`` slots: the step's status (``STATUS_*``), whether the inputs are encoded already, MF
#: fibres per variable, regular MF code, push-pull IO code, noise on, the first DCN cell's index
#: in ``S``, DCN half
_STATUS, _ENCODED, _N_PER, _REGULAR, _PUSH_PULL, _NOISE, _O_DCN, _HALF = range(8)
#: ``rows`` slots (the draws' cursors, :class:`cerebellum_snn.draws.DrawAhead`)
_MF_ROW, _IO_ROW, _NOISE_ROW = range(3)
#: ``cd`` slots (float64): MF p_base, p_span; IO p0, p_span; decoder alpha, Hz per spike, gain;
#: the context label the context fibres code (``MossyFibreEncoder.context``)
_MF_BASE, _MF_SPAN, _IO_P0, _IO_SPAN, _ALPHA, _TO_HZ, _GAIN, _CONTEXT = range(8)
#: the step is done; an input was not finite (nothing changed); MF->GR's product is wanted
#: (encoded, network not stepped); a block of draws is used up (nothing changed)
STATUS_OK, STATUS_NON_FINITE, STATUS_MF_GR, STATUS_DRAWS = 0, 1, 2, 3


@numba.njit(cache=True)
def _encode(q_d, v_d, q, v, err, ci, cd, rows, mf_buf, mf_pos, io_buf, io_pos, mf_tab, mf_phase, mf_u, io_u,
            noise_z, noise_sigma, noise_mv, mf_now, io_now):
    """Delay lines, MF and IO encoders and the noise draw (``CerebellarController.encode`` and
    ``draw_noise``)."""
    # MF delay: the oldest entry out, this step's in (no delay: pass-through)
    x0, x1, x2, x3 = q_d, v_d, q, v
    n = mf_buf.shape[0]
    if n > 0:
        k = mf_pos[0]
        x0, x1, x2, x3 = mf_buf[k, 0], mf_buf[k, 1], mf_buf[k, 2], mf_buf[k, 3]
        mf_buf[k, 0], mf_buf[k, 1], mf_buf[k, 2], mf_buf[k, 3] = q_d, v_d, q, v
        mf_pos[0] = (k + 1) % n
    e = err
    n = io_buf.shape[0]
    if n > 0:
        k = io_pos[0]
        e = io_buf[k, 0]
        io_buf[k, 0] = err
        io_pos[0] = (k + 1) % n
    # MF encoder
    n_per = ci[_N_PER]
    p_base, p_span = cd[_MF_BASE], cd[_MF_SPAN]
    regular = ci[_REGULAR] != 0
    row = rows[_MF_ROW]
    for i in range(mf_now.shape[1]):
        g = i // n_per  # 4 and above: the context fibres (encoding.contexts > 1)
        xi = x0 if g == 0 else (x1 if g == 1 else (x2 if g == 2 else (x3 if g == 3 else cd[_CONTEXT])))
        xi = min(max(xi, mf_tab[0, i]), mf_tab[1, i])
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
    # IO encoder
    e = min(max(e, -1.0), 1.0)
    p0, span = cd[_IO_P0], cd[_IO_SPAN]
    if ci[_PUSH_PULL]:
        p_ag = max(p0 + span * e, 0.0)
        p_ant = max(p0 - span * e, 0.0)
    else:
        p_ag = p0 + span * max(e, 0.0)
        p_ant = p0 + span * max(-e, 0.0)
    half = io_now.shape[1] // 2
    row = rows[_IO_ROW]
    for j in range(io_now.shape[1]):
        io_now[0, j] = io_u[row, j] < (p_ag if j < half else p_ant)
    rows[_IO_ROW] = row + 1
    # membrane noise: float64 draw times sigma, rounded to float32
    if ci[_NOISE]:
        row = rows[_NOISE_ROW]
        for k in range(noise_mv.shape[1]):
            noise_mv[0, k] = np.float32(noise_z[row, k] * noise_sigma[k])
        rows[_NOISE_ROW] = row + 1


@numba.njit(cache=True)
def controller_kernel_by_table(q_d, v_d, q, v, err, t):
    """One controller step on the arrays of the address table ``t`` (:mod:`cerebellum_snn.addresses`:
    its first 16 arrays, then :func:`cerebellum_snn.fused.network_kernel`'s 37 arguments, whose first
    two are this step's MF and IO spike buffers, written here, and third the IO layer's spikes);
    returns the command [Pa] (see ``ci[_STATUS]``: NaN unless done).

    (One function, the arrays made from the table where they are used: a tuple of the network's
    arguments handed through a second compiled level cost seconds of every first compile.)"""
    ci, cd, rows = i64_1d(t, 0), f64_1d(t, 1), i64_1d(t, 2)
    io_u, mf_u, noise_z = f64_2d(t, 10), f64_2d(t, 9), f64_2d(t, 11)
    mf_now, io_now = b_2d(t, 16), b_2d(t, 17)
    if not ci[_ENCODED]:
        if not math.isfinite(q_d + v_d + q + v + err):
            ci[_STATUS] = STATUS_NON_FINITE
            return math.nan
        if (rows[_IO_ROW] >= io_u.shape[0] or (not ci[_REGULAR] and rows[_MF_ROW] >= mf_u.shape[0])
                or (ci[_NOISE] and rows[_NOISE_ROW] >= noise_z.shape[0])):
            ci[_STATUS] = STATUS_DRAWS
            return math.nan
        _encode(q_d, v_d, q, v, err, ci, cd, rows, f64_2d(t, 3), i64_1d(t, 4), f64_2d(t, 5), i64_1d(t, 6),
                f64_2d(t, 7), f64_1d(t, 8), mf_u, io_u, noise_z, f64_1d(t, 12), f32_2d(t, 13), mf_now, io_now)
        ci[_ENCODED] = 1
    S = b_1d(t, 22)
    if not network_kernel(mf_now, io_now, b_2d(t, 18), f32_2d(t, 19), f32_2d(t, 20), f32_2d(t, 21), S,
                          f32_1d(t, 23), f32_1d(t, 24), f32_1d(t, 25), f32_2d(t, 26), f32_1d(t, 27), f32_1d(t, 28),
                          f32_1d(t, 29), i64_1d(t, 30), f32_1d(t, 31), f32_1d(t, 32), f32_2d(t, 33), f32_2d(t, 34),
                          i64_1d(t, 35), i64_1d(t, 36), f32_1d(t, 37), i64_1d(t, 38), f32_2d(t, 39), i64_1d(t, 40),
                          t[41, 0], i32_1d(t, 42), f32_1d(t, 43), u8_1d(t, 44), f32_2d(t, 45), i64_1d(t, 46),
                          f32_2d(t, 47), u32_1d(t, 48), i64_1d(t, 49), f64_1d(t, 50), u8_1d(t, 51), f64_1d(t, 52)):
        ci[_STATUS] = STATUS_MF_GR
        return math.nan
    ci[_ENCODED] = 0
    # Input.forward (s = x) of MF and IO, in place
    # (element loops, not ``a[0, :] = b[0, :]``: numba's slice assignment from an array compiles the
    # string formatting of its shape-mismatch message, seconds of every fresh environment's first run)
    mf_layer_s, io_layer_s = b_2d(t, 14), b_2d(t, 18)
    for i in range(mf_now.shape[1]):
        mf_layer_s[0, i] = mf_now[0, i]
    for i in range(io_now.shape[1]):
        io_layer_s[0, i] = io_now[0, i]
    # the decoder
    rates = f64_1d(t, 15)
    o, half = ci[_O_DCN], ci[_HALF]
    n_ag = 0
    n_ant = 0
    for j in range(half):
        if S[o + j]:
            n_ag += 1
        if S[o + half + j]:
            n_ant += 1
    alpha, to_hz = cd[_ALPHA], cd[_TO_HZ]
    ag, ant = rates[0], rates[1]
    rates[0] = ag + alpha * (n_ag * to_hz - ag)
    rates[1] = ant + alpha * (n_ant * to_hz - ant)
    ci[_STATUS] = STATUS_OK
    return cd[_GAIN] * (rates[0] - rates[1])


#: the number of the step's own arrays in the table, before the network kernel's arguments
_N_OWN = 16


class CompiledStep:
    """The compiled step of one controller with one :class:`~cerebellum_snn.fused.FusedEngine`.

    Parameters
    ----------
    engine : FusedEngine
        The controller's engine (the step runs only while it is the controller's engine).
    mf_encoder, io_encoder, decoder, mf_delay, io_delay
        The controller's parts, whose memory the kernel works on.
    draws : dict of str to DrawAhead or None
        The controller's per-step draws: ``"mf"`` (None for regular fibres), ``"io"``, ``"noise"``
        (None without noise).
    noise_sigma : numpy.ndarray
        The per-step noise standard deviations of PK then DCN [mV].
    """

    def __init__(self, engine, mf_encoder, io_encoder, decoder, mf_delay, io_delay, draws: dict,
                 noise_sigma: np.ndarray) -> None:
        self.engine = engine
        n_mf, n_io = mf_encoder.centres.size, 2 * io_encoder.half
        self._mf_now = np.zeros((1, n_mf), dtype=bool)
        self._io_now = np.zeros((1, n_io), dtype=bool)
        self._noise_mv = np.zeros((1, noise_sigma.size), dtype=np.float32)
        self._draws = [d for d in draws.values() if d is not None]
        empty = np.zeros((1, 0))
        tab, p_base, p_span = mf_encoder.tables()
        io_p0, io_span = io_encoder.rates_per_step()
        self._cd = cd = np.array([p_base, p_span, io_p0, io_span, decoder.alpha, decoder.hz_per_spike,
                                  decoder.gain_pa_per_hz, mf_encoder.context])
        gr, pk, dcn = engine.spikes()
        self._ci = ci = np.zeros(8, dtype=np.int64)
        ci[_N_PER] = mf_encoder.n_per_variable
        ci[_REGULAR] = mf_encoder.regular
        ci[_PUSH_PULL] = io_encoder.push_pull
        ci[_NOISE] = draws["noise"] is not None
        ci[_O_DCN] = gr.size + pk.size
        ci[_HALF] = dcn.size // 2
        noise = draws["noise"] is not None
        # every array the kernel works on is made or taken once: all are written in place
        mf_d, io_d, noise_d = draws["mf"], draws["io"], draws["noise"]
        self._args = (ci, cd, io_d.cursors, mf_delay.buffer, mf_delay.pos, io_delay.buffer, io_delay.pos, tab,
                      mf_encoder.phase if mf_encoder.regular else empty[0],
                      empty if mf_d is None else mf_d.block, io_d.block,
                      empty if noise_d is None else noise_d.block, noise_sigma, self._noise_mv,
                      engine.input_layer_spikes()[0], decoder.rates_hz)
        assert len(self._args) == _N_OWN
        self._net: tuple | None = None  # the engine's kernel arguments the table was made from
        self._table = np.zeros((0, 3), dtype=np.int64)
        self._pk_noise = self._noise_mv[:, : pk.size] if noise else None
        self._dcn_noise = self._noise_mv[:, pk.size :] if noise else None
        #: this step's spikes by layer, views overwritten by the next step (the controller's
        #: ``last_spikes`` while this runs)
        self.last_spikes = {"mf": self._mf_now[0], "io": self._io_now[0], "gr": gr, "pk": pk, "dcn": dcn}

    def set_context(self, label: int) -> None:
        """The context label the context fibres code from the next step on (the encoder's, which
        :attr:`cerebellum_snn.controller.CerebellarController.context` sets with it)."""
        self._cd[_CONTEXT] = label

    def step(self, q_d: float, v_d: float, q: float, v: float, err: float) -> float:
        """One step; the command [Pa]. Raises ValueError if an input is not finite."""
        engine = self.engine
        net = engine.begin_step(self._mf_now, self._io_now, self._pk_noise, self._dcn_noise, defer=True)
        if net is not self._net:  # (an array was replaced: a new table; the old arrays are let go)
            self._table = address_table([*self._args, *net])
            self._net = net
        u = controller_kernel_by_table(q_d, v_d, q, v, err, self._table)
        status = self._ci[_STATUS]
        while status != STATUS_OK:
            if status == STATUS_NON_FINITE:
                raise ValueError(f"non-finite cerebellum input: desired={(q_d, v_d)}, measured={(q, v)}, "
                                 f"teaching_error={err}")
            if status == STATUS_DRAWS:
                for d in self._draws:
                    d.refill_if_used_up()
            else:  # STATUS_MF_GR (no BLAS in the kernel)
                engine.mf_gr_product()
            u = controller_kernel_by_table(q_d, v_d, q, v, err, self._table)
            status = self._ci[_STATUS]
        return u  # (the engine's end_step is left to its next begin_step)
