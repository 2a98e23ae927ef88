"""Where a branch of the touchdown map's fixed points changes stability: its
flips (trace -2), folds (the branch turns in K2) and tangent bifurcations
(trace +2 without a fold), located by root-finding along the arc between two
continuation points (:mod:`._continuation`).
"""

from __future__ import annotations

import numpy as np

from ._continuation import (
    BIFURCATION_TOL,
    LOCATE_STEPS,
    SCALE,
    Bifurcation,
    Point,
    correct,
    tangent,
)

__all__ = ["locate", "bifurcations_between"]


def locate(template, energy, k, a: Point, b: Point, g):
    """The point between ``a`` and ``b`` where ``g(point)`` changes sign, by bisection.

    Trial points are corrected on planes normal to the chord, so the bracket's far end
    is ``b`` itself (along ``a``'s tangent it landed off ``b``, and crossings were lost).
    Near a branch point (trace +2, no fold) the corrector may fail or land on another
    branch: the quarters are tried, then the end nearer the sign change stands."""
    length = float(np.linalg.norm(b.z - a.z))
    if length == 0.0:
        raise ValueError("the two points coincide")
    t = (b.z - a.z) / length
    lo, hi, s_lo, s_hi, g_lo, g_hi = a, b, 0.0, length, g(a), g(b)
    if g_lo * g_hi > 0.0:
        raise ValueError("g has the same sign at both points")
    while s_hi - s_lo > BIFURCATION_TOL / SCALE[2] / 10:
        for share in (0.5, 0.25, 0.75):
            s = s_lo + share * (s_hi - s_lo)
            try:
                p = correct(template, energy, k, a.z + s * t, t, LOCATE_STEPS)[0]
            except ValueError:
                continue
            if np.linalg.norm(p.z - (a.z + s * t)) <= length:  # not another branch
                break
        else:
            break
        if (g_p := g(p)) * g_lo > 0.0:
            lo, s_lo, g_lo = p, s, g_p
        else:
            hi, s_hi, g_hi = p, s, g_p
    return lo if abs(g_lo) <= abs(g_hi) else hi


def bifurcations_between(template, energy, k, points, tangents):
    """Flips, folds and tangent bifurcations between the points, located."""
    out = []
    for i in range(1, len(points)):
        a, b = points[i - 1], points[i]
        fold = tangents[i - 1][2] * tangents[i][2] < 0.0
        for kind, g in (("flip", lambda p: p.trace + 2.0), ("plus", lambda p: p.trace - 2.0)):
            if g(a) * g(b) > 0.0 and not (kind == "plus" and fold):
                continue
            try:
                if kind == "plus" and fold:
                    at = locate(template, energy, k, a, b,
                                lambda p, ti=tangents[i - 1]: tangent(p, ti)[2])  # fmt: skip
                else:
                    at = locate(template, energy, k, a, b, g)
            except ValueError:
                continue
            name = kind if kind == "flip" else ("fold" if fold else "tangent")
            out.append((i, Bifurcation(at.k2, name), at))
    return out
