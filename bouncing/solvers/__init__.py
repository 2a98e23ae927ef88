"""Time integrators of the bouncing systems, behind one registry.

``SOLVERS`` maps a method name to a :class:`~bouncing.solvers.registry.Solver`:
``"rk4"`` (the thesis's fixed-step method, :mod:`.rk4`) and ``"exact"`` (closed-form
modes with switches to machine precision, :mod:`.exact`).
:func:`~bouncing.solvers.drop.simulate` and :func:`~bouncing.solvers.drop.integrate` run
any of them; :mod:`.reference` holds the ``solve_ivp`` baseline used for cross-checks
and benchmarks."""

from . import exact, rk4  # noqa: F401  (importing them registers the solvers)
from .drop import integrate, simulate
from .exact import ExactRun, simulate_exact, touchdown_section
from .registry import (
    CAPABILITIES,
    SOLVERS,
    TANGENT,
    THESIS_DT,
    TOUCHDOWN_MAP,
    TRAJECTORY,
    TWO_TRAJECTORY,
    Solver,
    get_solver,
    register_solver,
    solvers_that,
)
from .rk4 import MODE_SELECTIONS, max_stable_dt

#: The registered method names, in registration order.
METHODS = tuple(SOLVERS)

__all__ = [
    "simulate",
    "integrate",
    "max_stable_dt",
    "MODE_SELECTIONS",
    "THESIS_DT",
    "METHODS",
    "CAPABILITIES",
    "TRAJECTORY",
    "TANGENT",
    "TWO_TRAJECTORY",
    "TOUCHDOWN_MAP",
    "solvers_that",
    "SOLVERS",
    "Solver",
    "get_solver",
    "register_solver",
    "ExactRun",
    "simulate_exact",
    "touchdown_section",
]
