"""Grazing curves in two parameters: where a branch of periodic orbits ends over (K2, h).

A branch of :func:`bouncing.orbits.branches.branches` ends where its orbit grazes:
the foot touches the ground tangentially inside a flight, or nearly lifts off
inside a stance. There the touchdown map is not smooth, and the flip and fold
conditions of :mod:`bouncing.orbits.curves` do not apply. :func:`grazing_curve`
follows one such end over the dropping height instead, by natural continuation
in ``h``: at each new height Newton solves the orbit ``INSIDE`` N/m inside the last
end (where it fails, deeper inside by ``DEEPER``) from the last orbit there, and
where that fails, at the graze and inner orbit predicted along the secant of the
last two points; the branch is continued from there over a window of ``WINDOW``
N/m about the last end (or the prediction)
(:func:`bouncing.orbits.branches.continue_orbit`), and its end of the same kind
nearest that is the curve's next point, located to END_TOL (1e-3 N/m)
in K2 as every branch end is. A step that fails is halved, down to 1/8 of
``dh``; then the curve stops there. It also stops where it leaves ``h_range``,
or where the branch at the new height has no end of that kind within the
window (the graze has turned into another kind of end, or moved too fast).
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from .._validation import check_interval, check_positive
from ..models import TwoDOF
from ._continuation import CLOSE, SCALE
from .branches import BranchEnd, OrbitBranch, continue_orbit
from .periodic import periodic_orbit

__all__ = ["GrazingCurve", "grazing_curve", "GRAZE_KINDS", "INSIDE", "WINDOW", "DEEPER"]

#: The kinds of branch end a grazing curve follows.
GRAZE_KINDS = ("grazing in flight", "grazing in stance")
#: N/m inside the branch from its end at which each new height's orbit is solved
#: (Newton converges poorly at the graze itself, where the map is not smooth).
INSIDE = 8.0
#: Half-width (N/m) of the K2 window about the last end over which the branch is
#: continued at each new height.
WINDOW = 25.0
#: Smallest step in h, as a share of the first.
SMALLEST = 1.0 / 8.0
#: N/m further inside at which Newton is tried again where it failed at the last
#: orbit's depth (a steep graze moves by more than INSIDE within the smallest step:
#: 12.6 N/m in 3 mm at 1 m, 3240 N/m).
DEEPER = (0.0, INSIDE, 3.0 * INSIDE)


class GrazingCurve(NamedTuple):
    """A branch's grazing end followed over the dropping height.

    Attributes
    ----------
    kind : str
        "grazing in flight" or "grazing in stance".
    period : int
        Touchdowns per period of the orbits.
    h : ndarray
        Dropping heights in m, increasing.
    K2 : ndarray
        The graze's foot stiffness at each height (N/m).
    inner : ndarray
        At each height, the K2 (N/m) of the branch's point nearest INSIDE N/m inside
        the graze (where ``states`` is an orbit: the curve's next step starts there).
    states : ndarray
        Shape (n, 4): the orbit's touchdown state at ``inner``.
    stops : tuple of str
        Why the curve stops at its low and high end of h: "range" (the end of
        ``h_range``), "newton" (no orbit inside the branch at the next height,
        the step halved to its smallest) or "lost" (no end of this kind within
        the window there).
    """

    kind: str
    period: int
    h: np.ndarray
    K2: np.ndarray
    inner: np.ndarray
    states: np.ndarray
    stops: tuple

    def at_height(self, h: float) -> float:
        """The curve's K2 at a height it passes, by linear interpolation (NaN outside).

        Parameters
        ----------
        h : float
            Dropping height in m.

        Returns
        -------
        float
            N/m.
        """
        if not self.h[0] <= h <= self.h[-1]:
            return float("nan")
        return float(np.interp(h, self.h, self.K2))


def _inside(branch: OrbitBranch, end: BranchEnd) -> float:
    """+1 when the branch lies above the end in K2, -1 below."""
    return 1.0 if abs(end.K2 - branch.K2.min()) <= abs(end.K2 - branch.K2.max()) else -1.0


def _next(template, period, kind, side, h, k2, y, start):
    """The end of this kind at height ``h`` nearest ``k2`` (the predicted end), by Newton
    at ``start`` (N/m) from the orbit state ``y``: ``(K2, the K2 and state of the
    branch's point nearest INSIDE from it, at least INSIDE / 2 inside)``, or the reason
    there is none."""
    system = dataclasses.replace(template, K2=float(start))
    try:
        orbit = periodic_orbit(system, h, period, y, max_steps=15)
    except ValueError:
        return "newton"
    # Newton that lands far from its start found another branch (from a start deeper
    # inside, the flight graze at 117 N/m, 1 m, jumped to one 18 N/m away): no orbit here
    if np.max(np.abs((np.array([orbit.x[0], orbit.v[0]]) - y[[0, 2]]) / SCALE[:2])) > CLOSE:
        return "newton"
    lo, hi = min(k2, start) - WINDOW, max(k2, start) + WINDOW
    branch = continue_orbit(system, h, orbit, (lo, hi))
    near = [e for e in branch.ends if e.kind == kind and abs(e.K2 - k2) < 0.9 * WINDOW]
    if not near:
        return "lost"
    end = min(near, key=lambda e: abs(e.K2 - k2))
    return (float(end.K2), *_inner(template, branch, end, side))


def _inner(template, branch, end, side):
    """The orbit INSIDE N/m inside the end: its K2 and state, solved from the branch's
    point nearest it at least INSIDE / 2 inside (or that point, where Newton fails).

    The next step's Newton starts from this state: from a point within a step of the
    graze, where the map is not smooth, it diverged (at 1 m from the point 0.9 N/m
    inside the stance graze at 3240 N/m), and secants through points at other depths
    predicted a start outside the branch."""
    deep = np.flatnonzero(side * (branch.K2 - end.K2) >= 0.5 * INSIDE)
    pool = deep if deep.size else np.arange(branch.K2.size)
    j = int(pool[np.argmin(np.abs(branch.K2[pool] - (end.K2 + side * INSIDE)))])
    at = float(end.K2 + side * INSIDE)
    try:
        orbit = periodic_orbit(dataclasses.replace(template, K2=at), branch.h, branch.period,
                               branch.states[j], max_steps=15)  # fmt: skip
    except ValueError:
        return float(branch.K2[j]), branch.states[j]
    return at, np.concatenate([orbit.x, orbit.v])


def grazing_curve(template, branch, end, h_range=(0.1, 1.5), dh: float = 0.02) -> GrazingCurve:
    """Follow a grazing end of a branch over the dropping height, both ways.

    Parameters
    ----------
    template : TwoDOF
        The undamped system whose ``K2`` is replaced.
    branch : OrbitBranch
        The branch (:func:`bouncing.orbits.branches.branches`) at its height.
    end : BranchEnd
        One of its ends, of a kind in GRAZE_KINDS.
    h_range : (float, float), optional
        The heights (m) to follow it over; it must hold the branch's height.
    dh : float, optional
        Step in h (m); halved where a step fails, down to 1/8 of it.

    Returns
    -------
    GrazingCurve
        The curve, its first point the branch's own end.
    """
    if not isinstance(template, TwoDOF) or template.C2 != 0.0:
        raise ValueError(f"template must be an undamped TwoDOF, got {template!r}")
    if not isinstance(branch, OrbitBranch) or end not in branch.ends:
        raise ValueError("end must be one of the branch's ends (OrbitBranch.ends)")
    if end.kind not in GRAZE_KINDS:
        raise ValueError(f"end must be a graze ({' or '.join(GRAZE_KINDS)}), got {end.kind!r}")
    lo, hi = check_interval("h_range", h_range, "m")
    check_positive("h_range[0]", lo)
    dh = check_positive("dh", dh)
    if not lo <= branch.h <= hi:
        raise ValueError(f"h_range must hold the branch's height {branch.h!r} m, got {h_range!r}")
    side = _inside(branch, end)
    own = (branch.h, end.K2, *_inner(template, branch, end, side))
    sides, stops = [], []
    for sign in (-1.0, 1.0):
        h, k2, inner, y = own
        step, pts, stop, before = dh, [], "range", None
        while True:
            h_new = round(h + sign * step, 12)  # on the grid of steps, not off it by rounding
            if not lo - 1e-12 <= h_new <= hi + 1e-12:
                break
            # from the last point: Newton at the last orbit's depth from its state (where
            # it fails, deeper inside: the graze may have moved past it), the window about
            # the last end; where that fails, the graze, the inner point and its orbit
            # predicted along the secant of the last two points (from the last orbit alone,
            # Newton diverged within 20 N/m of a steep graze, and the window missed it).
            # The secant comes second: where the curve turns in h it overshoots, and a
            # curve led by it jumped to another graze (1 m, 117 N/m, at 0.85 m)
            tries = [(k2, y, inner)]
            if before is not None:
                share = (h_new - h) / (h - before[0])
                tries.append((k2 + share * (k2 - before[1]), y + share * (y - before[3]),
                              inner + share * (inner - before[2])))  # fmt: skip
            for ahead, guess, at in tries:
                for depth in DEEPER:
                    found = _next(template, branch.period, end.kind, side, h_new, ahead, guess,
                                  at + side * depth)  # fmt: skip
                    if found != "newton":
                        break
                if not isinstance(found, str):
                    break
            if isinstance(found, str):
                if step > dh * SMALLEST * (1.0 + 1e-9):
                    step *= 0.5
                    continue
                stop = found
                break
            before = (h, k2, inner, y)
            h, (k2, inner, y) = h_new, found
            pts.append((h, k2, inner, y))
        sides.append(pts[::-1] if sign < 0 else pts)
        stops.append(stop)
    points = [*sides[0], own, *sides[1]]
    return GrazingCurve(
        end.kind, branch.period, np.array([p[0] for p in points]),
        np.array([p[1] for p in points]), np.array([p[2] for p in points]),
        np.array([p[3] for p in points]), tuple(stops),
    )  # fmt: skip
