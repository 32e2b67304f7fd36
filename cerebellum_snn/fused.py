"""The ``fused`` engine: one compiled step over the live state of the BindsNET objects.

It computes what ``Network.run(inputs, time=dt)`` computes for the cerebellar network
(:mod:`cerebellum_snn.network`), bit for bit, but as one numba kernel working in place on numpy
views of the BindsNET tensors (a CPU tensor and its ``.numpy()`` share memory). All state stays
where BindsNET keeps it: the layers' ``v``, ``s`` and ``refrac_count``, the connections' ``w``
and the rule's ``traces``, so monitors, ``state_dict`` and the other engines see it, and the
engines can be swapped between steps.

One step, in ``Network.run``'s order (synchronous mode):

1. Inputs from the previous step's spikes. A float32 sum depends on its order and MKL's order
   is not a plain loop (nor the same for every alignment and thread count), so a dense product
   (MF->GR, GR->PK, MF->DCN; ``Connection.compute`` is ``s.float() @ w``) is done in the kernel
   only where every output is a sum of at most two non-zero terms (adding zeros is exact, and
   ``a + b`` is rounded once whatever the order): GR->PK and MF->DCN when at most two of their
   sources spiked, MF->GR (sparse, a CSR copy of ``w`` remade whenever ``w``'s version counter moves)
   when no GR cell gets more than two spiking inputs. Otherwise the product is the very same
   BLAS call ``torch.mm`` makes (MKL's ``sgemm_``, called from the kernel by its address,
   :mod:`cerebellum_snn.blas`, or ``torch.mm`` itself from Python where it is not found), on
   64-byte-aligned operands as BindsNET's own temporaries are. GR->PK and MF->DCN built as
   :class:`cerebellum_snn.synapses.EventSumConnection` (``connectivity.synaptic_sum``) are
   summed in the kernel in every case, as that class defines the sum. The two one-to-one connections
   (IO->PK, PK->DCN, diagonal weights) are one term each and are added in the kernel:
   ``x_pk = (0 + gr_pk) + io_pk + noise_pk``, ``x_dcn = (0 + mf_dcn) + pk_dcn + noise_dcn``.
2. The layers: MF and IO take the encoded spikes (``Input.forward``: ``s = x``); GR, PK, DCN do
   BindsNET 0.3.4's ``LIFNodes.forward`` in float32 in its order::

       v = (v - rest) * decay + rest;  x[refrac_count > 0] = 0;  refrac_count -= dt;  v += x
       s = v >= thresh;  refrac_count[s] = refrac;  v[s] = reset

3. With ``Network.learning``, :class:`cerebellum_snn.learning.CerebellarSTDP`'s update in its
   order (see that module): decay both traces; LTD ``w[:, j] += f32(-nu1) * (a - b)`` for every
   IO spike j (the rounding of BLAS's rank-1 ``addmm_``: the product rounded, then added);
   traces += this step's GR spikes; LTP ``w[i, :] += f32(nu0)`` for every GR spike i; clamp to
   [wmin, wmax] if anything changed.

The clamp would be the only other O(n_gr * n_pk) part. It clamps only the rows and columns this
step changed when every other weight is known to be in bounds: the engine clamped the
whole matrix before and the tensor's version counter (:func:`tensor_version`, bumped by every in-place torch write, e.g.
``load_state_dict`` or ``w.mul_``) has not moved since. Clamping an in-bounds weight is a no-op,
so this is still exactly BindsNET's full clamp. (A write through a numpy view of ``w`` does not
bump the version: write weights through torch.)

Deferred LTD (the compiled controller step, :mod:`cerebellum_snn.fused_controller`, on a GR->PK
matrix of at least :data:`DEFER_WEIGHTS` weights, :attr:`FusedEngine.defers_ltd`). Row-major,
the LTD of one olive spike is a column: one cache line per granule row, so 16 olive spikes a
step on a 4,000 x 3,200 matrix (51 MB) are 64,000 lines read and written back from main memory,
most of the step. Nothing reads a weight between its granule cell's spikes but the LTD itself
(the event sum reads the rows of the cells that spiked), so, as event-driven simulators update a
synapse when its presynaptic spike arrives (NEST's STDP synapses: Morrison, Diesmann and Gerstner
2008, "Phenomenological models of synaptic plasticity based on spike timing", Biol. Cybern. 98;
EDLUT's event-driven learning: Ros et al. 2006, Neural Comput. 18; Naveros et al. 2015, IEEE
TNNLS 26), each step's olive spikes are logged and a row gets them when its granule cell next
spikes, just before its LTP, or when :meth:`FusedEngine.flush` applies the log to every row
(the controller does before any outside read or write of the weights, at a trial's end, an
engine swap, a reset, a change of learning or rates). The row's traces at each logged step are
remade from the traces at its last update by the same float32 products, so every weight gets
the eager rule's operations in the eager rule's order, clamp included (the weights are the
same bit for bit), but a row at a time in cache. The traces themselves decay every step. While
the rows of this step's spikes are written, the next step's GR->PK event sum of them is made.

MF->DCN: every non-zero row is the same (the state fibres' ``mf_dcn_mv``), so its event sum is a
count times that row (:func:`count_sum`, exact), not the rows added; IO->PK and PK->DCN are read
from copies of their diagonals (one line per spike instead of one page). The LIF loop is written
as selects of values loaded before (:func:`_lif_cells`), the same operations, vectorised.

State layout: the voltages, refractory counters and spikes of GR, PK and DCN live in two
tensors owned by the engine, and the layers' buffers are views of them (so one kernel call with
few arguments steps all three layers); the MF and IO layers' spike buffers are the engine's too.
They are taken over, values included, when the engine is made and by
:meth:`FusedEngine.activate` (after another engine replaced them).

Differences from ``Network.run`` that have no effect on any value: the LIF layers' spike tensors
``s`` (and the MF and IO layers') are overwritten in place each step instead of being replaced by
a new tensor (so an array taken from ``layer.s`` last step now holds this step's spikes: copy it
to keep it); the inputs ``x`` are scratch buffers of this engine. Parameters of the layers (``rest``, ``decay``,
``thresh``, ``reset``, ``refrac``, ``dt``) and of the rule are read once, when the engine first
sees the network, like the rule's own ``nu0``/``nu1``, through the rule's public
``bounds`` and ``trace_decays``.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import torch
from bindsnet.learning import NoOp
from bindsnet.network.nodes import LIFNodes
from bindsnet.network.topology import Connection
from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from cerebellum_snn.blas import SGEMM_CONSTS, sgemm_address, sgemm_row
from cerebellum_snn.learning import CerebellarSTDP
from cerebellum_snn.network import CerebellarNetwork
from cerebellum_snn.synapses import EventSumConnection

__all__ = ["FusedEngine", "apply_deferred_ltd", "count_sum", "network_kernel", "tensor_version", "uniform_rows"]


# ---------------------------------------------------------------------------------- the kernel
#: ``ints`` slots of the kernel
(_N_GR, _N_PK, _N_DCN, _LEARN, _CLEAN, _HAS_PK_NOISE, _HAS_DCN_NOISE, _DO_LTP, _DO_LTD, _CHANGED,
 _N_MF, _DONE_MF_GR, _DONE_GR_PK, _DONE_MF_DCN, _MF_GR_TERMS, _EVENT_GR_PK, _EVENT_MF_DCN,
 _DEFER, _FLUSH, _LOG_STEPS, _LOG_EVENTS, _PK_READY, _MF_DCN_COUNT) = range(23)
_N_INTS = 23
#: ``scal`` slots of the kernel (float32)
_DT, _D_SLOW, _D_FAST, _NU0, _NEG_NU1, _LO, _HI = range(7)
#: the deferred LTD's log: learning steps, and olive spikes over them, before it is applied to every row
LOG_STEPS = 8192
LOG_EVENTS = 262144
#: GR->PK weights from which the compiled step defers the LTD (1 MiB of float32, a core's L2 here)
DEFER_WEIGHTS = 2**18


@numba.njit(cache=True)
def _rows_sum(src, w, out):
    """``out = src @ w`` by adding the rows of the spiking sources (caller: at most 2 spike)."""
    out[:] = 0.0
    for i in range(src.shape[0]):
        if src[i] != 0.0:
            for j in range(out.shape[0]):
                out[j] = out[j] + w[i, j]


@numba.njit(cache=True)
def _event_sum(src, w, out, acc):
    """``out = f32(sum of f64(w[i]) over the spiking rows i, ascending)``: the sum of
    :class:`cerebellum_snn.synapses.EventSumConnection`, bit for bit (each output's terms are
    added in ascending i in float64 and rounded once). ``acc``: float64 scratch of at least
    ``len(out)``."""
    n = out.shape[0]
    for j in range(n):
        acc[j] = 0.0
    for i in range(src.shape[0]):
        if src[i] != 0.0:
            for j in range(n):
                acc[j] += w[i, j]
    for j in range(n):
        out[j] = np.float32(acc[j])


@numba.njit(cache=True)
def count_sum(src, on, row, out):
    """:func:`_event_sum` of a matrix whose non-zero rows (``on``) all equal one row, ``row``
    (float64): ``out = f32(0 + k row)``, k the spiking sources with a non-zero row. The float64
    running sum of k equal float32 terms is ``k row`` exactly (24-bit significands times k < 2^29
    fit in 53 bits, and so does every partial sum); an all-zero row adds an exact zero."""
    k = 0
    for i in range(src.shape[0]):
        if src[i] != 0.0 and on[i]:
            k += 1
    kf = np.float64(k)
    for j in range(out.shape[0]):
        out[j] = np.float32(0.0 + kf * row[j])


def uniform_rows(w: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """``(on, row)`` if every row of ``w`` that is not all zeros equals one row bit for bit
    (``on``: uint8 per row, 1 where the row is that one; ``row``: it, float64), else None: where
    :func:`count_sum` gives :func:`_event_sum`'s values."""
    bits = np.ascontiguousarray(w, dtype=np.float32).view(np.uint32) & np.uint32(0x7FFFFFFF)  # (+-0 alike)
    nonzero = bits.any(axis=1)
    if not nonzero.any():
        return nonzero.astype(np.uint8), np.zeros(w.shape[1])
    rows = np.ascontiguousarray(w[nonzero], dtype=np.float32).view(np.uint32)
    if not (rows == rows[0]).all():
        return None
    return nonzero.astype(np.uint8), w[nonzero][0].astype(np.float64)


def order_free_terms(values: np.ndarray, most: int) -> int:
    """The largest n <= ``most`` such that a float32 sum of any n of ``values`` has one value in
    every order of additions (at least 2: ``a + b`` is rounded once whichever comes first).

    Beyond two terms this is known only when every value is the same ``w`` (the MF->GR weights of
    :mod:`cerebellum_snn.network`, one per connection): the sums a binary tree of n leaves can
    give are ``S(n) = {fl(a + b): a in S(k), b in S(n - k)}``, and n counts while every ``S(m)``,
    m <= n, holds one value. Adding an exact zero changes no sum, and with 0/1 spikes BLAS's
    products are exact, so any summation order BLAS takes is such a tree.
    """
    if values.size == 0 or np.any(values != values[0]) or most <= 2:
        return 2
    w = np.float32(values[0])
    sums = {1: {w}}
    n = 1
    while n < most:
        m = n + 1
        sums[m] = {np.float32(a + b) for k in range(1, m) for a in sums[k] for b in sums[m - k]}
        if len(sums[m]) != 1:
            break
        n = m
    return max(n, 2)


@numba.njit(cache=True)
def _csr_sum(src, indptr, indices, data, out, count, limit):
    """``out = src @ w`` from the rows of ``w`` in CSR form; False (out is then not used) if a
    target got more than ``limit`` non-zero terms (its float32 sum could then depend on the
    order; :func:`order_free_terms`). ``count`` is zeros before and after."""
    out[:] = 0.0
    ok = True
    for i in range(src.shape[0]):
        if src[i] != 0.0:
            for p in range(indptr[i], indptr[i + 1]):
                j = indices[p]
                count[j] += 1
                if count[j] > limit:
                    ok = False
                out[j] = out[j] + data[p]
    for i in range(src.shape[0]):  # count back to zeros, touching only what was counted
        if src[i] != 0.0:
            for p in range(indptr[i], indptr[i + 1]):
                count[indices[p]] = 0
    return ok


@numba.njit(cache=True)
def _n_spiking(src, limit):
    n = 0
    for i in range(src.shape[0]):
        if src[i] != 0.0:
            n += 1
            if n > limit:
                break
    return n


@numba.njit(cache=True)
def _spike_product(event, src, w, out, acc, blas, blas_dims, blas_consts, blas_flags):
    """``out = src @ w`` for a dense connection from spikes (GR->PK, MF->DCN); 1 if made, 0 if
    it is left to the caller's BLAS call. An :class:`~cerebellum_snn.synapses.EventSumConnection`
    (``event``) is its own sum; otherwise the rows are added here where at most two sources
    spiked (any order rounds alike), else by torch's ``sgemm_`` if its address ``blas`` is known."""
    if event:
        _event_sum(src, w, out, acc)
        return 1
    if _n_spiking(src, 2) <= 2:
        _rows_sum(src, w, out)
        return 1
    if blas != 0:
        sgemm_row(blas, blas_dims, blas_consts, blas_flags, src, w, out)
        return 1
    return 0


@numba.njit(cache=True)
def _lif_cells(v, r, s, rest, decay, thresh, reset, refrac, x, dt):
    """``LIFNodes.forward`` in place on one layer's voltages ``v``, refractory counters ``r`` and
    spikes ``s``: BindsNET's float32 operations in its order (module docstring), every value
    loaded before it is chosen, so that the choices are selects, not branches, and the loop is
    vectorised."""
    zero = np.float32(0.0)
    for k in range(x.shape[0]):
        rs, dc, th, rz, rf, xk, rk = rest[k], decay[k], thresh[k], reset[k], refrac[k], x[k], r[k]
        vi = (v[k] - rs) * dc
        vi = vi + rs
        xi = zero if rk > zero else xk
        vi = vi + xi
        sk = vi >= th
        rn = rk - dt
        r[k] = rf if sk else rn
        v[k] = rz if sk else vi
        s[k] = sk


@numba.njit(cache=True)
def _lif(F, S, C, start, x, dt):
    """``LIFNodes.forward`` in place for the cells ``start ... start + len(x)`` of F, S, C."""
    e = start + x.shape[0]
    _lif_cells(F[0][start:e], F[1][start:e], S[start:e], C[0][start:e], C[1][start:e], C[2][start:e], C[3][start:e],
               C[4][start:e], x, dt)


@intrinsic
def _prefetch(typingctx, arr, index):
    """Ask the cache for the line holding ``arr[index]`` (LLVM's ``prefetch``, read, high locality)."""
    def codegen(context, builder, signature, args):
        aryty = signature.args[0]
        ary = context.make_array(aryty)(context, builder, args[0])
        ptr = builder.gep(ary.data, [args[1]])
        i8p = ir.IntType(8).as_pointer()
        i32 = ir.IntType(32)
        fnty = ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.prefetch.p0i8")
        builder.call(fn, [builder.bitcast(ptr, i8p), i32(0), i32(3), i32(1)])
        return context.get_dummy_value()

    return types.void(arr, index), codegen


@numba.njit(cache=True, inline="always")
def _ltd_add(wi, ev_cols, e0, e1, dw, lo, hi, clamp):
    """``wi[j] = clamp(wi[j] + dw)`` (or without the clamp) for the columns ``ev_cols[e0:e1]``,
    distinct, four at a time (their loads are issued before their stores)."""
    q = e0
    while q + 4 <= e1:
        j0, j1, j2, j3 = ev_cols[q], ev_cols[q + 1], ev_cols[q + 2], ev_cols[q + 3]
        x0 = wi[j0] + dw
        x1 = wi[j1] + dw
        x2 = wi[j2] + dw
        x3 = wi[j3] + dw
        if clamp:
            x0 = min(max(x0, lo), hi)
            x1 = min(max(x1, lo), hi)
            x2 = min(max(x2, lo), hi)
            x3 = min(max(x3, lo), hi)
        wi[j0] = x0
        wi[j1] = x1
        wi[j2] = x2
        wi[j3] = x3
        q += 4
    while q < e1:
        j = ev_cols[q]
        x = wi[j] + dw
        if clamp:
            x = min(max(x, lo), hi)
        wi[j] = x
        q += 1


@numba.njit(cache=True)
def _one_to_one(x, spikes, w_diag, noise, has_noise):
    """``x[j] = (x[j] + w_diag[j] where spikes[j]) + noise[j]``: a one-to-one connection's input
    (the diagonal ``w_diag``) and the noise, as selects of values loaded beforehand."""
    if has_noise:
        for j in range(x.shape[0]):
            xj = x[j]
            y = xj + w_diag[j]
            xj = y if spikes[j] else xj
            x[j] = xj + noise[j]
    else:
        for j in range(x.shape[0]):
            xj = x[j]
            y = xj + w_diag[j]
            x[j] = y if spikes[j] else xj


@numba.njit(cache=True)
def _replay_row(i, upto, clamp_last, w, row_step, row_tr, ev_cols, ev_start, d_slow, d_fast, neg_nu1, lo, hi):
    """Apply to row ``i`` of ``w`` the deferred LTD of the logged learning steps ``row_step[i]``
    to ``upto - 1``, each as the eager rule makes it: the row's two traces decayed by one step's
    float32 product (from ``row_tr``, the row's traces after its last update), then
    ``w[i, j] = clamp(w[i, j] + f32(-nu1) (a - b))`` for every olive spike j of the step
    (``ev_cols``, unsigned: no index wraparound); the last step's additions are left unclamped
    unless ``clamp_last`` (an LTP follows them, then the clamp). Leaves ``row_tr[:, i]`` at the
    traces of step ``upto - 1`` and ``row_step[i] = upto``.

    A row whose traces are zero owes nothing: ``dw`` is then -0.0, and ``w + -0.0`` is ``w``."""
    u0 = row_step[i]
    row_step[i] = upto
    a = row_tr[0, i]
    b = row_tr[1, i]
    if a == 0.0 and b == 0.0:
        return
    wi = w[i]
    if ev_start[upto] - ev_start[u0] > 16:  # many lines of the row: fetch it all first, in order
        for j in range(0, wi.shape[0], 16):
            _prefetch(wi, j)
    last = upto - 1
    for u in range(u0, upto):
        a = a * d_slow
        b = b * d_fast
        e0 = ev_start[u]
        e1 = ev_start[u + 1]
        if e1 > e0:
            _ltd_add(wi, ev_cols, e0, e1, neg_nu1 * (a - b), lo, hi, clamp_last or u < last)
    row_tr[0, i] = a
    row_tr[1, i] = b


@numba.njit(cache=True)
def apply_deferred_ltd(w, scal, ints, row_step, row_tr, ev_cols, ev_start):
    """Apply every row's deferred LTD (:func:`network_kernel`, deferred mode) and empty the log:
    afterwards ``w`` is what the eager rule would have made of it."""
    n_steps = ints[_LOG_STEPS]
    if n_steps == 0:
        return
    d_slow, d_fast, neg_nu1, lo, hi = scal[_D_SLOW], scal[_D_FAST], scal[_NEG_NU1], scal[_LO], scal[_HI]
    for i in range(w.shape[0]):
        if row_step[i] < n_steps:
            _replay_row(i, n_steps, np.bool_(True), w, row_step, row_tr, ev_cols, ev_start, d_slow, d_fast, neg_nu1,
                        lo, hi)
    ints[_LOG_STEPS] = 0
    ints[_LOG_EVENTS] = 0


@numba.njit(cache=True)
def network_kernel(mf_now, io_now, io_prev, pk_noise, dcn_noise, F, S, x_gr, x_pk, x_dcn, C, mf_f, gr_f, scal, ints,
                   w_io_pk, w_pk_dcn, w, traces, mg_indptr, mg_indices, mg_data, count, w_mf_dcn, io_idx,
                   blas, blas_dims, blas_consts, blas_flags, w_mf_gr, row_step, row_tr, ev_cols, ev_start, acc,
                   mf_dcn_on, mf_dcn_row):
    """One network step in place.

    ``F[0]``, ``F[1]``, ``S``: voltages, refractory counters and spikes of GR, PK and DCN,
    concatenated; ``C`` rows rest, decay, thresh, reset, refrac of the same cells; ``x_*``: the
    layers' inputs; ``mf_f``, ``gr_f``: float copies of MF and GR spikes (written for the next
    step's dense products); spikes and noise ``[1, n]``. Sets ``ints[_CHANGED]`` to 1 if the rule changed (and clamped)
    ``w``, else 0. Returns True when the step is done, False when it returned early for a
    product the caller must make (nothing changed then). ``blas``: the address of torch's
    ``sgemm_`` (:mod:`cerebellum_snn.blas`), by which the kernel makes the products that need
    BLAS itself, or 0 (the caller makes them).

    Deferred LTD (``ints[_DEFER]``, with learning on and ``w`` known in bounds): the olive spikes
    of each learning step are logged (``ev_cols``, ``ev_start``) instead of being applied to all
    ``n_gr`` rows, and a row gets what it owes (:func:`_replay_row`) when its granule cell
    spikes, before its LTP, or when :func:`apply_deferred_ltd` applies all; ``row_step``,
    ``row_tr``: each row's last update (log step and traces). The traces themselves are decayed
    every step. In that mode the next step's GR->PK event sum is made while the spiking rows are
    written (``ints[_PK_READY]``). ``acc``: float64 scratch; ``mf_dcn_on``, ``mf_dcn_row``: MF->DCN
    as one row (``ints[_MF_DCN_COUNT]``, :func:`count_sum`).
    """
    zero = np.float32(0.0)
    one = np.float32(1.0)
    n_gr, n_pk = ints[_N_GR], ints[_N_PK]
    o_pk, o_dcn = n_gr, n_gr + n_pk
    ints[_CHANGED] = 0
    # the deferred LTD is applied first where it cannot go on: a step that does not defer
    # (learning off, an eager caller, w written through torch), or the traces written from outside
    if ints[_LOG_STEPS] > 0 and (ints[_FLUSH] or not (ints[_DEFER] and ints[_LEARN] and ints[_CLEAN])):
        apply_deferred_ltd(w, scal, ints, row_step, row_tr, ev_cols, ev_start)
    ints[_FLUSH] = 0
    # 0. the dense products (Connection.compute: s.float() @ w) not done yet (``_DONE_*``),
    # where every sum has at most two non-zero terms, so that its float32 value is the same in
    # any order, hence BLAS's; otherwise torch's own BLAS call, from here if ``blas``; if one is
    # left, return before any state changed: the caller does it with BLAS and calls again
    if not ints[_DONE_GR_PK]:
        if ints[_PK_READY] and ints[_EVENT_GR_PK]:  # made by the last step, from these rows and spikes
            ints[_DONE_GR_PK] = 1
        else:
            ints[_DONE_GR_PK] = _spike_product(ints[_EVENT_GR_PK], gr_f, w, x_pk, acc, blas, blas_dims, blas_consts,
                                               blas_flags)
    if not ints[_DONE_MF_DCN]:
        if ints[_MF_DCN_COUNT]:
            count_sum(mf_f, mf_dcn_on, mf_dcn_row, x_dcn)
            ints[_DONE_MF_DCN] = 1
        else:
            ints[_DONE_MF_DCN] = _spike_product(ints[_EVENT_MF_DCN], mf_f, w_mf_dcn, x_dcn, acc, blas, blas_dims,
                                                blas_consts, blas_flags)
    if not ints[_DONE_MF_GR]:
        if _csr_sum(mf_f, mg_indptr, mg_indices, mg_data, x_gr, count, ints[_MF_GR_TERMS]):
            ints[_DONE_MF_GR] = 1
        elif blas != 0:
            sgemm_row(blas, blas_dims, blas_consts, blas_flags, mf_f, w_mf_gr, x_gr)
            ints[_DONE_MF_GR] = 1
    if not (ints[_DONE_GR_PK] and ints[_DONE_MF_DCN] and ints[_DONE_MF_GR]):
        return False
    ints[_DONE_GR_PK] = 0  # (all made: none is made for the next step)
    ints[_DONE_MF_DCN] = 0
    ints[_DONE_MF_GR] = 0
    ints[_PK_READY] = 0
    # 1. one-to-one inputs of the previous step's spikes (IO->PK, PK->DCN; ``w_io_pk`` and
    # ``w_pk_dcn`` are their diagonals), then the noise
    _one_to_one(x_pk, io_prev[0], w_io_pk, pk_noise[0], ints[_HAS_PK_NOISE] != 0)
    _one_to_one(x_dcn, S[o_pk:o_dcn], w_pk_dcn, dcn_noise[0], ints[_HAS_DCN_NOISE] != 0)
    # 2. LIFNodes.forward of GR, PK, DCN (MF and IO are Input layers: the caller sets them)
    dt = scal[_DT]
    # (np.int64(0), np.bool_(...): a bare constant passed to a compiled callee, or a variable that
    # starts as one, makes numba compile the callee once more for the constant's literal type)
    _lif(F, S, C, np.int64(0), x_gr, dt)
    _lif(F, S, C, o_pk, x_pk, dt)
    _lif(F, S, C, o_dcn, x_dcn, dt)
    for i in range(mf_f.shape[0]):
        mf_f[i] = one if mf_now[0, i] else zero
    gr_any = np.bool_(False)
    for i in range(n_gr):
        if S[i]:
            gr_f[i] = one
            gr_any = True
        else:
            gr_f[i] = zero
    if not ints[_LEARN]:
        return True
    # 3. CerebellarSTDP.update: decay, LTD (history before this step), traces += GR, LTP, clamp.
    # Each weight gets its adds in the rule's order and one clamp after the last of them, so the
    # passes are fused: a row without LTP is clamped where LTD changed it, a row with LTP after it
    # (clamping min(max(w, lo), hi) is elementwise, and a weight nothing changed is in bounds
    # when the matrix is clean)
    d_slow = scal[_D_SLOW]
    d_fast = scal[_D_FAST]
    lo = scal[_LO]
    hi = scal[_HI]
    clean = ints[_CLEAN] != 0
    do_ltp = ints[_DO_LTP] != 0
    n_io = np.int64(0)
    for j in range(n_pk):
        if io_now[0, j]:
            io_idx[n_io] = j
            n_io += 1
    ltd = ints[_DO_LTD] != 0 and n_io > 0
    ltp = do_ltp and gr_any
    if ints[_DEFER] and clean:
        _deferred_rule(S, w, traces, io_idx, n_io, ltd, do_ltp, gr_any, scal, ints, row_step, row_tr, ev_cols,
                       ev_start, acc, x_pk)
        if ltd or ltp:
            ints[_CHANGED] = 1
        return True
    if ltd:
        neg_nu1 = scal[_NEG_NU1]
        for i in range(n_gr):
            a = traces[0, i] * d_slow
            b = traces[1, i] * d_fast
            traces[0, i] = a
            traces[1, i] = b
            dw = neg_nu1 * (a - b)
            clamp_here = clean and not (do_ltp and S[i])
            for q in range(n_io):
                j = io_idx[q]
                x = w[i, j] + dw
                if clamp_here:
                    x = min(max(x, lo), hi)
                w[i, j] = x
    else:
        for i in range(n_gr):
            traces[0, i] = traces[0, i] * d_slow
            traces[1, i] = traces[1, i] * d_fast
    if gr_any:
        nu0 = scal[_NU0]
        for i in range(n_gr):
            if S[i]:
                traces[0, i] = traces[0, i] + one
                traces[1, i] = traces[1, i] + one
                if ltp:
                    for j in range(n_pk):
                        x = w[i, j] + nu0
                        if clean:
                            x = min(max(x, lo), hi)
                        w[i, j] = x
    if not (ltd or ltp):
        return True
    if not clean:  # clamp as torch's clamp_ (min(max(w, lo), hi)), the whole matrix
        for i in range(n_gr):
            for j in range(n_pk):
                w[i, j] = min(max(w[i, j], lo), hi)
    ints[_CHANGED] = 1
    return True


@numba.njit(cache=True)
def _deferred_rule(S, w, traces, io_idx, n_io, ltd, do_ltp, gr_any, scal, ints, row_step, row_tr, ev_cols, ev_start,
                   acc, x_next):
    """The rule's step with the LTD deferred (``w`` in bounds): log the olive spikes, decay the
    traces; then for each spiking row in ascending order, bring it up to date
    (:func:`_replay_row`), add its spike to its traces, its LTP with the clamp, and its terms of
    the next step's GR->PK event sum into ``acc`` (then ``x_next``)."""
    n_gr, n_pk = w.shape
    one = np.float32(1.0)
    d_slow = scal[_D_SLOW]
    d_fast = scal[_D_FAST]
    lo = scal[_LO]
    hi = scal[_HI]
    n_steps = ints[_LOG_STEPS]
    if n_steps >= ev_start.shape[0] - 1 or ints[_LOG_EVENTS] + n_io > ev_cols.shape[0]:  # the log is full
        apply_deferred_ltd(w, scal, ints, row_step, row_tr, ev_cols, ev_start)
        n_steps = 0
    if n_steps == 0:  # a new log: every row is up to date, at the traces as they are
        ev_start[0] = 0
        for i in range(n_gr):
            row_step[i] = 0
            row_tr[0, i] = traces[0, i]
            row_tr[1, i] = traces[1, i]
    n_ev = ints[_LOG_EVENTS]
    if ltd:
        for q in range(n_io):
            ev_cols[n_ev + q] = io_idx[q]
        n_ev += n_io
    n_steps += 1
    ev_start[n_steps] = n_ev
    ints[_LOG_STEPS] = n_steps
    ints[_LOG_EVENTS] = n_ev
    for i in range(n_gr):
        traces[0, i] = traces[0, i] * d_slow
        traces[1, i] = traces[1, i] * d_fast
    pk_sum = ints[_EVENT_GR_PK] != 0  # (a dense GR->PK is BLAS's sum: not made here)
    if pk_sum:
        for j in range(n_pk):
            acc[j] = 0.0
    if gr_any:
        neg_nu1 = scal[_NEG_NU1]
        nu0 = scal[_NU0]
        # the spiking rows four at a time, in ascending order: each brought up to date and its
        # traces advanced, then the four rows' LTP and event-sum terms in one pass over the
        # columns (per weight and per column sum the same operations in the same order)
        rows = np.empty(4, dtype=np.int64)
        i = np.int64(0)
        while i < n_gr:
            k = 0
            while i < n_gr and k < 4:
                if S[i]:
                    _replay_row(i, n_steps, not do_ltp, w, row_step, row_tr, ev_cols, ev_start, d_slow, d_fast,
                                neg_nu1, lo, hi)
                    a = traces[0, i] + one
                    b = traces[1, i] + one
                    traces[0, i] = a
                    traces[1, i] = b
                    row_tr[0, i] = a
                    row_tr[1, i] = b
                    rows[k] = i
                    k += 1
                i += 1
            if k == 4 and do_ltp and pk_sum:
                _ltp_sum4(w[rows[0]], w[rows[1]], w[rows[2]], w[rows[3]], acc, nu0, lo, hi)
            else:
                for q in range(k):
                    wi = w[rows[q]]
                    if do_ltp and pk_sum:
                        for j in range(n_pk):
                            x = min(max(wi[j] + nu0, lo), hi)
                            wi[j] = x
                            acc[j] += x
                    elif do_ltp:
                        for j in range(n_pk):
                            wi[j] = min(max(wi[j] + nu0, lo), hi)
                    elif pk_sum:
                        for j in range(n_pk):
                            acc[j] += wi[j]
    if pk_sum:
        for j in range(n_pk):
            x_next[j] = np.float32(acc[j])
        ints[_PK_READY] = 1


@numba.njit(cache=True)
def _ltp_sum4(w0, w1, w2, w3, acc, nu0, lo, hi):
    """LTP with the clamp on four rows and their terms of the event sum, added in row order:
    ``acc[j] = (((acc[j] + w0[j]) + w1[j]) + w2[j]) + w3[j]`` in float64."""
    for j in range(w0.shape[0]):
        x0 = min(max(w0[j] + nu0, lo), hi)
        x1 = min(max(w1[j] + nu0, lo), hi)
        x2 = min(max(w2[j] + nu0, lo), hi)
        x3 = min(max(w3[j] + nu0, lo), hi)
        w0[j] = x0
        w1[j] = x1
        w2[j] = x2
        w3[j] = x3
        acc[j] = (((acc[j] + x0) + x1) + x2) + x3


# ---------------------------------------------------------------------------------- the plan
def _lif_consts(layer: LIFNodes) -> np.ndarray:
    n = layer.n
    rows = [layer.rest, layer.decay, layer.thresh, layer.reset, layer.refrac]
    return np.stack([np.broadcast_to(r.detach().to(torch.float32).numpy(), (n,)) for r in rows]).astype(np.float32)


def _unsupported(cn: CerebellarNetwork) -> list[str]:
    """What in ``cn`` this engine does not reproduce (empty: all of it)."""
    problems = []
    net = cn.network
    if net.batch_size != 1:
        problems.append(f"batch size {net.batch_size} (only 1)")
    if list(net.layers) != ["mf", "io", "gr", "pk", "dcn"]:
        problems.append(f"layers {list(net.layers)} (expects mf io gr pk dcn)")
    expected = [("mf", "gr"), ("gr", "pk"), ("io", "pk"), ("mf", "dcn"), ("pk", "dcn")]
    if list(net.connections) != expected:
        problems.append(f"connections {list(net.connections)} (expects {expected})")
    for name in ("gr", "pk", "dcn"):
        layer = getattr(cn, name)
        if type(layer) is not LIFNodes:
            problems.append(f"layer {name} is {type(layer).__name__} (only LIFNodes)")
        elif layer.lbound is not None or layer.traces or layer.sum_input:
            problems.append(f"layer {name} has lbound, traces or sum_input")
    for name in ("mf_gr", "gr_pk", "io_pk", "mf_dcn", "pk_dcn"):
        conn = getattr(cn, name)
        allowed = (Connection, EventSumConnection) if name in ("gr_pk", "mf_dcn") else (Connection,)
        if type(conn) not in allowed:
            problems.append(f"connection {name} is {type(conn).__name__} (only "
                            + " or ".join(c.__name__ for c in allowed) + ")")
        if conn.b is not None:
            problems.append(f"connection {name} has a bias")
        if name != "gr_pk":
            if not isinstance(conn.update_rule, NoOp) or conn.norm is not None or conn.Dales_rule is not None:
                problems.append(f"connection {name} is plastic or normalised (only GR->PK may learn)")
            elif bool((conn.wmin != -math.inf).any()) or bool((conn.wmax != math.inf).any()):
                problems.append(f"connection {name} has weight bounds (its NoOp rule would clamp)")
    for name in ("io_pk", "pk_dcn"):
        w = getattr(cn, name).w
        if w.shape[0] != w.shape[1] or bool((w - torch.diag(torch.diagonal(w))).any()):
            problems.append(f"connection {name} is not one-to-one (a diagonal weight matrix)")
    rule = cn.gr_pk.update_rule
    if type(rule) is not CerebellarSTDP:
        problems.append(f"GR->PK rule is {type(rule).__name__} (only CerebellarSTDP)")
    elif rule.bounds is None:
        problems.append("GR->PK weight bounds are not scalars")
    elif cn.gr_pk.norm is not None or cn.gr_pk.Dales_rule is not None:
        problems.append("GR->PK has norm or Dales_rule")
    return problems


def tensor_version(t: torch.Tensor) -> int:
    """The version counter torch bumps on every in-place write to ``t`` (autograd's own check).

    torch exposes it only as ``Tensor._version``; this and :func:`tensor_versions` are the only
    places that read it."""
    return t._version  # noqa: SLF001 - torch has no public accessor for the in-place version


def tensor_versions(a: torch.Tensor, b: torch.Tensor, c: torch.Tensor, d: torch.Tensor, e: torch.Tensor,
                    f: torch.Tensor, g: torch.Tensor) -> tuple[int, int, int, int, int, int, int]:
    """:func:`tensor_version` of seven tensors in one call (the engine's per-step checks)."""
    return a._version, b._version, c._version, d._version, e._version, f._version, g._version  # noqa: SLF001


class FusedEngine:
    """Engine ``fused``: the fused step of one :class:`~cerebellum_snn.network.CerebellarNetwork`.

    The voltages, refractory counters and spikes of GR, PK and DCN are moved into arrays owned by
    this object, and the layers' buffers (``v``, ``refrac_count``, ``s``) become views of them;
    the spikes of MF and IO are likewise written in place into buffers of this engine that the
    two ``Input`` layers hold. The layers still own their state (``state_dict``,
    ``reset_state_variables``, monitors), and one kernel call with few arguments steps them all.

    The buffers are taken over (values included) when the engine is made and whenever
    :meth:`activate` is called: call it after another engine stepped the network (BindsNET's
    ``forward`` replaces a layer's ``v`` and ``s``), as
    :meth:`cerebellum_snn.controller.CerebellarController.use_engine` does. In-place writes
    through torch (``reset_state_variables``, ``load_state_dict``, ``w.mul_``) are seen by the
    next step without it.

    :meth:`step` leaves every tensor as ``Network.run`` leaves it. A compiled caller
    (:mod:`cerebellum_snn.fused_controller`) may instead ask :meth:`begin_step` to defer the LTD
    (see the module docstring): then the GR->PK weights of a row are exact whenever its granule
    cell spikes (so every weight the network reads is), and all of them after :meth:`flush`,
    which applies what is owed; every other tensor, the rule's traces included, is exact after
    every step. Read or write the weights only after :meth:`flush` while steps are deferred
    (:class:`cerebellum_snn.controller.CerebellarController` does at every public access).

    Parameters
    ----------
    cn : CerebellarNetwork
        The network built by :func:`cerebellum_snn.network.build_network`.

    Raises
    ------
    ValueError
        If the network has something this engine does not reproduce (another topology, batch
        size, neuron type, plastic or bounded static connections, non-scalar weight bounds).
    """

    name = "fused"

    def __init__(self, cn: CerebellarNetwork) -> None:
        problems = _unsupported(cn)
        if problems:
            raise ValueError("engine 'fused' cannot step this network: " + "; ".join(problems))
        self.cn = cn
        rule = cn.gr_pk.update_rule
        rule.ensure_state()
        self._lif = (cn.gr, cn.pk, cn.dcn)
        sizes = [layer.n for layer in self._lif]
        n_lif = sum(sizes)
        self._slices = []
        start = 0
        for n in sizes:
            self._slices.append(slice(start, start + n))
            start += n
        self._F = np.zeros((2, n_lif), dtype=np.float32)
        self._S = np.zeros(n_lif, dtype=bool)
        # the layers' buffers are torch views of these two tensors, so that they share their
        # version counter: any in-place write to a layer's state bumps _S_t's / _F_t's
        self._S_t = torch.from_numpy(self._S)
        self._F_t = torch.from_numpy(self._F)
        self._C = np.concatenate([_lif_consts(layer) for layer in self._lif], axis=1)
        self._own: list[tuple[torch.nn.Module, str, torch.Tensor]] = []
        for layer, sl in zip(self._lif, self._slices):
            for name, view in (("v", self._F_t[0, sl]), ("refrac_count", self._F_t[1, sl]), ("s", self._S_t[sl])):
                self._own.append((layer, name, view.view(1, -1)))
        # the spikes of the two Input layers, written in place each step (Input.forward's s = x)
        self._mf_s = torch.zeros(1, cn.mf.n, dtype=torch.bool)
        self._io_s = torch.zeros(1, cn.io.n, dtype=torch.bool)
        self._mf_s_np, self._io_s_np = self._mf_s.numpy(), self._io_s.numpy()
        n_mf, n_gr = cn.mf.n, cn.gr.n
        # inputs of the dense products (float spikes of MF and GR) and their outputs, as torch
        # views for torch.mm(out=)
        # (separate torch allocations, 64-byte aligned as BindsNET's own temporaries: with more
        # than one thread MKL's sums can depend on the operands' alignment)
        self._mf_f = torch.zeros(1, n_mf)
        self._gr_f = torch.zeros(1, n_gr)
        self._x_t = [torch.zeros(1, n) for n in sizes]
        self._mf_np, self._gr_np = self._mf_f.numpy()[0], self._gr_f.numpy()[0]
        self._x_np = [t.numpy()[0] for t in self._x_t]
        lo, hi = rule.bounds
        self._scal = np.array(
            [cn.gr.dt.item(), *rule.trace_decays.reshape(2).tolist(), 0.0, 0.0, lo, hi], dtype=np.float32
        )
        # (float32 of the float64 values, as torch casts a Python scalar for a float32 tensor;
        # the decays are already float32; the two rates are written by set_rule_rates below)
        self._ints = np.zeros(_N_INTS, dtype=np.int64)
        # GR->PK and MF->DCN by their own class: BindsNET's dense product or the event-driven sum
        self._ints[_EVENT_GR_PK] = type(cn.gr_pk) is EventSumConnection
        self._ints[_EVENT_MF_DCN] = type(cn.mf_dcn) is EventSumConnection
        self._ints[[_N_GR, _N_PK, _N_DCN]] = sizes
        self._ints[_N_MF] = n_mf
        # the deferred LTD: each row's last update (log step, traces) and the log of olive spikes
        self._row_step = np.zeros(n_gr, dtype=np.int64)
        self._row_tr = np.zeros((2, n_gr), dtype=np.float32)
        self._ev_cols = np.zeros(LOG_EVENTS, dtype=np.uint32)
        self._ev_start = np.zeros(LOG_STEPS + 1, dtype=np.int64)
        self._acc = np.zeros(max(cn.pk.n, cn.dcn.n), dtype=np.float64)
        self._deferred_args: tuple | None = None  # the arrays the log's LTD is owed to
        self._defers = n_gr * cn.pk.n >= DEFER_WEIGHTS
        self._defer_flag = False  # ints[_DEFER] as last written
        self.set_rule_rates()  # nu0, -nu1 and whether each part of the rule runs
        self._empty = np.zeros((1, 0), dtype=np.float32)
        self._count = np.zeros(n_gr, dtype=np.int64)
        self._io_idx = np.zeros(cn.pk.n, dtype=np.int64)
        self._views: dict[int, tuple[torch.Tensor, np.ndarray]] = {}
        self.activate()

    @property
    def state_block(self) -> np.ndarray:
        """The engine's float32 ``[2, n_gr + n_pk + n_dcn]`` array of voltages (row 0) and
        refractory counters (row 1) of GR, PK and DCN, in that order: the memory the layers'
        ``v`` and ``refrac_count`` buffers are views of."""
        return self._F

    def set_rule_rates(self) -> None:
        """Read the rule's ``nu0`` and ``nu1`` (on construction, and again when a controller
        scaled them: a phase's ``learning_rate_scale``); the next step uses them. The bounds and
        decays are unchanged."""
        self.flush()  # (what is owed is owed at the old rates)
        rule = self.cn.gr_pk.update_rule
        self._scal[_NU0] = rule.nu0
        self._scal[_NEG_NU1] = -rule.nu1
        self._ints[_DO_LTP] = bool(rule.nu0)
        self._ints[_DO_LTD] = bool(rule.nu1)

    def activate(self) -> None:
        """Take over the layers' state buffers (keeping their values) and the weight tensors.

        Called on construction; call it again after anything *replaced* (not wrote into) a
        layer's buffer or a connection's weight tensor, e.g. another engine's step."""
        self.flush()
        cn = self.cn
        for layer, name, mine in self._own:
            current = getattr(layer, name)
            if current is not mine:
                mine.copy_(current.view(1, -1))
                setattr(layer, name, mine)  # Module.__setattr__ puts a tensor into the buffer
        for layer, mine in ((cn.mf, self._mf_s), (cn.io, self._io_s)):
            current = getattr(layer, "s")
            if current is not mine:
                mine.copy_(current.view(1, -1) if current.numel() else torch.zeros_like(mine))
                setattr(layer, "s", mine)
        self._w = tuple(getattr(cn, c).w for c in ("mf_gr", "gr_pk", "io_pk", "pk_dcn", "mf_dcn"))
        self._rule = cn.gr_pk.update_rule
        self._build_csr(self._w[0])
        self._build_diagonals(self._w[2], self._w[3])
        self._build_mf_dcn(self._w[4])
        self._clean_version = -1  #: gr_pk.w's version at which every weight was last known in bounds
        # the MF and LIF spike versions the float spikes were made from (-1: remake them)
        self._mirror = (-1, -1)
        self._args = None  # the kernel's arguments, kept while their arrays are the same
        self._w_version = -1  # gr_pk.w's version during the step
        self._traces_version = -1  # the rule's traces' version after the last step
        # the kernel calls torch's sgemm_ itself (blas.py) if the weights are as torch.mm takes them
        contiguous = all(t.is_contiguous() and t.dtype == torch.float32 for t in self._w)
        self._blas = sgemm_address() if contiguous else 0
        self._blas_dims = np.zeros(6, dtype=np.int32)
        self._args_key: tuple = (None,) * 5

    def _build_csr(self, w: torch.Tensor) -> None:
        """MF->GR's non-zero weights row by row (CSR), remade whenever ``w`` is written."""
        a = w.detach().numpy()
        rows, cols = np.nonzero(a)
        indptr = np.zeros(a.shape[0] + 1, dtype=np.int64)
        np.cumsum(np.bincount(rows, minlength=a.shape[0]), out=indptr[1:])
        self._csr = (indptr, cols.astype(np.int64), a[rows, cols].astype(np.float32))
        in_degree = int(np.bincount(cols, minlength=a.shape[1]).max()) if cols.size else 0
        self._ints[_MF_GR_TERMS] = order_free_terms(self._csr[2], in_degree)
        self._csr_version = tensor_version(w)

    def _build_diagonals(self, w_io_pk: torch.Tensor, w_pk_dcn: torch.Tensor) -> None:
        """The one-to-one weights (IO->PK, PK->DCN) as their diagonals, remade whenever written:
        the kernel reads one per spike, and the diagonal of an n x n matrix is n cache lines
        (and pages) apart."""
        self._diagonals = tuple(np.ascontiguousarray(np.diagonal(w.detach().numpy())) for w in (w_io_pk, w_pk_dcn))
        self._diagonal_versions = (tensor_version(w_io_pk), tensor_version(w_pk_dcn))

    def _build_mf_dcn(self, w: torch.Tensor) -> None:
        """MF->DCN as one row (:func:`uniform_rows`) where that sums as its event sum does."""
        ints = self._ints
        found = uniform_rows(w.detach().numpy()) if ints[_EVENT_MF_DCN] else None
        ints[_MF_DCN_COUNT] = found is not None
        self._mf_dcn_on, self._mf_dcn_row = found if found is not None else (np.zeros(0, np.uint8), np.zeros(0))
        self._mf_dcn_version = tensor_version(w)

    def flush(self) -> None:
        """Apply the LTD deferred by compiled steps (:meth:`begin_step` with ``defer``), so that
        the GR->PK weights are what the rule made of them; nothing if none is owed."""
        if self._ints[_LOG_STEPS] and self._deferred_args is not None:
            apply_deferred_ltd(*self._deferred_args)

    @property
    def defers_ltd(self) -> bool:
        """Whether a compiled step defers this network's LTD (``begin_step(defer=True)``): for a
        GR->PK matrix of at least :data:`DEFER_WEIGHTS` weights, bigger than a core's cache, where
        each olive spike's column of LTD would be one cache line per row from main memory; a
        smaller matrix is updated as the rule does, in place. The weights are the same either way."""
        return self._defers

    @property
    def deferred_steps(self) -> int:
        """The learning steps whose LTD is logged and not yet applied to every row (0 after
        :meth:`flush`)."""
        return int(self._ints[_LOG_STEPS])

    def _np(self, t: torch.Tensor) -> np.ndarray:
        """Numpy view of ``t`` (a weight or the traces), cached while it is the same tensor."""
        hit = self._views.get(id(t))
        if hit is not None and hit[0] is t:
            return hit[1]
        a = t.detach().numpy()
        if len(self._views) > 16:  # tensors replaced often (repeated load_state_dict): forget
            self._views.clear()
        self._views[id(t)] = (t, a)
        return a

    def spikes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """This step's GR, PK and DCN spikes: bool views, overwritten by the next step."""
        S = self._S
        return S[self._slices[0]], S[self._slices[1]], S[self._slices[2]]

    def step(
        self,
        mf_spikes: torch.Tensor,
        io_spikes: torch.Tensor,
        pk_noise: torch.Tensor | None = None,
        dcn_noise: torch.Tensor | None = None,
    ) -> None:
        """One step (spikes ``[1, n]`` bool tensors; noise ``[1, n]`` float32 mV or None)."""
        mf_now, io_now = mf_spikes.numpy(), io_spikes.numpy()
        args = self.begin_step(mf_now, io_now, None if pk_noise is None else pk_noise.numpy(),
                               None if dcn_noise is None else dcn_noise.numpy())  # (not deferred)
        if not network_kernel(*args):
            self.mf_gr_product()
            network_kernel(*args)
        # Input.forward (s = x): this step's input spikes become the layers' spikes, in place
        np.copyto(self._mf_s_np, mf_now)
        np.copyto(self._io_s_np, io_now)
        self.end_step()

    # ------------------------------------------------------------------ the step in three parts
    # (for a compiled caller that runs the kernel itself, :mod:`cerebellum_snn.fused_controller`)
    def begin_step(self, mf_now: np.ndarray, io_now: np.ndarray, pk_noise: np.ndarray | None,
                   dcn_noise: np.ndarray | None, defer: bool = False) -> tuple:
        """Make ready one step on the given numpy input buffers (``[1, n]``; noise None for none)
        and return the arguments of :func:`network_kernel`: checks what was written through
        torch since the last step, sets the step's flags and makes the dense products that
        need BLAS. The caller runs the kernel, then :meth:`mf_gr_product` and the kernel again
        if it returned False, then copies the input spikes into
        :meth:`input_layer_spikes` (``Input.forward``) and calls :meth:`end_step`.

        ``defer``: the step may defer its LTD (the caller then calls :meth:`flush` before the
        weights are read or written from outside); a step without it first applies what is owed."""
        cn = self.cn
        w_mg, w_t, w_ip, w_pd, w_md = self._w
        ints = self._ints
        # the float spikes are still those the last step wrote unless MF's or the LIF spikes
        # were written since through torch (reset_state_variables, load_state_dict); the
        # kernel's numpy writes bump no version, so the versions read here hold after the step
        v_mf, v_s, v_mg, v_w, v_ip, v_pd, v_md = tensor_versions(self._mf_s, self._S_t, w_mg, w_t, w_ip, w_pd, w_md)
        if v_mf != self._mirror[0] or v_s != self._mirror[1]:
            np.copyto(self._mf_np, self._mf_s_np.reshape(-1))
            np.copyto(self._gr_np, self._S[self._slices[0]])
            self._mirror = (v_mf, v_s)
            ints[_PK_READY] = 0  # (made from the spikes that were)
        if v_mg != self._csr_version:
            self._build_csr(w_mg)
            self._args = None
        if v_ip != self._diagonal_versions[0] or v_pd != self._diagonal_versions[1]:
            self._build_diagonals(w_ip, w_pd)
            self._args = None
        if v_md != self._mf_dcn_version:
            self._build_mf_dcn(w_md)
            self._args = None
        if ints[_CHANGED]:  # the last step's kernel clamped all it changed: in bounds at that version
            self._clean_version = self._w_version
            ints[_CHANGED] = 0
        if v_w != self._w_version and self._defers:  # written through torch since the last step
            ints[_PK_READY] = 0
        self._w_version = v_w
        ints[_CLEAN] = v_w == self._clean_version
        learn = cn.network.learning
        ints[_LEARN] = learn
        traces_t = None
        if learn:
            rule = self._rule
            traces_t = rule.traces
            if traces_t is None or (traces_t is not self._args_key[4] and traces_t.shape[-1] != cn.gr.n):
                rule.ensure_state()
                traces_t = rule.traces
            if self._defers and tensor_version(traces_t) != self._traces_version:  # written from outside
                ints[_FLUSH] = 1
        defer = defer and learn and self._defers
        if defer != self._defer_flag:
            ints[_DEFER] = self._defer_flag = defer
        args = self._args
        key = self._args_key
        if (args is None or mf_now is not key[0] or io_now is not key[1] or pk_noise is not key[2]
                or dcn_noise is not key[3] or traces_t is not key[4]):
            if traces_t is not key[4] or args is None:  # (another traces or weight tensor: settle the old)
                self.flush()
            traces = self._empty.reshape(2, 0) if traces_t is None else self._np(traces_t)[:, 0, :]
            ints[_HAS_PK_NOISE] = pk_noise is not None
            ints[_HAS_DCN_NOISE] = dcn_noise is not None
            args = (
                mf_now, io_now, self._io_s_np,
                self._empty if pk_noise is None else pk_noise,
                self._empty if dcn_noise is None else dcn_noise,
                self._F, self._S, *self._x_np, self._C, self._mf_np, self._gr_np, self._scal, ints,
                *self._diagonals, self._np(w_t), traces,
                self._csr[0], self._csr[1], self._csr[2], self._count, self._np(w_md), self._io_idx,
                self._blas, self._blas_dims, *SGEMM_CONSTS, self._np(w_mg),
                self._row_step, self._row_tr, self._ev_cols, self._ev_start, self._acc, self._mf_dcn_on,
                self._mf_dcn_row,
            )
            self._args, self._args_key = args, (mf_now, io_now, pk_noise, dcn_noise, traces_t)
            self._deferred_args = (args[17], self._scal, ints, self._row_step, self._row_tr, self._ev_cols,
                                   self._ev_start)
        if traces_t is not None and self._defers:
            self._traces_version = tensor_version(traces_t)
        if self._blas:  # the kernel makes every product itself (and leaves the DONE flags at 0)
            return args
        # a product whose source had more than two spikes: the same BLAS call as
        # Connection.compute now (float32 sums of three or more terms depend on their order);
        # the kernel does the others, or returns early asking for MF->GR's
        gr_many = not ints[_EVENT_GR_PK] and np.count_nonzero(self._gr_np) > 2
        mf_many = not ints[_EVENT_MF_DCN] and np.count_nonzero(self._mf_np) > 2
        ints[_DONE_MF_GR] = 0
        ints[_DONE_GR_PK] = gr_many
        ints[_DONE_MF_DCN] = mf_many
        if gr_many:
            torch.mm(self._gr_f, w_t, out=self._x_t[1])
        if mf_many:
            torch.mm(self._mf_f, w_md, out=self._x_t[2])
        return args

    def mf_gr_product(self) -> None:
        """MF->GR by BLAS (the kernel returned early: a GR cell got three or more MF spikes)."""
        torch.mm(self._mf_f, self._w[0], out=self._x_t[0])
        self._ints[_DONE_MF_GR] = 1

    def input_layer_spikes(self) -> tuple[np.ndarray, np.ndarray]:
        """The MF and IO layers' spike buffers ``[1, n]`` (the layers' ``s``, in place)."""
        return self._mf_s_np, self._io_s_np

    def end_step(self) -> None:
        """Bookkeeping after the kernel ran (and the input spikes were copied); the next
        :meth:`begin_step` does it too, so a caller stepping continuously may leave it out."""
        if self._ints[_CHANGED]:  # the kernel clamped all it changed: w is known in bounds
            self._clean_version = self._w_version
            self._ints[_CHANGED] = 0
