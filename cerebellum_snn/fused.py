"""The ``fused`` engine: one compiled step over the live state of the BindsNET objects.

It computes what ``Network.run(inputs, time=dt)`` computes for the cerebellar network
(:mod:`cerebellum_snn.network`), bit for bit, but as one numba kernel working in place on numpy
views of the BindsNET tensors (a CPU tensor and its ``.numpy()`` share memory). All state stays
where BindsNET keeps it: the layers' ``v``, ``s`` and ``refrac_count``, the connections' ``w``
and the rule's ``traces``, so monitors, ``state_dict`` and the other engines see it, and the
engines can be swapped between steps.

One step, in ``Network.run``'s order (synchronous mode):

1. Inputs from the previous step's spikes. The three dense connections (MF->GR, GR->PK, MF->DCN)
   go through the very same MKL/BLAS product BindsNET uses (``torch.mm`` of the float spikes and
   ``w``): a float32 sum depends on its order, and BLAS's order is not a plain loop, so only the
   same call gives the same bits. The two one-to-one connections (IO->PK, PK->DCN, diagonal
   weights) are one term each, exact in any order, and are added in the kernel:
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

The clamp is the only O(n_gr * n_pk) part besides the dense products. It clamps only the rows and
columns this step changed when every other weight is known to be in bounds: the engine clamped the
whole matrix before and the tensor's ``_version`` (bumped by every in-place torch write, e.g.
``load_state_dict`` or ``w.mul_``) has not moved since. Clamping an in-bounds weight is a no-op,
so this is still exactly BindsNET's full clamp. (A write through a numpy view of ``w`` does not
bump ``_version``: write weights through torch.)

Differences from ``Network.run`` that have no effect on any value: the LIF layers' spike tensors
``s`` are overwritten in place each step instead of being replaced by a new tensor (so an array
taken from ``layer.s`` last step now holds this step's spikes: copy it to keep it); the inputs
``x`` are scratch buffers of this engine. Parameters of the layers (``rest``, ``decay``,
``thresh``, ``reset``, ``refrac``, ``dt``) and of the rule are read once, when the engine first
sees the network, like the rule's own ``nu0``/``nu1``.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import torch
from bindsnet.learning import NoOp
from bindsnet.network.nodes import LIFNodes

from cerebellum_snn.learning import CerebellarSTDP
from cerebellum_snn.network import CerebellarNetwork

__all__ = ["FusedStepper", "step_fused"]


# ---------------------------------------------------------------------------------- the kernel
@numba.njit(cache=True)
def _lif(v, rc, s, x, consts, dt):
    """``LIFNodes.forward`` in place (float32); ``consts`` rows: rest, decay, thresh, reset, refrac."""
    zero = np.float32(0.0)
    for i in range(v.shape[0]):
        vi = (v[i] - consts[0, i]) * consts[1, i]
        vi = vi + consts[0, i]
        xi = x[i]
        if rc[i] > zero:
            xi = zero
        rc[i] = rc[i] - dt
        vi = vi + xi
        if vi >= consts[2, i]:
            rc[i] = consts[4, i]
            v[i] = consts[3, i]
            s[i] = True
        else:
            v[i] = vi
            s[i] = False


@numba.njit(cache=True)
def _kernel(
    mf_now, io_now, io_prev, pk_prev,
    x_gr, x_pk, x_dcn, w_io_pk, w_pk_dcn, pk_noise, dcn_noise, has_pk_noise, has_dcn_noise,
    gr_v, gr_rc, gr_s, gr_c,
    pk_v, pk_rc, pk_s, pk_c,
    dcn_v, dcn_rc, dcn_s, dcn_c, dt,
    learn, w, traces, decays, nu0, neg_nu1, do_ltp, do_ltd, lo, hi, clean,
):
    """One network step in place; returns 1 if the rule changed (and clamped) ``w``, else 0."""
    zero = np.float32(0.0)
    one = np.float32(1.0)
    # 1. one-to-one inputs of the previous step's spikes, then the external noise
    for j in range(x_pk.shape[0]):
        xj = x_pk[j]
        if io_prev[j]:
            xj = xj + w_io_pk[j, j]
        if has_pk_noise:
            xj = xj + pk_noise[j]
        x_pk[j] = xj
    for j in range(x_dcn.shape[0]):
        xj = x_dcn[j]
        if pk_prev[j]:
            xj = xj + w_pk_dcn[j, j]
        if has_dcn_noise:
            xj = xj + dcn_noise[j]
        x_dcn[j] = xj
    # 2. layers (MF and IO are Input layers: the caller sets their spikes)
    _lif(gr_v, gr_rc, gr_s, x_gr, gr_c, dt)
    _lif(pk_v, pk_rc, pk_s, x_pk, pk_c, dt)
    _lif(dcn_v, dcn_rc, dcn_s, x_dcn, dcn_c, dt)
    if not learn:
        return 0
    # 3. CerebellarSTDP.update
    n_gr, n_pk = w.shape
    d_slow = decays[0]
    d_fast = decays[1]
    for i in range(n_gr):
        traces[0, i] = traces[0, i] * d_slow
        traces[1, i] = traces[1, i] * d_fast
    io_any = False
    for j in range(n_pk):
        if io_now[j]:
            io_any = True
            break
    gr_any = False
    for i in range(n_gr):
        if gr_s[i]:
            gr_any = True
            break
    ltd = do_ltd and io_any
    ltp = do_ltp and gr_any
    if ltd:
        for i in range(n_gr):
            dw = neg_nu1 * (traces[0, i] - traces[1, i])
            for j in range(n_pk):
                if io_now[j]:
                    w[i, j] = w[i, j] + dw
    if gr_any:
        for i in range(n_gr):
            if gr_s[i]:
                traces[0, i] = traces[0, i] + one
                traces[1, i] = traces[1, i] + one
        if ltp:
            for i in range(n_gr):
                if gr_s[i]:
                    for j in range(n_pk):
                        w[i, j] = w[i, j] + nu0
    if not (ltd or ltp):
        return 0
    # clamp (min(max(w, lo), hi), as torch's clamp_): only what changed when the rest is clean
    if clean:
        for i in range(n_gr):
            if ltp and gr_s[i]:
                for j in range(n_pk):
                    w[i, j] = min(max(w[i, j], lo), hi)
            elif ltd:
                for j in range(n_pk):
                    if io_now[j]:
                        w[i, j] = min(max(w[i, j], lo), hi)
    else:
        for i in range(n_gr):
            for j in range(n_pk):
                w[i, j] = min(max(w[i, j], lo), hi)
    return 1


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
    if net.monitors:
        pass  # monitors are read by the caller from the live state; nothing to do here
    for name in ("gr", "pk", "dcn"):
        layer = getattr(cn, name)
        if type(layer) is not LIFNodes:
            problems.append(f"layer {name} is {type(layer).__name__} (only LIFNodes)")
        elif layer.lbound is not None or layer.traces or layer.sum_input:
            problems.append(f"layer {name} has lbound, traces or sum_input")
    for name in ("mf_gr", "gr_pk", "io_pk", "mf_dcn", "pk_dcn"):
        conn = getattr(cn, name)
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
    elif rule._bounds is None:
        problems.append("GR->PK weight bounds are not scalars")
    elif cn.gr_pk.norm is not None or cn.gr_pk.Dales_rule is not None:
        problems.append("GR->PK has norm or Dales_rule")
    return problems


class FusedStepper:
    """The fused step of one :class:`~cerebellum_snn.network.CerebellarNetwork`.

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

    def __init__(self, cn: CerebellarNetwork) -> None:
        problems = _unsupported(cn)
        if problems:
            raise ValueError("engine 'fused' cannot step this network: " + "; ".join(problems))
        self.cn = cn
        rule = cn.gr_pk.update_rule
        rule.ensure_state()
        self._consts = {name: _lif_consts(getattr(cn, name)) for name in ("gr", "pk", "dcn")}
        self._dt = np.float32(cn.gr.dt.item())
        self._decays = rule._decays.reshape(2).numpy().astype(np.float32)
        self._nu0 = np.float32(rule.nu0)
        self._neg_nu1 = np.float32(-rule.nu1)
        self._do_ltp = bool(rule.nu0)
        self._do_ltd = bool(rule.nu1)
        lo, hi = rule._bounds
        self._lo, self._hi = np.float32(lo), np.float32(hi)
        n = {name: getattr(cn, name).n for name in ("mf", "io", "gr", "pk", "dcn")}
        # float copies of the previous step's MF and GR spikes (the dense products' inputs) and
        # the three input buffers, as tensors for torch.mm(out=) and as numpy views of them
        self._mf_f = torch.zeros(1, n["mf"])
        self._gr_f = torch.zeros(1, n["gr"])
        self._x = {name: torch.zeros(1, n[name]) for name in ("gr", "pk", "dcn")}
        self._x_np = {name: t.numpy()[0] for name, t in self._x.items()}
        self._f_np = {name: getattr(self, f"_{name}_f").numpy()[0] for name in ("mf", "gr")}
        self._empty = np.zeros(0, dtype=np.float32)
        self._views: dict[tuple[int, str], tuple[torch.Tensor, np.ndarray]] = {}
        self._clean_version = -1  # w._version at which every weight was last known in bounds

    def _np(self, module: torch.nn.Module, buffer: str, flat: bool = True) -> np.ndarray:
        """Numpy view of ``module``'s tensor ``buffer`` (cached while it is the same tensor),
        flattened from ``[1, n]`` to ``[n]`` when ``flat``."""
        t = module._buffers[buffer] if buffer in module._buffers else getattr(module, buffer)
        key = (id(module), buffer)
        hit = self._views.get(key)
        if hit is not None and hit[0] is t:
            return hit[1]
        a = t.detach().numpy()
        a = a.reshape(-1) if flat else a
        self._views[key] = (t, a)
        return a

    def _sync_float_spikes(self) -> None:
        """Float copies of MF and GR spikes from the live ``s`` (after a reset, another engine
        or a state load they may differ from the copies this engine wrote)."""
        np.copyto(self._f_np["mf"], self._np(self.cn.mf, "s"))
        np.copyto(self._f_np["gr"], self._np(self.cn.gr, "s"))

    def step(
        self,
        mf_spikes: torch.Tensor,
        io_spikes: torch.Tensor,
        pk_noise: torch.Tensor | None = None,
        dcn_noise: torch.Tensor | None = None,
    ) -> None:
        """One step (spikes ``[1, n]`` bool tensors; noise ``[1, n]`` float32 mV or None)."""
        cn = self.cn
        self._sync_float_spikes()
        io_prev = self._np(cn.io, "s")
        pk_prev = self._np(cn.pk, "s")
        pk_s = pk_prev  # PK's spikes are overwritten in place after the kernel read them
        x = self._x
        # dense products, the same BLAS call as Connection.compute (s.float() @ w)
        torch.mm(self._mf_f, cn.mf_gr.w, out=x["gr"])
        torch.mm(self._gr_f, cn.gr_pk.w, out=x["pk"])
        torch.mm(self._mf_f, cn.mf_dcn.w, out=x["dcn"])
        mf_now = mf_spikes.numpy().reshape(-1)
        io_now = io_spikes.numpy().reshape(-1)
        learn = bool(cn.network.learning)
        rule = cn.gr_pk.update_rule
        if learn and (rule.traces is None or rule.traces.shape[-1] != cn.gr.n):
            rule.ensure_state()
        w_t = cn.gr_pk.w
        clean = w_t._version == self._clean_version
        xn = self._x_np
        c = self._consts
        changed = _kernel(
            mf_now, io_now, io_prev, pk_prev,
            xn["gr"], xn["pk"], xn["dcn"], self._np(cn.io_pk, "w", flat=False), self._np(cn.pk_dcn, "w", flat=False),
            self._empty if pk_noise is None else pk_noise.numpy().reshape(-1),
            self._empty if dcn_noise is None else dcn_noise.numpy().reshape(-1),
            pk_noise is not None, dcn_noise is not None,
            self._np(cn.gr, "v"), self._np(cn.gr, "refrac_count"), self._np(cn.gr, "s"), c["gr"],
            self._np(cn.pk, "v"), self._np(cn.pk, "refrac_count"), pk_s, c["pk"],
            self._np(cn.dcn, "v"), self._np(cn.dcn, "refrac_count"), self._np(cn.dcn, "s"), c["dcn"],
            self._dt,
            learn, self._np(cn.gr_pk, "w", flat=False), self._traces(rule) if learn else self._empty.reshape(2, 0),
            self._decays, self._nu0, self._neg_nu1, self._do_ltp, self._do_ltd, self._lo, self._hi, clean,
        )
        if changed:
            self._clean_version = w_t._version
        # Input.forward: the layer's spikes are the given tensor (Module.__setattr__ of a buffer)
        cn.mf._buffers["s"] = mf_spikes
        cn.io._buffers["s"] = io_spikes

    def _traces(self, rule: CerebellarSTDP) -> np.ndarray:
        t = rule.traces
        hit = self._views.get((id(rule), "traces"))
        if hit is not None and hit[0] is t:
            return hit[1]
        a = t.numpy()[:, 0, :]
        self._views[(id(rule), "traces")] = (t, a)
        return a


def step_fused(
    cn: CerebellarNetwork,
    mf_spikes: torch.Tensor,
    io_spikes: torch.Tensor,
    pk_noise: torch.Tensor | None = None,
    dcn_noise: torch.Tensor | None = None,
) -> None:
    """One step of engine ``fused`` (the :data:`cerebellum_snn.engines.ENGINES` signature).

    The :class:`FusedStepper` of ``cn`` is made on the first call and kept on ``cn``.
    """
    stepper = cn.__dict__.get("_fused")
    if stepper is None:
        stepper = FusedStepper(cn)
        cn.__dict__["_fused"] = stepper
    stepper.step(mf_spikes, io_spikes, pk_noise, dcn_noise)
