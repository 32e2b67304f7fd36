"""What a run records: the ``recording:`` block and the series every trial keeps.

The series' names are the run directory's (``trace.npz``, :mod:`experiments.run.rundir`); their
per-tick size is what :mod:`experiments.config.config.memory` counts before a run starts. Importing this
module does not import torch or BindsNET.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from plant.errors import ParameterError, check_non_negative
from plant.system import STATE_NAMES

__all__ = ["Recording", "TRACE_BYTES_PER_TICK", "TRACE_FIELDS"]

#: time series kept per trial, in this order (angles in degrees, pressures in kPa gauge); the
#: attributes of :class:`TrialTrace`
TRACE_FIELDS = (
    "time_s",
    "desired_deg",
    "measured_deg",
    "velocity_deg_s",
    "u_fb_kpa",
    "u_ff_kpa",
    "p1_kpa",
    "p2_kpa",
    "p1_set_kpa",
    "p2_set_kpa",
    "teaching",
)


#: [bytes] what :class:`TrialTrace` holds per tick while a trial runs: the plant's float64 state
#: vector and three Python floats in lists (24 bytes each and an 8-byte pointer)
TRACE_BYTES_PER_TICK = 8 * len(STATE_NAMES) + 3 * 32



@dataclass(frozen=True)
class Recording:
    """What the run directory keeps besides metrics.

    A raster window longer than a trial records the whole trial (not an error: shortened test
    and sweep configs keep the default window).
    """

    raster_window_s: float = 1.0  #: [s] spike raster of every population, start of the trial
    trace_all_trials: bool = False  #: keep every trial's time series, not only each phase's last
    #: draw the run's figures (``figures/*.png``) when it finishes; off for a sweep of many short
    #: runs, whose figures cost more than their trials (a PNG is 0.3-1 s of matplotlib)
    figures: bool = True
    #: [MB] a run whose estimated memory (its series, rasters, network and saved states,
    #: :mod:`experiments.config.memory`, checked by :func:`experiments.config.loader.config_from_dict`)
    #: exceeds this is refused before it starts; ``.inf``: no limit
    max_memory_mb: float = field(default=4096.0, metadata={"allow_infinite": True})

    def __post_init__(self):
        p: list[tuple[str, str]] = []
        check_non_negative(p, "raster_window_s", self.raster_window_s, "s")
        if not self.max_memory_mb > 0:
            p.append(("max_memory_mb", f"must be > 0 MB (or .inf for no limit), got {self.max_memory_mb!r}"))
        if p:
            raise ParameterError(p)


