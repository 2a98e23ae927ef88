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
    if not isinstance(value, (tuple, list, np.ndarray)) or len(value) != 2:
        raise ValueError(f"{name} must be a pair (low, high) in {unit}, got {value!r}")
    low = (check_nonnegative if nonnegative else check_real)(f"{name}[0]", value[0])
    high = check_real(f"{name}[1]", value[1])
    if not high > low:
        raise ValueError(f"{name} must have low < high, got {value!r}")
    return low, high


_BOUNDS = {
    # bound: (the condition as written, the allowed range, the test)
    "positive": ("> 0", "(0, inf)", np.greater),
    "nonnegative": (">= 0", "[0, inf)", np.greater_equal),
}


def check_array(
    name: str,
    value,
    ndim=1,
    *,
    allow_empty=False,
    min_size=1,
    bound=None,
    unit="",
    label=None,
    scalar=False,
    distinct=False,
) -> np.ndarray:
    """Return ``value`` as a finite float array, or raise ``ValueError`` naming ``name``.

    The one check of an array argument in the package: numbers only (no
    bools or text), ``ndim`` dimensions, at least ``min_size`` entries, every
    entry finite and, with ``bound``, ``"positive"`` (> 0) or
    ``"nonnegative"`` (>= 0).

    Parameters
    ----------
    name : str
        The parameter's name, as the caller wrote it.
    value : array_like
        What the caller passed.
    ndim : int or None, optional
        Dimensions required (after ``scalar``); None accepts any.
    allow_empty : bool, optional
        Accept an array with no entries (``min_size`` is then ignored).
    min_size : int, optional
        Entries required.
    bound : {None, "positive", "nonnegative"}, optional
        Sign every entry must have.
    unit : str, optional
        Unit shown after the bound in the message (``"N/m"``).
    label : str, optional
        The parameter as the message names it (default ``name``), e.g.
        ``"K2 (foot stiffness)"``.
    scalar : bool, optional
        Accept one number as a 1-D array of one entry.
    distinct : bool, optional
        Refuse repeated entries.
    """
    label = name if label is None else label
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):  # ragged nesting
        arr = np.asarray(None)
    if arr.dtype.kind not in "iuf":  # not bools, text, objects or ragged lists
        raise ValueError(f"{label} must be a number or an array of numbers, got {value!r}")
    arr = np.array(arr, dtype=float, order="C")  # a copy: the caller keeps its array
    if scalar:
        arr = np.atleast_1d(arr)
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{label} must be {ndim}-dimensional, got shape {arr.shape}")
    if arr.size < (0 if allow_empty else min_size):
        if min_size == 1:
            shape = "array" if ndim is None else f"{ndim}-D array"
            raise ValueError(f"{label} must be a non-empty {shape}, got {value!r}")
        raise ValueError(f"{label} must hold at least {min_size} values, got {arr.size}")
    if bound is None:
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{label} must be finite, got {arr[~np.isfinite(arr)][0]:g}")
    else:
        text, allowed, test = _BOUNDS[bound]
        bad = ~(np.isfinite(arr) & test(arr, 0.0))
        if bad.any():
            unit = f" {unit}" if unit else ""
            raise ValueError(
                f"{label} must be finite and {text}{unit} (allowed range {allowed}),"
                f" got {arr[bad][0]:g}"
            )
    if distinct and np.unique(arr).size != arr.size:
        raise ValueError(
            f"{label} values must be distinct, got {arr.size - np.unique(arr).size} repeats"
        )
    return arr
