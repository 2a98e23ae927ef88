"""Pseudo-arclength continuation of periodic orbits of the touchdown map in K2.

The machinery behind :mod:`bouncing.orbits.branches`: a point of a branch
(:class:`Point`: the unknowns ``z = (x1, v1, K2) / SCALE``, the Jacobians of
``F(w, K2) = P^k(w) - w``), the predictor-corrector step and the location of a
branch's ends (bisection in K2, then the graze's margin extrapolated to zero);
the walk along a branch is in :mod:`._walk`, the location of its bifurcations in
:mod:`._bifurcations`.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from .._validation import check_positive
from ..solvers.switches import scan_spacing
from .periodic import _embedding, _state, periodic_orbit
from .touchdown import _phase, touchdown_map, touchdown_steps

#: An end is located to this in K2 (N/m).
END_TOL = 1e-3
#: A bifurcation is located to this in K2 (N/m).
BIFURCATION_TOL = 1e-6
#: The foot within this of the ground inside a phase (m), or a phase shorter than
#: GRAZE_TIME (s), at an end: a graze.
GRAZE, GRAZE_TIME = 1e-3, 1e-3
#: Scales of x1 (m), v1 (m/s) and K2 (N/m) in the arclength.
SCALE = np.array([0.1, 1.0, 1000.0])
#: First, largest arclength step (scaled units), and the corrector's limits.
DS_FIRST, DS_MAX = 0.005, 0.05
#: Below this step in K2 (N/m) the walk settles its end by bisection in K2.
WALK_MIN = 0.05
#: Newton from a branch point must land within this (scaled) to be the same branch.
CLOSE = 0.1
CORRECTOR_STEPS, CORRECTOR_TOL = 8, 1e-11
#: Corrector steps of a point being located: at trace +2, J - I is singular and Newton
#: converges only linearly (by about 4 a step at 624 N/m, 0.5 m, period 2).
LOCATE_STEPS = 4 * CORRECTOR_STEPS
#: Two touchdown states closer than this (m and m/s) are the same point.
SAME = 1e-6


class BranchEnd(NamedTuple):
    """Where and why a branch stops.

    Attributes
    ----------
    K2 : float
        Foot stiffness in N/m.
    kind : str
        "grazing in flight", "grazing in stance", "end of the interval", "flip"
        (a branch of even period, born at a flip of the half period), "lower
        period" (a period-k branch that runs into an orbit of period d with
        k / d >= 3, tupled), "closed" (the walk came back to a point it had
        passed: the branch closes on itself) or "lost".
    """

    K2: float
    kind: str


class Bifurcation(NamedTuple):
    """A change of stability along a branch.

    Attributes
    ----------
    K2 : float
        Foot stiffness in N/m.
    kind : str
        "flip" (trace -2), "fold" (trace +2, the branch turns in K2) or
        "tangent" (trace +2 without a fold).
    """

    K2: float
    kind: str


class Point(NamedTuple):
    """A solved point: the scaled unknowns, the residual's Jacobians and the orbit."""

    z: np.ndarray  # (x1, v1, K2) / SCALE
    jw: np.ndarray  # d P^k / d w on the energy surface
    dk: np.ndarray  # d F / d K2 (1 / (N/m))
    y: np.ndarray  # the touchdown state
    period: float
    lowest: float

    @property
    def k2(self) -> float:
        return float(self.z[2] * SCALE[2])

    @property
    def trace(self) -> float:
        return float(np.trace(self.jw))


def residual(template, energy, k, w, k2):
    """F(w, K2), dP^k/dw on the energy surface, and the orbit's state, period and lowest."""
    k2 = check_positive("K2", k2)
    y = _state(template, energy, w)  # at a touchdown the foot spring holds no energy
    # every caller's template is an undamped TwoDOF (branches' and curves' _check), which
    # the kernel covers; K2 goes to it alone (a quarter of the time went on new systems)
    end, jac, period, lowest = touchdown_steps(template, y, k, K2=k2)
    jw = jac[[0, 2], :] @ _embedding(template, w, y)
    return np.array([end[0], end[2]]) - w, jw, y, period, lowest


def evaluate(template, energy, k, z):
    """Evaluate everything at the scaled unknowns ``z``."""
    u = z * SCALE
    w, k2 = u[:2], float(u[2])
    f, jw, y, period, lowest = residual(template, energy, k, w, k2)
    dk2 = 1e-6 * k2  # central difference in K2 (F is smooth between grazes)
    fp = residual(template, energy, k, w, k2 + dk2)[0]
    fm = residual(template, energy, k, w, k2 - dk2)[0]
    return f, Point(z.copy(), jw, (fp - fm) / (2.0 * dk2), y, period, lowest)


def tangent(p: Point, previous=None) -> np.ndarray:
    """Unit tangent of the branch at ``p`` (scaled), oriented along ``previous``."""
    a = np.column_stack([(p.jw - np.eye(2)) * SCALE[:2], p.dk * SCALE[2]])
    t = np.cross(a[0], a[1])
    t /= np.linalg.norm(t)
    if previous is not None and t @ previous < 0.0:
        t = -t
    return t


def correct(template, energy, k, zp, t, most=CORRECTOR_STEPS):
    """Newton on F = 0 and t . (z - zp) = 0 from the predictor ``zp``, at most
    ``most`` steps."""
    z = zp.copy()
    for steps in range(1, most + 1):
        f, p = evaluate(template, energy, k, z)
        if np.linalg.norm(f) <= CORRECTOR_TOL * max(np.linalg.norm(z[:2] * SCALE[:2]), 1e-3):
            return p, steps
        a = np.vstack([np.column_stack([(p.jw - np.eye(2)) * SCALE[:2], p.dk * SCALE[2]]), t])
        dz = np.linalg.solve(a, -np.concatenate([f, [t @ (z - zp)]]))
        z = z + dz
        if not np.all(np.isfinite(z)):
            break
    raise ValueError("the corrector did not converge")


def solve_at(template, energy, k, w, k2):
    """Newton in w at fixed K2 (the interval's bounds), as a Point."""
    system = dataclasses.replace(template, K2=float(k2))
    orbit = periodic_orbit(system, height(template, energy), k,
                           [w[0], 0.0, w[1], -1.0], max_steps=15)  # fmt: skip
    z = np.array([orbit.x[0], orbit.v[0], k2]) / SCALE
    return evaluate(template, energy, k, z)[1]


def height(template, energy):
    return energy / (template.total_mass * template.g)


def flip_at_collapse(template, energy, k, last: Point):
    """Where a period-k branch meets the doubled period-k/2 orbit: the flip of
    that orbit next to ``last`` (trace of P^(k/2) through -2), found by Newton on
    P^(k/2) and root-finding in K2 from ``last`` alone, as a period-k point."""
    half = k // 2
    system = dataclasses.replace(template, K2=last.k2)
    y = last.y
    for _ in range(half):
        y = touchdown_map(system, y).state
    guess = [0.5 * (last.y[[0, 2]] + y[[0, 2]])]

    def trace(k2):
        p = solve_at(template, energy, half, guess[0], k2)
        guess[0] = p.y[[0, 2]]
        return p.trace + 2.0

    try:
        f0 = trace(last.k2)
        for width in (0.5, 1.0, 2.0, 4.0, 8.0):
            for side in (-1.0, 1.0):
                k2 = last.k2 + side * width
                if f0 * trace(k2) < 0.0:
                    at = brentq(trace, *sorted((last.k2, k2)), xtol=BIFURCATION_TOL / 10,
                                rtol=1e-15)  # fmt: skip
                    flip = solve_at(template, energy, half, guess[0], at)
                    return evaluate(template, energy, k, flip.z)[1]
                trace(last.k2)  # back to the start for the other side
    except (ValueError, np.linalg.LinAlgError):
        return None
    return None


def half_gap(template, k, p: Point) -> np.ndarray:
    """(x1, v1) at the touchdown half a period on, less p's own (scaled): zero on
    the doubled orbit of period k/2, and of one sign along each half of the branch."""
    return gap(template, k // 2, p)


def gap(template, d, p: Point) -> np.ndarray:
    """(x1, v1) ``d`` touchdowns on, less p's own (scaled): zero on an orbit of period d."""
    system = dataclasses.replace(template, K2=p.k2)
    y = p.y
    for _ in range(d):
        y = touchdown_map(system, y).state
    return (y[[0, 2]] - p.y[[0, 2]]) / SCALE[:2]


def try_at(template, energy, k, good: Point, k2):
    """The orbit at ``k2`` by Newton from ``good``, if it is found close to it."""
    try:
        p = solve_at(template, energy, k, good.y[[0, 2]], k2)
    except (ValueError, np.linalg.LinAlgError):
        return None
    return p if np.linalg.norm(p.z[:2] - good.z[:2]) < CLOSE else None


def settle(template, energy, k, good: Point, bad: float):
    """Bisect in K2 between the last point found and where the walk failed.

    Returns the last point that exists (to END_TOL of the first that does not)
    and False, or a point past ``bad`` and True when the branch goes on there
    (the corrector had lost it, the branch had not ended). A ``bad`` within
    END_TOL of the last point (the walk failing where the branch turns in K2)
    is never past it: Newton there finds the last point again, and the walk
    would add it for ever.
    """
    beyond = try_at(template, energy, k, good, bad) if abs(bad - good.k2) > END_TOL else None
    if beyond is not None:
        return beyond, True
    while abs(bad - good.k2) > END_TOL:
        mid = 0.5 * (good.k2 + bad)
        p = try_at(template, energy, k, good, mid)
        if p is None:
            bad = mid
        else:
            good = p
    return good, False


def margins(template, k, p: Point) -> dict:
    """How far the orbit at ``p`` is from each graze, each measured so that it
    goes to zero linearly in K2 (for the extrapolation of an end).

    "flight": the foot's lowest dip inside a flight (m), or the shortest ground
    phase (s: the foot barely touches); "stance": the foot's highest rise inside
    a ground phase (m, as a depth), or the shortest flight (s: the foot barely
    lifts off). Each is scaled by GRAZE (m) or GRAZE_TIME (s).
    """
    system = dataclasses.replace(template, K2=p.k2)
    scan = scan_spacing(system)
    y, flight, stance = p.y, math.inf, math.inf
    for _ in range(k):
        for ground in (True, False):
            end, tau, flow = _phase(system, ground, y, scan)
            xc = flow.contact_rows(np.linspace(0.0, tau, 201))[0]
            inner = xc[1:-1]
            if ground:
                flight = min(flight, tau / GRAZE_TIME)
                peaks = inner[(inner > xc[:-2]) & (inner > xc[2:])]
                if peaks.size:
                    stance = min(stance, -float(peaks.max()) / GRAZE)
            else:
                stance = min(stance, tau / GRAZE_TIME)
                dips = inner[(inner < xc[:-2]) & (inner < xc[2:])]
                if dips.size:
                    flight = min(flight, float(dips.min()) / GRAZE)
            y = end
    return {"grazing in flight": flight, "grazing in stance": stance}


def end_of(template, energy, k, points) -> BranchEnd:
    """The end after the last point: the graze it approaches, located by
    extrapolating its margin to zero from the last two points, or "lost"."""
    try:
        last = margins(template, k, points[-1])
    except ValueError:
        return BranchEnd(points[-1].k2, "lost")
    kind = min(last, key=last.get)
    if last[kind] >= 1.0:
        return BranchEnd(points[-1].k2, "lost")
    at = points[-1].k2
    if len(points) > 1:
        try:
            before = margins(template, k, points[-2])[kind]
        except ValueError:
            before = math.inf
        k1, k2 = points[-2].k2, points[-1].k2
        if math.isfinite(before) and before > last[kind] and k1 != k2:
            root = k2 - last[kind] * (k2 - k1) / (last[kind] - before)
            if abs(root - k2) <= 10.0 * max(abs(k2 - k1), END_TOL):
                at = root
    return BranchEnd(float(at), kind)
