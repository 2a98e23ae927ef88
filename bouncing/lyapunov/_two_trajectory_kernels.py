"""Compiled two-trajectory (Benettin) kernels: a reference run and a run
displaced by ``d0`` advanced side by side with the RK4 kernels of
``bouncing.solvers._rk4_kernels``, the second pulled back to ``d0`` after
every chunk. Elementwise arithmetic only, so a batch gives the same bits as
single runs."""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..solvers._rk4_kernels import rk4_state, rk4_two_dof_lanes

__all__ = ["two_trajectory_logs", "two_trajectory_lanes", "two_trajectory_batch"]

#: Two-DOF drops stepped in lockstep per thread (each with its displaced run):
#: 4 independent RK4 runs keep the processor busy while each waits on its divisions.
LANE_DROPS = 2


@njit(cache=True)
def two_trajectory_logs(dof, p, y0, d0, dt, steps, per_stage, no_tension, logs):
    """Two-trajectory (Benettin) separation logs: ``logs[k]`` = ln(d / d0)
    after chunk k of ``steps`` RK4 steps, the second run pulled back to ``d0``
    along the separation after each chunk. It starts displaced by ``d0``
    along the release (a higher drop, same contact point)."""
    n = 2 * dof
    ref = y0.copy()
    other = y0.copy()
    for i in range(dof, n):
        other[i] = y0[i] + d0 * (-1.0 / np.sqrt(dof))
    sep = np.empty(n)
    buf = np.empty((2, 4))
    for k in range(logs.shape[0]):
        rk4_state(dof, p, ref, dt, steps, per_stage, no_tension, buf)
        rk4_state(dof, p, other, dt, steps, per_stage, no_tension, buf)
        d2 = 0.0
        for i in range(n):
            sep[i] = other[i] - ref[i]
            d2 += sep[i] * sep[i]
        d = np.sqrt(d2)
        if d == 0.0:
            logs[k:] = np.nan  # the runs coincided: reported by the caller
            return
        logs[k] = np.log(d / d0)
        for i in range(n):
            other[i] = ref[i] + sep[i] * (d0 / d)


@njit(cache=True)
def two_trajectory_lanes(params, v0s, d0, dt, steps, per_stage, no_tension, logs):
    """:func:`two_trajectory_logs` of several two-DOF drops at once (rows of
    ``params``, released at ``v0s``): every reference run and displaced run is a
    row of one :func:`~bouncing.solvers._rk4_kernels.rk4_two_dof_lanes` call, and
    each drop's separation and pull-back is computed as in the single-drop kernel,
    so each row of ``logs`` has its bits."""
    m = params.shape[0]
    lanes = np.empty((2 * m, 6))
    states = np.zeros((2 * m, 4))
    for j in range(m):
        lanes[2 * j] = params[j]
        lanes[2 * j + 1] = params[j]
        for i in range(2, 4):
            states[2 * j, i] = v0s[j]
            states[2 * j + 1, i] = v0s[j] + d0 * (-1.0 / np.sqrt(2))
    alive = np.ones(m, dtype=np.bool_)
    sep = np.empty(4)
    for k in range(logs.shape[1]):
        rk4_two_dof_lanes(lanes, states, dt, steps, per_stage, no_tension)
        for j in range(m):
            if not alive[j]:
                continue
            ref = states[2 * j]
            other = states[2 * j + 1]
            d2 = 0.0
            for i in range(4):
                sep[i] = other[i] - ref[i]
                d2 += sep[i] * sep[i]
            d = np.sqrt(d2)
            if d == 0.0:
                logs[j, k:] = np.nan  # the runs coincided: reported by the caller
                alive[j] = False
                continue
            logs[j, k] = np.log(d / d0)
            for i in range(4):
                other[i] = ref[i] + sep[i] * (d0 / d)


@njit(cache=True, parallel=True)
def two_trajectory_batch(dof, params, v0s, d0, dt, steps, per_stage, no_tension, logs):
    """:func:`two_trajectory_logs` for many systems of ``dof`` degrees of
    freedom (rows of ``params``) released at speeds ``v0s``; ``logs`` has one
    row per system. Two-DOF drops go LANE_DROPS at a time through
    :func:`two_trajectory_lanes`."""
    n = params.shape[0]
    if dof == 2:
        for g in prange((n + LANE_DROPS - 1) // LANE_DROPS):
            lo = g * LANE_DROPS
            hi = min(lo + LANE_DROPS, n)
            two_trajectory_lanes(
                params[lo:hi], v0s[lo:hi], d0, dt, steps, per_stage, no_tension, logs[lo:hi]
            )
        return
    for j in prange(n):
        y0 = np.empty(2 * dof)
        for i in range(dof):
            y0[i] = 0.0
            y0[dof + i] = v0s[j]
        two_trajectory_logs(dof, params[j], y0, d0, dt, steps, per_stage, no_tension, logs[j])
