"""What a run will hold in memory, estimated from its config before anything is allocated.

:func:`memory_problems` is part of a config's validation: a run whose estimate exceeds
``recording.max_memory_mb`` is refused before anything runs, naming its largest part and the key
that sets it. The estimate counts the run's own arrays, not the interpreter and libraries (a few
hundred MB), and takes the worst case where it cannot know (a series that does not compress):

- ``series``: one trial's series while it runs (:class:`experiments.run.loop.TrialTrace`:
  :data:`experiments.run.loop.TRACE_BYTES_PER_TICK` a tick) and its float32 copy, the float32
  series of every kept trial (each phase's last, or every trial with
  ``recording.trace_all_trials``) and, while ``trace.npz`` is written, its compressed bytes
  twice (buffer and copy);
- ``rasters``: one bool per neuron and tick of the raster window, for the running trial and every
  kept trial of a phase that runs the cerebellum, and again twice while written;
- ``learner``, ``contexts`` (a yardstick's): its state, and its weight vector (the adaptive
  filter) or stored command (ILC) per context label, live and in every saved state;
- ``reference``: a smooth_random reference's peak search (:attr:`plant.Trajectory.peak_search_bytes`);
- ``cerebellum``: the network's dense connection weights (float32) and neuron state, the
  temporaries of building it, and the saved states (the initial one, one per phase, the last
  trial's). A state holds no fixed weights (:func:`cerebellum_snn.network.learned_state_copy`: a
  network built from the config has them), and the states share the tensors they have in common
  (:func:`experiments.run.recorder.share_equal_tensors`): the learned GR->PK weights once for the
  initial state and once per phase that learns (a phase with learning off ends where the one
  before it did), and only the small tensors (neuron state, rule traces) once per phase. Beside
  those, the learner's state after the last trial, with a new one being taken or its bytes twice
  while ``resume.pt`` is written (three whole states), and the serialised bytes of ``weights.pt``
  twice while it is written (buffer and copy).

A sweep runs one run per worker: its peak is about ``--workers`` times one run's.

The estimate holds for the arrays; what the process's resident memory adds to them depends on the
allocator. A run frees and takes whole learner states (tens of MB each at 1,600 Purkinje cells)
every trial, and glibc's malloc, once such a block is freed, raises its mmap threshold to the
block's size (up to 32 MB), so the next ones come from the heap, which fragments and is not given
back: the resident memory of a 26-phase run grew by about 50 MB a phase where its arrays grew by
9 MB. :func:`fix_mmap_threshold`, called by :func:`experiments.run.experiment.run_experiment`, fixes
the threshold (mallopt(3): setting it turns the adjustment off), so blocks of 1 MB or more are
mapped and unmapped whole.
"""

from __future__ import annotations

from experiments.config.config import Config
from experiments.config.record import TRACE_BYTES_PER_TICK, TRACE_FIELDS

MB = 1 << 20  #: [bytes]
#: a saved state's tensors of at least this many elements are shared with an equal one
#: (:func:`experiments.run.recorder.share_equal_tensors`); smaller ones are kept per state
SHARE_MIN_NUMEL = 1 << 12
MMAP_THRESHOLD_BYTES = 1 << 20  #: blocks of at least this are mapped whole (:func:`fix_mmap_threshold`)
_M_MMAP_THRESHOLD = -3  #: mallopt's parameter number (glibc malloc.h)


def memory_parts(cfg: Config) -> dict[str, tuple[int, str, str]]:
    """The estimate by part: name -> (bytes, the dotted key that sets it, what it is). On a plant of
    ``J`` joints every series has ``J`` columns (and a tip path's six more), the learner's cells and
    state ``J`` times one joint's and each of its weight matrices ``J^2`` times
    (:mod:`cerebellum_snn.microcomplexes`)."""
    steps = max(cfg.steps_of(ph) for ph in cfg.phases)  # the longest trial (a phase may have its own)
    joints = cfg.plant.n_joints
    n_fields = len(TRACE_FIELDS) * joints + (6 if cfg.multi_joint else 0)
    rec = cfg.recording
    kept = sum(ph.trials for ph in cfg.phases) if rec.trace_all_trials else len(cfg.phases)
    series_one = n_fields * steps * 4  # float32
    # + a failed trial's partial one
    series = TRACE_BYTES_PER_TICK * joints * steps + 2 * series_one + 3 * kept * series_one
    series_key = "recording.trace_all_trials" if rec.trace_all_trials else "trajectory.duration_s"
    parts = {"series": (series, series_key,
                        f"{n_fields} series of {steps} ticks (trajectory.duration_s / dt_ms) in {kept} kept trial(s)")}
    parts.update(_reference_part(cfg))
    if not cfg.uses_feedforward:
        return parts
    if cfg.feedforward != "snn":  # a yardstick: no spikes, a small state saved per phase
        scale = joints ** (2 if cfg.feedforward == "adaptive_filter" else 1)  # (several joints: per joint)
        size, key, what = _yardstick(cfg, steps)
        parts["learner"] = (size * scale, key, what)
        size, key, what = _yardstick_labels(cfg, steps)
        parts["contexts"] = (size * scale, key, what)
        return parts
    sz = cfg.cerebellum.sizes
    n_mf = sz.mf_layer(cfg.cerebellum.encoding)  # the state fibres, and context fibres if any
    if joints > 1:  # one microcomplex per joint: every layer J blocks of one joint's cells
        sz = type(sz)(mf=sz.mf * joints, gr=sz.gr * joints, pk=sz.pk * joints, io=sz.io * joints,
                      dcn=sz.dcn * joints)
        n_mf *= joints
    neurons = n_mf + sz.io + sz.gr + sz.pk + sz.dcn
    raster_steps = min(steps, round(rec.raster_window_s / cfg.dt_s))
    kept_ff = (sum(ph.trials for ph in cfg.phases if ph.controller != "pd") if rec.trace_all_trials
               else sum(ph.controller != "pd" for ph in cfg.phases))
    parts["rasters"] = ((1 + 3 * kept_ff) * raster_steps * neurons, "recording.raster_window_s",
                        f"{raster_steps} ticks x {neurons} neurons in {kept_ff} kept trial(s)")
    # the dense float32 matrices: GR->PK (learned; a state's gr_pk_weights is the same tensor), then
    # MF->GR, IO->PK, MF->DCN, PK->DCN (never learned: live, in no state)
    matrices = (sz.gr * sz.pk, n_mf * sz.gr, sz.io * sz.pk, n_mf * sz.dcn, sz.pk * sz.dcn)
    plastic, fixed = 4 * matrices[0], 4 * sum(matrices[1:])
    live = plastic + fixed + 32 * neurons
    dl = cfg.cerebellum.delays
    line = 8 * joints * (4 * round(dl.mf_delay_ms / cfg.dt_ms) + round(dl.io_delay_ms / cfg.dt_ms) + 2)  # delay lines
    unshared = 4 * matrices[0] if matrices[0] < SHARE_MIN_NUMEL else 0  # too small to be shared: kept per state
    small = 32 * neurons + 8 * (sz.gr + n_mf) + line + unshared  # per state: neurons, traces, delay lines
    whole = plastic + small  # a state as taken (its gr_pk_weights and the network's entry one copy)
    build = 12 * sz.gr * sz.pk + 6 * n_mf * sz.gr  # the initial weights' draw, the MF->GR map
    n_phases = len(cfg.phases)
    learned = 1 + sum(ph.learning for ph in cfg.phases)  # distinct GR->PK tensors: the initial, one a learning phase
    saved = learned * plastic + (n_phases + 2) * small  # weights.pt's states, the last trial's included
    # held: the saved states and weights.pt's bytes twice while written (3 x saved), the last
    # trial's state beside a new one or serialised for resume.pt (3 x whole)
    parts["cerebellum"] = (live + build + 3 * saved + 3 * whole, "cerebellum.sizes",
                           f"{plastic // 4 + fixed // 4} synapses (mf {n_mf}, gr {sz.gr}, pk {sz.pk}) and "
                           f"{n_phases + 2} saved states, {learned} of them with their own GR->PK weights")
    return parts


def _reference_part(cfg: Config) -> dict[str, tuple[int, str, str]]:
    """The largest smooth_random reference's peak search (one is built at a time), if any."""
    refs = [(f"phases.{i}." if ph.trajectory is not None or ph.references else "", ref)
            for i, ph in enumerate(cfg.phases) for ref in cfg.references_of(ph)]
    refs.append(("", cfg.trajectory))
    prefix, ref = max(refs, key=lambda r: r[1].peak_search_bytes)
    if not ref.peak_search_bytes:
        return {}
    return {"reference": (ref.peak_search_bytes, f"{prefix}trajectory.frequency_hz",
                          f"smooth_random's peak searched over {ref.harmonics} harmonics")}


def _yardstick(cfg: Config, steps: int) -> tuple[int, str, str]:
    """The adaptive filter's or ILC's state, live and in every saved state."""
    saved = 3 * len(cfg.phases) + 4
    if cfg.feedforward == "ilc":  # a command and an error record per tick
        return (2 * steps * 8 * saved, "trajectory.duration_s", f"ILC's command and error of {steps} ticks")
    af = cfg.adaptive_filter
    n_basis = _n_basis(af)
    delay = round(max(af.eligibility_delay_ms or af.io_delay_ms, af.mf_delay_ms) / cfg.dt_ms) + 1
    return (8 * n_basis * (delay + 4) * saved, "adaptive_filter.rbf_grid",
            f"{n_basis} basis signals over a {delay}-tick eligibility line")


def _yardstick_labels(cfg: Config, steps: int) -> tuple[int, str, str]:
    """The adaptive filter's weight vector or ILC's stored command per context label (and the one
    they share), live and in every saved state: what scales with the labels the phases use."""
    saved = 3 * len(cfg.phases) + 4
    labels = cfg.learner_contexts
    per_label = steps if cfg.feedforward == "ilc" else _n_basis(cfg.adaptive_filter)
    what = "stored command of" if cfg.feedforward == "ilc" else "weight vector of"
    key = f"{cfg.learner_key}.contexts"
    if labels > 1:  # the labels come from the phases' context labels (context_signal): name the largest's
        key = f"phases.{max(range(len(cfg.phases)), key=lambda i: cfg.phases[i].context)}.context"
    return (8 * (labels + 1) * per_label * saved, key, f"a {what} {per_label} values for each of {labels} context "
                                                       "label(s)")


def _n_basis(af) -> int:
    return af.rbf_grid[0] * af.rbf_grid[1] + 4 * (1 + len(af.filter_time_constants_ms)) + 1


def _size(n: float) -> str:
    for unit, scale in (("TB", 1 << 40), ("GB", 1 << 30), ("MB", MB)):
        if n >= scale:
            return f"{n / scale:.3g} {unit}"
    return f"{n / (1 << 10):.3g} kB"


def memory_problems(cfg: Config) -> list[tuple[str, str]]:
    """A problem naming the largest part's key if the estimate exceeds ``recording.max_memory_mb``."""
    parts = memory_parts(cfg)
    total = sum(b for b, _, _ in parts.values())
    limit = cfg.recording.max_memory_mb
    if total <= limit * MB:
        return []
    name = max(parts, key=lambda k: parts[k][0])
    size, key, what = parts[name]
    breakdown = ", ".join(f"{k} {_size(b)}" for k, (b, _, _) in parts.items())
    return [(key, f"the run would need about {_size(total)} of memory ({breakdown}; estimated before anything "
                  f"is allocated), more than recording.max_memory_mb = {limit:g} MB; the largest part is the "
                  f"{name}, {what}: make it smaller, or raise recording.max_memory_mb")]


def fix_mmap_threshold(threshold: int = MMAP_THRESHOLD_BYTES) -> bool:
    """Fix glibc malloc's mmap threshold at ``threshold`` bytes for this process (the module
    docstring says why); True if set, False where there is no glibc ``mallopt`` (macOS, musl:
    nothing changes). The values a run computes do not depend on it."""
    import ctypes  # only a run sets it; config validation does not need ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None)
    except OSError:
        return False
    # musl has a mallopt that ignores its arguments: glibc is told by its version call
    if not (hasattr(libc, "mallopt") and hasattr(libc, "gnu_get_libc_version")):
        return False
    mallopt = libc.mallopt
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    return mallopt(_M_MMAP_THRESHOLD, int(threshold)) == 1
