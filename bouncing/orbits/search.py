"""Every periodic orbit of low period that Newton finds from a drop's own
touchdowns, and the elliptic one a drop circles (the circling test itself is
:mod:`.islands`)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._validation import check_array, check_positive
from ..models import TwoDOF
from .diagram import touchdown_sequence
from .islands import circles_any
from .periodic import _foot_speed, drop_energy, periodic_orbit
from .touchdown import touchdown_map

__all__ = [
    "orbit_states",
    "section_grid",
    "section_portrait",
    "find_orbits",
    "circled_orbit",
    "circles_branch",
    "island_orbit",
]

#: Two touchdown states closer than this (m and m/s) are the same point.
SAME = 1e-6


def orbit_states(system, orbit) -> np.ndarray:
    """The touchdown states of an orbit over one period.

    Parameters
    ----------
    system : TwoDOF
        The system.
    orbit : PeriodicOrbit
        The orbit.

    Returns
    -------
    ndarray
        Shape (touchdowns, 4).
    """
    y = np.concatenate([orbit.x, orbit.v])
    out = [y]
    for _ in range(orbit.touchdowns - 1):
        y = touchdown_map(system, y).state
        out.append(y)
    return np.array(out)


def _reach(system, energy) -> tuple:
    """The body positions between which the section holds states of this energy: the
    roots of 1/2 K1 x1^2 + M1 g x1 = E (the body at rest, the foot's speed zero)."""
    m1, k1, g = system.M1, system.K1, system.g
    disc = math.sqrt((m1 * g) ** 2 + 2.0 * k1 * energy)
    return (-m1 * g - disc) / k1, (-m1 * g + disc) / k1


def section_grid(system, h) -> list:
    """A 3 x 3 grid of touchdown states over the section at the energy of a drop.

    Body positions at 1/4, 1/2 and 3/4 of the section's reach on the energy
    surface (``0.5 M1 v1^2 + 0.5 K1 x1^2 + M1 g x1 < E``), and at each the body
    velocities 0 and +-1/2 of the largest the energy allows; the foot at the
    ground, coming down (its speed follows from the energy when Newton starts).

    Parameters
    ----------
    system : TwoDOF
        The system.
    h : float
        Dropping height in m (fixes the energy).

    Returns
    -------
    list of ndarray
        Nine states ``(x1, 0, v1, -1)``.
    """
    energy = drop_energy(system, h)
    m1, k1, g = system.M1, system.K1, system.g
    x_lo, x_hi = _reach(system, energy)
    grid = []
    for fx in (0.25, 0.5, 0.75):
        x1 = x_lo + fx * (x_hi - x_lo)
        room = energy - 0.5 * k1 * x1 * x1 - m1 * g * x1
        for fv in (-0.5, 0.0, 0.5):
            grid.append(np.array([x1, 0.0, fv * math.sqrt(2.0 * room / m1), -1.0]))
    return grid


def section_portrait(system, h, grid: int = 8, n: int = 200) -> list:
    """The touchdown map's phase portrait at the energy of a drop.

    The starting touchdowns form a ``grid`` x ``grid`` lattice over the section:
    body positions evenly inside the section's reach (its ends left out) and, at
    each, body velocities evenly inside what the energy allows there; the foot is
    at the ground, coming down at the speed the energy leaves. Each start is
    iterated ``n`` times by :func:`~bouncing.orbits.touchdown.touchdown_map`; an
    orbit ends early where the map fails (a foot that never lifts off).

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system (the energy is conserved).
    h : float
        Dropping height in m (fixes the energy).
    grid : int, optional
        Starts per axis, at least 2.
    n : int, optional
        Touchdowns per start, at least 1.

    Returns
    -------
    list of ndarray
        Per start that the map takes at least one step: shape (m, 2), the
        ``(x1, v1)`` of its ``m <= n`` touchdowns after the start.
    """
    if not isinstance(system, TwoDOF) or system.C2 != 0.0:
        raise ValueError(f"system must be an undamped TwoDOF, got {system!r}")
    h = check_positive("h", h)
    for name, value, low in (("grid", grid, 2), ("n", n, 1)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
            raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    energy = drop_energy(system, h)
    m1, k1, g = system.M1, system.K1, system.g
    x_lo, x_hi = _reach(system, energy)
    inner = (np.arange(grid) + 0.5) / grid  # the lattice's cells' centres in (0, 1)
    out = []
    for fx in inner:
        x1 = x_lo + fx * (x_hi - x_lo)
        top = math.sqrt(2.0 * (energy - 0.5 * k1 * x1 * x1 - m1 * g * x1) / m1)
        for fv in inner:
            v1 = (2.0 * fv - 1.0) * top
            v2 = _foot_speed(system, energy, x1, v1)
            y, points = np.array([x1, 0.0, v1, v2]), []
            for _ in range(n):
                try:
                    y = touchdown_map(system, y).state
                except ValueError:
                    break
                points.append((y[0], y[2]))
            if points:
                out.append(np.array(points))
    return out


def find_orbits(
    system, h, periods=range(1, 7), seeds: int = 6, max_steps: int = 10, grid: bool = False
) -> list:
    """Periodic orbits of minimal period in ``periods``, each found once.

    Newton starts from the first ``seeds`` touchdowns of the drop from ``h``
    and, with ``grid``, from :func:`section_grid` too. An orbit is kept when its
    period is minimal (no earlier return) and it is not one already found (any
    of its touchdown states).

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system.
    h : float
        Dropping height in m (fixes the energy).
    periods : iterable of int, optional
        Touchdowns per period to search.
    seeds : int, optional
        Starting points from the drop.
    max_steps : int, optional
        Newton steps per start.
    grid : bool, optional
        Start from the 3 x 3 grid over the section as well (orbits the drop
        never comes near).

    Returns
    -------
    list of PeriodicOrbit
        In order of period.
    """
    starts = list(touchdown_sequence(system, h, seeds))
    if grid:
        starts += section_grid(system, h)
    found, points = [], []
    for k in periods:
        for y0 in starts:
            try:
                orbit = periodic_orbit(system, h, k, y0, max_steps=max_steps)
            except ValueError:
                continue
            states = orbit_states(system, orbit)
            if k > 1 and np.min(np.linalg.norm(states[1:] - states[0], axis=1)) < SAME:
                continue  # returns earlier: a lower period
            if any(np.min(np.linalg.norm(p - states[0], axis=1)) < SAME for p in points):
                continue
            found.append(orbit)
            points.append(states)
    return found


def circled_orbit(template, h, k2, section, branch):
    """The elliptic orbit of ``branch`` at ``k2`` that a drop's touchdowns circle.

    Parameters
    ----------
    template : TwoDOF
        The system whose ``K2`` is replaced.
    h : float
        Dropping height in m.
    k2 : float
        The drop's foot stiffness in N/m.
    section : ndarray
        Shape (n, 2): the drop's ``(x1, v1)`` at successive touchdowns.
    branch : OrbitBranch
        A branch with an elliptic orbit near ``k2``
        (:func:`bouncing.orbits.branches.branches`).

    Returns
    -------
    PeriodicOrbit or None
        The orbit Newton finds at ``k2`` from the branch's nearest point (at most
        15 steps), when it is elliptic and the drop circles one of its points, every
        ``period``-th touchdown or its returns to the point's island
        (:func:`~bouncing.orbits.islands.circles_any`); None otherwise.
    """
    near = int(np.argmin(np.abs(branch.K2 - k2)))
    system = dataclasses.replace(template, K2=float(k2))
    try:
        orbit = periodic_orbit(system, h, branch.period, branch.states[near], max_steps=15)
    except ValueError:
        return None
    if orbit.stability != "elliptic":
        return None
    centres = orbit_states(system, orbit)[:, [0, 2]]
    return orbit if circles_any(section, centres, [branch.period]) else None


def circles_branch(template, h, k2, section, branch) -> bool:
    """Whether a drop's touchdowns circle the elliptic orbit of ``branch`` at ``k2``.

    Parameters
    ----------
    template, h, k2, section, branch
        As for :func:`circled_orbit`.

    Returns
    -------
    bool
        Whether :func:`circled_orbit` finds the orbit.
    """
    return circled_orbit(template, h, k2, section, branch) is not None


def island_orbit(system, h, section, periods=range(1, 7)):
    """The elliptic orbit whose island a drop's touchdowns circle, found from
    the island's centre.

    A drop that circles an elliptic period-``k`` orbit visits its ``k`` islands in
    turn, so every ``k``-th touchdown goes round one of them and the mean of those
    touchdowns lies near its centre. For each ``k`` in ``periods`` (in order) and
    each of the ``k`` interleaved subsequences ``section[j::k]``, Newton starts from
    that mean (at most 15 steps); the first elliptic orbit that the drop circles
    (:func:`~bouncing.orbits.islands.circles_any`) is returned at its minimal
    period. An orbit reached from two centres is tested once.

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system (the drop's).
    h : float
        Dropping height in m (fixes the energy).
    section : array_like
        Shape (n, 2): the drop's ``(x1, v1)`` at successive touchdowns, n >= 10.
    periods : iterable of int, optional
        Touchdowns per period to try, each at least 1.

    Returns
    -------
    PeriodicOrbit or None
        The orbit (``touchdowns`` its minimal period), or None when no elliptic
        orbit found this way is circled.
    """
    sec = check_array("section", section, ndim=2, min_size=20)
    if sec.shape[1] != 2:  # 20 entries in two columns: at least 10 rows
        raise ValueError(
            f"section must be (x1, v1) rows, at least 10 of them, got shape {sec.shape}"
        )
    periods = [int(k) for k in periods]
    if any(k < 1 for k in periods):
        raise ValueError(f"periods must be integers >= 1, got {periods!r}")
    for k in periods:
        tested = []  # the orbits of this period tested already (and not circled)
        for j in range(k):
            centre = sec[j::k].mean(axis=0)
            try:
                orbit = periodic_orbit(system, h, k, [centre[0], 0.0, centre[1], -1.0],
                                       max_steps=15)  # fmt: skip
            except ValueError:
                continue
            if orbit.stability != "elliptic":
                continue
            states = orbit_states(system, orbit)
            if any(np.min(np.linalg.norm(t - states[0], axis=1)) < SAME for t in tested):
                continue  # the same orbit from another island's centre
            tested.append(states)
            if not circles_any(sec, states[:, [0, 2]], [k]):
                continue
            back = np.linalg.norm(states[1:] - states[0], axis=1) < SAME
            d = 1 + int(np.argmax(back)) if back.any() else k  # the minimal period
            if d < k:
                orbit = periodic_orbit(system, h, d, states[0], max_steps=15)
            return orbit
    return None
