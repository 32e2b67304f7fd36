"""Builder of the cerebellar BindsNET ``Network`` (Zhang et al. 2021, Sect. 2 and its topology figure).

Layers (added in this order; names are the keys of ``Network.layers``):

=====  ===================  =====================================================================
name   BindsNET type        role
=====  ===================  =====================================================================
mf     ``Input``            mossy fibres; spikes set each step by the MF encoder (afferent fibres,
                            not simulated neurons: the paper's MF carry encoded joint state)
io     ``Input``            inferior olive; spikes set each step by the IO encoder (the teaching
                            signal is an input to the cerebellum, coded as a stochastic rate)
gr     ``LIFNodes``         granule cells, conjunctions of MF groups (partition mapping)
pk     ``LIFNodes``         Purkinje cells, agonist half then antagonist half
dcn    ``LIFNodes``         deep cerebellar nuclei, agonist half then antagonist half
=====  ===================  =====================================================================

Connections (``Network.connections`` keys; weights are voltage jumps per spike, mV):

- ``("mf", "gr")`` excitatory, partition mapping: granule cell ``g = c * n_a * n_v + a * n_v + b``
  (``c`` its copy of the grid, :mod:`cerebellum_snn.scaling`; 0 for a layer of one grid) takes the
  desired-angle fibres of angle bin ``a`` and the desired-velocity fibres of velocity bin ``b``
  (fibre i of a group belongs to bin ``floor(i * n_bins / n_fibres)``; with several copies of the
  MF layer, of the MF copies ``copy_pairs(c)`` and counted within the copy), weight ``mf_gr_mv``; the
  measured-state fibres of the same bins with ``measured_weight * mf_gr_mv``. Each granule cell
  is one cell of a grid over the (angle, velocity) plane, as in the EDLUT models' conjunctive
  MF->GR mapping (Abadia et al. 2021), so for a sinusoid the active cells follow its phase.
  With ``encoding.gr_1d = (m_a, m_v)`` the last ``m_a + m_v`` granule cells are one-dimensional:
  cell ``n_a n_v + a`` takes the angle fibres of angle bin ``a`` of ``m_a`` (desired, and measured
  with ``measured_weight``), cell ``n_a n_v + m_a + b`` the velocity fibres of bin ``b`` of
  ``m_v``, each at ``gr_1d_weight * mf_gr_mv``; with ``encoding.acceleration_fibres`` the fourth
  MF group codes the desired acceleration, feeds no grid cell and, with a third entry ``m_acc``
  of ``gr_1d``, the last ``m_acc`` cells, one per acceleration bin.
  With ``encoding.contexts`` K > 1 each grid copy is K sub-grids, ``g = c K n_a n_v + k n_a n_v +
  a n_v + b`` for label ``k``, wired alike to the state fibres; the ``context_fibres`` fibres of
  label ``k`` (after the state fibres) inhibit every cell of the other labels' sub-grids at
  ``-context_gate_weight * mf_gr_mv``, so only the sub-grid of the context in force fires and, its
  own label's fibres not being wired to it, fires as the layer without contexts would. With
  ``encoding.context_shared`` each copy's first sub-grid is shared: no context fibre reaches it,
  and it fires in every context (``g = c (K + 1) n_a n_v + (k + 1) n_a n_v + ...`` for label k).
- ``("gr", "pk")`` excitatory, dense and plastic, :class:`cerebellum_snn.learning.CerebellarSTDP`
  (the only plastic synapses, as in the paper), seeded initial weights
  ``w_init (1 + jitter U(-1, 1))``, clamped to ``[w_min, w_max]`` (``w_min`` 0 by default).
- ``("io", "pk")`` excitatory, one-to-one (one climbing fibre per Purkinje cell); the IO layer is
  also the rule's ``teacher``.
- ``("mf", "dcn")`` excitatory, all-to-all from the state fibres (the DCN's tonic drive, Abadia et
  al. 2021); the context fibres' rows are 0.
- GR->PK and MF->DCN are BindsNET ``Connection``s (a dense float32 product) or, by
  ``connectivity.synaptic_sum``, :class:`cerebellum_snn.synapses.EventSumConnection` (the
  event-driven sum of the spiking rows; by default for a layer of more than one granule grid).
- ``("pk", "dcn")`` inhibitory, one-to-one (agonist PK -> agonist DCN, antagonist -> antagonist).

BindsNET's ``Network.run`` is synchronous: every connection carries the spikes of the previous
step, so MF -> GR -> PK -> DCN takes three steps and MF -> DCN one.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from bindsnet.learning import NoOp
from bindsnet.network import Network
from bindsnet.network.nodes import Input, LIFNodes
from bindsnet.network.topology import Connection

from cerebellum_snn.learning import CerebellarSTDP
from cerebellum_snn.params import CerebellumParams, LIFParams
from cerebellum_snn.scaling import copy_pairs, grid_copies, mf_copies, sub_grids
from cerebellum_snn.synapses import EventSumConnection

__all__ = ["CerebellarNetwork", "build_network", "LAYER_NAMES", "learned_state_copy", "load_network_state",
           "mf_gr_weights", "partition_map", "sub_grid_labels"]

#: layer names in the order they are added to the network
LAYER_NAMES = ("mf", "io", "gr", "pk", "dcn")


@dataclasses.dataclass
class CerebellarNetwork:
    """The built network and handles to its parts (all owned by ``network``)."""

    network: Network
    mf: Input
    io: Input
    gr: LIFNodes
    pk: LIFNodes
    dcn: LIFNodes
    mf_gr: Connection
    gr_pk: Connection
    io_pk: Connection
    mf_dcn: Connection
    pk_dcn: Connection

    @property
    def rule(self) -> CerebellarSTDP:
        """The GR->PK learning rule."""
        return self.gr_pk.update_rule


def _lif(n: int, p: LIFParams) -> LIFNodes:
    return LIFNodes(
        n=n,
        thresh=p.thresh_mv,
        rest=p.rest_mv,
        reset=p.reset_mv,
        refrac=p.refrac_ms,
        tc_decay=p.tau_membrane_ms,
    )


def partition_map(n_fibres: int, n_bins: int) -> np.ndarray:
    """Bin of each of ``n_fibres`` consecutive fibres split into ``n_bins`` contiguous bins."""
    return (np.arange(n_fibres) * n_bins) // n_fibres


def sub_grid_labels(params: CerebellumParams) -> np.ndarray:
    """The context label of each granule cell's sub-grid (``encoding.contexts`` > 1): 0 to K - 1,
    or -1 for the shared sub-grid (``encoding.context_shared``), which fires in every context."""
    enc = params.encoding
    n_sub = sub_grids(enc)
    shared = 1 if n_sub > enc.contexts else 0  # (the shared sub-grid comes first in its copy)
    return (np.arange(params.sizes.gr) // (enc.gr_grid[0] * enc.gr_grid[1])) % n_sub - shared


def _mf_gr_weights(params: CerebellumParams) -> torch.Tensor:
    sizes, enc, con = params.sizes, params.encoding, params.connectivity
    n = sizes.mf_per_variable
    n_a, n_v = enc.gr_grid
    n_copies = grid_copies(sizes, enc)
    per_copy = n // mf_copies(n_copies)  # fibres per variable in one MF copy
    w = np.zeros((sizes.mf_layer(enc), sizes.gr), dtype=np.float32)
    if any(enc.gr_1d):  # one grid copy and one-dimensional cells after it
        gr_angle_bin = np.arange(n_a * n_v) // n_v
        gr_velocity_bin = np.arange(n_a * n_v) % n_v
        angle_bin = partition_map(n, n_a)
        velocity_bin = partition_map(n, n_v)
        for group, (bins, gr_bins, scale) in enumerate(
            [
                (angle_bin, gr_angle_bin, 1.0),
                (velocity_bin, gr_velocity_bin, 1.0),
                (angle_bin, gr_angle_bin, enc.measured_weight),
                (velocity_bin, gr_velocity_bin, 0.0 if enc.acceleration_fibres else enc.measured_weight),
            ]
        ):
            block = bins[:, None] == gr_bins[None, :]
            w[group * n : (group + 1) * n, : n_a * n_v] = np.where(block, con.mf_gr_mv * scale, 0.0)
        # one-dimensional cells after the grid's: angle bins, then velocity bins (encoding.gr_1d)
        start = n_a * n_v
        for variable, n_bins in enumerate(enc.gr_1d):
            bins = partition_map(n, n_bins)
            block = bins[:, None] == np.arange(n_bins)[None, :]
            if variable == 2:  # acceleration: the fourth group alone (acceleration_fibres)
                pairs = ((3, 1.0),)
            elif variable == 1 and enc.acceleration_fibres:  # no measured velocity fibres
                pairs = ((1, 1.0),)
            else:
                pairs = ((variable, 1.0), (variable + 2, enc.measured_weight))
            for group, scale in pairs:
                w[group * n : (group + 1) * n, start : start + n_bins] = np.where(
                    block, con.mf_gr_mv * enc.gr_1d_weight * scale, 0.0)
            start += n_bins
    else:  # k copies of the grid, each on its own pair of MF copies (cerebellum_snn.scaling)
        n_sub = sub_grids(enc)  # each copy: [a shared sub-grid,] one per context label, on the copy's MF fibres
        cell = np.arange(sizes.gr) % (n_a * n_v)  # the cell within its (sub-)grid
        pairs = np.array(copy_pairs(n_copies)).repeat(n_a * n_v * n_sub, axis=0)  # (angle, velocity) MF copy of each GR
        gr_angle = (pairs[:, 0], cell // n_v)
        gr_velocity = (pairs[:, 1], cell % n_v)
        fibre = np.arange(n)
        angle = (fibre // per_copy, partition_map(per_copy, n_a)[fibre % per_copy])
        velocity = (fibre // per_copy, partition_map(per_copy, n_v)[fibre % per_copy])
        for group, (fibres, grs, scale) in enumerate(
            [
                (angle, gr_angle, 1.0),
                (velocity, gr_velocity, 1.0),
                (angle, gr_angle, enc.measured_weight),
                (velocity, gr_velocity, 0.0 if enc.acceleration_fibres else enc.measured_weight),
            ]
        ):
            # a fibre drives a granule cell where both are of the same MF copy and the same bin
            block = (fibres[0][:, None] == grs[0][None, :]) & (fibres[1][:, None] == grs[1][None, :])
            w[group * n : (group + 1) * n] = np.where(block, con.mf_gr_mv * scale, 0.0)
        if n_sub > 1:  # label k's fibres inhibit every cell of the other labels' sub-grids (not the shared one)
            label = sub_grid_labels(params)
            fibre_label = np.repeat(np.arange(enc.contexts), enc.context_fibres)
            w[4 * n :] = np.where((fibre_label[:, None] != label[None, :]) & (label[None, :] >= 0),
                                  -con.mf_gr_mv * enc.context_gate_weight, 0.0)
    return torch.from_numpy(w)


def mf_gr_weights(params: CerebellumParams) -> torch.Tensor:
    """The MF->GR weight matrix [mV], float32 ``[MF layer, gr]``: the partition map of the module
    docstring (a network of several microcomplexes, :mod:`cerebellum_snn.microcomplexes`, puts
    one on the diagonal per joint)."""
    return _mf_gr_weights(params)


def build_network(params: CerebellumParams, dt_ms: float, generator: torch.Generator) -> CerebellarNetwork:
    """Build the cerebellum from its parameters.

    Parameters
    ----------
    params : CerebellumParams
        Sizes, neurons, connectivity and learning parameters.
    dt_ms : float
        Simulation step [ms].
    generator : torch.Generator
        Source of the random initial GR->PK weights.

    Returns
    -------
    CerebellarNetwork
        The ``bindsnet.network.Network`` and handles to its layers and connections.
    """
    sizes, con, lp = params.sizes, params.connectivity, params.learning
    net = Network(dt=dt_ms, batch_size=1, learning=True)
    mf = Input(n=sizes.mf_layer(params.encoding))
    io = Input(n=sizes.io)
    gr = _lif(sizes.gr, params.neurons.gr)
    pk = _lif(sizes.pk, params.neurons.pk)
    dcn = _lif(sizes.dcn, params.neurons.dcn)
    for name, layer in zip(LAYER_NAMES, (mf, io, gr, pk, dcn)):
        net.add_layer(layer, name=name)

    jitter = torch.rand(sizes.gr, sizes.pk, generator=generator, dtype=torch.float64) * 2.0 - 1.0
    w0 = (lp.w_init * (1.0 + lp.w_init_jitter * jitter)).to(torch.float32)
    eye = torch.eye(sizes.pk, dtype=torch.float32)
    mf_gr = Connection(source=mf, target=gr, w=_mf_gr_weights(params))
    # GR->PK and MF->DCN: BindsNET's dense product, or the event-driven sum (connectivity.synaptic_sum)
    summing = EventSumConnection if con.event_sums(grid_copies(sizes, params.encoding)) else Connection
    gr_pk = summing(
        source=gr,
        target=pk,
        w=w0,
        wmin=lp.w_min,
        wmax=lp.w_max,
        update_rule=CerebellarSTDP,
        nu=(lp.nu0, lp.nu1),
        teacher=io,
        tau_kernel=lp.tau_kernel_ms,
    )
    io_pk = Connection(source=io, target=pk, w=con.io_pk_mv * eye)
    w_mf_dcn = torch.full((mf.n, sizes.dcn), con.mf_dcn_mv)
    w_mf_dcn[sizes.mf :] = 0.0  # context fibres, if any, drive no DCN cell: its tonic drive is the state fibres'
    mf_dcn = summing(source=mf, target=dcn, w=w_mf_dcn)
    pk_dcn = Connection(source=pk, target=dcn, w=-con.pk_dcn_inhibition_mv * eye)
    for (src, tgt), conn in (
        (("mf", "gr"), mf_gr),
        (("gr", "pk"), gr_pk),
        (("io", "pk"), io_pk),
        (("mf", "dcn"), mf_dcn),
        (("pk", "dcn"), pk_dcn),
    ):
        net.add_connection(conn, source=src, target=tgt)
    return CerebellarNetwork(net, mf, io, gr, pk, dcn, mf_gr, gr_pk, io_pk, mf_dcn, pk_dcn)


def _fixed_weight_keys(network: Network) -> set[str]:
    """The ``state_dict`` keys of the weights that no rule changes (the connections whose
    ``update_rule`` is BindsNET's ``NoOp``): a network built from the same parameters has them."""
    return {f"{src}_to_{tgt}.w" for (src, tgt), conn in network.connections.items()
            if isinstance(conn.update_rule, NoOp)}


def learned_state_copy(network: Network, learned: torch.Tensor) -> tuple[torch.Tensor, dict]:
    """A copy of the learned weights ``learned`` (a tensor of ``network``), and a copy of
    ``network``'s ``state_dict`` without the fixed weights (:func:`_fixed_weight_keys`, which
    :func:`load_network_state` keeps from the network it loads into) whose learned weights' entry
    is that same copy. So a state holds what a run changes, once: for 4,000 GR x 3,200 PK the 51 MB
    of learned weights, not also the 114 MB of the fixed ones (``torch.save`` writes a tensor that
    appears twice once)."""
    learned = learned.detach()
    copy = learned.clone()
    fixed = _fixed_weight_keys(network)
    state = {}
    for key, value in network.state_dict().items():
        if key in fixed:
            continue
        same = value.data_ptr() == learned.data_ptr() and value.shape == learned.shape and value.dtype == learned.dtype
        state[key] = copy if same else value.detach().clone()
    return copy, state


def load_network_state(network: Network, state: dict) -> None:
    """Load a ``state_dict`` made by :func:`learned_state_copy` (or a whole one, as states saved
    before it were) into ``network``, which keeps its own fixed weights where ``state`` has none:
    BindsNET's strict loading, every other key required and every shape checked."""
    missing = _fixed_weight_keys(network) - set(state)
    if missing:
        live = network.state_dict()
        state = {**state, **{k: live[k] for k in missing}}
    network.load_state_dict(state)
