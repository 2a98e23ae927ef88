"""Time integration of the bouncing systems.

:func:`simulate` drops a system from a height as the thesis does;
:func:`integrate` starts it from any state. Both use the thesis's fixed-step
Runge-Kutta method (classical fourth order, RK4).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _kernels
from ._validation import check_choice, check_positive, check_real
from .models import OneDOF, TwoDOF, mode_matrix
from .trajectory import Trajectory

__all__ = ["simulate", "integrate", "max_stable_dt", "MODE_SELECTIONS", "METHODS"]

#: "rk4": the thesis's fixed-step method; "exact": closed-form propagation of
#: each linear mode with switch times found to machine precision
#: (:mod:`bouncing.exact`), sampled on the same grid.
METHODS = ("rk4", "exact")

#: How an RK4 step picks the mode. "stage" (the default) evaluates the
#: contact condition in the right-hand side at every stage; "step" decides
#: once per step from the state at the start of the step.
MODE_SELECTIONS = ("stage", "step")


def _rk4_amplification(z):
    """RK4 stability function R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))


def max_stable_dt(system) -> float:
    """Largest RK4 time step (s) that is stable in both modes of ``system``.

    RK4 applied to ``y' = A y`` is stable when ``|R(lambda dt)| <= 1`` for
    every eigenvalue ``lambda`` of ``A``; for an undamped oscillator of
    angular frequency ``omega`` this is ``dt <= 2 sqrt(2) / omega``. Zero
    eigenvalues (free fall, rigid-body flight) impose no limit.
    """
    check_system(system)
    limit = math.inf
    for ground in (True, False):
        lams = np.linalg.eigvals(mode_matrix(system, ground))
        # the rigid-body flight mode is a double zero eigenvalue (a Jordan
        # block), which eigvals returns as ~sqrt(machine eps) * scale
        scale = max(float(np.max(np.abs(lams))), 1e-300)
        for lam in lams:
            if abs(lam) <= 1e-6 * scale:
                continue
            # |R(lam dt)| - 1 changes sign once on (0, hi]: bisect for it
            lo, hi = 0.0, 3.0 / abs(lam)
            while abs(_rk4_amplification(lam * hi)) <= 1.0:
                hi *= 2.0
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if abs(_rk4_amplification(lam * mid)) <= 1.0:
                    lo = mid
                else:
                    hi = mid
            limit = min(limit, lo)
    return float(limit)


def check_system(system):
    if not isinstance(system, (OneDOF, TwoDOF)):
        raise ValueError(
            f"system must be a bouncing.OneDOF or bouncing.TwoDOF, got {type(system).__name__}"
        )


def check_step(system, duration, dt):
    duration = check_positive("duration", duration)
    dt = check_positive("dt", dt)
    if dt > duration:
        raise ValueError(f"dt must be <= duration ({duration!r} s), got {dt!r}")
    limit = max_stable_dt(system)
    if dt > limit:
        raise ValueError(
            f"dt = {dt!r} s is too coarse for the fastest mode of {system!r}: "
            f"RK4 is unstable above dt = {limit:.6g} s (allowed range (0, {limit:.6g}])"
        )
    # a tiny tolerance so that e.g. duration = 14, dt = 1e-3 gives exactly 14000 steps
    n_steps = int(math.floor(duration / dt + 1e-9))
    return duration, dt, n_steps


def integrate(
    system, x0, v0, duration, dt=1e-3, method="rk4", mode_selection="stage", save_every=1
):
    """Integrate ``system`` from the state ``(x0, v0)``.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    x0, v0 : sequence of float, length ``system.dof``
        Initial displacements (m) and velocities (m/s).
    duration : float
        Simulated time in s (> 0); the last sample is at
        ``floor(duration / dt) * dt``.
    dt : float, optional
        Time step in s; must not exceed :func:`max_stable_dt`.
    method : {"rk4", "exact"}, optional
        ``"rk4"``: the classical fourth-order Runge-Kutta method with a fixed
        step, as in the thesis. ``"exact"``: each mode propagated in closed
        form and every switch located to machine precision
        (:mod:`bouncing.exact`); ``dt`` is then only the sampling interval and
        the switch times are in ``Trajectory.options["events"]``.
    mode_selection : {"stage", "step"}, optional
        How an RK4 step chooses between flight and ground mode: ``"stage"``
        (default) tests the contact condition at each of the four stages, as a
        right-hand-side function with ``if x2 <= 0`` does, which keeps the
        undamped vector field continuous and is the more accurate of the two;
        ``"step"`` decides once per step from the state at its start.
    save_every : int, optional
        Keep every ``save_every``-th step (a divisor of the number of steps),
        to compare fine steps on a coarse grid; ``Trajectory.dt`` is then the
        sample interval ``save_every * dt``.

    Returns
    -------
    Trajectory
        Samples at every ``save_every``-th step, with ``h = None``.
    """
    check_system(system)
    check_choice("method", method, METHODS)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    x0 = _state_vector("x0", x0, system.dof)
    v0 = _state_vector("v0", v0, system.dof)
    if method == "exact":
        return _integrate_exact(system, x0, v0, duration, dt, save_every)
    duration, dt, n_steps = check_step(system, duration, dt)
    save_every = _check_save_every(save_every, n_steps)
    x, v = propagate(system, x0, v0, dt, n_steps, mode_selection == "stage", save_every)
    t = np.arange(x.shape[0]) * (dt * save_every)
    contact = system.in_contact(x[:, system.dof - 1], v[:, system.dof - 1])
    return Trajectory(
        t=t,
        x=x,
        v=v,
        contact=contact,
        system=system,
        h=None,
        dt=dt * save_every,
        method=method,
        options={"mode_selection": mode_selection, "step": dt, "save_every": save_every},
    )


def _integrate_exact(system, x0, v0, duration, dt, save_every):
    from .exact import simulate_exact

    duration = check_positive("duration", duration)
    dt = check_positive("dt", dt)
    if dt > duration:
        raise ValueError(f"dt must be <= duration ({duration!r} s), got {dt!r}")
    n_steps = int(math.floor(duration / dt + 1e-9))
    save_every = _check_save_every(save_every, n_steps)
    step = dt * save_every
    t, states, contact, events, event_states = simulate_exact(system, x0 + v0, n_steps * dt, step)
    dof = system.dof
    return Trajectory(
        t=t,
        x=np.ascontiguousarray(states[:, :dof]),
        v=np.ascontiguousarray(states[:, dof:]),
        contact=contact,
        system=system,
        h=None,
        dt=step,
        method="exact",
        options={
            "events": events,
            "event_states": event_states,
            "save_every": save_every,
            "step": dt,
        },
    )


def _check_save_every(save_every, n_steps):
    if isinstance(save_every, bool) or not isinstance(save_every, (int, np.integer)):
        raise ValueError(f"save_every must be a positive integer, got {save_every!r}")
    if save_every < 1 or n_steps % save_every:
        raise ValueError(
            f"save_every must be a positive divisor of the number of steps ({n_steps}), "
            f"got {save_every!r}"
        )
    return int(save_every)


def propagate(system, x0, v0, dt, n_steps, per_stage=True, save_every=1):
    """RK4 samples ``(x, v)``, each of shape (n_steps + 1, dof), without any
    argument checks: the inner building block of :func:`integrate`, for
    callers that have validated their inputs once and step many times."""
    s = system
    no_tension = s.contact_law == "no-tension"
    if s.dof == 1:
        x, v = _kernels.rk4_one_dof(
            s.M, s.K, s.C, s.g, x0[0], v0[0], dt, n_steps, per_stage, no_tension, save_every
        )
        return x[:, None], v[:, None]
    out = _kernels.rk4_two_dof(
        s.M1,
        s.M2,
        s.K1,
        s.K2,
        s.C2,
        s.g,
        x0[0],
        x0[1],
        v0[0],
        v0[1],
        dt,
        n_steps,
        per_stage,
        no_tension,
        save_every,
    )
    return np.ascontiguousarray(out[:, :2]), np.ascontiguousarray(out[:, 2:])


def release_velocity(h: float, g: float) -> float:
    """Speed at first ground contact after a fall from rest through ``h``."""
    return math.sqrt(2.0 * g * h)


def simulate(system, h, duration, dt=1e-3, method="rk4", mode_selection="stage", save_every=1):
    """Drop ``system`` from height ``h`` and integrate for ``duration`` seconds.

    The thesis's initial conditions (Sections 2.3 and 2.5): at ``t = 0`` the
    contact spring just touches the ground, every displacement is zero and
    every mass moves at ``-sqrt(2 g h)`` (rigid-body free fall until then).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    h : float
        Dropping height in m (> 0).
    duration, dt, method, mode_selection, save_every
        As for :func:`integrate`.

    Returns
    -------
    Trajectory
    """
    check_system(system)
    h = check_positive("h", h)
    v0 = -release_velocity(h, system.g)
    traj = integrate(
        system,
        [0.0] * system.dof,
        [v0] * system.dof,
        duration,
        dt=dt,
        method=method,
        mode_selection=mode_selection,
        save_every=save_every,
    )
    return dataclasses.replace(traj, h=h)


def _state_vector(name, values, dof):
    try:
        items = list(values)
    except TypeError:
        raise ValueError(f"{name} must be a sequence of {dof} numbers, got {values!r}") from None
    if len(items) != dof:
        raise ValueError(f"{name} must have {dof} entries (one per mass), got {len(items)}")
    return [check_real(f"{name}[{i}]", item) for i, item in enumerate(items)]
