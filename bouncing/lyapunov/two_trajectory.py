"""Two-trajectory (finite perturbation) estimate of the largest Lyapunov
exponent, after Benettin et al., on the thesis's RK4 integrator.

A reference run and a run displaced by ``d0`` (along the release: a higher
drop, same contact point) are integrated side by side with the same
integrator; every ``renormalize_every`` seconds the log of their separation
growth is accumulated and the second run is pulled back to distance ``d0``
along the current separation. Regular (periodic or quasi-periodic) bouncing
gives an exponent that decays towards zero like ln(T)/T; chaotic bouncing
gives a positive exponent independent of T.
"""

from __future__ import annotations

import numpy as np

from ..modal import fastest_rate
from ..models import release_velocity
from ..solvers import get_solver
from . import _two_trajectory_kernels

__all__ = ["two_trajectory_exponents", "kernel_parameters"]


def kernel_parameters(system) -> np.ndarray:
    """The compiled kernels' parameter vector of a system.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    ndarray
        ``(M1, M2, K1, K2, C2, g)`` or ``(M, K, C, g)``.
    """
    return system.parameter_vector()


def _chunks(duration, tau) -> int:
    """Number of renormalisation chunks; duration must be a multiple of tau."""
    n_chunks = int(round(duration / tau))
    if n_chunks < 2 or abs(n_chunks * tau - duration) > 1e-9 * duration:
        raise ValueError(
            f"duration = {duration!r} s must be a multiple (>= 2) of renormalize_every = {tau!r} s"
        )
    return n_chunks


def two_trajectory_exponents(systems, heights, duration, dt, d0, renormalize_every, per_stage):
    """Two-trajectory exponents of many drops of systems of one kind.

    Parameters
    ----------
    systems : sequence of OneDOF or TwoDOF
        The systems (one contact law, one number of degrees of freedom).
    heights : sequence of float
        Their dropping heights in m.
    duration : float
        Simulated time in s, a multiple (>= 2) of ``renormalize_every``.
    dt : float
        RK4 step in s; checked against the stiffest system.
    d0 : float
        Separation kept between the two runs (Euclidean norm of the state).
    renormalize_every : float
        Time between renormalisations in s.
    per_stage : bool
        RK4 mode selection at every stage (``"stage"``) or once per step.

    Returns
    -------
    tuple of ndarray
        Exponents over the run and over its first half (1/s), bit-identical
        to single-drop calls.
    """
    n_chunks = _chunks(duration, renormalize_every)
    # the system with the fastest mode limits the step
    fastest = max(systems, key=fastest_rate)
    _, dt, steps = get_solver("rk4").steps(fastest, renormalize_every, dt)
    params = np.array([kernel_parameters(s) for s in systems])
    v0s = np.array(
        [-release_velocity(float(h), s.g) for s, h in zip(systems, heights, strict=True)]
    )
    logs = np.empty((len(systems), n_chunks))
    no_tension = systems[0].contact_law == "no-tension"
    _two_trajectory_kernels.two_trajectory_batch(
        systems[0].dof, params, v0s, d0, dt, steps, per_stage, no_tension, logs
    )
    if np.isnan(logs).any():
        raise ValueError("the two runs coincided; increase d0")
    half = n_chunks // 2
    tau = renormalize_every
    return (
        np.sum(logs, axis=-1) / (n_chunks * tau),
        np.sum(logs[..., :half], axis=-1) / (half * tau),
    )
