"""Compiled tangent-vector kernel on the exact flow of the undamped two-DOF
system: the fast path of :func:`~bouncing.lyapunov` (maps and whole
sweeps). The tangent dynamics of a mode are the mode's own linear flow
without gravity, so the closed form of ``bouncing.solvers._exact_kernels``
carries the tangent vector too; without a foot damper the force is
continuous at contact and the saltation matrix is the identity."""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..solvers._exact_kernels import advance, coefficients, next_switch

__all__ = ["largest_exponent", "largest_exponents"]


@njit(cache=True)
def largest_exponent(M1, M2, K1, K2, g, h, duration, scale):
    """Largest Lyapunov exponent over ``duration`` and over its first half,
    the fraction of time in contact and the number of switches, for a drop
    from ``h``. The tangent norm weights positions by ``scale`` (1/s)."""
    v0 = -math.sqrt(2.0 * g * h)
    y1, y2, y3, y4 = 0.0, 0.0, v0, v0
    # tangent vector: along the release (a higher drop), unit length
    d1, d2, d3, d4 = 0.0, 0.0, -1.0 / math.sqrt(2.0), -1.0 / math.sqrt(2.0)
    ground = True
    cs = np.empty((2, 7))
    ct = np.empty((2, 7))
    t = 0.0
    half = 0.5 * duration
    logsum = 0.0
    log_half = math.nan
    t_contact = 0.0
    switches = 0
    while t < duration:
        wa, wb = coefficients(cs, ground, y1, y2, y3, y4, M1, M2, K1, K2, g)
        coefficients(ct, ground, d1, d2, d3, d4, M1, M2, K1, K2, 0.0)
        tau = next_switch(cs, wa, wb, ground, duration - t)
        step = duration - t if tau < 0.0 else tau
        if t < half and t + step >= half:
            e1, e2, e3, e4 = advance(ct, wa, wb, half - t)
            n = math.sqrt((scale * e1) ** 2 + (scale * e2) ** 2 + e3 * e3 + e4 * e4)
            log_half = logsum + math.log(n)
        y1, y2, y3, y4 = advance(cs, wa, wb, step)
        d1, d2, d3, d4 = advance(ct, wa, wb, step)
        n = math.sqrt((scale * d1) ** 2 + (scale * d2) ** 2 + d3 * d3 + d4 * d4)
        logsum += math.log(n)
        d1, d2, d3, d4 = d1 / n, d2 / n, d3 / n, d4 / n
        if ground:
            t_contact += step
        if tau < 0.0:
            break
        ground = not ground
        switches += 1
        t += step
    return logsum / duration, log_half / half, t_contact / duration, switches


@njit(cache=True, parallel=True)
def largest_exponents(M1, M2, K1, K2s, g, hs, duration, scales, out):
    """:func:`largest_exponent` for every (K2s[j], hs[j]); ``out`` rows:
    exponent over T, over T/2, contact fraction, switches."""
    for j in prange(K2s.shape[0]):
        lam, lam_half, frac, n = largest_exponent(M1, M2, K1, K2s[j], g, hs[j], duration, scales[j])
        out[j, 0] = lam
        out[j, 1] = lam_half
        out[j, 2] = frac
        out[j, 3] = n
