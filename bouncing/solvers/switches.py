"""Switch times of the general exact solver, to machine precision.

A switch happens where the contact function

    e = x_c                              (linear contact law, or no damping)
    e = max(x_c, x_c + (C / K) v_c)      (no-tension law with a damper)

changes sign (ground mode is e <= 0; x_c is the contact coordinate, x or
x2). Switch times are found by scanning the closed form on a fine grid and
bisecting to machine precision. No double crossing is missed: between two
scan points where e keeps its sign, e cannot reach zero when the scan
points lie farther from zero than ``a_max * delta**2 / 8``, with ``a_max`` a
bound on ``|e''|`` over the interval taken from the closed form; otherwise the
segment is refined. (The undamped two-DOF system's compiled path has its
own safe-step search in ``_exact_kernels``; the tests show both find the
same switches.)
"""

from __future__ import annotations

import numpy as np

from ..modal import fastest_rate
from ._exact_kernels import MIN_GAP

__all__ = ["contact_parts", "scan_spacing", "next_switch"]

_EPS = np.finfo(float).eps


def contact_parts(system):
    """The contact spring of a system and whether its law clips.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    tuple
        ``(stiffness, damping, clip)``: N/m, N s/m, and True for the
        no-tension law with a damper.
    """
    k, c = system.contact_spring
    return k, c, system.contact_law == "no-tension" and c > 0.0


def scan_spacing(system) -> float:
    """Spacing of the switch scan.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    float
        A quarter of 1/omega of the fastest mode, in s; refinement near zeros
        of the contact function does the rest.
    """
    return 0.25 / fastest_rate(system)


def _ef(flow, taus, k, c, clip):
    """Contact function along a flow at times ``taus``: ground mode is <= 0
    (the same condition as ``system.in_contact``)."""
    xc, vc = flow.contact_rows(taus)
    if not clip:
        return xc
    return np.maximum(xc, xc + (c / k) * vc)


def next_switch(flow, horizon, k, c, clip, scan):
    """First time at which the contact function leaves the current mode.

    Parameters
    ----------
    flow : ModeFlow
        The current mode's flow.
    horizon : float
        Latest time searched, in s from the start of ``flow``.
    k, c, clip
        The contact spring, as :func:`contact_parts` returns it.
    scan : float
        Scan spacing in s (:func:`scan_spacing`).

    Returns
    -------
    float or None
        The switch time in (0, horizon], or None when there is none.
    """
    ground = flow.ground
    a2 = flow.curvature_bound(horizon, 2)
    a3 = flow.curvature_bound(horizon, 3) if clip else 0.0
    bound = a2 + (c / k) * a3 if clip else a2  # bounds |f''| of both parts

    def wrong(vals):  # on the other mode's side
        return vals > 0.0 if ground else vals <= 0.0

    def safe(lo_v, hi_v, width):
        """Segments proven free of a crossing (arrays or scalars)."""
        margin = bound * width * width / 8.0
        if ground:
            return np.maximum(lo_v, hi_v) + margin < 0.0
        return np.minimum(lo_v, hi_v) - margin > 0.0

    # a short first step, proven on the right side from the initial slope of
    # x_c; two switches closer than MIN_GAP are not resolved
    e0 = _ef(flow, [0.0], k, c, clip)[0]
    slope = abs(float(flow.contact_rows([0.0])[1][0]))
    start = 0.0
    if abs(e0) < 1e-9:
        start = min(scan, slope / bound) if (bound > 0.0 and slope > 0.0) else 0.0
        start = max(start, MIN_GAP)
    t0 = start
    while t0 < horizon:
        n = 256
        taus = t0 + scan * np.arange(n + 1)
        if taus[-1] >= horizon:  # the last chunk ends exactly at the horizon
            taus = np.append(taus[taus < horizon], horizon)
        vals = _ef(flow, taus, k, c, clip)
        bad = np.flatnonzero(wrong(vals))
        first_bad = bad[0] if bad.size else None
        stop = first_bad if first_bad is not None else vals.size - 1
        # segments before the first sign change must be proven free of crossings
        ok = safe(vals[:stop], vals[1 : stop + 1], np.diff(taus[: stop + 1]))
        for j in np.flatnonzero(~ok):
            found = _refine(flow, taus[j], taus[j + 1], k, c, clip, wrong, safe, 0)
            if found is not None:
                return _bisect(flow, found[0], found[1], k, c, clip, wrong)
        if first_bad is not None:
            if first_bad == 0:
                return _bisect(flow, 0.0, taus[0], k, c, clip, wrong) if taus[0] > 0 else 0.0
            return _bisect(flow, taus[first_bad - 1], taus[first_bad], k, c, clip, wrong)
        t0 = taus[-1]
        if taus[-1] >= horizon:
            break
    return None


def _refine(flow, a, b, k, c, clip, wrong, safe, depth):
    """Search [a, b] for a point on the wrong side; return a bracket or None."""
    taus = np.linspace(a, b, 9)
    vals = _ef(flow, taus, k, c, clip)
    bad = np.flatnonzero(wrong(vals))
    if bad.size:
        i = bad[0]
        return (taus[i - 1], taus[i]) if i > 0 else (a, taus[0])
    if depth >= 30:
        return None  # a grazing contact closer than the refinement resolves
    ok = safe(vals[:-1], vals[1:], np.diff(taus))
    for j in np.flatnonzero(~ok):
        found = _refine(flow, taus[j], taus[j + 1], k, c, clip, wrong, safe, depth + 1)
        if found is not None:
            return found
    return None


def _bisect(flow, a, b, k, c, clip, wrong):
    """Locate the switch in [a, b] (a on the right side, b on the wrong one)
    to machine precision: one 64-section, then Brent's method on the closed
    form; return the first time found on the wrong side."""
    taus = np.linspace(a, b, 65)
    bad = np.flatnonzero(wrong(_ef(flow, taus, k, c, clip)))
    i = bad[0] if bad.size else 64
    if i == 0:
        return a
    a, b = taus[i - 1], taus[i]

    ratio = c / k

    def f(tau):
        xc, vc = flow.contact_at(float(tau))
        return max(xc, xc + ratio * vc) if clip else xc

    fa, fb = f(a), f(b)
    if fa == 0.0 or fb == 0.0 or np.sign(fa) == np.sign(fb):
        root = b  # touching zero: the wrong-side end is the switch
    else:
        # imported here: scipy.optimize takes about 1 s to import, and the RK4
        # commands (sweep, lyapunov --method rk4) load this module without a switch search
        from scipy.optimize import brentq  # noqa: PLC0415

        root = brentq(f, a, b, xtol=1e-16, rtol=4.0 * _EPS, maxiter=200)
    # step to the first float on the wrong side (at most a few ulps away)
    for _ in range(64):
        if wrong(f(root)) or root >= b:
            return min(root, b)
        root = np.nextafter(root, np.inf)
    return b
