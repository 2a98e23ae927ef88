"""The thesis's integrator: classical fourth-order Runge-Kutta (RK4) with a
fixed step, compiled in ``bouncing.solvers._rk4_kernels``.

Mode selection inside a step (``mode_selection``): "stage" (the default)
evaluates the contact condition in the right-hand side at every stage;
"step" decides once per step from the state at the start of the step.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ..modal import mode_eigenvalues
from ..models import OneDOF, TwoDOF, check_system
from ..trajectory import Trajectory
from . import _rk4_kernels
from .registry import THESIS_DT, TRAJECTORY, TWO_TRAJECTORY, Solver, check_times, register_solver

__all__ = ["MODE_SELECTIONS", "THESIS_DT", "max_stable_dt", "check_step", "propagate", "RK4"]

#: How an RK4 step picks the mode (see the module docstring).
MODE_SELECTIONS = ("stage", "step")


def _rk4_amplification(z):
    """RK4 stability function R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))


def max_stable_dt(system) -> float:
    """Largest RK4 time step that is stable in both modes of ``system``.

    RK4 applied to ``y' = A y`` is stable when ``|R(lambda dt)| <= 1`` for
    every eigenvalue ``lambda`` of ``A``; for an undamped oscillator of
    angular frequency ``omega`` this is ``dt <= 2 sqrt(2) / omega``. Zero
    eigenvalues (free fall, rigid-body flight) impose no limit.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    float
        The step limit in s.
    """
    return _max_stable_dt(check_system(system))


@lru_cache(maxsize=4096)
def _max_stable_dt(system) -> float:
    # remembered per system: every RK4 run checks its step against it
    limit = math.inf
    for ground in (True, False):
        lams = mode_eigenvalues(system, ground)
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
                if not lo < mid < hi:
                    break  # lo and hi are adjacent floats: no step changes them
                if abs(_rk4_amplification(lam * mid)) <= 1.0:
                    lo = mid
                else:
                    hi = mid
            limit = min(limit, lo)
    return float(limit)


def check_step(system, duration, dt):
    """Check an RK4 run's time settings against the stability limit.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system; its fastest mode limits the step.
    duration : float
        Simulated time in s (> 0).
    dt : float
        Time step in s, at most ``duration`` and :func:`max_stable_dt`.

    Returns
    -------
    tuple
        ``(duration, dt, n_steps)`` as floats and an int.
    """
    duration, dt, n_steps = check_times(duration, dt)
    limit = max_stable_dt(system)
    if dt > limit:
        raise ValueError(
            f"dt = {dt!r} s is too coarse for the fastest mode of {system!r}: "
            f"RK4 is unstable above dt = {limit:.6g} s (allowed range (0, {limit:.6g}])"
        )
    return duration, dt, n_steps


def propagate(system, x0, v0, dt, n_steps, per_stage=True, save_every=1):
    """RK4 samples of a run, without argument checks.

    The inner building block of the RK4 solver, for callers that have
    validated their inputs once and step many times.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    x0, v0 : sequence of float
        Initial displacements (m) and velocities (m/s), one per mass.
    dt : float
        Time step in s.
    n_steps : int
        Number of steps.
    per_stage : bool, optional
        Test the contact condition at every stage (``"stage"``) or once per
        step (``"step"``).
    save_every : int, optional
        Keep every ``save_every``-th step.

    Returns
    -------
    tuple of ndarray
        ``(x, v)``, each of shape (n_steps // save_every + 1, dof).
    """
    no_tension = system.contact_law == "no-tension"
    return _KERNELS[type(system)](system, x0, v0, dt, n_steps, per_stage, no_tension, save_every)


def _one_dof(s, x0, v0, dt, n_steps, per_stage, no_tension, save_every):
    x, v = _rk4_kernels.rk4_one_dof(
        s.M, s.K, s.C, s.g, x0[0], v0[0], dt, n_steps, per_stage, no_tension, save_every
    )
    return x[:, None], v[:, None]


def _two_dof(s, x0, v0, dt, n_steps, per_stage, no_tension, save_every):
    out = _rk4_kernels.rk4_two_dof(
        s.M1, s.M2, s.K1, s.K2, s.C2, s.g, x0[0], x0[1], v0[0], v0[1],
        dt, n_steps, per_stage, no_tension, save_every,
    )  # fmt: skip
    return np.ascontiguousarray(out[:, :2]), np.ascontiguousarray(out[:, 2:])


#: The compiled kernel of each kind of system.
_KERNELS = {OneDOF: _one_dof, TwoDOF: _two_dof}


def _run(system, y0, n_steps, dt, mode_selection, save_every):
    dof = system.dof
    x, v = propagate(
        system, list(y0[:dof]), list(y0[dof:]), dt, n_steps, mode_selection == "stage", save_every
    )
    contact = system.in_contact(x[:, dof - 1], v[:, dof - 1])
    return Trajectory(
        t=np.arange(x.shape[0]) * (dt * save_every),
        x=x,
        v=v,
        contact=contact,
        system=system,
        h=None,
        dt=dt * save_every,
        method="rk4",
        options={"mode_selection": mode_selection, "step": dt, "save_every": save_every},
    )


#: The thesis's fixed-step RK4.
RK4 = register_solver(
    Solver(
        name="rk4",
        summary="classical fourth-order Runge-Kutta with a fixed step, as in the thesis",
        steps=check_step,
        run=_run,
        dt=THESIS_DT,
        fixed_step=True,
        mode_selections=MODE_SELECTIONS,
        capabilities=frozenset({TRAJECTORY, TWO_TRAJECTORY}),
    )
)
