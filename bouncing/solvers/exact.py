"""Exact event-driven simulation: each mode propagated in closed form
(``modes``), every switch located to machine precision (``switches``),
sampled on a regular grid. Registered as the ``"exact"`` solver.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..models import TwoDOF, sample_count
from ..trajectory import Trajectory
from . import _exact_kernels
from .modes import ModeFlow
from .registry import (
    TANGENT,
    THESIS_DT,
    TOUCHDOWN_MAP,
    TRAJECTORY,
    Solver,
    check_times,
    register_solver,
)
from .switches import contact_parts, next_switch, scan_spacing

__all__ = ["ExactRun", "simulate_exact", "touchdown_section", "EXACT"]


class ExactRun(NamedTuple):
    """Result of :func:`simulate_exact`.

    Attributes
    ----------
    t : ndarray
        Sample times in s.
    states : ndarray
        States at the samples, rows ``(x..., v...)``.
    contact : ndarray
        Ground-mode flags at the samples.
    events : ndarray
        Switch times in s (the first switch of a drop is a lift-off;
        touchdowns and lift-offs alternate).
    event_states : ndarray
        States at the switches, rows ``(x..., v...)``.
    """

    t: np.ndarray
    states: np.ndarray
    contact: np.ndarray
    events: np.ndarray
    event_states: np.ndarray


def simulate_exact(system, y0, duration, dt, compiled=True) -> ExactRun:
    """Exact event-driven run sampled every ``dt`` from state ``y0``.

    The undamped two-DOF system runs on the compiled closed form of
    ``bouncing.solvers._exact_kernels`` (``compiled=False`` forces the
    general path below, which the tests compare it with).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    y0 : array_like
        Initial state ``(x..., v...)``.
    duration : float
        Simulated time in s; the last sample is at ``floor(duration / dt) * dt``.
    dt : float
        Sampling interval in s (switch times do not depend on it).
    compiled : bool, optional
        Use the compiled path where it applies.

    Returns
    -------
    ExactRun
    """
    if compiled and isinstance(system, TwoDOF) and system.C2 == 0.0:  # the kernel's case
        return _simulate_compiled(system, y0, duration, dt)
    dof = system.dof
    k, c, clip = contact_parts(system)
    n = sample_count(duration, dt)
    t_grid = np.arange(n + 1) * dt
    states = np.empty((n + 1, 2 * dof))
    y = np.asarray(y0, dtype=float).copy()
    ground = bool(system.in_contact(y[dof - 1], y[2 * dof - 1]))
    scan = scan_spacing(system)
    t = 0.0
    events = []
    event_states = []
    filled = 0
    while True:
        flow = ModeFlow(system, ground, y)
        tau = next_switch(flow, t_grid[-1] - t, k, c, clip, scan)
        end = t_grid[-1] if tau is None else t + tau
        # samples in [t, end): by the closed form of this mode
        upto = int(np.searchsorted(t_grid, end, side="left"))
        if tau is None:
            upto = n + 1
        if upto > filled:
            states[filled:upto] = flow.state(t_grid[filled:upto] - t)
            filled = upto
        if tau is None:
            break
        y = flow.state([tau])[0]
        t = end
        events.append(t)
        event_states.append(y.copy())
        ground = not ground
    contact = system.in_contact(states[:, dof - 1], states[:, 2 * dof - 1])
    return ExactRun(
        t_grid, states, contact, np.array(events), np.array(event_states).reshape(-1, 2 * dof)
    )


def _simulate_compiled(system, y0, duration, dt):
    """:func:`simulate_exact` for the undamped two-DOF system, compiled."""
    s = system
    n = sample_count(duration, dt)
    states = np.empty((n + 1, 4))
    y0 = np.asarray(y0, dtype=float)
    room = 64 + int(8 * duration)  # about four bounces a second; grown when short
    while True:
        event_t, event_y = np.empty(room), np.empty((room, 4))
        count = _exact_kernels.sample_run(
            s.M1, s.M2, s.K1, s.K2, s.g, y0, dt, states, event_t, event_y
        )
        if count >= 0:
            break
        room *= 4
    contact = system.in_contact(states[:, 1], states[:, 3])
    return ExactRun(
        np.arange(n + 1) * dt, states, contact, event_t[:count].copy(), event_y[:count].copy()
    )


def touchdown_section(traj):
    """Poincare section at foot touchdown (x_c = 0, moving down).

    Parameters
    ----------
    traj : Trajectory
        A run of ``simulate(..., method="exact")``.

    Returns
    -------
    ndarray
        The state at every touchdown of the run, rows ``(x..., v...)``.
    """
    if not isinstance(traj, Trajectory) or traj.method != "exact":
        raise ValueError("traj must be a Trajectory from simulate(..., method='exact')")
    states = traj.options["event_states"]
    dof = traj.system.dof
    falling = states[:, 2 * dof - 1] < 0.0  # touchdowns: contact point moving down
    return states[falling]


def _run(system, y0, n_steps, dt, mode_selection, save_every):
    step = dt * save_every
    run = simulate_exact(system, y0, n_steps * dt, step)
    dof = system.dof
    return Trajectory(
        t=run.t,
        x=np.ascontiguousarray(run.states[:, :dof]),
        v=np.ascontiguousarray(run.states[:, dof:]),
        contact=run.contact,
        system=system,
        h=None,
        dt=step,
        method="exact",
        options={
            "events": run.events,
            "event_states": run.event_states,
            "save_every": save_every,
            "step": dt,
        },
    )


#: Closed-form propagation of each mode, switches to machine precision.
EXACT = register_solver(
    Solver(
        name="exact",
        summary="closed-form modes, switch times to machine precision, sampled every dt",
        steps=lambda system, duration, dt: check_times(duration, dt),
        run=_run,
        dt=THESIS_DT,  # sampled on the thesis's grid, so its samples line up with RK4's
        fixed_step=False,
        mode_selections=(),
        capabilities=frozenset({TRAJECTORY, TANGENT, TOUCHDOWN_MAP}),
    )
)
