"""Reference solutions from scipy's adaptive integrators, for cross-checks.

:func:`solve_ivp_drop` integrates one linear mode at a time with
``scipy.integrate.solve_ivp`` and stops at each switch with its event
location, so the switch is resolved to the integrator's tolerance. It is
slow, and used only to check and benchmark the book's own solvers.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.integrate import solve_ivp

from ..models import mode_matrix, release_velocity, sample_count
from .registry import THESIS_DT

__all__ = ["ReferenceRun", "solve_ivp_drop"]


class ReferenceRun(NamedTuple):
    """Result of :func:`solve_ivp_drop`.

    Attributes
    ----------
    t : ndarray
        Sample times in s.
    states : ndarray
        States at the samples, rows ``(x..., v...)``.
    events : ndarray
        Switch times in s.
    """

    t: np.ndarray
    states: np.ndarray
    events: np.ndarray


def solve_ivp_drop(system, h, duration, dt=THESIS_DT, method="DOP853", rtol=1e-12, atol=1e-12):
    """Drop ``system`` from ``h`` (linear contact law) and sample every ``dt``.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system (linear contact law).
    h : float
        Dropping height in m.
    duration, dt : float
        Simulated time and sampling interval in s.
    method : str, optional
        A ``solve_ivp`` method.
    rtol, atol : float, optional
        Its tolerances.

    Returns
    -------
    ReferenceRun
    """
    if system.contact_law != "linear" and (getattr(system, "C2", 0.0) or getattr(system, "C", 0.0)):
        raise ValueError("contact_law must be 'linear' for the reference solver")
    dof = system.dof
    a = {g: mode_matrix(system, g) for g in (True, False)}
    force = np.zeros(2 * dof)
    force[dof:] = -system.g
    col = dof - 1

    def lift_off(t, y):
        return y[col]

    def touchdown(t, y):
        return y[col]

    lift_off.terminal, lift_off.direction = True, 1.0
    touchdown.terminal, touchdown.direction = True, -1.0
    n = sample_count(duration, dt)
    t_grid = np.arange(n + 1) * dt
    out = np.empty((n + 1, 2 * dof))
    v0 = -release_velocity(h, system.g)
    y = np.array([0.0] * dof + [v0] * dof)
    t, ground, events = 0.0, True, []
    while True:
        m = a[ground]
        sol = solve_ivp(
            lambda _t, y, m=m: m @ y + force, (t, t_grid[-1]), y, method=method,
            rtol=rtol, atol=atol, events=lift_off if ground else touchdown, dense_output=True,
        )  # fmt: skip
        end = sol.t[-1]
        inside = (t_grid >= t) & (t_grid <= end)
        out[inside] = sol.sol(t_grid[inside]).T
        if sol.status != 1:
            break
        t, y = end, sol.y[:, -1]
        events.append(t)
        ground = not ground
    return ReferenceRun(t_grid, out, np.array(events))
