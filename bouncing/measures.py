"""The thesis's phase-plane measures: "sum of standard deviations" and "area".

The thesis (Section 3.2) takes the body phase plane (x1 against v1), and at
each point of the velocity axis within a band (``|v1| <= 1`` m/s at h = 0.2 m,
2 m/s at 0.5 and 1.0 m) the standard deviation of x1; these are summed over
the band. It also computes an "area" of the phase plane over the band. It
states neither the velocity spacing nor what the area is.

Definitions used here
---------------------
* **Velocity grid**: points ``c_k`` at the centres of cells of width
  ``spacing`` (default 0.01 m/s) covering the band.
* **Branches**: at a given v1 the trajectory passes on several branches: in
  flight and in ground mode, and with v1 rising or falling. Each pass of the
  trajectory through ``v1 = c_k`` is a *crossing*; its x1 is interpolated
  linearly between the two samples that bracket it, and it is filed under
  its branch (mode of the foot at the earlier sample, sign of the change of
  v1). Mixing branches would give a large standard deviation even for an
  exactly repeated orbit, whose two branches lie at different x1.
* **Sum of standard deviations** (m): over all grid points and branches with
  at least two crossings, the sum of the population standard deviation of
  the crossings' x1.
* **Area** (m^2/s): over the same cells, the sum of (max - min of x1) times
  ``spacing``: the area of the phase plane the spread of the branches covers.

A repeated orbit crosses each ``v1 = c_k`` at the same x1 on every pass, so
both measures vanish up to the integrator's drift; a chaotic orbit smears
the crossings and both grow. The book shows that the conclusions (where the
peaks and valleys lie in K2) do not hinge on the spacing or on the area's
definition.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ._validation import check_interval, check_positive
from .models import G, release_velocity
from .trajectory import Trajectory

__all__ = [
    "PhasePlaneMeasures",
    "phase_plane_measures",
    "thesis_band",
    "scaled_band",
    "velocity_grid",
    "section_measures",
    "SPACING",
]

#: Default spacing of the velocity grid in m/s.
SPACING = 0.01

_N_BRANCH = 4  # (flight, ground) x (v1 falling, v1 rising)


@dataclass(frozen=True)
class PhasePlaneMeasures:
    """Sum of standard deviations and area of a body phase plane.

    Attributes
    ----------
    sum_std : float
        Sum of standard deviations in m.
    area : float
        Area in m^2/s.
    """

    sum_std: float
    area: float
    band: tuple
    spacing: float


def thesis_band(h: float) -> tuple:
    """The thesis's v1 band for a dropping height.

    (-1, 1) m/s at 0.2 m, (-2, 2) m/s at 0.5 and 1.0 m. Other heights scale
    the band with the touchdown speed (:func:`scaled_band`).

    Parameters
    ----------
    h : float
        Dropping height in m.

    Returns
    -------
    tuple of float
        ``(low, high)`` in m/s.
    """
    h = check_positive("h", h)
    table = {0.2: 1.0, 0.5: 2.0, 1.0: 2.0}
    for key, half in table.items():
        if abs(h - key) < 1e-12:
            return (-half, half)
    return scaled_band(h)


def scaled_band(h: float) -> tuple:
    """A v1 band that scales with the touchdown speed (for maps over many heights).

    Parameters
    ----------
    h : float
        Dropping height in m.

    Returns
    -------
    tuple of float
        ``+-0.5 sqrt(2 g h)`` rounded to a multiple of 0.05 m/s, in m/s.
    """
    h = check_positive("h", h)
    half = max(1, round(0.5 * release_velocity(h, G) / 0.05)) * 0.05
    return (-half, half)


@njit(cache=True)
def section_measures(x, v, ground, lo, spacing, n_grid, split_branches=True):
    """Sum of std and area of x at the crossings of v = grid points (compiled).

    Parameters
    ----------
    x, v : ndarray
        Body displacement (m) and velocity (m/s) samples.
    ground : ndarray of bool
        Ground-mode flags.
    lo, spacing : float
        Lower end of the band and grid spacing in m/s.
    n_grid : int
        Number of grid cells.
    split_branches : bool, optional
        As for :func:`phase_plane_measures`.

    Returns
    -------
    tuple of float
        ``(sum_std, area)`` (see the module docstring).
    """
    n_cells = n_grid * _N_BRANCH
    count = np.zeros(n_cells, dtype=np.int64)
    mean = np.zeros(n_cells)
    m2 = np.zeros(n_cells)
    xmin = np.full(n_cells, np.inf)
    xmax = np.full(n_cells, -np.inf)
    for i in range(x.shape[0] - 1):
        v0 = v[i]
        v1 = v[i + 1]
        if v0 == v1:
            continue
        vlo = min(v0, v1)
        vhi = max(v0, v1)
        # grid points c_k = lo + (k + 0.5) * spacing with vlo < c_k <= vhi
        k0 = int(math.floor((vlo - lo) / spacing - 0.5)) + 1
        k1 = int(math.floor((vhi - lo) / spacing - 0.5))
        if k0 < 0:
            k0 = 0
        if k1 > n_grid - 1:
            k1 = n_grid - 1
        branch = ((2 if ground[i] else 0) + (1 if v1 > v0 else 0)) if split_branches else 0
        for k in range(k0 - 1, k1 + 2):  # re-check the ends against rounding
            if k < 0 or k >= n_grid:
                continue
            c = lo + (k + 0.5) * spacing
            if not (vlo < c <= vhi):
                continue
            s = (c - v0) / (v1 - v0)
            xc = x[i] + s * (x[i + 1] - x[i])
            cell = branch * n_grid + k
            count[cell] += 1
            delta = xc - mean[cell]
            mean[cell] += delta / count[cell]
            m2[cell] += delta * (xc - mean[cell])
            if xc < xmin[cell]:
                xmin[cell] = xc
            if xc > xmax[cell]:
                xmax[cell] = xc
    total_std = 0.0
    total_area = 0.0
    for cell in range(n_cells):
        if count[cell] >= 2:
            total_std += math.sqrt(m2[cell] / count[cell])
            total_area += (xmax[cell] - xmin[cell]) * spacing
    return total_std, total_area


def velocity_grid(band, spacing):
    """The velocity grid of the measures.

    Parameters
    ----------
    band : (float, float)
        The v1 band in m/s.
    spacing : float
        Grid spacing in m/s; must divide the band.

    Returns
    -------
    tuple
        ``(low, high, spacing, n_cells)``.
    """
    lo, hi = check_interval("band", band, "m/s")
    spacing = check_positive("spacing", spacing)
    n_grid = int(round((hi - lo) / spacing))
    if n_grid < 1 or abs(n_grid * spacing - (hi - lo)) > 1e-9 * (hi - lo):
        raise ValueError(
            f"spacing = {spacing!r} m/s must divide the band width {hi - lo!r} m/s "
            "into a whole number of cells"
        )
    return lo, hi, spacing, n_grid


def phase_plane_measures(
    traj: Trajectory, band=None, spacing=SPACING, split_branches=True
) -> PhasePlaneMeasures:
    """Sum of standard deviations and area of the body phase plane of ``traj``.

    Parameters
    ----------
    traj : Trajectory
        A two-DOF run (body x1, v1; the foot's contact flag gives the mode),
        or a one-DOF run (x, v and its contact flag).
    band : (float, float), optional
        v1 band in m/s; default :func:`thesis_band` of ``traj.h``.
    spacing : float, optional
        Velocity grid spacing in m/s; must divide the band.
    split_branches : bool, optional
        File crossings by branch (the default). False pools all crossings at
        a velocity, a literal reading of the thesis that scores even a
        repeated orbit high; kept to show why the branches must be split.

    Returns
    -------
    PhasePlaneMeasures
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(f"traj must be a bouncing.Trajectory, got {type(traj).__name__}")
    if band is None:
        if traj.h is None:
            raise ValueError("band must be given for a trajectory without a dropping height")
        band = thesis_band(traj.h)
    lo, hi, spacing, n_grid = velocity_grid(band, spacing)
    s, a = section_measures(
        np.ascontiguousarray(traj.x[:, 0]),
        np.ascontiguousarray(traj.v[:, 0]),
        traj.contact,
        lo,
        spacing,
        n_grid,
        bool(split_branches),
    )
    return PhasePlaneMeasures(sum_std=float(s), area=float(a), band=(lo, hi), spacing=spacing)
