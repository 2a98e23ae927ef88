"""Bifurcation curves in two parameters: where a periodic orbit flips or folds over (K2, h).

A period-``k`` orbit of the touchdown map (:mod:`bouncing.orbits.branches`) flips where the
trace of its Jacobian is -2 and folds where it is +2 (the map keeps area, so
its two multipliers then are both -1 or both +1). With the dropping height
``h`` free as well as the foot stiffness ``K2``, these conditions hold on
curves in the (K2, h) plane. :func:`bifurcation_curve` follows one such curve
from a point on it by pseudo-arclength continuation of

    G(x1, v1, K2, h) = (P^k(w; K2, h) - w,  trace(dP^k/dw) - s) = 0,

``s = -2`` (flip) or ``+2`` (fold), in the four unknowns: three equations,
so a curve. The Jacobian of ``G`` is taken by forward differences; Newton's
corrector still converges to ``G = 0`` within ``TOL``, so a curve's points are
exact to that tolerance whatever the difference step. A curve ends where it
leaves the box, where its orbit grazes (the foot touches the ground inside a
flight or nearly lifts off inside a stance, within 1 mm: the map is no longer
smooth there: the branches' margins to a graze), or where the corrector fails
("lost"). :func:`crossings` finds where a curve crosses a height, each point
solved again at that height: the check against the one-parameter branches.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from .._validation import check_array, check_interval, check_positive
from ..models import TwoDOF, check_system
from ._continuation import SCALE as BRANCH_SCALE
from ._continuation import Point, margins, residual
from .periodic import drop_energy

__all__ = ["BifurcationCurve", "bifurcation_curve", "crossings", "refine", "CURVE_KINDS"]

#: The condition on the trace per kind of curve.
CURVE_KINDS = {"flip": -2.0, "fold": 2.0}
#: Scales of x1 (m), v1 (m/s), K2 (N/m) and h (m) in the arclength (the
#: branches' scales, and 1 m for h).
SCALE = np.append(BRANCH_SCALE, 1.0)
#: First and largest arclength step (scaled units); below MIN_STEP the curve is
#: lost. (With 0.06, two flip curves 10 N/m apart at h = 0.5 m were merged by
#: a step from one to the other; with 0.02 they stay apart.)
FIRST_STEP, MAX_STEP, MIN_STEP = 0.01, 0.02, 1e-4
#: Forward-difference step of the Jacobian (scaled units).
DIFF = 1e-7
#: Newton's limits: iterations, the orbit's closing (m and m/s) and the last
#: step (scaled units) of a located point (1e-9 N/m in K2, 1e-12 m in h) and
#: of a point of the walk (1e-6 N/m, 1e-9 m: enough to draw and to start from).
STEPS, TOL, STEP_TOL, WALK_TOL = 10, 1e-10, 1e-12, 1e-9
#: A margin (in units of the branches' GRAZE, 1 mm, or GRAZE_TIME, 1 ms) below
#: which the orbit grazes.
GRAZING = 1.0
#: Most points on one curve (a guard against a curve that circles for ever).
MAX_POINTS = 2000


class BifurcationCurve(NamedTuple):
    """A curve of flips or folds of period-``k`` orbits over (K2, h).

    Attributes
    ----------
    kind : str
        "flip" (trace -2) or "fold" (trace +2).
    period : int
        Touchdowns per period of the orbit that flips or folds.
    K2 : ndarray
        Foot stiffness in N/m at each point, in order along the curve.
    h : ndarray
        Dropping height in m at each point.
    states : ndarray
        Shape (n, 2): the orbit's touchdown ``(x1, v1)`` at each point.
    ends : tuple of str
        Why the curve stops at its first and its last point: "edge of the
        box", "grazing in flight", "grazing in stance" or "lost".
    """

    kind: str
    period: int
    K2: np.ndarray
    h: np.ndarray
    states: np.ndarray
    ends: tuple

    def at_height(self, h: float) -> list[tuple]:
        """Where the curve's points, joined by straight lines, cross the height ``h``.

        Parameters
        ----------
        h : float
            Dropping height in m.

        Returns
        -------
        list of tuple
            ``(K2, (x1, v1))`` per crossing, interpolated linearly between the
            two points either side, in order along the curve (a point at ``h``
            exactly counts once).
        """
        side = self.h - h
        out = []
        for i in np.flatnonzero((side[:-1] * side[1:] <= 0.0) & (side[1:] != 0.0)):
            a = (h - self.h[i]) / (self.h[i + 1] - self.h[i])
            k2 = self.K2[i] + a * (self.K2[i + 1] - self.K2[i])
            out.append((k2, self.states[i] + a * (self.states[i + 1] - self.states[i])))
        return out


def _g(template, k, target, z):
    """G at the scaled unknowns, and the orbit's touchdown state (a ValueError off the map)."""
    x1, v1, k2, h = z * SCALE
    system = dataclasses.replace(template, K2=float(k2))
    f, jw, y, _, _ = residual(system, drop_energy(system, float(h)), k, np.array([x1, v1]), k2)
    return np.array([f[0], f[1], np.trace(jw) - target]), y


def _jacobian(template, k, target, z, g0):
    """dG/dz by forward differences (3 x 4)."""
    cols = []
    for i in range(4):
        dz = np.zeros(4)
        dz[i] = DIFF
        cols.append((_g(template, k, target, z + dz)[0] - g0) / DIFF)
    return np.column_stack(cols)


def _null(jac, previous=None):
    """Unit tangent of the curve: the null vector of the 3 x 4 Jacobian."""
    t = np.linalg.svd(jac)[2][-1]
    if previous is not None and t @ previous < 0.0:
        t = -t
    return t


def _correct(template, k, target, zp, t, fixed=None, step_tol=STEP_TOL, chord=None):
    """Newton from ``zp`` on G = 0 and t . (z - zp) = 0 (or, with ``fixed``,
    h held at ``fixed``); with ``chord`` (a Jacobian from a point nearby),
    the chord method: that Jacobian for every step, one evaluation of G each.

    Returns the solution, its Jacobian (the chord's, for the chord method) and
    its touchdown state, or raises ValueError.
    """
    row = np.eye(4)[3] if fixed is not None else t
    z = zp.copy()
    for _ in range(STEPS):
        g0, y = _g(template, k, target, z)
        jac = chord if chord is not None else _jacobian(template, k, target, z, g0)
        extra = (z[3] - fixed) if fixed is not None else t @ (z - zp)
        dz = np.linalg.solve(np.vstack([jac, row]), -np.concatenate([g0, [extra]]))
        # converged when the orbit closes and the next step is below STEP_TOL:
        # the trace's own residual is no guide, as it can change by 1e5 per
        # scaled unit, so z's last bits move it by 1e-10
        if np.max(np.abs(g0[:2])) <= TOL and np.max(np.abs(dz)) <= step_tol:
            return z, jac, y
        z = z + dz
        if not np.all(np.isfinite(z)) or np.max(np.abs(dz)) > 1.0:
            break
    raise ValueError("the corrector did not converge")


def refine(system, kind, K2, h, state, period=1):
    """The point of a flip or fold curve at height ``h`` nearest a guess.

    Parameters
    ----------
    system : TwoDOF
        The bouncing system (its K2 is replaced by the unknown).
    kind : {"flip", "fold"}
        Which curve.
    K2 : float
        A guess of the foot stiffness in N/m.
    h : float
        Dropping height in m (held fixed).
    state : array_like
        A guess of the orbit's touchdown ``(x1, v1)`` (or a 4-state).
    period : int, optional
        Touchdowns per period.

    Returns
    -------
    tuple
        ``(K2, (x1, v1))``, the orbit closed to TOL and Newton's last step
        below STEP_TOL.

    Raises
    ------
    ValueError
        If Newton does not converge.
    """
    template, target, w = _check(system, kind, period, state)
    check_positive("h", h)
    z = np.array([w[0], w[1], float(K2), float(h)]) / SCALE
    z = _correct(template, period, target, z, None, fixed=z[3])[0]
    u = z * SCALE
    return float(u[2]), u[:2].copy()


def _check(system, kind, period, state):
    check_system(system)
    if not isinstance(system, TwoDOF):
        raise ValueError(f"system must be a TwoDOF (got {type(system).__name__})")
    if system.C2 != 0.0:  # the orbits lie on an energy surface
        raise ValueError(
            f"system must be an undamped TwoDOF (periodic orbits need C2 = 0), got C2={system.C2!r}"
        )
    if kind not in CURVE_KINDS:
        raise ValueError(f"kind must be one of {sorted(CURVE_KINDS)} (got {kind!r})")
    if not isinstance(period, int | np.integer) or period < 1:
        raise ValueError(f"period must be a positive integer (got {period!r})")
    w = check_array("state", state, label="state (x1, v1) or a 4-state")
    if w.size not in (2, 4):
        raise ValueError(f"state must be (x1, v1) or a 4-state, got {w.size} numbers")
    return system, CURVE_KINDS[kind], (w[[0, 2]] if w.size == 4 else w)


def _margin(template, k, z, y):
    """The orbit's nearest graze at ``z`` and its margin (of GRAZE or GRAZE_TIME)."""
    p = Point(z[:3].copy(), None, None, y, 0.0, 0.0)  # margins reads its K2 and state
    m = margins(template, k, p)
    kind = min(m, key=m.get)
    return kind, m[kind]


def _walk(template, k, target, z, y, direction, box):
    """The points from ``z`` along the curve in ``direction``, and why it stopped.

    A step that would take more than half the margin to the nearest graze is
    retried shorter, so the walk comes up to a graze and stops there (within
    GRAZING) instead of stepping over it onto orbits of another kind.
    """
    (k_lo, k_hi), (h_lo, h_hi) = box
    jac = _jacobian(template, k, target, z, _g(template, k, target, z)[0])
    t = direction * _null(jac)
    points, step = [z], FIRST_STEP
    margin = _margin(template, k, z, y)[1]
    while len(points) < MAX_POINTS:
        try:
            zp = points[-1] + step * t
            try:  # the chord with the last point's Jacobian: a third of Newton's cost
                zn, _, yn = _correct(template, k, target, zp, t, step_tol=WALK_TOL, chord=jac)
            except ValueError:
                zn, _, yn = _correct(template, k, target, zp, t, step_tol=WALK_TOL)
            jn = _jacobian(template, k, target, zn, _g(template, k, target, zn)[0])
            if np.linalg.norm(zn - points[-1]) > 3.0 * step:
                raise ValueError("the corrector jumped")  # to another curve
            kind, mn = _margin(template, k, zn, yn)
            if mn < 0.5 * margin and mn >= GRAZING and step > MIN_STEP:
                raise ValueError("too close to a graze in one step")
        except ValueError:
            step /= 2.0
            if step < MIN_STEP:
                return points, "lost"
            continue
        k2, h = zn[2] * SCALE[2], zn[3] * SCALE[3]
        if not (k_lo <= k2 <= k_hi and h_lo <= h <= h_hi):
            return points, "edge of the box"
        points.append(zn)
        if mn < GRAZING:
            return points, kind
        t, jac, margin = _null(jn, t), jn, mn
        step = min(step * 1.5, MAX_STEP)
    return points, "lost"


def bifurcation_curve(system, kind, K2, h, state, period=1, *, box=((100.0, 4000.0), (0.1, 1.5))):
    """Follow a flip or fold curve over (K2, h) from a point on it, both ways.

    Parameters
    ----------
    system : TwoDOF
        The bouncing system (its K2 is replaced by the unknown).
    kind : {"flip", "fold"}
        Which condition: trace -2 or +2.
    K2 : float
        Foot stiffness in N/m of a point on (or near) the curve.
    h : float
        Its dropping height in m.
    state : array_like
        The orbit's touchdown ``(x1, v1)`` there (or a 4-state).
    period : int, optional
        Touchdowns per period.
    box : ((float, float), (float, float)), optional
        The K2 interval (N/m) and the h interval (m) to follow the curve in.

    Returns
    -------
    BifurcationCurve

    Raises
    ------
    ValueError
        For a bad argument, or if no point of the curve is found near the start.
    """
    template, target, w = _check(system, kind, period, state)
    check_positive("h", h)
    if len(box) != 2:
        raise ValueError(f"box must be ((K2 low, K2 high), (h low, h high)), got {box!r}")
    box = (check_interval("box[0] (K2)", box[0], "N/m", nonnegative=True),
           check_interval("box[1] (h)", box[1], "m", nonnegative=True))  # fmt: skip
    k2, w = refine(template, kind, K2, h, w, period)
    z = np.array([w[0], w[1], k2, float(h)]) / SCALE
    y = _g(template, period, target, z)[1]
    back, why_back = _walk(template, period, target, z, y, -1.0, box)
    ahead, why_ahead = _walk(template, period, target, z, y, 1.0, box)
    pts = np.array(back[::-1] + ahead[1:]) * SCALE
    return BifurcationCurve(kind, int(period), pts[:, 2].copy(), pts[:, 3].copy(),
                            pts[:, :2].copy(), (why_back, why_ahead))  # fmt: skip


def crossings(system, curve: BifurcationCurve, h: float) -> list[tuple]:
    """Where a curve crosses the height ``h``, each point solved again at ``h``.

    Parameters
    ----------
    system : TwoDOF
        The system the curve was followed for.
    curve : BifurcationCurve
        A curve of :func:`bifurcation_curve`.
    h : float
        Dropping height in m.

    Returns
    -------
    list of tuple
        ``(K2, (x1, v1))`` per crossing, in order along the curve.
    """
    check_positive("h", h)
    return [refine(system, curve.kind, k2, h, w, curve.period) for k2, w in curve.at_height(h)]
