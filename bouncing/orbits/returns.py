"""Where a drop comes back: the strides at which its touchdowns return close to
where they were, the periods worth a Newton search for the island it circles."""

from __future__ import annotations

import numpy as np

from .._validation import check_array
from .search import island_orbit

__all__ = ["return_distances", "return_strides", "long_island_orbit", "LONGEST_STRIDE", "NEAR"]

#: The longest stride tried (touchdowns).
LONGEST_STRIDE = 60
#: A stride returns when the median distance between touchdowns that far apart is
#: below this share of the touchdowns' spread.
NEAR = 0.25


def return_distances(section, longest: int = LONGEST_STRIDE) -> np.ndarray:
    """The median distance between touchdowns ``k`` apart, for k = 1..``longest``.

    Each coordinate is measured in units of its standard deviation over the
    touchdowns, so the distance is that of points spread over about 1.

    Parameters
    ----------
    section : array_like
        Shape (n, 2): the drop's ``(x1, v1)`` at successive touchdowns, n > ``longest``.
    longest : int, optional
        The longest stride, at least 1.

    Returns
    -------
    ndarray
        Shape (longest,): entry ``k - 1`` is the median over i of
        ``|section[i + k] - section[i]|`` in the scaled coordinates.
    """
    if isinstance(longest, bool) or not isinstance(longest, (int, np.integer)) or longest < 1:
        raise ValueError(f"longest must be an integer >= 1, got {longest!r}")
    sec = check_array("section", section, ndim=2)
    if sec.shape[1] != 2 or sec.shape[0] <= longest:
        raise ValueError(
            f"section must be (x1, v1) rows, more than longest = {longest} of them, "
            f"got shape {sec.shape}"
        )
    scale = np.std(sec, axis=0)
    scale[scale == 0.0] = 1.0
    q = sec / scale
    return np.array([np.median(np.hypot(*(q[k:] - q[:-k]).T)) for k in range(1, longest + 1)])


def return_strides(section, longest: int = LONGEST_STRIDE, near: float = NEAR, most: int = 4):
    """The strides at which a drop's touchdowns return: those whose
    :func:`return_distances` entry is below ``near``, closest first.

    A drop round an elliptic period-k orbit, or on a chain of k islands, comes
    back near where it was every k touchdowns (and every multiple of k); a
    chaotic drop spreads over its region and comes back at no stride.

    Parameters
    ----------
    section : array_like
        As for :func:`return_distances`.
    longest : int, optional
        The longest stride tried.
    near : float, optional
        The largest scaled median distance that counts as a return (> 0).
    most : int, optional
        At most this many strides are returned (>= 1).

    Returns
    -------
    list of int
        The strides, closest return first; empty when there is none.
    """
    if not near > 0.0:
        raise ValueError(f"near must be > 0, got {near!r}")
    if isinstance(most, bool) or not isinstance(most, (int, np.integer)) or most < 1:
        raise ValueError(f"most must be an integer >= 1, got {most!r}")
    d = return_distances(section, longest)
    order = np.argsort(d, kind="stable")
    return [int(k) + 1 for k in order if d[k] < near][:most]


def long_island_orbit(system, h, section, longest: int = LONGEST_STRIDE, near: float = NEAR):
    """The elliptic orbit whose island a drop circles, searched at the strides where
    the drop returns (:func:`return_strides`), up to ``longest`` touchdowns.

    For each stride k, closest return first, Newton starts from the island
    centres of :func:`bouncing.orbits.search.island_orbit` with period k.

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system (the drop's).
    h : float
        Dropping height in m (fixes the energy).
    section : array_like
        As for :func:`return_distances`.
    longest, near : optional
        As for :func:`return_strides`.

    Returns
    -------
    tuple
        ``(orbit, stride)``: the orbit at its minimal period (PeriodicOrbit) and the
        stride at which the drop circles it, or ``(None, 0)``.
    """
    sec = check_array("section", section, ndim=2)
    for k in return_strides(sec, longest, near):
        orbit = island_orbit(system, h, sec, [k])
        if orbit is not None:
            return orbit, k
    return None, 0
