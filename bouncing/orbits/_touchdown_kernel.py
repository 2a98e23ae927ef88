"""Compiled touchdown map of the undamped two-DOF system.

The fast path of :func:`bouncing.orbits.touchdown.touchdown_map`, built on the
exact solver's compiled closed form (:mod:`bouncing.solvers._exact_kernels`):
the same switch search and the same real closed form of each mode as the
compiled exact drops. The Jacobian has the general path's pieces: each mode's
state-transition matrix is its tangent flow (the closed form with ``g = 0``)
started from the unit vectors, the lift-off saltation matrix, and the
projection onto the section along the arriving flow. Products are written out
in a fixed order (no BLAS), so results are bit-identical run to run.
``tests/test_orbits.py`` checks it against the general path.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..solvers._exact_kernels import advance, coefficients, next_switch

__all__ = ["touchdown_step", "touchdown_steps"]

#: Points of the ground phase at which the foot's lowest point is taken (as the
#: general path does).
LOWEST_SAMPLES = 64
#: A state farther than this from the section (m) is not at a touchdown (as the
#: general path checks).
ON_SECTION = 1e-9


@njit(cache=True)
def _transition(out, ground, M1, M2, K1, K2, t):
    """State-transition matrix of one mode over ``t``: its tangent flow from each unit vector."""
    c = np.empty((2, 7))
    e = np.zeros(4)
    for j in range(4):
        e[:] = 0.0
        e[j] = 1.0
        wa, wb = coefficients(c, ground, e[0], e[1], e[2], e[3], M1, M2, K1, K2, 0.0)
        x1, x2, v1, v2 = advance(c, wa, wb, t)
        out[0, j] = x1
        out[1, j] = x2
        out[2, j] = v1
        out[3, j] = v2


@njit(cache=True)
def _matmul(a, b):
    """``a @ b`` for 4 x 4 matrices, summed in a fixed order."""
    out = np.empty((4, 4))
    for i in range(4):
        for j in range(4):
            acc = 0.0
            for k in range(4):
                acc += a[i, k] * b[k, j]
            out[i, j] = acc
    return out


@njit(cache=True)
def _field(ground, y, M1, M2, K1, K2, g):
    """The mode's vector field at ``y``."""
    leg = K1 * (y[0] - y[1])
    foot = K2 * y[1] if ground else 0.0
    return np.array([y[2], y[3], -leg / M1 - g, (leg - foot) / M2 - g])


@njit(cache=True)
def touchdown_step(M1, M2, K1, K2, g, y, horizon, state, jacobian):
    """One touchdown map from ``y`` (x2 = 0, v2 < 0) into ``state`` and
    ``jacobian``; returns ``(ground_time, flight_time, lowest, status)`` with
    status 0, or 1 when the foot does not lift off within ``horizon`` s,
    2 when it does not touch down."""
    c = np.empty((2, 7))
    wa, wb = coefficients(c, True, y[0], y[1], y[2], y[3], M1, M2, K1, K2, g)
    t_g = next_switch(c, wa, wb, True, horizon)
    if t_g < 0.0:
        return 0.0, 0.0, 0.0, 1
    lowest = np.inf
    for i in range(LOWEST_SAMPLES):
        tau = t_g * i / (LOWEST_SAMPLES - 1)
        x1, x2, v1, v2 = advance(c, wa, wb, tau)
        lowest = min(lowest, x2)
    y_l = np.array(advance(c, wa, wb, t_g))
    wa, wb = coefficients(c, False, y_l[0], y_l[1], y_l[2], y_l[3], M1, M2, K1, K2, g)
    t_f = next_switch(c, wa, wb, False, horizon)
    if t_f < 0.0:
        return t_g, 0.0, lowest, 2
    x1, x2, v1, v2 = advance(c, wa, wb, t_f)
    state[0], state[1], state[2], state[3] = x1, x2, v1, v2
    # ground flow, the lift-off saltation (switch function x2), the flight flow
    phi_g = np.empty((4, 4))
    phi_f = np.empty((4, 4))
    _transition(phi_g, True, M1, M2, K1, K2, t_g)
    _transition(phi_f, False, M1, M2, K1, K2, t_f)
    f_minus = _field(True, y_l, M1, M2, K1, K2, g)
    f_plus = _field(False, y_l, M1, M2, K1, K2, g)
    salt = np.zeros((4, 4))
    for i in range(4):
        salt[i, i] = 1.0
        salt[i, 1] += (f_plus[i] - f_minus[i]) / f_minus[1]
    phi = _matmul(phi_f, _matmul(salt, phi_g))
    # the next touchdown: project along the arriving (flight) flow
    f_t = _field(False, state, M1, M2, K1, K2, g)
    proj = np.zeros((4, 4))
    for i in range(4):
        proj[i, i] = 1.0
        proj[i, 1] -= f_t[i] / f_t[1]
    jacobian[:, :] = _matmul(proj, phi)
    return t_g, t_f, lowest, 0


@njit(cache=True)
def touchdown_steps(M1, M2, K1, K2, g, y, k, horizon, state, jacobian):
    """``k`` touchdown maps from ``y``: the last state into ``state`` and the
    product of the ``k`` Jacobians (the latest on the left) into ``jacobian``, as
    ``k`` calls of :func:`touchdown_step` with the contact coordinate set to 0 at
    each touchdown; returns ``(time, lowest, status)``: the total time, the foot's
    lowest point, and status 0, or that of the step that failed (3: its start is
    not on the section), whose start is then left in ``state``."""
    cur = y.copy()
    jac = np.zeros((4, 4))
    for i in range(4):
        jac[i, i] = 1.0
    step_state = np.empty(4)
    step_jac = np.empty((4, 4))
    time, lowest = 0.0, np.inf
    for _ in range(k):
        finite = np.isfinite(cur[0]) and np.isfinite(cur[2]) and np.isfinite(cur[3])
        if not finite or abs(cur[1]) > ON_SECTION or cur[3] >= 0.0:
            state[:] = cur
            return time, lowest, 3
        cur[1] = 0.0
        t_g, t_f, low, status = touchdown_step(
            M1, M2, K1, K2, g, cur, horizon, step_state, step_jac
        )
        if status:
            state[:] = cur
            return time, lowest, status
        jac = _matmul(step_jac, jac)
        time += t_g + t_f
        lowest = min(lowest, low)
        cur[:] = step_state
    state[:] = cur
    jacobian[:, :] = jac
    return time, lowest, 0
