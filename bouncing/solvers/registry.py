"""One registry from a method name to its solver.

:func:`~bouncing.solvers.drop.simulate`, :func:`~bouncing.solvers.drop.integrate`, the
sweeps, the Lyapunov estimates and the maps all look a method up here, so a method name
means the same integrator everywhere and an unknown name gives the same error. A
:class:`Solver` carries what it can do (:data:`CAPABILITIES`) and its own defaults, so
code elsewhere asks the solver (``solver.can(TANGENT)``, ``solver.dt``) instead of
comparing its name with a string; a new solver is one :func:`register_solver` call."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from .._validation import check_choice, check_positive
from ..models import sample_count

__all__ = [
    "Solver",
    "register_solver",
    "get_solver",
    "solvers_that",
    "check_times",
    "SOLVERS",
    "THESIS_DT",
    "CAPABILITIES",
    "TRAJECTORY",
    "TANGENT",
    "TWO_TRAJECTORY",
    "TOUCHDOWN_MAP",
]

#: The thesis's time step in s (1 ms, Section 2.3 and Appendix A), the RK4 solver's
#: step and the exact solver's sample spacing unless a caller gives another.
THESIS_DT = 1e-3

#: Sampled runs of a drop (:func:`~bouncing.solvers.drop.simulate`).
TRAJECTORY = "trajectory"
#: Tangent (variational) dynamics of the flow, with the saltation at every switch
#: (the exponents by tangent vectors, :mod:`bouncing.lyapunov.tangent`).
TANGENT = "tangent"
#: Two runs advanced side by side with one integrator (the finite-perturbation
#: exponent, :mod:`bouncing.lyapunov.two_trajectory`).
TWO_TRAJECTORY = "two-trajectory"
#: The touchdown map and its Jacobian (:mod:`bouncing.orbits`).
TOUCHDOWN_MAP = "touchdown-map"
#: Every capability a solver can declare.
CAPABILITIES = (TRAJECTORY, TANGENT, TWO_TRAJECTORY, TOUCHDOWN_MAP)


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
    dt : float
        Its default ``dt`` in s.
    fixed_step : bool
        Whether ``dt`` is an integration step, on which accuracy and stability
        depend (RK4), rather than only the spacing of the samples (exact).
    mode_selections : tuple of str
        The ``mode_selection`` choices it honours (empty: the switch times are
        exact and there is nothing to choose).
    capabilities : frozenset of str
        What it can do, from :data:`CAPABILITIES`.
    """

    name: str
    summary: str
    steps: Callable
    run: Callable
    dt: float
    fixed_step: bool
    mode_selections: tuple
    capabilities: frozenset

    def __post_init__(self):
        unknown = set(self.capabilities) - set(CAPABILITIES)
        if unknown:
            raise ValueError(
                f"capabilities must be among {', '.join(CAPABILITIES)}, got {sorted(unknown)}"
            )

    def can(self, capability: str) -> bool:
        """Whether the solver can do ``capability`` (one of :data:`CAPABILITIES`).

        Parameters
        ----------
        capability : str

        Returns
        -------
        bool
        """
        check_choice("capability", capability, CAPABILITIES)
        return capability in self.capabilities

    def require(self, capability: str, what: str) -> Solver:
        """The solver itself, or a ``ValueError`` naming the methods that can do it.

        Parameters
        ----------
        capability : str
            One of :data:`CAPABILITIES`.
        what : str
            What the caller computes, for the message.

        Returns
        -------
        Solver
        """
        if not self.can(capability):
            able = ", ".join(repr(s.name) for s in solvers_that(capability))
            raise ValueError(f"{what} needs method {able}, got method={self.name!r}")
        return self

    def step(self, dt=None) -> float:
        """``dt`` checked (> 0), or the solver's default where it is None.

        Parameters
        ----------
        dt : float, optional

        Returns
        -------
        float
        """
        return self.dt if dt is None else check_positive("dt", dt)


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


def solvers_that(capability: str) -> tuple:
    """The registered solvers that can do ``capability``, in registration order.

    Parameters
    ----------
    capability : str
        One of :data:`CAPABILITIES`.

    Returns
    -------
    tuple of Solver
    """
    check_choice("capability", capability, CAPABILITIES)
    return tuple(s for s in SOLVERS.values() if capability in s.capabilities)


def get_solver(method) -> Solver:
    """The solver registered as ``method``.

    Parameters
    ----------
    method : str or Solver
        A name in :data:`SOLVERS` (``"rk4"`` or ``"exact"``), or a registered
        solver (returned as it is).

    Returns
    -------
    Solver
    """
    if isinstance(method, Solver) and SOLVERS.get(method.name) is method:
        return method
    check_choice("method", method, tuple(SOLVERS))
    return SOLVERS[method]
