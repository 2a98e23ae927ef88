"""Argument checks shared by the public API.

Every check raises :class:`ValueError` naming the parameter, the value it
received and the allowed range, so a bad input never turns into a silent NaN
or a traceback from deep inside numpy.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "check_real",
    "check_positive",
    "check_nonnegative",
    "check_choice",
    "check_interval",
    "check_array",
    "check_positive_values",
]


def check_real(name: str, value) -> float:
    """Return ``value`` as a finite float, or raise ``ValueError`` naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(
            f"{name} must be a finite real number, got {value!r} (type {type(value).__name__})"
        )
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def check_positive(name: str, value) -> float:
    """Return ``value`` as a float if it is finite and > 0."""
    value = check_real(name, value)
    if value <= 0.0:
        raise ValueError(f"{name} must be > 0 (allowed range (0, inf)), got {value!r}")
    return value


def check_nonnegative(name: str, value) -> float:
    """Return ``value`` as a float if it is finite and >= 0."""
    value = check_real(name, value)
    if value < 0.0:
        raise ValueError(f"{name} must be >= 0 (allowed range [0, inf)), got {value!r}")
    return value


def check_choice(name: str, value, choices) -> str:
    """Return ``value`` if it is one of ``choices``."""
    if not isinstance(value, str) or value not in choices:
        allowed = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return value


def check_interval(name: str, value, unit: str, nonnegative=False) -> tuple:
    """Return ``value`` as a pair of floats ``(low, high)`` with low < high."""
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise ValueError(f"{name} must be a pair (low, high) in {unit}, got {value!r}")
    low = (check_nonnegative if nonnegative else check_real)(f"{name}[0]", value[0])
    high = check_real(f"{name}[1]", value[1])
    if not high > low:
        raise ValueError(f"{name} must have low < high, got {value!r}")
    return low, high


def check_positive_values(name: str, values: np.ndarray) -> np.ndarray:
    """Return the float array ``values`` if every entry is finite and > 0."""
    bad = ~(np.isfinite(values) & (values > 0.0))
    if bad.any():
        raise ValueError(
            f"{name} values must be finite and > 0 (allowed range (0, inf)), got {values[bad][0]!r}"
        )
    return values


def check_array(name: str, value, ndim=1, allow_empty=False) -> np.ndarray:
    """Return ``value`` as a finite float array of ``ndim`` dimensions."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of numbers, got {value!r}") from None
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be {ndim}-dimensional, got shape {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got non-finite values")
    return arr
