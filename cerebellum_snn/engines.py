"""Ways to advance the cerebellar network by one BindsNET step.

``network_run`` is the reference: BindsNET's own ``Network.run(inputs, time=dt)``.

``bindsnet`` makes exactly the same BindsNET calls in the same order as ``Network.run`` does for
this network (read from ``bindsnet/network/network.py``, 0.3.4), and leaves out only the work
that has no effect here: building the input dictionaries and zero tensors, parsing keyword
arguments, the static connections' ``NoOp`` rule updates (no weight decay, no clamp, no mask, no
Dale's rule), monitors (none) and ``normalize`` (no ``norm``). One ``Network.run`` step is:

1. input to every layer from the previous step's spikes, ``Connection.compute(source.s)``,
   summed per target in connection order (synchronous mode);
2. ``forward`` of every layer in the order they were added (MF and IO take the encoded spikes);
3. ``Connection.update`` of every connection in order, which for GR->PK calls
   ``CerebellarSTDP.update`` when ``Network.learning`` is True.

Both engines keep all state in the BindsNET objects (layers' ``v``, ``s``, ``refrac_count``,
connections' ``w``, the rule's traces), so they can be swapped between steps.
"""

from __future__ import annotations

import torch

from cerebellum_snn.network import CerebellarNetwork

__all__ = ["step_network_run", "step_bindsnet", "ENGINES"]


def step_network_run(cn: CerebellarNetwork, mf_spikes: torch.Tensor, io_spikes: torch.Tensor) -> None:
    """One step through ``Network.run`` (spikes of shape ``[1, n]``, bool)."""
    net = cn.network
    net.run(inputs={"mf": mf_spikes, "io": io_spikes}, time=net.dt)


def step_bindsnet(cn: CerebellarNetwork, mf_spikes: torch.Tensor, io_spikes: torch.Tensor) -> None:
    """One step with the same BindsNET calls as ``Network.run``, without its generic overhead."""
    # 1. synchronous inputs, per target in connection order ((0 + a) + b == a + b exactly)
    x_gr = cn.mf_gr.compute(cn.mf.s)
    x_pk = cn.gr_pk.compute(cn.gr.s)
    x_pk += cn.io_pk.compute(cn.io.s)
    x_dcn = cn.mf_dcn.compute(cn.mf.s)
    x_dcn += cn.pk_dcn.compute(cn.pk.s)
    # 2. layers in the order they were added
    cn.mf.forward(x=mf_spikes)
    cn.io.forward(x=io_spikes)
    cn.gr.forward(x=x_gr)
    cn.pk.forward(x=x_pk)
    cn.dcn.forward(x=x_dcn)
    # 3. connection updates: only GR->PK has a rule that does anything
    if cn.network.learning:
        cn.gr_pk.update_rule.update()


ENGINES = {"network_run": step_network_run, "bindsnet": step_bindsnet}
