"""Running a system: :func:`simulate` drops it from a height as the thesis
does, :func:`integrate` starts it from any state. Both look the method up
in the solver registry (:mod:`bouncing.solvers.registry`)."""

from __future__ import annotations

import dataclasses

import numpy as np

from .._validation import check_choice, check_real
from ..models import check_system, drop_state
from ..trajectory import Trajectory
from .registry import get_solver
from .rk4 import MODE_SELECTIONS

__all__ = ["simulate", "integrate"]


def integrate(
    system, x0, v0, duration, dt=None, method="rk4", mode_selection="stage", save_every=1
) -> Trajectory:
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
        Time step in s (default the solver's, the thesis's 1 ms); must not exceed
        :func:`~bouncing.solvers.rk4.max_stable_dt` for RK4.
    method : {"rk4", "exact"}, optional
        A name of :data:`~bouncing.solvers.registry.SOLVERS`. ``"rk4"``: the classical
        fourth-order Runge-Kutta method with a fixed step, as in the thesis.
        ``"exact"``: each mode propagated in closed form and every switch
        located to machine precision; ``dt`` is then only the sampling
        interval and the switch times are in ``Trajectory.options["events"]``.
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
    solver = get_solver(method)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    x0 = _state_vector("x0", x0, system.dof)
    v0 = _state_vector("v0", v0, system.dof)
    _, dt, n_steps = solver.steps(system, duration, solver.step(dt))
    save_every = _check_save_every(save_every, n_steps)
    return solver.run(system, np.array(x0 + v0), n_steps, dt, mode_selection, save_every)


def simulate(
    system, h, duration, dt=None, method="rk4", mode_selection="stage", save_every=1
) -> Trajectory:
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
        The run, with ``h`` set.
    """
    y0 = drop_state(system, h)
    traj = integrate(
        system,
        y0[: system.dof],
        y0[system.dof :],
        duration,
        dt=dt,
        method=method,
        mode_selection=mode_selection,
        save_every=save_every,
    )
    return dataclasses.replace(traj, h=float(h))


def _check_save_every(save_every, n_steps):
    if isinstance(save_every, bool) or not isinstance(save_every, (int, np.integer)):
        raise ValueError(f"save_every must be a positive integer, got {save_every!r}")
    if save_every < 1 or n_steps % save_every:
        raise ValueError(
            f"save_every must be a positive divisor of the number of steps ({n_steps}), "
            f"got {save_every!r}"
        )
    return int(save_every)


def _state_vector(name, values, dof):
    try:
        items = list(values)
    except TypeError:
        raise ValueError(f"{name} must be a sequence of {dof} numbers, got {values!r}") from None
    if len(items) != dof:
        raise ValueError(f"{name} must have {dof} entries (one per mass), got {len(items)}")
    return [check_real(f"{name}[{i}]", item) for i, item in enumerate(items)]
