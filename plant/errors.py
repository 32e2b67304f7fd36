"""Errors raised by the plant: invalid parameters and a diverged simulation."""
from __future__ import annotations

import math


class ParameterError(ValueError):
    """One or more parameters of a parameter group are invalid.

    Parameters
    ----------
    problems : list of (str, str)
        ``(field_name, message)`` pairs, every problem of one object, the message saying what is
        wrong and what is allowed. Config loaders duck-type on ``.problems``.
    """

    def __init__(self, problems: list[tuple[str, str]]):
        self.problems = list(problems)
        super().__init__("; ".join(f"{name}: {message}" for name, message in self.problems))


class PlantDivergedError(RuntimeError):
    """The plant's state stopped being finite; the message names the time and the state."""


def check_positive(problems: list, name: str, value: float, unit: str) -> None:
    """Append a problem unless ``value`` is a finite number > 0."""
    if not (math.isfinite(value) and value > 0):
        problems.append((name, f"must be > 0 {unit}, got {value!r}"))


def check_non_negative(problems: list, name: str, value: float, unit: str) -> None:
    """Append a problem unless ``value`` is a finite number >= 0."""
    if not (math.isfinite(value) and value >= 0):
        problems.append((name, f"must be >= 0 {unit}, got {value!r}"))


def check_range(problems: list, name: str, value: float, low: float, high: float,
                unit: str) -> None:
    """Append a problem unless ``low < value < high`` (open interval)."""
    if not (math.isfinite(value) and low < value < high):
        problems.append((name, f"must lie in ({low}, {high}) {unit}, got {value!r}"))
