"""Parameter errors and the checks the baselines' parameter dataclasses share.

:class:`ParameterError` has the same shape as ``cerebellum_snn.params.ParameterError`` and
``plant.errors.ParameterError`` (a ``ValueError`` with ``.problems``, a list of
``(field, message)`` pairs), so the experiment's config loader (``experiments/schema.py``, which
duck-types on ``.problems``) reports each problem under its dotted key. It is a class of its own
because ``baselines`` imports neither of those packages (DESIGN.md, dependency direction).
"""

from __future__ import annotations

import math

__all__ = ["ParameterError", "Problems"]

Problems = list[tuple[str, str]]


class ParameterError(ValueError):
    """One or more parameters are invalid.

    Parameters
    ----------
    problems : list of (str, str)
        ``(field name, message)`` pairs; the message says what is wrong and what is allowed.
    """

    def __init__(self, problems: Problems) -> None:
        self.problems = list(problems)
        super().__init__("; ".join(f"{name}: {message}" for name, message in self.problems))


def raise_if(problems: Problems) -> None:
    """Raise :class:`ParameterError` if ``problems`` is not empty."""
    if problems:
        raise ParameterError(problems)


def is_number(value: object) -> bool:
    """A finite int or float, not a bool."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def check_finite(problems: Problems, name: str, value: object, unit: str) -> None:
    if not is_number(value):
        problems.append((name, f"must be a finite number [{unit}], got {value!r}"))


def check_positive(problems: Problems, name: str, value: object, unit: str) -> None:
    if not (is_number(value) and value > 0):
        problems.append((name, f"must be a finite number > 0 [{unit}], got {value!r}"))


def check_non_negative(problems: Problems, name: str, value: object, unit: str) -> None:
    if not (is_number(value) and value >= 0):
        problems.append((name, f"must be a finite number >= 0 [{unit}], got {value!r}"))


def check_optional_positive(problems: Problems, name: str, value: object, unit: str, none_means: str) -> None:
    if value is not None and not (is_number(value) and value > 0):
        problems.append((name, f"must be None ({none_means}) or a finite number > 0 [{unit}], got {value!r}"))


def check_bool(problems: Problems, name: str, value: object) -> None:
    if not isinstance(value, bool):
        problems.append((name, f"must be true or false, got {value!r}"))


def check_choice(problems: Problems, name: str, value: object, choices: tuple[str, ...]) -> None:
    if value not in choices:
        problems.append((name, f"must be one of {', '.join(repr(c) for c in choices)}, got {value!r}"))


def check_range(problems: Problems, name: str, value: object, unit: str) -> None:
    if not (isinstance(value, tuple) and len(value) == 2 and all(is_number(v) for v in value) and value[0] < value[1]):
        problems.append((name, f"must be (low, high), finite, with low < high [{unit}], got {value!r}"))


def check_dt(dt_ms: object) -> float:
    """``dt_ms`` as a float, or ``ValueError`` if it is not a finite number > 0."""
    if not (is_number(dt_ms) and dt_ms > 0):
        raise ValueError(f"dt_ms must be a finite number > 0 ms, got {dt_ms!r}")
    return float(dt_ms)


def rate_scale(scale: object) -> float:
    """A learning-rate scale (a phase's ``learning_rate_scale``) as a float, or ``ValueError`` if
    it is not a finite number > 0."""
    if not (is_number(scale) and scale > 0):
        raise ValueError(f"learning_rate_scale must be a finite number > 0, got {scale!r}")
    return float(scale)


def context_label(label: object, contexts: int) -> int:
    """``label`` as an int if it is a context label of ``contexts`` (0 to ``contexts - 1``);
    ``ValueError`` naming the range otherwise."""
    import numpy as np  # (numpy only where a label is checked)

    if not (isinstance(label, (int, np.integer)) and not isinstance(label, bool) and 0 <= label < contexts):
        raise ValueError(f"context label must be an integer in [0, {contexts - 1}] (contexts = {contexts}), "
                         f"got {label!r}")
    return int(label)
