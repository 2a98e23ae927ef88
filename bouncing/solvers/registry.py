"""One registry from a method name to its solver.

:func:`~bouncing.solvers.drop.simulate`, :func:`~bouncing.solvers.drop.integrate`, the
sweeps and the Lyapunov estimates all look a method up here, so a method name means the
same integrator everywhere and an unknown name gives the same error."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from .._validation import check_choice, check_positive
from ..models import sample_count

__all__ = ["Solver", "register_solver", "get_solver", "check_times", "SOLVERS"]


@dataclass(frozen=True)
class Solver:
    """A time integrator of the bouncing systems.

    Attributes
    ----------
    name : str
        The method name (``method=`` everywhere in the package).
    summary : str
        One line on what it does.
    steps : callable
        ``steps(system, duration, dt) -> (duration, dt, n_steps)``: checks the
        time settings for ``system`` and returns the number of steps (RK4:
        integration steps, with its stability limit; exact: sample intervals).
    run : callable
        ``run(system, y0, n_steps, dt, mode_selection, save_every) -> Trajectory``
        with validated arguments.
    """

    name: str
    summary: str
    steps: Callable
    run: Callable


#: Every registered solver by name, in registration order.
SOLVERS: dict = {}


def check_times(duration, dt) -> tuple:
    """The time settings every solver checks: duration and step.

    Parameters
    ----------
    duration : float
        Simulated time in s (> 0).
    dt : float
        Step (RK4) or sampling interval (exact) in s, at most ``duration``.

    Returns
    -------
    tuple
        ``(duration, dt, n_steps)`` as floats and an int.
    """
    duration = check_positive("duration", duration)
    dt = check_positive("dt", dt)
    if dt > duration:
        raise ValueError(f"dt must be <= duration ({duration!r} s), got {dt!r}")
    return duration, dt, sample_count(duration, dt)


def register_solver(solver: Solver) -> Solver:
    """Add ``solver`` to :data:`SOLVERS`.

    Parameters
    ----------
    solver : Solver
        The solver; its name must be new.

    Returns
    -------
    Solver
        ``solver`` itself.
    """
    if solver.name in SOLVERS:
        raise ValueError(f"a solver named {solver.name!r} is already registered")
    SOLVERS[solver.name] = solver
    return solver


def get_solver(method: str) -> Solver:
    """The solver registered as ``method``.

    Parameters
    ----------
    method : str
        A name in :data:`SOLVERS` (``"rk4"`` or ``"exact"``).

    Returns
    -------
    Solver
    """
    check_choice("method", method, tuple(SOLVERS))
    return SOLVERS[method]
