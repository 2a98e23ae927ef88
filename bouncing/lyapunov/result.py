"""The one result type of the Lyapunov estimates."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .verdict import labels

__all__ = ["LyapunovResult"]


@dataclass(frozen=True, eq=False)
class LyapunovResult:
    """Largest Lyapunov exponents of one drop or of a batch of drops.

    For a single drop (scalar ``h``, no ``K2`` array) the per-drop fields are
    floats; for a batch they are arrays in the broadcast shape of the inputs.

    Attributes
    ----------
    K2 : float or ndarray
        Foot stiffness in N/m (NaN for the one-DOF system).
    h : float or ndarray
        Dropping height in m.
    exponent : float or ndarray
        Largest exponent over the whole run (1/s).
    exponent_half : float or ndarray
        The same over the first half of the run (a convergence check).
    contact_fraction : float or ndarray
        Fraction of the run in ground mode (NaN for ``method="rk4"``).
    switches : float or ndarray
        Number of mode switches (NaN for ``method="rk4"``).
    duration : float
        Simulated time in s.
    method : str
        The solver the estimate ran on: ``"exact"`` (tangent vectors on the
        exact flow) or ``"rk4"`` (two-trajectory estimate with RK4).
    spectrum : ndarray or None
        The full spectrum, largest first, in the last axis (``spectrum=True``).
    spectrum_half : ndarray or None
        The full spectrum over the first half of the run.
    """

    K2: object
    h: object
    exponent: object
    exponent_half: object
    contact_fraction: object
    switches: object
    duration: float
    method: str
    spectrum: np.ndarray | None = None
    spectrum_half: np.ndarray | None = None

    @property
    def exponent_late(self):
        """Exponent over the second half of the run, [T/2, T] (1/s).

        ``2 exponent - exponent_half``: it drops the transient, so a tangent
        vector that grows only linearly (a regular orbit) gives about
        2 ln(2) / T instead of ln(c T) / T.
        """
        return 2.0 * self.exponent - self.exponent_half

    @property
    def regular_bound(self) -> float:
        """``ln(duration) / duration``: the size a zero exponent can still show (1/s)."""
        return math.log(self.duration) / self.duration

    @property
    def label(self):
        """The verdict (:func:`~bouncing.lyapunov.verdict.classify`): a str, or an array of str."""
        out = labels(self.exponent, self.exponent_half)
        return str(out) if out.ndim == 0 else out

    def __repr__(self) -> str:
        n = np.size(self.exponent)
        return f"LyapunovResult(n={n}, duration={self.duration} s, method={self.method!r})"
