"""Whether a drop's touchdowns circle a point: the circling test of the orbits'
islands, every k-th touchdown or the drop's returns to a cut island."""

from __future__ import annotations

import numpy as np

from ._circling_kernel import turns

__all__ = ["circles", "circles_any", "island_returns", "ISLAND_LEAST"]

#: Share of a drop's touchdowns nearest an orbit's point that lie in its island
#: whatever the gaps among them (:func:`island_returns`).
ISLAND_LEAST = 0.05


def circles(section, centre, share: float = 0.9, smooth: float = 0.05) -> bool:
    """Whether touchdown points lie on a closed curve around a centre.

    Parameters
    ----------
    section : ndarray
        Shape (n, 2): successive ``(x1, v1)`` at touchdown.
    centre : array_like
        ``(x1, v1)`` of the orbit.
    share : float, optional
        Share of the steps that must turn the same way.
    smooth : float, optional
        Largest median jump of the radius between neighbours in angle,
        relative to the median radius: points on a curve, not a cloud.

    Returns
    -------
    bool
        True when at least ``share`` of the angular steps about the centre have
        one sign, they add up to at least one full turn, and the points ordered
        by angle trace a curve.
    """
    sec = np.asarray(section, dtype=float)
    c = np.asarray(centre, dtype=float)
    if not turns(sec, float(c[0]), float(c[1]), float(share)):
        return False  # the curve test below is the costly part: only when it matters
    d = sec - c
    scale = np.std(sec, axis=0)
    scale[scale == 0.0] = 1.0
    ang = np.unwrap(np.arctan2(d[:, 1] / scale[1], d[:, 0] / scale[0]))
    radius = np.hypot(d[:, 0] / scale[0], d[:, 1] / scale[1])
    order = np.argsort(np.mod(ang, 2 * np.pi))
    jump = np.median(np.abs(np.diff(radius[order]))) / np.median(radius)
    return bool(jump <= smooth)


def island_returns(section, centre) -> np.ndarray:
    """The touchdowns in the island round an orbit's point: the drop's first returns
    to it.

    Near an elliptic orbit whose flight passes close to the ground, the island is
    cut by the touchdowns' grazing line: from the part beyond it the foot touches
    down once more in that flight, and the drop comes back round the orbit a
    touchdown or two later than from the rest (at h = 0.2 m and 3045 N/m, 1148 of
    2002 touchdowns round the period-1 orbit, the others in two arcs near the
    section's edge, one to three of them between returns). The island's touchdowns
    are those nearer the centre (in units of the drop's spread) than the widest
    gap in their distances from it, the gap sought past the nearest
    ``ISLAND_LEAST`` of them.

    Parameters
    ----------
    section : ndarray
        Shape (n, 2): the drop's ``(x1, v1)`` at successive touchdowns.
    centre : array_like
        ``(x1, v1)`` of the orbit's point.

    Returns
    -------
    ndarray
        Shape (m, 2): those touchdowns in order, m < n (none when n is below 20).
    """
    sec = np.asarray(section, dtype=float)
    scale = np.std(sec, axis=0)
    scale[scale == 0.0] = 1.0
    r = np.hypot(*((sec - np.asarray(centre, dtype=float)) / scale).T)
    ordered = np.sort(r)
    first = max(int(ISLAND_LEAST * r.size), 10)
    if r.size < 2 * first:
        return sec[:0]
    # the widest gap as a ratio of distances: a gap between two rings, whatever their size
    ratio = ordered[first:] / np.maximum(ordered[first - 1 : -1], np.finfo(float).tiny)
    return sec[r < ordered[first + int(np.argmax(ratio))]]


def circles_any(section, centres, strides, returns: bool = True) -> bool:
    """Whether a drop circles one of an orbit's points: every ``k``-th touchdown,
    for some ``k`` in ``strides``, or the drop's returns to that point's island.

    A drop around an elliptic period-``p`` orbit visits its ``p`` islands in turn;
    every ``k``-th touchdown, ``k`` a multiple of ``p``, stays round one of them.
    Where the islands are cut by the grazing line the drop takes a touchdown or
    two more on some turns, and only its returns to the island circle it
    (:func:`island_returns`).

    Parameters
    ----------
    section : ndarray
        Shape (n, 2): the drop's ``(x1, v1)`` at successive touchdowns.
    centres : array_like
        Shape (m, 2): the orbit's ``(x1, v1)`` at its touchdowns.
    strides : iterable of int
        The ``k`` to try, each at least 1.
    returns : bool, optional
        Whether the returns to an island count too (False: the strides alone).

    Returns
    -------
    bool
        True when some ``section[i::k]`` (``i < k``) circles some centre, or (with
        ``returns``) the touchdowns in some centre's island do (:func:`circles`).
    """
    sec = np.asarray(section, dtype=float)
    pts = np.asarray(centres, dtype=float).reshape(-1, 2)
    if any(circles(sec[i::k], c) for k in strides for i in range(k) for c in pts):
        return True
    return returns and any(len(isl := island_returns(sec, c)) and circles(isl, c) for c in pts)
