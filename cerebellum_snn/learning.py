"""The GR->PK plasticity of Zhang et al. (2021), Eqs. 1-3, as a BindsNET ``LearningRule``.

Eq. 1 (LTP)::

    dw_ij = nu0                                  at every spike of granule cell i

Eqs. 2-3 (LTD)::

    dw_ij(t) = -nu1 * sum_{t_k <= t} K((t_k - t) / tau)     at every spike of IO cell j at t
    K(x) = exp(x) - exp(4 x)                                (x <= 0)

summed over the spikes t_k of granule cell i; times in ms, ``tau`` = ``tau_kernel``. The paper
gives no time unit for x; ``tau`` is ours (docs/model.md, section 2). Then w is clamped to
[wmin, wmax]. IO cell j is the climbing fibre of Purkinje cell j (the ``teacher`` layer has as
many cells as the target).

O(1) per step: the sum over the spike history is ``a_i - b_i`` with two exponential traces of
the GR spikes, ``a_i(t) = sum_k exp((t_k - t)/tau)`` and ``b_i(t) = sum_k exp(4 (t_k - t)/tau)``,
decayed by ``exp(-dt/tau)`` and ``exp(-4 dt/tau)`` each step. This is exact, not an
approximation: both traces are the kernel's two exponentials sampled at the spike times.

Order within one step (step n, time t = n dt), after the layers have spiked:

1. decay both traces by one step;
2. LTD with the traces holding the GR spikes of steps < n only. A GR spike in the same step as
   the IO spike has t_k = t and K(0) = exp(0) - exp(0) = 0: it counts, and contributes exactly 0
   (leaving it out of the traces at this point makes that 0 exact in floating point too);
3. add this step's GR spikes to the traces;
4. LTP: ``nu0`` for every GR spike of this step, on its whole row;
5. clamp to [wmin, wmax] once, after both (BindsNET's ``LearningRule.update``).

LTP and LTD of the same step are summed before the clamp, so their order does not matter.
"""

from __future__ import annotations

import math
from typing import Optional, Sequence, Union

import torch
from bindsnet.learning import LearningRule
from bindsnet.network.nodes import Nodes
from bindsnet.network.topology import AbstractConnection, Connection

__all__ = ["CerebellarSTDP", "kernel"]

#: keyword arguments that BindsNET's ``Connection`` forwards to every learning rule; anything
#: else reaching the constructor is a misspelt parameter and is rejected
_CONNECTION_KWARGS = frozenset({"update_rule", "w", "b", "wmin", "wmax", "norm", "decay", "Dales_rule"})


def kernel(x: torch.Tensor) -> torch.Tensor:
    """The LTD kernel ``K(x) = exp(x) - exp(4x)`` (Zhang et al. 2021, Eq. 3), for x <= 0.

    ``K(0) = 0``, ``K > 0`` for ``x < 0``, maximum at ``x = -ln(4)/3``, integral over
    ``(-inf, 0]`` equal to ``3/4``.
    """
    return torch.exp(x) - torch.exp(4.0 * x)


class CerebellarSTDP(LearningRule):
    """GR->PK plasticity driven by climbing fibres (Zhang et al. 2021, Eqs. 1-3).

    Use it as::

        Connection(source=gr, target=pk, w=w0, wmin=0.0, wmax=w_max,
                   update_rule=CerebellarSTDP, nu=(nu0, nu1), teacher=io, tau_kernel=tau_ms)

    Parameters
    ----------
    connection : bindsnet.network.topology.Connection
        The dense GR->PK connection whose weights ``w[i, j]`` (GR i -> PK j) the rule changes.
    nu : (float, float)
        ``(nu0, nu1)``: LTP increment per GR spike (Eq. 1) and LTD rate (Eq. 2), both >= 0.
    reduction : None
        Must be None: the batch dimension is summed (BindsNET's default for batch size 1).
    weight_decay : float
        Must be 0: the paper's rule has no weight decay.
    teacher : bindsnet.network.nodes.Nodes
        The inferior olive layer; its spike in column j triggers LTD on the synapses onto PK j.
    tau_kernel : float
        Time unit of the kernel, ``x = (t_k - t) / tau_kernel`` [ms]; the kernel peaks
        ``tau_kernel * ln(4) / 3`` before the IO spike.
    **connection_kwargs
        Only the keywords BindsNET's ``Connection`` forwards to its rule (``w``, ``wmin``,
        ``wmax``, ``update_rule``, ...); any other name raises ``TypeError``.

    Raises
    ------
    TypeError
        For an unknown keyword argument or a connection that is not a dense ``Connection``.
    ValueError
        For a missing or mis-sized teacher, a non-positive ``tau_kernel``, negative or
        per-synapse learning rates, a reduction or a weight decay.

    Notes
    -----
    State: ``traces``, shape ``[2, batch, n_gr]``: ``trace_slow`` (tau) and ``trace_fast``
    (tau/4), on this object. ``nu0``, ``nu1`` and ``tau_kernel`` are read once, here.
    ``Network.reset_state_variables`` does not reach a learning rule, so call
    :meth:`reset_state_variables` with it. When ``Network.learning`` is False, BindsNET does not
    call the rule and the traces stand still; the controller restarts them
    (``reset_state_variables``) whenever learning is switched back on.

    References
    ----------
    Zhang, Li, Guo, Chen, Ren (2021), "Control of pneumatic artificial muscles with SNN-based
    cerebellar-like model", ICSR 2021, Eqs. 1-3.
    """

    def __init__(
        self,
        connection: AbstractConnection,
        nu: Optional[Union[float, Sequence[float]]] = None,
        reduction: Optional[callable] = None,
        weight_decay: float = 0.0,
        teacher: Optional[Nodes] = None,
        tau_kernel: Optional[float] = None,
        **connection_kwargs,
    ) -> None:
        unknown = sorted(set(connection_kwargs) - _CONNECTION_KWARGS)
        if unknown:
            raise TypeError(f"CerebellarSTDP got unexpected keyword argument(s) {unknown}")
        if not isinstance(connection, Connection):
            raise TypeError(f"CerebellarSTDP needs a dense Connection, got {type(connection).__name__}")
        if reduction is not None:
            raise ValueError("CerebellarSTDP sums over the batch; reduction must be None")
        if weight_decay:
            raise ValueError(f"CerebellarSTDP has no weight decay (Eqs. 1-3); got weight_decay={weight_decay}")
        if not isinstance(teacher, Nodes):
            raise ValueError("CerebellarSTDP needs teacher=<the inferior olive Nodes layer>")
        if teacher.n != connection.target.n:
            raise ValueError(f"teacher has {teacher.n} cells, the target {connection.target.n}: one climbing fibre "
                             "per target cell")
        if tau_kernel is None or not float(tau_kernel) > 0:
            raise ValueError(f"tau_kernel must be > 0 ms, got {tau_kernel!r}")
        super().__init__(connection=connection, nu=nu, reduction=reduction, weight_decay=weight_decay)
        if self.nu.dim() != 1 or (self.nu < 0).any():
            raise ValueError(f"nu must be (nu0, nu1), two numbers >= 0, got {nu!r}")
        self.reduction = None  # unused: the update sums over the batch by matrix products
        self.teacher = teacher
        self.tau_kernel = float(tau_kernel)
        self.nu0 = float(self.nu[0])
        self.nu1 = float(self.nu[1])
        #: the two traces, ``traces[0]`` (tau) and ``traces[1]`` (tau/4), shape [2, batch, n_gr]
        self.traces: Optional[torch.Tensor] = None
        self._decays: Optional[torch.Tensor] = None  # [2, 1, 1]: exp(-dt/tau), exp(-4 dt/tau)
        self._dt: Optional[float] = None
        # scalar bounds, so the clamp is one call (the same values as BindsNET's clamp_(wmin, wmax))
        self._bounds = (
            (float(self.wmin), float(self.wmax)) if self.wmin.dim() == 0 and self.wmax.dim() == 0 else None
        )

    @property
    def bounds(self) -> Optional[tuple[float, float]]:
        """``(wmin, wmax)`` as two floats when both bounds are scalars (the clamp is then one
        ``clamp_`` call), else None (per-synapse bounds: BindsNET's own clamp is used)."""
        return self._bounds

    @property
    def trace_decays(self) -> Optional[torch.Tensor]:
        """The traces' per-step decays ``exp(-dt/tau)``, ``exp(-4 dt/tau)`` as float32, shape
        ``[2, 1, 1]`` (set by :meth:`ensure_state` for the connection's ``dt``; None before)."""
        return self._decays

    @property
    def trace_slow(self) -> Optional[torch.Tensor]:
        """``a_i(t) = sum_k exp((t_k - t)/tau)`` over the GR spikes so far, [batch, n_gr]."""
        return None if self.traces is None else self.traces[0]

    @property
    def trace_fast(self) -> Optional[torch.Tensor]:
        """``b_i(t) = sum_k exp(4 (t_k - t)/tau)`` over the GR spikes so far, [batch, n_gr]."""
        return None if self.traces is None else self.traces[1]

    def reset_state_variables(self) -> None:
        """Forget the GR spike history (both traces to zero)."""
        if self.traces is not None:
            self.traces.zero_()

    def rest(self, io_spikes_per_step: float) -> None:
        """Apply the LTD the GR spikes so far still owe if every IO cell fires with probability
        ``p = io_spikes_per_step`` each step from now on (its baseline rate: zero error), in
        expectation, until the traces have decayed; then clamp and restart the traces.

        After ``m`` more steps the traces are ``a q1^m`` and ``b q4^m`` (``q1 = exp(-dt/tau)``,
        ``q4 = exp(-4 dt/tau)``), so the expected LTD on every synapse from GR i is
        ``nu1 p sum_{m>=1} (a_i q1^m - b_i q4^m) = nu1 p (a_i q1 / (1 - q1) - b_i q4 / (1 - q4))``:
        for one spike, ``nu1 p 0.75 tau / dt`` to first order in ``dt / tau``, the LTP ``nu0`` it
        got at the drift balance ``nu0 = 0.75 tau nu1 r_IO0``. The same for every Purkinje cell."""
        if self.traces is None or not self.nu1:
            self.reset_state_variables()
            return
        dt = float(self.connection.dt)
        q1, q4 = math.exp(-dt / self.tau_kernel), math.exp(-4.0 * dt / self.tau_kernel)
        a, b = self.traces[0].double().sum(0), self.traces[1].double().sum(0)  # [n_gr], batch summed
        owed = self.nu1 * float(io_spikes_per_step) * (a * (q1 / (1.0 - q1)) - b * (q4 / (1.0 - q4)))
        w = self.connection.w
        w.sub_(owed.to(w.dtype).unsqueeze(1))
        self._clamp()
        self.reset_state_variables()

    def _clamp(self) -> None:
        """Clamp the weights to [wmin, wmax]: one ``clamp_`` for scalar bounds, else BindsNET's
        ``LearningRule.update`` (no weight decay here: rejected in __init__, so only the clamp)."""
        if self._bounds is not None:
            self.connection.w.clamp_(*self._bounds)
        else:
            super().update()

    def ensure_state(self) -> None:
        """Allocate the traces for the source's batch size and precompute the decays for the
        connection's ``dt`` (done on every update; call it once the network is built to have
        the traces before the first step)."""
        dt = float(self.connection.dt)
        if self._dt != dt:
            self._dt = dt
            decays = torch.exp(torch.tensor([-dt / self.tau_kernel, -4.0 * dt / self.tau_kernel], dtype=torch.float64))
            self._decays = decays.to(torch.float32).view(2, 1, 1)
        shape = (2, *self.source.s.view(self.source.s.size(0), -1).shape)
        if self.traces is None or self.traces.shape != shape:
            self.traces = torch.zeros(shape, device=self.connection.w.device)

    def update(self, **kwargs) -> None:
        """One step of Eqs. 1-3 from this step's GR (source) and IO (teacher) spikes."""
        self.ensure_state()
        w = self.connection.w
        batch = self.source.s.size(0)
        gr = self.source.s.view(batch, -1)
        io = self.teacher.s.view(batch, -1)
        traces = self.traces

        traces.mul_(self._decays)
        changed = False
        if self.nu1 and io.any():
            changed = True
            # nu1 * sum_k K((t_k - t)/tau) over GR spikes before this step, outer IO spikes
            history = traces[0] - traces[1]
            w.addmm_(history.t(), io.float(), alpha=-self.nu1)
        if gr.any():
            gr_f = gr.float()
            traces.add_(gr_f)
            if self.nu0:
                changed = True
                w.add_(gr_f.sum(0).unsqueeze(1), alpha=self.nu0)
        if changed:
            self._clamp()
