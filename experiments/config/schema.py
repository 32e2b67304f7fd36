"""Build frozen parameter dataclasses from parsed YAML, collecting every problem at once.

The parameter groups of ``plant`` and ``cerebellum_snn`` are frozen dataclasses whose fields carry
plain type hints; this module walks a nested dict against those hints. It never imports torch.

Rules
-----
- A mapping is required where the hint is a dataclass; a key that is not a field is an error,
  with the closest field names offered ("did you mean ...").
- ``float`` accepts ints, floats and numeric strings such as ``1e5`` (which YAML 1.1 reads as a
  string), not bools, and only finite values: ``.inf`` only where the dataclass field says
  ``metadata={"allow_infinite": True}`` (a documented switch such as
  ``learning.drift_tolerance: .inf``), ``.nan`` never; ``int`` accepts whole numbers that fit
  in 64 bits only; ``bool`` only ``true``/``false``; ``str`` only strings; ``Literal[...]`` one
  of its values; ``tuple[X, ...]`` a list; ``X | None`` also ``null``.
- A message quotes a value shortened to about :data:`QUOTE_CHARS` characters (:func:`quote`).
- A dataclass whose ``__post_init__`` raises an exception carrying ``.problems`` (a list of
  ``(field, message)`` pairs, the ``ParameterError`` of ``plant`` and ``cerebellum_snn``) has
  those problems reported under its dotted path.
- Every problem is collected; nothing is constructed from a group with a problem below it.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import math
import re
import reprlib
import types
import typing
from typing import Any, Literal, get_args, get_origin

Problem = tuple[str, str]  #: (dotted key, message)

MISSING = object()  #: "no such field" and "no value given" (public: other modules compare with it)
_FLOAT_RE = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
INT_LIMIT = 2**63 - 1  #: largest magnitude of an ``int`` field (what numpy and torch can hold)
ALLOW_INFINITE = "allow_infinite"  #: dataclass field metadata key: this float may be +-inf
QUOTE_CHARS = 80  #: longest quotation of a value in a message
_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxstring, _REPR.maxother = 3, QUOTE_CHARS, QUOTE_CHARS
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 6


def quote(value: Any, limit: int = QUOTE_CHARS) -> str:
    """``repr(value)`` cut to about ``limit`` characters, without building the whole of it (a
    value read from YAML may be huge or nested deep)."""
    text = _REPR.repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def parse_number(text: str) -> float | None:
    """A decimal number written as text (``1e5``, ``-0.5``, ``.25``), or None if it is not one.

    YAML 1.1 reads ``1e5`` (no dot) as a string; this is how the schema and the sweep summary
    read such text back as a number."""
    text = text.strip()
    return float(text) if _FLOAT_RE.fullmatch(text) else None


class SchemaProblems(Exception):
    """Raised by :func:`build` with every ``(dotted key, message)`` problem found."""

    def __init__(self, problems: list[Problem]):
        self.problems = problems
        super().__init__("\n".join(f"{key or '<root>'}: {msg}" for key, msg in problems))


def _join(path: str, key: str | int) -> str:
    return f"{path}.{key}" if path else str(key)


def _type_name(hint: Any) -> str:
    origin = get_origin(hint)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in get_args(hint))
    if origin is tuple:
        return "a list"
    if dataclasses.is_dataclass(hint):
        return "a mapping"
    return getattr(hint, "__name__", str(hint))


def _convert(hint: Any, value: Any, path: str, problems: list[Problem], infinite: bool = False) -> Any:
    """Convert ``value`` to ``hint``; on failure append a problem and return ``MISSING``.

    ``infinite``: a float may be +-inf (the field's ``allow_infinite`` metadata)."""
    origin = get_origin(hint)
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, path, problems)
    if origin in (typing.Union, types.UnionType):
        args = get_args(hint)
        if value is None and type(None) in args:
            return None
        others = [a for a in args if a is not type(None)]
        if len(others) == 1:
            return _convert(others[0], value, path, problems, infinite)
        raise TypeError(f"unsupported union {hint!r} at {path}")
    if origin is Literal:
        choices = get_args(hint)
        if value in choices and type(value) in {type(c) for c in choices}:
            return value
        problems.append((path, f"must be one of {', '.join(repr(c) for c in choices)}, got {quote(value)}"))
        return MISSING
    if origin is tuple:
        args = get_args(hint)
        if not isinstance(value, (list, tuple)):
            problems.append((path, f"must be a list, got {type(value).__name__} {quote(value)}"))
            return MISSING
        if len(args) == 2 and args[1] is Ellipsis:
            item_hints = [args[0]] * len(value)
        else:
            if len(value) != len(args):
                problems.append((path, f"must be a list of {len(args)} items, got {len(value)}"))
                return MISSING
            item_hints = list(args)
        before = len(problems)
        items = [_convert(h, v, _join(path, i), problems, infinite)
                 for i, (h, v) in enumerate(zip(item_hints, value))]
        return MISSING if len(problems) > before else tuple(items)
    if hint is float:
        number = None
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            try:
                number = float(value)
            except OverflowError:  # an int beyond the float range
                number = math.inf
        elif isinstance(value, str) and parse_number(value) is not None:
            number = parse_number(value)  # YAML 1.1 reads 1e5 (no dot) as a string
        if number is None:
            problems.append((path, f"must be a number, got {type(value).__name__} {quote(value)}"))
            return MISSING
        if math.isnan(number) or (math.isinf(number) and not infinite):
            allowed = "a finite number or .inf" if infinite else "a finite number"
            problems.append((path, f"must be {allowed}, got {quote(value)}"))
            return MISSING
        return number
    if hint is int:
        number = None
        if isinstance(value, int) and not isinstance(value, bool):
            number = value
        elif isinstance(value, float) and value.is_integer():
            number = int(value)
        if number is None:
            problems.append((path, f"must be a whole number, got {type(value).__name__} {quote(value)}"))
            return MISSING
        if abs(number) > INT_LIMIT:
            problems.append((path, f"must be a whole number of magnitude <= 2**63 - 1, got {quote(value)}"))
            return MISSING
        return number
    if hint is bool:
        if isinstance(value, bool):
            return value
        problems.append((path, f"must be true or false, got {quote(value)}"))
        return MISSING
    if hint is str:
        if isinstance(value, str):
            return value
        problems.append((path, f"must be a string, got {type(value).__name__} {quote(value)}"))
        return MISSING
    raise TypeError(f"unsupported type hint {hint!r} at {path}")


@functools.lru_cache(maxsize=None)
def _hints(cls: type) -> dict[str, Any]:
    """``typing.get_type_hints(cls)``, once per class (a config builds the same classes hundreds
    of times; callers only read the dict)."""
    return typing.get_type_hints(cls)


def _build(cls: type, data: Any, path: str, problems: list[Problem]) -> Any:
    if data is None:
        data = {}
    if isinstance(data, cls):
        return data
    if not isinstance(data, dict):
        problems.append((path, f"must be a mapping of {cls.__name__} fields, got {type(data).__name__} {quote(data)}"))
        return MISSING
    hints = _hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    before = len(problems)
    for key in data:
        if key not in fields:
            shown = key if isinstance(key, str) and len(key) <= QUOTE_CHARS else quote(key)
            close = difflib.get_close_matches(str(shown), list(fields), n=3, cutoff=0.6)
            hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
            problems.append((_join(path, shown), f"unknown key{hint} (allowed: {', '.join(fields)})"))
    kwargs = {}
    for name, f in fields.items():
        if name in data:
            value = _convert(hints[name], data[name], _join(path, name), problems,
                             bool(f.metadata.get(ALLOW_INFINITE)))
            if value is not MISSING:
                kwargs[name] = value
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            problems.append((_join(path, name), f"missing; {_type_name(hints[name])} is required"))
    if len(problems) > before:
        return MISSING
    try:
        return cls(**kwargs)
    except Exception as err:  # the packages' ParameterError (duck-typed on .problems)
        found = getattr(err, "problems", None)
        if not found:
            raise
        problems.extend((_join(path, field) if field else path, msg) for field, msg in found)
        return MISSING


def build(cls: type, data: Any, path: str = "") -> Any:
    """Build dataclass ``cls`` from nested ``data``; raise :class:`SchemaProblems` listing all problems."""
    problems: list[Problem] = []
    obj = _build(cls, data, path, problems)
    if problems:
        raise SchemaProblems(problems)
    return obj


def to_plain(obj: Any) -> Any:
    """A dataclass tree as YAML-ready builtins (tuples become lists), every default filled in."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_plain(getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.init}
    if isinstance(obj, (list, tuple)):
        return [to_plain(v) for v in obj]
    return obj


def _unwrap_optional(hint: Any) -> Any:
    """``X | None`` -> ``X`` (a key below an optional block is a key of the block)."""
    if get_origin(hint) in (typing.Union, types.UnionType):
        others = [a for a in get_args(hint) if a is not type(None)]
        if len(others) == 1:
            return others[0]
    return hint


def unknown_key(cls: type, dotted: str) -> str:
    """Why ``dotted`` is not a key below ``cls``: the first part that is not a field, with the
    closest field names there ("did you mean ...")."""
    hint: Any = cls
    parts = dotted.split(".")
    for i, part in enumerate(parts):
        hint = _unwrap_optional(hint)
        origin = get_origin(hint)
        if dataclasses.is_dataclass(hint):
            hints = _hints(hint)
            if part not in hints:
                close = difflib.get_close_matches(part, list(hints), n=3, cutoff=0.6)
                where = ".".join(parts[:i + 1])
                suggestion = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
                return f"no such key in the config schema: {where}{suggestion}"
            hint = hints[part]
        elif origin is tuple and part.isdigit():
            args = get_args(hint)
            hint = args[0] if len(args) == 2 and args[1] is Ellipsis else args[int(part)]
        else:
            return f"no such key in the config schema: {'.'.join(parts[:i])} has no keys below it"
    return "no such key in the config schema"


def field_hint(cls: type, dotted: str) -> Any:
    """The type hint at ``dotted`` below dataclass ``cls`` (list indices allowed), or ``MISSING``."""
    hint: Any = cls
    for part in dotted.split("."):
        hint = _unwrap_optional(hint)
        origin = get_origin(hint)
        if dataclasses.is_dataclass(hint):
            hints = _hints(hint)
            if part not in hints:
                return MISSING
            hint = hints[part]
        elif origin is tuple and part.isdigit():
            args = get_args(hint)
            hint = args[0] if len(args) == 2 and args[1] is Ellipsis else args[int(part)]
        else:
            return MISSING
    return hint
