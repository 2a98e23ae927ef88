"""Finite-time exponents of nearby drops: a spread instead of one number.

The finite-time exponent of a chaotic drop depends on where the drop starts
(estimators and starts 1e-9 m apart differ by tens of per cent). Every verdict
of the book is therefore taken over an ensemble: the drop itself and drops
from heights nudged by 1e-9 to 1e-6 m, reported as median and range, and
labelled by the median (:func:`~bouncing.lyapunov.verdict.classify`).
"""

from __future__ import annotations

from functools import cache
from typing import NamedTuple

import numpy as np

from .._validation import check_array
from ..models import THESIS_TWO_DOF
from .estimate import DURATION, lyapunov_exponents
from .verdict import classify

__all__ = ["NUDGES", "Ensemble", "lyapunov_ensemble", "case_ensembles"]

#: Height nudges of the ensemble in m, the drop itself and eight nearby ones.
NUDGES = (0.0, *np.geomspace(1e-9, 1e-6, 8).tolist())


class Ensemble(NamedTuple):
    """Exponents of one drop and its nudged neighbours.

    Attributes
    ----------
    K2 : float
        Foot stiffness (N/m).
    h : float
        The dropping height before the nudges (m).
    exponents : ndarray
        Per member, the exponent over T (1/s).
    halves : ndarray
        Per member, the exponent over T/2 (1/s).
    median : float
        The median of ``exponents`` (1/s).
    median_half : float
        The median of ``halves`` (1/s).
    low : float
        The smallest member exponent (1/s).
    high : float
        The largest member exponent (1/s).
    label : str
        The verdict of the medians: "chaotic", "regular" or "undecided".
    agree : int
        Members whose own verdict is ``label``.
    method : str
        The estimator (``"exact"`` or ``"rk4"``).
    """

    K2: float
    h: float
    exponents: np.ndarray
    halves: np.ndarray
    median: float
    median_half: float
    low: float
    high: float
    label: str
    agree: int
    method: str

    def text(self) -> str:
        """Median, range and size, e.g. ``0.059 1/s (0.041-0.072, 9 drops)``.

        Returns
        -------
        str
        """
        return (
            f"{self.median:.3f} 1/s ({self.low:.3f}-{self.high:.3f}, {self.exponents.size} drops)"
        )


def lyapunov_ensemble(
    system, h, duration=DURATION, method="exact", *, K2=None, nudges=NUDGES, dt=None
) -> list:
    """Exponents of drops from ``h + nudge`` for every nudge, one ensemble per case.

    Parameters
    ----------
    system : TwoDOF or OneDOF
        The system, or the template whose ``K2`` the ``K2`` argument replaces.
    h : float or sequence of float
        Dropping height(s) in m.
    duration : float, optional
        Simulated time per drop in s.
    method : {"exact", "rk4"}, optional
        As for :func:`~bouncing.lyapunov.estimate.lyapunov_exponents`.
    K2 : float or sequence of float, optional
        Foot stiffnesses in N/m, one per height.
    nudges : sequence of float, optional
        Height offsets in m (at least 8 besides 0 by default).
    dt : float, optional
        RK4 step (``method="rk4"`` only).

    Returns
    -------
    list of Ensemble
        One per case, in the order given.
    """
    hh = np.atleast_1d(np.asarray(h, dtype=float))
    d = check_array("nudges", nudges, min_size=2, bound="nonnegative", unit="m")
    kw = {} if dt is None else {"dt": dt}
    heights = hh[:, None] + d[None, :]
    if K2 is None:
        res = lyapunov_exponents(system, heights, duration, method, **kw)
        k2 = np.full(hh.size, getattr(system, "K2", np.nan))
    else:
        k2 = np.broadcast_to(np.atleast_1d(np.asarray(K2, dtype=float)), hh.shape)
        grid = np.broadcast_to(k2[:, None], heights.shape)
        res = lyapunov_exponents(system, heights, duration, method, K2=grid, **kw)
    lam = np.asarray(res.exponent).reshape(heights.shape)
    half = np.asarray(res.exponent_half).reshape(heights.shape)
    out = []
    for i in range(hh.size):
        med, med_half = float(np.median(lam[i])), float(np.median(half[i]))
        label = classify(med, med_half)
        out.append(
            Ensemble(
                K2=float(k2[i]),
                h=float(hh[i]),
                exponents=lam[i].copy(),
                halves=half[i].copy(),
                median=med,
                median_half=med_half,
                low=float(lam[i].min()),
                high=float(lam[i].max()),
                label=label,
                agree=sum(classify(a, b) == label for a, b in zip(lam[i], half[i], strict=True)),
                method=method,
            )
        )
    return out


@cache
def case_ensembles(cases: tuple, method: str = "exact", duration: float = DURATION) -> tuple:
    """Ensembles of drops of the thesis's two-DOF system, computed once per process
    (the pages that judge the same cases share them).

    Parameters
    ----------
    cases : tuple of (float, float)
        ``(K2, h)`` pairs in N/m and m.
    method : {"exact", "rk4"}, optional
        The estimator.
    duration : float, optional
        Simulated time per drop in s.

    Returns
    -------
    tuple of Ensemble
        One per case, in order.
    """
    k2 = [float(k) for k, _ in cases]
    h = [float(x) for _, x in cases]
    return tuple(lyapunov_ensemble(THESIS_TWO_DOF, h, duration, method, K2=k2))
