"""How each map quantity computes a chunk of points, and what a point costs.

A compute function fills ``out`` (one array per variable) for the points of a
chunk; a cost function estimates the seconds of one drop on one core, to size
the tasks. :mod:`.quantities` ties each pair to its quantity.
"""

from __future__ import annotations

import functools

import numpy as np

from ..damping import count_bounces
from ..lyapunov import LABELS, labels, lyapunov_exponents
from ..measures import scaled_band
from ..models import TwoDOF
from ..orbits import periodic_orbit
from ..orbits.diagram import touchdown_sequence
from ..orbits.islands import circles_any
from ..orbits.search import find_orbits
from ..solvers import TANGENT, get_solver, simulate
from ..sweep import sweep

__all__ = [
    "STABILITY",
    "CIRCLE_TOUCHDOWNS",
    "lyapunov_points",
    "lyapunov_cost",
    "measure_points",
    "sweep_measure",
    "measure_cost",
    "bounces_points",
    "bounces_cost",
    "orbit_points",
    "orbit_cost",
    "elliptic_points",
    "elliptic_cost",
]

#: The names of a period-1 orbit's stability codes (-1 is "not computed").
STABILITY = ("none found", "elliptic", "hyperbolic", "flip")
#: Touchdowns of the drop tested for circling an elliptic orbit ("elliptic").
CIRCLE_TOUCHDOWNS = 300


def _groups(points: dict, keys: tuple) -> list:
    """Indices of the points sharing the values of ``keys``, in first-seen order."""
    table = np.stack([points[k] for k in keys], axis=1)
    _, first, inverse = np.unique(table, axis=0, return_index=True, return_inverse=True)
    return [np.flatnonzero(inverse.ravel() == g) for g in np.argsort(first, kind="stable")]


def _system(points: dict, i: int) -> TwoDOF:
    return TwoDOF(K2=float(points["K2"][i]), M1=float(points["M1"][i]),
                  M2=float(points["M2"][i]), K1=float(points["K1"][i]),
                  C2=float(points["C2"][i]))  # fmt: skip


def _step(settings):
    """The settings' step for a call that takes one (None: the method has none)."""
    return settings.dt if settings.dt > 0.0 else None


def lyapunov_points(points, settings, out):
    """The largest exponent of every point, one batch per fixed-parameter group.

    Parameters
    ----------
    points : dict
        C2, K1, M2, M1, h and K2 as 1-D arrays, one entry per point.
    settings : MapSettings
        The quantity's settings.
    out : dict
        One array per variable, filled in place.

    Returns
    -------
    None
    """
    for idx in _groups(points, ("M1", "M2", "K1", "C2")):
        result = lyapunov_exponents(
            _system(points, idx[0]), points["h"][idx], settings.duration, settings.method,
            K2=points["K2"][idx], dt=_step(settings),
        )  # fmt: skip
        out["exponent"][idx] = result.exponent
        out["exponent_half"][idx] = result.exponent_half
        named = labels(result.exponent, result.exponent_half)
        out["label"][idx] = [LABELS.index(str(x)) for x in np.atleast_1d(named)]
        out["contact_fraction"][idx] = result.contact_fraction
        out["switches"][idx] = result.switches


def lyapunov_cost(settings, damped):
    """Seconds per drop of the Lyapunov estimate (tangent or two-trajectory).

    Parameters
    ----------
    settings : MapSettings
        The quantity's settings.
    damped : bool
        Whether the grid has damping.

    Returns
    -------
    float
    """
    if get_solver(settings.method).can(TANGENT):
        return (4e-4 if damped else 4.4e-6) * settings.duration  # QR path with damping
    return 7.4e-8 * settings.duration / settings.dt


def measure_points(name):
    """The compute function of the measure ``name`` of a sweep.

    Parameters
    ----------
    name : {"sum_std", "area"}
        The measure.

    Returns
    -------
    callable
        ``compute(points, settings, out)``: :func:`sweep_measure` for ``name``.
    """
    return functools.partial(sweep_measure, name)


def sweep_measure(name, points, settings, out):
    """A measure of every point, one sweep per fixed-parameter group.

    Parameters
    ----------
    name : {"sum_std", "area"}
        The measure.
    points : dict
        C2, K1, M2, M1, h and K2 as 1-D arrays, one entry per point.
    settings : MapSettings
        The quantity's settings.
    out : dict
        One array per variable, filled in place.

    Returns
    -------
    None
    """
    for idx in _groups(points, ("M1", "M2", "K1", "h")):
        h = float(points["h"][idx[0]])
        result = sweep(points["K2"][idx], h, duration=settings.duration, dt=settings.dt,
                       band=scaled_band(h), system=_system(points, idx[0]))  # fmt: skip
        out[name][idx] = getattr(result, name)
        out["grid_points"][idx] = round((result.band[1] - result.band[0]) / result.spacing)


def measure_cost(settings, damped):
    """Seconds per drop of a measure (RK4 steps).

    Parameters
    ----------
    settings : MapSettings
        The quantity's settings.
    damped : bool
        Whether the grid has damping.

    Returns
    -------
    float
    """
    return 4.1e-8 * settings.duration / settings.dt


def bounces_points(points, settings, out):
    """The bounce count of every point.

    Parameters
    ----------
    points : dict
        C2, K1, M2, M1, h and K2 as 1-D arrays, one entry per point.
    settings : MapSettings
        The quantity's settings.
    out : dict
        One array per variable, filled in place.

    Returns
    -------
    None
    """
    for i in range(points["h"].size):
        run = simulate(_system(points, i), float(points["h"][i]), settings.duration,
                       dt=_step(settings), method=settings.method)  # fmt: skip
        out["bounces"][i] = count_bounces(run)


def bounces_cost(settings, damped):
    """Seconds per drop of a bounce count.

    Parameters
    ----------
    settings : MapSettings
        The quantity's settings.
    damped : bool
        Whether the grid has damping.

    Returns
    -------
    float
    """
    per_second = 2.7e-4 if get_solver(settings.method).can(TANGENT) else 1.3e-4
    return 1e-3 + per_second * settings.duration


def orbit_points(points, settings, out):
    """The period-1 orbit Newton finds from the drop's first touchdown, per point.

    Parameters
    ----------
    points : dict
        C2, K1, M2, M1, h and K2 as 1-D arrays, one entry per point.
    settings : MapSettings
        The quantity's settings.
    out : dict
        One array per variable, filled in place.

    Returns
    -------
    None
    """
    for i in range(points["h"].size):
        try:
            orbit = periodic_orbit(_system(points, i), float(points["h"][i]), 1)
        except ValueError:  # Newton did not converge from the drop's touchdown
            out["stability"][i] = 0
            continue
        out["stability"][i] = STABILITY.index(orbit.stability)
        out["trace"][i] = float(np.sum(orbit.multipliers).real)
        out["period"][i] = orbit.period
        out["lowest"][i] = orbit.lowest


def orbit_cost(settings, damped):
    """Seconds per point of one Newton solve.

    Parameters
    ----------
    settings : MapSettings
        The quantity's settings.
    damped : bool
        Whether the grid has damping.

    Returns
    -------
    float
    """
    return 3e-3  # one Newton solve of the touchdown map


def elliptic_points(points, settings, out):
    """Every period-1 orbit found from 13 starts per point, how many are elliptic,
    and whether the drop circles one.

    Parameters
    ----------
    points : dict
        C2, K1, M2, M1, h and K2 as 1-D arrays, one entry per point.
    settings : MapSettings
        The quantity's settings.
    out : dict
        One array per variable, filled in place.

    Returns
    -------
    None
    """
    for i in range(points["h"].size):
        system, h = _system(points, i), float(points["h"][i])
        orbits = find_orbits(system, h, (1,), seeds=4, max_steps=15, grid=True)
        traces = [float(np.sum(o.multipliers).real) for o in orbits]
        stable = [o for o in orbits if o.stability == "elliptic"]
        out["found"][i] = len(orbits)
        out["elliptic"][i] = len(stable)
        if traces:
            out["trace"][i] = min(traces, key=abs)
        out["circled"][i] = 0
        if stable:
            seq = touchdown_sequence(system, h, CIRCLE_TOUCHDOWNS)
            section = np.column_stack([seq[:, 0], seq[:, 2]])
            out["circled"][i] = any(circles_any(section, [(o.x[0], o.v[0])], [1]) for o in stable)


def elliptic_cost(settings, damped):
    """Seconds per point of the 13 Newton solves and the drop's touchdowns.

    Parameters
    ----------
    settings : MapSettings
        The quantity's settings.
    damped : bool
        Whether the grid has damping.

    Returns
    -------
    float
    """
    return 0.12  # 13 Newton solves, then 300 touchdowns of the drop where one is elliptic
