"""Fixed-step fourth-order Runge-Kutta kernels (compiled with numba).

Only scalar, elementwise arithmetic happens inside the loops: no BLAS calls
and no reductions, so a given input produces bit-identical output on every
run and every machine (numba is used without ``fastmath``, so the compiler may
not contract or reorder floating-point operations).

Mode selection inside a step (``per_stage``):

* ``True`` ("stage"): the right-hand side tests the contact condition at
  every one of the four stage evaluations, as a derivative subroutine with an
  ``if x2 <= 0`` does;
* ``False`` ("step"): the mode is chosen once per step from the state at the
  start of the step and kept for all four stages.

Contact law (``no_tension``): in ground mode the ground pushes on the contact
spring's end with ``N = -(K x + C v)``. With ``no_tension`` False ("linear")
that force acts whatever its sign, so the damper may pull the foot down;
with ``no_tension`` True it is clipped at zero, so the ground only pushes.

``save_every``: samples are written every ``save_every`` steps (1: every
step), so very fine steps can be compared on a coarse grid without storing
every step.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["rk4_one_dof", "rk4_two_dof", "rk4_two_dof_lanes", "rk4_state"]


@njit(cache=True, inline="always")
def _ground_force(x, v, K, C, no_tension):
    """Force of the ground on the contact spring's end (positive upwards)."""
    f = -(K * x + C * v)
    if no_tension and f < 0.0:
        return 0.0
    return f


@njit(cache=True, inline="always")
def _accel_one_dof(x, v, ground, M, K, C, g, no_tension):
    if ground:
        return -g + _ground_force(x, v, K, C, no_tension) / M
    return -g


@njit(cache=True)
def rk4_one_dof(M, K, C, g, x0, v0, dt, n_steps, per_stage, no_tension=False, save_every=1):
    """Integrate the one-DOF system; return ``(x, v)`` at the n_steps // save_every + 1
    samples."""
    n_out = n_steps // save_every + 1
    x = np.empty(n_out)
    v = np.empty(n_out)
    x[0] = x0
    v[0] = v0
    xi = x0
    vi = v0
    half = 0.5 * dt
    sixth = dt / 6.0
    for i in range(n_steps):
        mode = xi <= 0.0
        k1x = vi
        k1v = _accel_one_dof(xi, vi, mode, M, K, C, g, no_tension)
        xs = xi + half * k1x
        vs = vi + half * k1v
        if per_stage:
            mode = xs <= 0.0
        k2x = vs
        k2v = _accel_one_dof(xs, vs, mode, M, K, C, g, no_tension)
        xs = xi + half * k2x
        vs = vi + half * k2v
        if per_stage:
            mode = xs <= 0.0
        k3x = vs
        k3v = _accel_one_dof(xs, vs, mode, M, K, C, g, no_tension)
        xs = xi + dt * k3x
        vs = vi + dt * k3v
        if per_stage:
            mode = xs <= 0.0
        k4x = vs
        k4v = _accel_one_dof(xs, vs, mode, M, K, C, g, no_tension)
        xi = xi + sixth * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
        vi = vi + sixth * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        if (i + 1) % save_every == 0:
            j = (i + 1) // save_every
            x[j] = xi
            v[j] = vi
    return x, v


@njit(cache=True, inline="always")
def _accel_two_dof(x1, x2, v2, ground, M1, M2, K1, K2, C2, g, no_tension, select=False):
    leg = K1 * (x1 - x2)  # leg spring force, positive when the leg is stretched
    a1 = -g - leg / M1
    if select:  # the mode picks the numerator, with no branch: the same bits, and a
        # loop over drops compiles to vector instructions (a branch is faster alone)
        pushed = leg + _ground_force(x2, v2, K2, C2, no_tension)
        return a1, -g + (pushed if ground else leg) / M2
    if ground:
        a2 = -g + (leg + _ground_force(x2, v2, K2, C2, no_tension)) / M2
    else:
        a2 = -g + leg / M2
    return a1, a2


@njit(cache=True, inline="always")
def _step_two_dof(
    x1, x2, v1, v2, M1, M2, K1, K2, C2, g, dt, half, sixth, per_stage, no_tension, select=False
):
    """One RK4 step of the two-DOF system; the one definition of its arithmetic
    (``select``: the mode chosen without a branch, for loops over drops)."""
    mode = x2 <= 0.0
    k1x1 = v1
    k1x2 = v2
    k1v1, k1v2 = _accel_two_dof(x1, x2, v2, mode, M1, M2, K1, K2, C2, g, no_tension, select)

    s1 = x1 + half * k1x1
    s2 = x2 + half * k1x2
    u1 = v1 + half * k1v1
    u2 = v2 + half * k1v2
    if per_stage:
        mode = s2 <= 0.0
    k2x1 = u1
    k2x2 = u2
    k2v1, k2v2 = _accel_two_dof(s1, s2, u2, mode, M1, M2, K1, K2, C2, g, no_tension, select)

    s1 = x1 + half * k2x1
    s2 = x2 + half * k2x2
    u1 = v1 + half * k2v1
    u2 = v2 + half * k2v2
    if per_stage:
        mode = s2 <= 0.0
    k3x1 = u1
    k3x2 = u2
    k3v1, k3v2 = _accel_two_dof(s1, s2, u2, mode, M1, M2, K1, K2, C2, g, no_tension, select)

    s1 = x1 + dt * k3x1
    s2 = x2 + dt * k3x2
    u1 = v1 + dt * k3v1
    u2 = v2 + dt * k3v2
    if per_stage:
        mode = s2 <= 0.0
    k4x1 = u1
    k4x2 = u2
    k4v1, k4v2 = _accel_two_dof(s1, s2, u2, mode, M1, M2, K1, K2, C2, g, no_tension, select)

    x1 = x1 + sixth * (k1x1 + 2.0 * k2x1 + 2.0 * k3x1 + k4x1)
    x2 = x2 + sixth * (k1x2 + 2.0 * k2x2 + 2.0 * k3x2 + k4x2)
    v1 = v1 + sixth * (k1v1 + 2.0 * k2v1 + 2.0 * k3v1 + k4v1)
    v2 = v2 + sixth * (k1v2 + 2.0 * k2v2 + 2.0 * k3v2 + k4v2)
    return x1, x2, v1, v2


@njit(cache=True)
def rk4_two_dof_into(
    out, M1, M2, K1, K2, C2, g, x10, x20, v10, v20, dt, n_steps, per_stage, no_tension, save_every
):
    """RK4 for one two-DOF trajectory, writing every ``save_every``-th sample
    into ``out`` (n_steps // save_every + 1, 4)."""
    x1 = x10
    x2 = x20
    v1 = v10
    v2 = v20
    out[0, 0] = x1
    out[0, 1] = x2
    out[0, 2] = v1
    out[0, 3] = v2
    half = 0.5 * dt
    sixth = dt / 6.0
    countdown = save_every  # steps to the next sample (a counter, not an integer division)
    j = 0
    for _ in range(n_steps):
        x1, x2, v1, v2 = _step_two_dof(
            x1, x2, v1, v2, M1, M2, K1, K2, C2, g, dt, half, sixth, per_stage, no_tension
        )
        countdown -= 1
        if countdown == 0:
            countdown = save_every
            j += 1
            out[j, 0] = x1
            out[j, 1] = x2
            out[j, 2] = v1
            out[j, 3] = v2


@njit(cache=True)
def rk4_two_dof_lanes(params, states, dt, n_steps, per_stage, no_tension):
    """Advance every row of ``states`` (x1, x2, v1, v2) in place by ``n_steps``
    RK4 steps of the system in the same row of ``params`` (M1, M2, K1, K2, C2, g).

    The rows are independent runs stepped in lockstep, so the processor overlaps
    their dependency chains (a lone run waits on its own divisions); each row's
    arithmetic is :func:`rk4_two_dof_into`'s, so it gets the same bits as a run of
    its own."""
    half = 0.5 * dt
    sixth = dt / 6.0
    for _ in range(n_steps):
        for r in range(states.shape[0]):
            states[r, 0], states[r, 1], states[r, 2], states[r, 3] = _step_two_dof(
                states[r, 0], states[r, 1], states[r, 2], states[r, 3],
                params[r, 0], params[r, 1], params[r, 2], params[r, 3], params[r, 4],
                params[r, 5], dt, half, sixth, per_stage, no_tension,
            )  # fmt: skip


@njit(cache=True)
def rk4_two_dof_lanes_into(out, M1, M2, K1, K2, C2, g, start, dt, n_steps, per_stage, no_tension):
    """Drops of one system that differ only in the foot stiffness, stepped in
    lockstep, writing every step: row ``r`` of ``start`` (x1, x2, v1, v2) is stepped
    with ``K2[r]`` and its samples go to ``out[r]`` (n_steps + 1, 4); each row gets
    the bits of a run of its own.

    The drops' states are held as columns of two (4, n) arrays, one read and one
    written each step, so the loop over drops compiles to vector instructions
    (about 4x faster than stepping them as rows); the samples are then copied out."""
    m = start.shape[0]
    half = 0.5 * dt
    sixth = dt / 6.0
    cur = np.empty((4, m))
    nxt = np.empty((4, m))
    for r in range(m):
        for c in range(4):
            out[r, 0, c] = start[r, c]
            cur[c, r] = start[r, c]
    for i in range(n_steps):
        x1, x2, v1, v2 = cur[0], cur[1], cur[2], cur[3]
        y1, y2, w1, w2 = nxt[0], nxt[1], nxt[2], nxt[3]
        for r in range(m):
            y1[r], y2[r], w1[r], w2[r] = _step_two_dof(
                x1[r], x2[r], v1[r], v2[r], M1, M2, K1, K2[r], C2, g, dt, half, sixth,
                per_stage, no_tension, True,
            )  # fmt: skip
        for r in range(m):
            out[r, i + 1, 0], out[r, i + 1, 1] = y1[r], y2[r]
            out[r, i + 1, 2], out[r, i + 1, 3] = w1[r], w2[r]
        cur, nxt = nxt, cur


@njit(cache=True)
def rk4_two_dof(
    M1,
    M2,
    K1,
    K2,
    C2,
    g,
    x10,
    x20,
    v10,
    v20,
    dt,
    n_steps,
    per_stage,
    no_tension=False,
    save_every=1,
):
    """Integrate the two-DOF system; return samples as an (n_steps // save_every + 1, 4)
    array with columns ``x1, x2, v1, v2``."""
    out = np.empty((n_steps // save_every + 1, 4))
    rk4_two_dof_into(
        out,
        M1,
        M2,
        K1,
        K2,
        C2,
        g,
        x10,
        x20,
        v10,
        v20,
        dt,
        n_steps,
        per_stage,
        no_tension,
        save_every,
    )
    return out


@njit(cache=True)
def rk4_state(dof, p, y, dt, n_steps, per_stage, no_tension, buf):
    """Advance the state ``y`` (x..., v...) in place by ``n_steps`` RK4 steps;
    ``p`` holds (M1, M2, K1, K2, C2, g) or (M, K, C, g)."""
    if dof == 2:
        rk4_two_dof_into(
            buf, p[0], p[1], p[2], p[3], p[4], p[5], y[0], y[1], y[2], y[3],
            dt, n_steps, per_stage, no_tension, n_steps,
        )  # fmt: skip
        for i in range(4):
            y[i] = buf[1, i]
    else:
        x, v = rk4_one_dof(p[0], p[1], p[2], p[3], y[0], y[1], dt, n_steps, per_stage,
                           no_tension, n_steps)  # fmt: skip
        y[0] = x[1]
        y[1] = v[1]
