"""Compiled exact flow of the undamped two-DOF system.

The fast path of the exact solver (:mod:`bouncing.solvers.exact`) and of the
tangent-vector Lyapunov kernel. Without a foot damper both modes are
undamped linear oscillators with constant forcing, so every coordinate of a
mode has the real closed form

    x_i(t) = P0 + P1 t + P2 t^2 + sum_k (A_ik cos w_k t + B_ik sin w_k t)

(flight: free fall of the centre of mass plus the leg oscillation; ground:
two normal modes about the static equilibrium). ``g = 0`` in
:func:`coefficients` gives the tangent flow. The ground-mode shapes are a
compiled copy of :func:`bouncing.modal.ground_mode_shapes`, shown equal bit
for bit by ``tests/test_modal.py``.

Switches (x2 = 0) are found by safe steps: with |x2''| <= a2 (from the
closed form), x2 cannot reach zero within the time where
``u + u' s - a2 s^2 / 2`` stays positive, so no crossing is skipped; the
bracketing step is then bisected to the last bit. Only elementwise scalar
arithmetic in a fixed order: results are bit-identical run to run and in a
batch of any size.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["MIN_GAP", "ground_shapes", "coefficients", "next_switch", "advance", "sample_run"]

#: Two switches closer than this (s) are not told apart (here and in the general
#: exact solver).
MIN_GAP = 1e-9


@njit(cache=True)
def ground_shapes(M1, M2, K1, K2):
    """Normal modes of ground mode: frequencies (rad/s), x2/x1 shape ratios
    and the static equilibrium."""
    s = M1 * (K1 + K2) + M2 * K1
    root = math.sqrt(s * s - 4.0 * M1 * M2 * K1 * K2)
    wa = math.sqrt((s - root) / (2.0 * M1 * M2))
    wb = math.sqrt((s + root) / (2.0 * M1 * M2))
    pa = (K1 - wa * wa * M1) / K1
    pb = (K1 - wb * wb * M1) / K1
    return wa, wb, pa, pb


@njit(cache=True)
def coefficients(c, ground, x1, x2, v1, v2, M1, M2, K1, K2, g):
    """Fill ``c`` (2 coordinates x 7: P0, P1, P2, A0, B0, A1, B1) and return
    the two frequencies for the mode started at (x1, x2, v1, v2). ``g = 0``
    gives the tangent flow."""
    if ground:
        wa, wb, pa, pb = ground_shapes(M1, M2, K1, K2)
        x2e = -g * (M1 + M2) / K2
        x1e = x2e - g * M1 / K1
        d1 = x1 - x1e
        d2 = x2 - x2e
        den = pb - pa
        aa = (pb * d1 - d2) / den
        ab = (d2 - pa * d1) / den
        va = (pb * v1 - v2) / den
        vb = (v2 - pa * v1) / den
        c[0, 0] = x1e
        c[1, 0] = x2e
        for i in range(2):
            c[i, 1] = 0.0
            c[i, 2] = 0.0
        c[0, 3] = aa
        c[0, 4] = va / wa
        c[0, 5] = ab
        c[0, 6] = vb / wb
        c[1, 3] = pa * aa
        c[1, 4] = pa * va / wa
        c[1, 5] = pb * ab
        c[1, 6] = pb * vb / wb
        return wa, wb
    m = M1 + M2
    xc = (M1 * x1 + M2 * x2) / m
    vc = (M1 * v1 + M2 * v2) / m
    w = math.sqrt(K1 * m / (M1 * M2))
    r0 = x1 - x2
    u0 = v1 - v2
    a = M2 / m
    b = M1 / m
    for i in range(2):
        c[i, 0] = xc
        c[i, 1] = vc
        c[i, 2] = -0.5 * g
        c[i, 5] = 0.0
        c[i, 6] = 0.0
    c[0, 3] = a * r0
    c[0, 4] = a * u0 / w
    c[1, 3] = -b * r0
    c[1, 4] = -b * u0 / w
    return w, 0.0


@njit(cache=True, inline="always")
def _at(c, i, wa, wb, t):
    """Coordinate i and its velocity at time t of a mode."""
    ca, sa = math.cos(wa * t), math.sin(wa * t)
    cb, sb = math.cos(wb * t), math.sin(wb * t)
    x = c[i, 0] + c[i, 1] * t + c[i, 2] * t * t + (c[i, 3] * ca + c[i, 4] * sa)
    x = x + (c[i, 5] * cb + c[i, 6] * sb)
    v = c[i, 1] + 2.0 * c[i, 2] * t + wa * (c[i, 4] * ca - c[i, 3] * sa)
    v = v + wb * (c[i, 6] * cb - c[i, 5] * sb)
    return x, v


@njit(cache=True)
def _curvature(c, wa, wb):
    """Bound on |x2''| over all time of a mode (undamped: constant)."""
    return (
        abs(2.0 * c[1, 2])
        + math.hypot(c[1, 3], c[1, 4]) * wa * wa
        + math.hypot(c[1, 5], c[1, 6]) * wb * wb
    )


@njit(cache=True, inline="always")
def _wrong(x2, ground):
    """On the other mode's side (ground mode is x2 <= 0)."""
    return x2 > 0.0 if ground else x2 <= 0.0


@njit(cache=True)
def next_switch(c, wa, wb, ground, horizon):
    """First time in (0, horizon] on the other mode's side, or -1.0."""
    a2 = _curvature(c, wa, wb)
    sign = -1.0 if ground else 1.0
    t = 0.0
    while True:
        x, v = _at(c, 1, wa, wb, t)
        u = sign * x
        up = sign * v
        if u < 0.0:
            u = 0.0
        if a2 > 0.0:
            safe = (up + math.sqrt(up * up + 2.0 * a2 * u)) / a2
        elif up < 0.0:
            safe = u / -up
        else:
            safe = horizon
        step = max(safe, MIN_GAP)
        tn = min(t + step, horizon)
        xn, _ = _at(c, 1, wa, wb, tn)
        if _wrong(xn, ground):
            lo, hi = t, tn
            for _ in range(200):  # bisect to adjacent floats
                mid = 0.5 * (lo + hi)
                if mid <= lo or mid >= hi:
                    break
                xm, _ = _at(c, 1, wa, wb, mid)
                if _wrong(xm, ground):
                    hi = mid
                else:
                    lo = mid
            return hi
        if tn >= horizon:
            return -1.0
        t = tn


@njit(cache=True)
def advance(c, wa, wb, t):
    x1, v1 = _at(c, 0, wa, wb, t)
    x2, v2 = _at(c, 1, wa, wb, t)
    return x1, x2, v1, v2


@njit(cache=True, nogil=True)  # nogil: drops run on threads (bouncing._parallel)
def sample_run(M1, M2, K1, K2, g, y0, dt, states, event_t, event_y):
    """Exact run from ``y0`` sampled every ``dt`` into ``states`` (n + 1, 4);
    switch times and states go to ``event_t`` / ``event_y``. Returns the
    number of switches, or -1 when more than ``event_t.size`` happened (the
    caller retries with room for more)."""
    n = states.shape[0] - 1
    t_end = n * dt
    y1, y2, y3, y4 = y0[0], y0[1], y0[2], y0[3]
    ground = y2 <= 0.0
    cs = np.empty((2, 7))
    t = 0.0
    filled = 0
    n_events = 0
    while True:
        wa, wb = coefficients(cs, ground, y1, y2, y3, y4, M1, M2, K1, K2, g)
        tau = next_switch(cs, wa, wb, ground, t_end - t)
        end = t_end if tau < 0.0 else t + tau
        # samples before the switch belong to this mode (the last one: to the end)
        while filled <= n and (tau < 0.0 or filled * dt < end):
            x1, x2, v1, v2 = advance(cs, wa, wb, filled * dt - t)
            states[filled, 0] = x1
            states[filled, 1] = x2
            states[filled, 2] = v1
            states[filled, 3] = v2
            filled += 1
        if tau < 0.0:
            return n_events
        if n_events >= event_t.shape[0]:
            return -1
        y1, y2, y3, y4 = advance(cs, wa, wb, tau)
        t = end
        event_t[n_events] = t
        event_y[n_events, 0] = y1
        event_y[n_events, 1] = y2
        event_y[n_events, 2] = y3
        event_y[n_events, 3] = y4
        n_events += 1
        ground = not ground
