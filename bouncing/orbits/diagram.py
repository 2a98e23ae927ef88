"""Orbit diagrams over the foot stiffness, and the period-1 branch continued
across them.

:func:`touchdown_sequence` records the states at the first ``n`` foot
touchdowns of a drop on the exact flow (the compiled event-driven solver),
:func:`touchdowns_within` those of its first seconds;
:func:`orbit_diagram` does it for every K2 of a sweep. :func:`continue_branch`
follows one period-1 orbit from K2 to its neighbours by Newton's method, each
solve starting from the neighbour's solution, and records where its stability
changes and where it grazes (a new switch about to appear).
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from .._parallel import ordered_map
from .._validation import check_positive
from ..models import THESIS_TWO_DOF, drop_state
from ..solvers.exact import simulate_exact
from .periodic import periodic_orbit
from .touchdown import interior_extrema

__all__ = [
    "touchdown_sequence",
    "touchdowns_within",
    "OrbitDiagram",
    "orbit_diagram",
    "Branch",
    "continue_branch",
    "GRAZE_MARGIN",
]

#: A foot extremum within this of the ground (m) counts as grazing.
GRAZE_MARGIN = 1e-3
#: Sampling interval of the recording runs in s (the touchdowns are exact events).
_SAMPLE = 1.0


def touchdown_sequence(system, h: float, n: int = 300) -> np.ndarray:
    """States at the first ``n`` foot touchdowns of a drop, on the exact flow.

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system (the compiled exact solver).
    h : float
        Dropping height in m.
    n : int, optional
        Touchdowns to record (the drop's own start is the first).

    Returns
    -------
    ndarray
        Shape (n, 4), rows ``(x1, x2, v1, v2)``.
    """
    y0 = drop_state(system, h)
    duration = 1.5 * n
    while True:
        states = _touchdowns(system, y0, duration)
        if states.shape[0] >= n:
            return states[:n].copy()
        duration *= 2


def touchdowns_within(system, h: float, duration: float) -> np.ndarray:
    """States at the foot touchdowns of a drop within its first ``duration`` s,
    on the exact flow.

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system (the compiled exact solver).
    h : float
        Dropping height in m.
    duration : float
        Simulated time in s (> 0).

    Returns
    -------
    ndarray
        Shape (n, 4), rows ``(x1, x2, v1, v2)``; the drop's own start is the first.
    """
    duration = check_positive("duration", duration)
    return _touchdowns(system, drop_state(system, h), duration)


def _touchdowns(system, y0, duration) -> np.ndarray:
    """``y0`` and the states at the touchdowns of the run from it (v2 < 0 at a switch)."""
    run = simulate_exact(system, y0, duration, _SAMPLE)
    down = run.event_states[run.event_states[:, 3] < 0.0]
    return np.vstack([y0[None, :], down])


class OrbitDiagram(NamedTuple):
    """Touchdown states of one drop per foot stiffness.

    Attributes
    ----------
    K2 : ndarray
        Foot stiffnesses in N/m.
    h : float
        Dropping height in m.
    x1 : ndarray
        Shape (K2, n): the body displacement at each touchdown (m).
    v1 : ndarray
        Shape (K2, n): the body velocity at each touchdown (m/s).
    """

    K2: np.ndarray
    h: float
    x1: np.ndarray
    v1: np.ndarray


def orbit_diagram(K2, h: float, n: int = 300, template=THESIS_TWO_DOF) -> OrbitDiagram:
    """The orbit diagram of a sweep: touchdown states against foot stiffness.

    Parameters
    ----------
    K2 : array_like
        Foot stiffnesses in N/m.
    h : float
        Dropping height in m.
    n : int, optional
        Touchdowns per drop.
    template : TwoDOF, optional
        The system whose ``K2`` is replaced.

    Returns
    -------
    OrbitDiagram
    """
    K2 = np.asarray(K2, dtype=float)
    seqs = ordered_map(
        lambda k: touchdown_sequence(dataclasses.replace(template, K2=float(k)), h, n), K2
    )
    return OrbitDiagram(
        K2=K2, h=float(h), x1=np.array([s[:, 0] for s in seqs]),
        v1=np.array([s[:, 2] for s in seqs]),
    )  # fmt: skip


class Branch(NamedTuple):
    """A period-1 orbit followed over foot stiffness.

    Attributes
    ----------
    K2 : ndarray
        The stiffnesses where the branch was found (N/m), ascending.
    x1, v1 : ndarray
        The body's state at touchdown on the orbit (m, m/s).
    period : ndarray
        Period in s.
    trace : ndarray
        Trace of the Jacobian on the energy surface (elliptic when ``|trace| < 2``).
    stability : list of str
        "elliptic", "hyperbolic" or "flip" per point.
    lowest : ndarray
        The foot's lowest point on the orbit (m).
    changes : list of tuple
        ``(K2, from, to)`` where the stability changes (K2 interpolated where
        ``|trace| = 2``).
    grazes : list of float
        K2 where the orbit grazes: its foot comes within GRAZE_MARGIN of the
        ground inside a phase.
    ends : tuple of str
        Why the branch stops at its lower and upper end.
    """

    K2: np.ndarray
    x1: np.ndarray
    v1: np.ndarray
    period: np.ndarray
    trace: np.ndarray
    stability: list
    lowest: np.ndarray
    changes: list
    grazes: list
    ends: tuple


def _walk(template, h, grid, seed):
    """Newton along ``grid``, each solve from the previous point's solution."""
    out, guess, reason = [], seed, "end of the range"
    for k in grid:
        try:
            orbit = periodic_orbit(dataclasses.replace(template, K2=float(k)), h, 1, guess)
        except ValueError as exc:
            reason = f"Newton fails at {k:g} N/m: {exc}"
            break
        if out and abs(orbit.period - out[-1][1].period) > 0.05 * out[-1][1].period:
            reason = f"the orbit jumps to another branch at {k:g} N/m"
            break
        out.append((float(k), orbit))
        guess = np.concatenate([orbit.x, orbit.v])
    return out, reason


def continue_branch(K2, h: float, start: float, template=THESIS_TWO_DOF) -> Branch:
    """Continue the period-1 orbit through ``start`` over the grid ``K2``.

    Parameters
    ----------
    K2 : array_like
        Ascending grid of foot stiffnesses (N/m); ``start`` must be on it.
    h : float
        Dropping height in m (fixes the energy).
    start : float
        Foot stiffness where the branch is first found, from the drop's own
        first touchdown.
    template : TwoDOF, optional
        The system whose ``K2`` is replaced.

    Returns
    -------
    Branch
    """
    K2 = np.asarray(K2, dtype=float)
    i0 = int(np.argmin(np.abs(K2 - start)))
    first = periodic_orbit(dataclasses.replace(template, K2=float(K2[i0])), h)
    seed = np.concatenate([first.x, first.v])
    # the two directions are independent walks
    (up, why_up), (down, why_down) = ordered_map(
        lambda grid: _walk(template, h, grid, seed), [K2[i0:], K2[i0::-1]]
    )
    points = down[::-1] + up[1:]
    ks = np.array([k for k, _ in points])
    orbits = [o for _, o in points]
    trace = np.array([float(np.sum(o.multipliers).real) for o in orbits])
    stab = [o.stability for o in orbits]
    changes = []
    for j in range(1, len(orbits)):
        if stab[j] != stab[j - 1]:
            a, b = abs(trace[j - 1]) - 2.0, abs(trace[j]) - 2.0
            at = ks[j - 1] + (ks[j] - ks[j - 1]) * a / (a - b) if a != b else ks[j]
            changes.append((float(at), stab[j - 1], stab[j]))
    lowest = np.array([o.lowest for o in orbits])
    return Branch(
        K2=ks, x1=np.array([o.x[0] for o in orbits]), v1=np.array([o.v[0] for o in orbits]),
        period=np.array([o.period for o in orbits]), trace=trace, stability=stab,
        lowest=lowest, changes=changes, grazes=_grazes(template, ks, orbits),
        ends=(why_down, why_up),
    )  # fmt: skip


def _grazes(template, ks, orbits):
    """K2 where the foot comes within GRAZE_MARGIN of the ground inside a phase."""
    out = []
    for k, o in zip(ks, orbits, strict=True):
        system = dataclasses.replace(template, K2=float(k))
        ground_max, flight_min = interior_extrema(system, np.concatenate([o.x, o.v]))
        if ground_max > -GRAZE_MARGIN or flight_min < GRAZE_MARGIN:
            out.append(float(k))
    return out
