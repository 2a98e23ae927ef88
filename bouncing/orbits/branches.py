"""Every periodic branch of the touchdown map over an interval of foot stiffness.

A period-``k`` orbit at foot stiffness ``K2`` is a zero of

    F(w, K2) = P^k(w; K2) - w,

with ``w = (x1, v1)`` at a foot touchdown on the energy surface of a drop from
``h`` (``v2 < 0`` follows from the energy, :mod:`.periodic`). :func:`branches`
finds zeros from many starts (the drops' own touchdowns, a grid over the
section and, for even ``k``, the flips of the period-``k/2`` branches), keeps
each orbit once, and follows it in ``K2`` by pseudo-arclength continuation in
``(x1, v1, K2)``, so a branch that folds back is followed round its fold. Each
branch records

* its **ends**: "grazing in flight" (the foot comes down to the ground inside
  a flight: a touchdown is about to appear), "grazing in stance" (the foot
  nearly lifts off inside a ground phase), "end of the interval", or "lost"
  (the corrector fails for another reason, e.g. the orbit leaves the energy
  surface), located to ``END_TOL`` (1e-3 N/m) in ``K2``; a branch of even period
  born at a flip of the half period ends there: "flip"; a period-``k`` branch that
  runs into an orbit of period ``d`` (``k / d >= 3``, the islands shrinking onto
  it) ends at its last point before it: "lower period"; a walk that comes back
  to a point it passed stops there: "closed";
* its **bifurcations**: "flip" (the trace of the Jacobian passes -2: a
  period-``2k`` branch is born), "fold" (the branch turns back in ``K2``; the
  trace passes +2 there) and "tangent" (the trace passes +2 without a fold),
  located by root-finding along the branch to ``BIFURCATION_TOL`` (1e-6 N/m).
"""

from __future__ import annotations

import dataclasses
import itertools
from typing import NamedTuple

import numpy as np

from .._validation import check_interval, check_positive, check_real
from ..models import TwoDOF, check_system
from ._bifurcations import bifurcations_between
from ._continuation import (
    BIFURCATION_TOL,
    END_TOL,
    SAME,
    SCALE,
    Bifurcation,
    BranchEnd,
    evaluate,
    solve_at,
    tangent,
)
from ._walk import walk
from .diagram import touchdown_sequence
from .periodic import drop_energy, periodic_orbit, stability_of
from .search import orbit_states, section_grid

__all__ = [
    "BranchEnd",
    "Bifurcation",
    "OrbitBranch",
    "branches",
    "continue_orbit",
    "elliptic_cover",
    "END_TOL",
    "BIFURCATION_TOL",
]


class OrbitBranch(NamedTuple):
    """A branch of period-``k`` orbits followed over foot stiffness.

    Attributes
    ----------
    period : int
        Touchdowns per period.
    h : float
        Dropping height in m (fixes the energy).
    K2 : ndarray
        Foot stiffness at each point, in order along the branch (not monotone
        where it folds).
    states : ndarray
        Shape (n, 4): the touchdown state ``(x1, x2, v1, v2)`` of each point.
    periods : ndarray
        Period in s.
    multipliers : ndarray
        Shape (n, 2): eigenvalues of the Jacobian of ``P^k`` on the energy surface.
    trace : ndarray
        Their sum (elliptic when ``|trace| < 2``).
    stability : tuple of str
        "elliptic", "hyperbolic" or "flip" per point.
    lowest : ndarray
        The foot's lowest point over the period (m).
    ends : tuple of BranchEnd
        At the first and at the last point.
    bifurcations : tuple of Bifurcation
        In order along the branch.
    """

    period: int
    h: float
    K2: np.ndarray
    states: np.ndarray
    periods: np.ndarray
    multipliers: np.ndarray
    trace: np.ndarray
    stability: tuple
    lowest: np.ndarray
    ends: tuple
    bifurcations: tuple

    def to_json(self) -> dict:
        """The branch as plain JSON values (the command line's output).

        Returns
        -------
        dict
        """
        return {
            "period": self.period,
            "h": self.h,
            "K2": self.K2.tolist(),
            "trace": self.trace.tolist(),
            "stability": list(self.stability),
            "ends": [{"K2": e.K2, "kind": e.kind} for e in self.ends],
            "bifurcations": [{"K2": b.K2, "kind": b.kind} for b in self.bifurcations],
        }


def _assemble(template, h, k, points, ends, bifs) -> OrbitBranch:
    mult = np.array([np.linalg.eigvals(p.jw) for p in points])
    trace = np.array([p.trace for p in points])
    return OrbitBranch(
        period=k, h=float(h), K2=np.array([p.k2 for p in points]),
        states=np.array([p.y for p in points]), periods=np.array([p.period for p in points]),
        multipliers=mult, trace=trace, stability=tuple(stability_of(m) for m in mult),
        lowest=np.array([p.lowest for p in points]), ends=tuple(ends),
        bifurcations=tuple(bifs),
    )  # fmt: skip


def continue_orbit(system, h, orbit, K2=(100.0, 4000.0)) -> OrbitBranch:
    """Follow one periodic orbit over foot stiffness, both ways, to its ends.

    Parameters
    ----------
    system : TwoDOF
        The undamped system at whose ``K2`` the orbit was found.
    h : float
        Dropping height in m.
    orbit : PeriodicOrbit
        The orbit (:func:`~bouncing.orbits.periodic.periodic_orbit`).
    K2 : tuple of float, optional
        The interval of foot stiffness (N/m).

    Returns
    -------
    OrbitBranch
    """
    template, energy, (lo, hi) = _check(system, h, K2)
    k = int(orbit.touchdowns)
    z = np.array([orbit.x[0], orbit.v[0], system.K2]) / SCALE
    start = evaluate(template, energy, k, z)[1]
    up, end_up, loops_up = walk(template, energy, k, start, +1.0, (lo, hi))
    down, end_down, loops_down = walk(template, energy, k, start, -1.0, (lo, hi))
    points = down[::-1] + up[1:]
    n = len(down) - 1  # the start's index in points
    loops = [(n - b, n - a) for a, b in loops_down] + [(n + a, n + b) for a, b in loops_up]
    # each tangent points along the branch's order (towards the next point)
    chords = [b.z - a.z for a, b in zip(points[:-1], points[1:], strict=True)]
    if not chords:  # no step either way: the orbit grazes where it was found
        return _assemble(template, h, k, points, (end_down, end_up), [])
    tangents = [tangent(p, c) for p, c in zip(points, chords + chords[-1:], strict=True)]
    # at the two ends (where the branch may graze within the difference step) the chord,
    # unless the walk's last step was too short to give one
    for i, c in ((0, chords[0]), (-1, chords[-1])):
        if np.linalg.norm(c) > 0.0:
            tangents[i] = c / np.linalg.norm(c)
    found = bifurcations_between(template, energy, k, points, tangents)
    bifs = _through_loops(points, loops, found)
    # born at a flip, a period-2k branch is the doubled orbit, whose trace is +2 there by
    # construction: that is the branch's "flip" end, not a tangent bifurcation
    bifs = [b for b in bifs if not (b.kind == "tangent" and any(
        e.kind == "flip" and abs(b.K2 - e.K2) <= END_TOL for e in (end_down, end_up)))]  # fmt: skip
    # where the branch grazes at a fold the walk zigzags across it by 1e-10 N/m: one fold
    # (two points of one kind closer than they are located are one point)
    bifs = [b for i, b in enumerate(bifs) if not any(
        a.kind == b.kind and abs(a.K2 - b.K2) <= BIFURCATION_TOL for a in bifs[:i])]  # fmt: skip
    return _assemble(template, h, k, points, (end_down, end_up), bifs)


def _through_loops(points, loops, found) -> list:
    """The bifurcations, with those at a closed curve of orbits at one K2 made one.

    Round the curve the trace is +2 at every point, so its rounding crosses +2 and the
    K2 of the tangent turns back and forth: at h = 1.35 m, a fold and three tangents
    within 6e-4 N/m of the curve at 398.824 N/m. Those located between two points of
    the curve, or between it and the points either side, are dropped; where the walk
    passed the curve, one bifurcation at the curve's K2 (the median of its points')
    stands in for them when the trace passes +2 across it: "tangent", or "fold" if
    the branch comes back on the side it arrived from."""
    out = [(i, b) for i, b, _ in found if not any(a <= i <= e + 1 for a, e in loops)]
    for a, e in loops:
        if a == 0 or e + 1 >= len(points):  # the walk began on the curve: nothing passed
            continue
        here = float(np.median([p.k2 for p in points[a : e + 1]]))
        before, after = points[a - 1], points[e + 1]
        if (before.trace - 2.0) * (after.trace - 2.0) < 0.0:
            fold = (before.k2 - here) * (after.k2 - here) > 0.0
            out.append((a, Bifurcation(here, "fold" if fold else "tangent")))
    return [b for _, b in sorted(out, key=lambda ib: ib[0])]


def _check(system, h, K2):
    check_system(system)
    if not isinstance(system, TwoDOF) or system.C2 != 0.0:
        raise ValueError("system must be an undamped TwoDOF (periodic orbits need C2 = 0)")
    h = check_positive("h", h)
    lo, hi = check_interval("K2", K2, "N/m")
    check_positive("K2[0]", lo)
    template = dataclasses.replace(system, K2=lo)
    return template, drop_energy(template, h), (lo, hi)


def _on_branch(template, energy, k, branch: OrbitBranch, k2, states) -> bool:
    """Whether the orbit with these touchdown ``states`` at ``k2`` lies on ``branch``."""
    for i in range(1, branch.K2.size):
        a, b = branch.K2[i - 1], branch.K2[i]
        if not min(a, b) - 1e-9 <= k2 <= max(a, b) + 1e-9:
            continue
        near = i - 1 if abs(k2 - a) <= abs(k2 - b) else i
        guess = branch.states[near]
        try:
            p = solve_at(template, energy, k, guess[[0, 2]], k2)
        except ValueError:
            continue
        if np.min(np.linalg.norm(states - p.y, axis=1)) < 1e3 * SAME:
            return True
    return False


def _seeds(template, h, k, lo, hi, n_k2):
    """Starting states: the drops' first touchdowns and a grid over the section."""
    grid = section_grid(template, h)  # the energy is K2's: one grid for the interval
    for k2 in np.linspace(lo, hi, n_k2):
        system = dataclasses.replace(template, K2=float(k2))
        for y in [*touchdown_sequence(system, h, 4), *grid]:
            yield system, y


def branches(system, h, K2=(100.0, 4000.0), period: int = 1, *, seeds: int = 9,
             parents=None, guesses=(), known=()) -> tuple:  # fmt: skip
    """Every period-``k`` branch found over an interval of foot stiffness.

    Parameters
    ----------
    system : TwoDOF
        The undamped system (its ``K2`` is replaced).
    h : float
        Dropping height in m (fixes the energy).
    K2 : tuple of float, optional
        The interval (low, high) in N/m.
    period : int, optional
        Touchdowns per period, 1 to 6.
    seeds : int, optional
        Stiffnesses of the interval where Newton starts (from the drop's first
        touchdowns and a 3 x 3 grid over the section).
    parents : sequence of OrbitBranch, optional
        For an even period, the period-``k/2`` branches whose flips seed it
        (computed when not given).
    guesses : sequence of (float, array_like), optional
        More starts: ``(K2, (x1, v1))`` pairs, each a stiffness in the interval
        and a touchdown state near an orbit there (for example where a
        bifurcation curve, :func:`bouncing.orbits.curves.crossings`, crosses ``h``).
        They are tried after the flips and before the drops and the grid.
    known : sequence of OrbitBranch, optional
        Branches found before (of this period and height): an orbit on one of
        them starts nothing, and they are not returned again.

    Returns
    -------
    tuple of OrbitBranch
        Each branch once, in the order found (the ``known`` ones left out).
    """
    template, energy, (lo, hi) = _check(system, h, K2)
    integer = isinstance(period, (int, np.integer)) and not isinstance(period, bool)
    if not integer or not 1 <= period <= 6:
        raise ValueError(f"period must be an integer in 1..6, got {period!r}")
    k = int(period)
    known = tuple(known)
    if any(not isinstance(b, OrbitBranch) or b.period != k or b.h != h for b in known):
        raise ValueError(f"known must hold period-{k} OrbitBranch objects at h = {h!r} m")
    starts = [_guess(template, lo, hi, g) for g in guesses]
    found: list[OrbitBranch] = list(known)

    def consider(sys_, orbit):
        states = orbit_states(sys_, orbit)
        if k > 1 and np.min(np.linalg.norm(states[1:] - states[0], axis=1)) < SAME:
            return  # an orbit of lower period
        if any(_on_branch(template, energy, k, b, sys_.K2, states) for b in found):
            return
        found.append(continue_orbit(sys_, h, orbit, (lo, hi)))

    if k % 2 == 0:
        for sys_, orbit in _flip_seeds(template, h, k, lo, hi, parents):
            consider(sys_, orbit)
    for sys_, y in itertools.chain(starts, _seeds(template, h, k, lo, hi, int(seeds))):
        try:
            orbit = periodic_orbit(sys_, h, k, y, max_steps=15)
        except ValueError:
            continue
        consider(sys_, orbit)
    return tuple(found[len(known) :])


def _guess(template, lo, hi, guess):
    """A start of ``guesses``: the system at its stiffness and a touchdown state."""
    try:
        k2, (x1, v1) = guess
    except (TypeError, ValueError):
        raise ValueError(f"guesses must be (K2, (x1, v1)) pairs, got {guess!r}") from None
    k2 = check_positive("guesses K2", k2)
    if not lo <= k2 <= hi:
        raise ValueError(f"guesses K2 must lie in the interval [{lo:g}, {hi:g}] N/m, got {k2!r}")
    system = dataclasses.replace(template, K2=k2)
    return system, [check_real("guesses x1", x1), 0.0, check_real("guesses v1", v1), -1.0]


def _flip_seeds(template, h, k, lo, hi, parents):
    """Period-k orbits next to each flip of the period-k/2 branches."""
    if parents is None:
        parents = branches(template, h, (lo, hi), k // 2)
    energy = drop_energy(template, h)
    for parent in parents:
        for bif in parent.bifurcations:
            if bif.kind != "flip":
                continue
            i = int(np.argmin(np.abs(parent.K2 - bif.K2)))
            for side in (-1.0, 1.0):
                k2 = bif.K2 + side * 0.5
                if not lo <= k2 <= hi:
                    continue
                try:
                    base = solve_at(template, energy, k // 2, parent.states[i][[0, 2]], k2)
                except ValueError:
                    continue
                vals, vecs = np.linalg.eig(base.jw)
                e = np.real(vecs[:, int(np.argmin(np.abs(vals + 1.0)))])
                e = e / np.linalg.norm(e / SCALE[:2])
                system = dataclasses.replace(template, K2=float(k2))
                for amp in (0.02, -0.02):
                    w = base.y[[0, 2]] + amp * e
                    try:
                        yield system, periodic_orbit(system, h, k, [w[0], 0.0, w[1], -1.0],
                                                     max_steps=20)  # fmt: skip
                    except ValueError:
                        continue


def elliptic_cover(found, grid) -> np.ndarray:
    """Whether some branch has an elliptic orbit at each stiffness of ``grid``.

    Parameters
    ----------
    found : sequence of OrbitBranch
        The branches.
    grid : ndarray
        Stiffnesses in N/m.

    Returns
    -------
    ndarray of bool
        True between two consecutive elliptic points of a branch with no
        bifurcation between them.
    """
    out = np.zeros(grid.size, dtype=bool)
    for b in found:
        ell = np.asarray(b.stability) == "elliptic"
        marks = np.array([x.K2 for x in b.bifurcations])
        for i in range(1, b.K2.size):
            lo, hi = sorted((b.K2[i - 1], b.K2[i]))
            if ell[i - 1] and ell[i] and not np.any((marks > lo) & (marks < hi)):
                out |= (grid >= lo) & (grid <= hi)
    return out
