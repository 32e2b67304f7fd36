"""The sweep file: a grid of config overrides x seeds, resolved to one valid config per run.

A sweep file::

    name: tau_kernel                 # optional; default: the file's stem
    base: ../ff_pd.yaml              # relative to the sweep file
    grid:                            # every combination of these is one grid point
      pd.kp: [5.0e+5, 1.0e+6]
      cerebellum.decoding.gain_pa_per_hz: [null, {times: 2}]   # the base's value, twice it
      gr_count:                      # a paired entry: a list of mappings, each sets several keys
        - {cerebellum.sizes.gr: 100, cerebellum.encoding.gr_grid: [10, 10]}
        - {cerebellum.sizes.gr: 400, cerebellum.encoding.gr_grid: [20, 20]}
    seeds: [0, 1, 2]                 # every grid point runs once per seed
    set: {phases.1.trials: 10}       # optional fixed overrides, applied first

``base`` may also name another sweep file: this sweep then runs on that sweep's base config
with that sweep's ``set:`` first (less any key this file sets or sweeps) and this file's
``set:`` after it; ``grid`` and ``seeds`` are this file's own. So "the same references at a
narrower hold band" is one line of ``set:`` over the sweep that names the references, and
both give the same ``--set`` lines for what they share.

A grid value ``null`` keeps the base config's value (after ``set``; named ``base`` in run
directory names), and ``{times: k}`` is ``k`` times it (named ``x<k>``), so an ablation file states
its question relative to the main config and stays valid when that config is retuned. The
summary shows the resolved value.

Each run is the single-run path: the base file's mapping plus ``--set`` overrides (``set``, then
the grid point, then ``seed``) through :func:`experiments.configfile.config_from_dict`. So
``python -m experiments.run BASE --set ...`` with the overrides written at the top of a run's
``config.yaml`` gives the same metrics. :func:`load_sweep` validates the whole sweep (every
problem at once, as :class:`~experiments.configfile.ConfigError`) before any run starts; run
directory names are ``key=value,...,seed=N`` (:func:`run_name`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import math
import os
import re
from pathlib import Path
from typing import Any, Iterable

import yaml

from .config import Config
from .configfile import ConfigError, config_from_dict, is_dotted_key, is_sweep_data, read_yaml, resolve_config_data
from .schema import MISSING, field_hint, quote, to_plain, unknown_key

SWEEP_KEYS = ("name", "base", "grid", "seeds", "set")
_SAFE_RE = re.compile(r"[^A-Za-z0-9._+\-=,]")
_NAME_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*")
#: a run directory name longer than this is cut and given a hash of the whole name
MAX_RUN_NAME = 180
MAX_SWEEP_NAME = 100  #: longest sweep name (it names the sweep's directory) [characters]



@dataclasses.dataclass(frozen=True)
class Axis:
    """One grid entry: the dotted keys it sets and, per point, one value for each key.

    A plain entry (``pd.kp: [1, 2]``) sets one key; a paired entry (a list of mappings) sets
    several at once, and ``label`` is its grid key as written.
    """

    label: str
    keys: tuple[str, ...]
    points: tuple[tuple[Any, ...], ...]


@dataclasses.dataclass(frozen=True)
class SweepRun:
    """One grid point and seed: its directory name, swept values and ``--set`` overrides."""

    name: str
    values: tuple[tuple[str, Any], ...]  #: (dotted key, value) for every swept key, grid order
    seed: int
    overrides: tuple[str, ...]  #: ``key=value`` strings, as ``python -m experiments.run --set``
    config: Config = dataclasses.field(compare=False, repr=False)


@dataclasses.dataclass(frozen=True)
class Sweep:
    """A validated sweep: every run resolves to a valid :class:`Config`."""

    name: str
    path: Path
    base_path: Path
    base_data: dict = dataclasses.field(compare=False, repr=False)
    axes: tuple[Axis, ...]
    seeds: tuple[int, ...]
    fixed: tuple[str, ...]  #: the ``set:`` overrides as ``key=value`` strings (a base sweep's first)
    runs: tuple[SweepRun, ...]

    @property
    def swept_keys(self) -> tuple[str, ...]:
        """The summary's value columns: every dotted key the grid sets, in grid order."""
        return tuple(k for axis in self.axes for k in axis.keys)


def yaml_value(value: Any) -> str:
    """``value`` as one line of YAML that :func:`parse_override` reads back to an equal value."""
    text = yaml.safe_dump(value, default_flow_style=True, width=math.inf).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")].strip()
    elif text.endswith("..."):
        text = text[:-3].strip()
    return text


def name_value(value: Any) -> str:
    """A short, filesystem-safe spelling of a swept value for run directory names."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (list, tuple)):
        return "x".join(name_value(v) for v in value)
    if isinstance(value, dict):
        return "+".join(f"{k}-{name_value(v)}" for k, v in value.items())
    return _SAFE_RE.sub("_", str(value))


def run_name(values: Iterable[tuple[str, Any]], seed: int) -> str:
    """``key=value,...,seed=N``, stable for the same values; long names get a hash suffix.

    ``values`` pairs each dotted key with its value (spelled by :func:`name_value` unless it is
    a string already, such as ``base`` or ``x0.5``).
    """
    parts = [
        f"{_SAFE_RE.sub('_', k)}={_SAFE_RE.sub('_', v) if isinstance(v, str) else name_value(v)}" for k, v in values
    ] + [f"seed={seed}"]
    name = ",".join(parts)
    if len(name) > MAX_RUN_NAME:
        digest = hashlib.sha1(name.encode()).hexdigest()[:10]
        name = f"{name[: MAX_RUN_NAME - 12]}~{digest}"
    return name


def _check_key(src: str, where: str, key: Any, problems: list) -> bool:
    if not is_dotted_key(key):
        problems.append((src, where, f"must be a dotted config key such as pd.kp, got {quote(key)}"))
        return False
    if key == "seed" or key == "name":
        problems.append((src, where, f"{key!r} cannot be swept or set here (use seeds: / name: of the sweep)"))
        return False
    if field_hint(Config, key) is MISSING:
        problems.append((src, where, unknown_key(Config, key)))
        return False
    return True


def _is_relative(value: Any) -> bool:
    """``{times: k}``: a grid value relative to the base config's value."""
    return isinstance(value, dict) and list(value) == ["times"]


def base_value(cfg: Config, key: str) -> Any:
    """The value at dotted ``key`` of a built config (list items by index), as plain data."""
    node: Any = cfg
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, tuple) else getattr(node, part)
    return to_plain(node)


def _resolve(base_cfg: Config, key: str, raw: Any) -> tuple[Any, str, str | None]:
    """A grid value -> (value, its run-name spelling, its --set override or None).

    ValueError says what is wrong with a relative value.
    """
    if raw is None:
        return base_value(base_cfg, key), "base", None
    if _is_relative(raw):
        k = raw["times"]
        base = base_value(base_cfg, key)
        if not (isinstance(k, (int, float)) and not isinstance(k, bool) and math.isfinite(k)):
            raise ValueError(f"times must be a finite number, got {quote(k)}")
        if isinstance(base, bool) or not isinstance(base, (int, float)):
            raise ValueError(f"times needs a numeric base value, got {base!r}")
        value = base * k
        if field_hint(Config, key) is int:
            if abs(value - round(value)) > 1e-9:
                raise ValueError(f"{k} x {base} = {value} is not a whole number, as {key} must be")
            value = int(round(value))
        return value, f"x{name_value(k)}", f"{key}={yaml_value(value)}"
    return raw, name_value(raw), f"{key}={yaml_value(raw)}"


def _parse_axes(src: str, grid: Any, problems: list) -> list[Axis]:
    if grid is None:
        return []
    if not isinstance(grid, dict):
        problems.append((src, "grid", f"must be a mapping of dotted key: [values], got {type(grid).__name__}"))
        return []
    axes = []
    for label, values in grid.items():
        where = f"grid.{label}"
        if not isinstance(values, list) or not values:
            problems.append((src, where, f"must be a non-empty list of values, got {quote(values)}"))
            continue
        mappings = [isinstance(v, dict) and not _is_relative(v) for v in values]
        if all(mappings):
            keys = list(values[0])
            bad = False
            for i, point in enumerate(values):
                if list(point) != keys:
                    problems.append((src, f"{where}.{i}", "a paired entry's mappings must all set the same keys "
                                     f"in the same order {quote(keys)}, got {quote(list(point))}"))
                    bad = True
            if not keys:
                problems.append((src, where, "a paired entry's mappings must set at least one key"))
                continue
            for k in keys:
                bad |= not _check_key(src, f"{where}.0.{k}", k, problems)
            if not bad:
                axes.append(Axis(str(label), tuple(keys), tuple(tuple(p[k] for k in keys) for p in values)))
        elif any(mappings):
            problems.append((src, where, "mixes mappings and plain values; use a list of values, or a list of "
                                         "mappings (a paired entry)"))
        elif _check_key(src, where, label, problems):
            axes.append(Axis(label, (label,), tuple((v,) for v in values)))
    seen: dict[str, str] = {}
    for axis in axes:
        for k in axis.keys:
            if k in seen:
                problems.append((src, f"grid.{axis.label}", f"sets {k}, which grid.{seen[k]} sets too"))
            seen.setdefault(k, axis.label)
    for axis in axes:
        spelled = [tuple(yaml_value(v) for v in p) for p in axis.points]
        if len(set(spelled)) != len(spelled):
            problems.append((src, f"grid.{axis.label}", "lists the same value twice"))
    return axes


def _parse_seeds(src: str, seeds: Any, problems: list) -> tuple[int, ...]:
    ok = isinstance(seeds, list) and seeds and all(
        isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds)
    if not ok:
        problems.append((src, "seeds", f"must be a non-empty list of whole numbers >= 0, got {quote(seeds)}"))
        return ()
    if len(set(seeds)) != len(seeds):
        problems.append((src, "seeds", f"lists a seed twice: {seeds}"))
    return tuple(seeds)


def _init_weights_problems(runs: list[SweepRun], src: str, base_src: str) -> list[tuple[str, str, str]]:
    """``cerebellum.init_weights`` checked once per distinct file and network shape, as the run
    command checks it before it starts (the file named by the sweep file if a run sets it there)."""
    from .feedforward import check_init_weights

    by_value: dict[tuple, list[SweepRun]] = {}
    for run in runs:
        cb = run.config.cerebellum
        if cb.init_weights is not None:
            by_value.setdefault((cb.init_weights, cb.sizes.gr, cb.sizes.pk, cb.learning.w_max), []).append(run)
    problems = []
    for group in by_value.values():
        found = check_init_weights(group[0].config)
        if not found:
            continue
        where = src if any(o.startswith("cerebellum.init_weights=") for o in group[0].overrides) else base_src
        shown = ", ".join(r.name for r in group[:2]) + (f" and {len(group) - 2} more" if len(group) > 2 else "")
        problems.extend((where, key, f"{msg} (in {len(group)} run(s): {shown})") for key, msg in found)
    return problems


def _override_key(override: str) -> str:
    return override.split("=", 1)[0]


def load_sweep(path: str | Path, _chain: tuple[Path, ...] = ()) -> Sweep:
    """Read a sweep file and resolve every grid point x seed; :class:`ConfigError` lists all problems.

    ``_chain`` holds the sweep files that named this one as their ``base`` (a loop is an error).
    """
    path = Path(path)
    src = str(path)
    chain = _chain + (Path(os.path.abspath(path)),)
    data = read_yaml(path)
    problems: list[tuple[str, str, str]] = []
    for key in data:
        if key not in SWEEP_KEYS:
            problems.append((src, str(key), f"unknown key (allowed: {', '.join(SWEEP_KEYS)})"))

    name = data.get("name", path.stem)
    if not isinstance(name, str) or not _NAME_RE.fullmatch(name) or len(name) > MAX_SWEEP_NAME:
        problems.append((src, "name", f"must be a name of 1 to {MAX_SWEEP_NAME} letters, digits, '_', '-' or '.', "
                                      f"got {quote(name)}"))

    base = data.get("base")
    base_path = None
    base_data: dict = {}
    inherited: tuple[str, ...] = ()  # the ``set:`` of a sweep named as base, as key=value strings
    if not isinstance(base, str) or not base:
        problems.append((src, "base", f"must be the path of the base config or sweep file, relative to the "
                                      f"sweep file, got {quote(base)}"))
    else:
        base_path = Path(os.path.normpath(path.parent / base))
        try:
            base_data = read_yaml(base_path)
            if not is_sweep_data(base_data):  # a config, perhaps built on a base of its own
                base_data = resolve_config_data(base_data, base_path)
        except ConfigError as err:
            problems.extend((src, "base", line) for line in err.lines())
            base_path = None
        if base_path is not None and is_sweep_data(base_data):
            if Path(os.path.abspath(base_path)) in chain:
                shown = " -> ".join(str(p) for p in chain + (Path(os.path.abspath(base_path)),))
                problems.append((src, "base", f"sweep files name each other as base in a loop: {shown}"))
                base_path = None
            else:
                try:
                    parent = load_sweep(base_path, chain)
                except ConfigError as err:  # the parent's own problems, each naming its file
                    problems.extend(err.problems)
                    base_path = None
                else:
                    base_path, base_data, inherited = parent.base_path, parent.base_data, parent.fixed

    axes = _parse_axes(src, data.get("grid"), problems)
    seeds = _parse_seeds(src, data.get("seeds"), problems)

    fixed: list[str] = []
    set_block = data.get("set") or {}
    if not isinstance(set_block, dict):
        problems.append((src, "set", f"must be a mapping of dotted key: value, got {type(set_block).__name__}"))
        set_block = {}
    swept = {k for axis in axes for k in axis.keys}
    for key, value in set_block.items():
        if _check_key(src, f"set.{key}", key, problems):
            if key in swept:
                problems.append((src, f"set.{key}", "is swept in grid too; keep it in one place"))
            fixed.append(f"{key}={yaml_value(value)}")
    own = {_override_key(o) for o in fixed} | swept
    fixed[:0] = [o for o in inherited if _override_key(o) not in own]

    if problems or base_path is None:
        raise ConfigError(problems)
    base_cfg = None
    if any(raw is None or _is_relative(raw) for axis in axes for point in axis.points for raw in point):
        try:
            base_cfg = config_from_dict(base_data, str(base_path), fixed)
        except ConfigError as err:
            raise ConfigError([(b_src, key, f"{msg} (null and times: grid values are relative to the base "
                                            f"config with set: applied, which must be valid itself)")
                               for b_src, key, msg in err.problems]) from None

    resolved: dict[tuple[str, str], tuple[Any, str, str | None]] = {}
    for axis in axes:
        for i, point in enumerate(axis.points):
            for key, raw in zip(axis.keys, point):
                try:
                    resolved[key, yaml_value(raw)] = _resolve(base_cfg, key, raw)
                except ValueError as err:
                    where = f"grid.{axis.label}" + (f".{i}.{key}" if len(axis.keys) > 1 else f".{i}")
                    problems.append((src, where, str(err)))
    if problems:
        raise ConfigError(problems)

    runs = []
    run_problems: dict[tuple[str, str, str], list[str]] = {}
    for combo in itertools.product(*(axis.points for axis in axes)):
        raws = [(k, v) for axis, point in zip(axes, combo) for k, v in zip(axis.keys, point)]
        res = [resolved[k, yaml_value(v)] for k, v in raws]
        values = tuple((k, r[0]) for (k, _), r in zip(raws, res))
        grid_overrides = tuple(r[2] for r in res if r[2] is not None)
        spelled = [(k, r[1]) for (k, _), r in zip(raws, res)]
        for seed in seeds:
            overrides = tuple(fixed) + grid_overrides + (f"seed={seed}",)
            rname = run_name(spelled, seed)
            try:
                cfg = config_from_dict(base_data, str(base_path), overrides)
            except ConfigError as err:
                for p in err.problems:
                    run_problems.setdefault(p, []).append(rname)
                continue
            runs.append(SweepRun(rname, values, seed, overrides, cfg))
    for (p_src, key, msg), names in run_problems.items():
        shown = ", ".join(names[:2]) + (f" and {len(names) - 2} more" if len(names) > 2 else "")
        problems.append((p_src, key, f"{msg} (in {len(names)} run(s) of {src}: {shown})"))
    names = [r.name for r in runs]
    for n in sorted({n for n in names if names.count(n) > 1}):
        problems.append((src, "grid", f"two runs would share the directory name {n!r}; make the values differ in "
                                      "letters or digits"))
    problems.extend(_init_weights_problems(runs, src, str(base_path)))
    if problems:
        raise ConfigError(problems)
    return Sweep(name, path, base_path, base_data, tuple(axes), seeds, tuple(fixed), tuple(runs))
