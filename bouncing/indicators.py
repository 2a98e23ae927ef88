"""Measured indicators of chaos for a dropped system.

:func:`finite_time_lyapunov` is the two-trajectory (finite perturbation)
estimate of the largest Lyapunov exponent of Benettin et al.: a reference run
and a run displaced by ``d0`` are integrated side by side with the same
integrator; every ``renormalize_every`` seconds the log of their separation
growth is accumulated and the second run is pulled back to distance ``d0``
along the current separation. Regular (periodic or quasi-periodic) bouncing
gives an exponent that decays towards zero like ln(T)/T; chaotic bouncing
gives a positive exponent independent of T.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _kernels
from ._validation import check_choice, check_positive
from .integrators import MODE_SELECTIONS, check_step, check_system, release_velocity

__all__ = [
    "LyapunovEstimate",
    "finite_time_lyapunov",
    "classify",
    "verdict",
    "THESIS_WORDS",
    "CHAOTIC_ABOVE",
    "REGULAR_BELOW",
]


@dataclass(frozen=True)
class LyapunovEstimate:
    """Result of :func:`finite_time_lyapunov`.

    Attributes
    ----------
    exponent : float
        Estimated largest Lyapunov exponent in 1/s over the whole run.
    exponent_half : float
        The same estimate over the first half of the run (a convergence check).
    duration : float
        Simulated time in s.
    regular_bound : float
        ``ln(duration) / duration``: the size a zero exponent can still show
        at this duration.
    """

    exponent: float
    exponent_half: float
    duration: float
    regular_bound: float


def finite_time_lyapunov(
    system, h, duration=1000.0, dt=1e-3, d0=1e-8, renormalize_every=0.5, mode_selection="stage"
) -> LyapunovEstimate:
    """Two-trajectory estimate of the largest Lyapunov exponent (1/s).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system, dropped from ``h`` with the thesis's initial conditions.
    h : float
        Dropping height in m.
    duration : float, optional
        Simulated time in s; a multiple of ``renormalize_every``.
    dt : float, optional
        RK4 time step in s.
    d0 : float, optional
        Separation kept between the two runs, in the Euclidean norm of the
        state (x in m, v in m/s).
    renormalize_every : float, optional
        Time between renormalisations in s.
    mode_selection : {"stage", "step"}, optional
        Passed to :func:`bouncing.integrate`.
    """
    check_system(system)
    h = check_positive("h", h)
    duration = check_positive("duration", duration)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    d0 = check_positive("d0", d0)
    tau = check_positive("renormalize_every", renormalize_every)
    n_chunks = _chunks(duration, tau)
    _, dt, steps = check_step(system, tau, dt)
    dof = system.dof
    y0 = np.array([0.0] * dof + [-release_velocity(h, system.g)] * dof)
    logs = np.empty(n_chunks)
    _kernels.two_trajectory_logs(
        dof, _params(system), y0, d0, dt, steps, mode_selection == "stage",
        system.contact_law == "no-tension", logs,
    )  # fmt: skip
    if np.isnan(logs).any():
        raise ValueError("the two runs coincided; increase d0")
    exponent, exponent_half = _exponents(logs, tau)
    return LyapunovEstimate(
        exponent=float(exponent),
        exponent_half=float(exponent_half),
        duration=duration,
        regular_bound=math.log(duration) / duration,
    )


def _chunks(duration, tau) -> int:
    """Number of renormalisation chunks; duration must be a multiple of tau."""
    n_chunks = int(round(duration / tau))
    if n_chunks < 2 or abs(n_chunks * tau - duration) > 1e-9 * duration:
        raise ValueError(
            f"duration = {duration!r} s must be a multiple (>= 2) of renormalize_every = {tau!r} s"
        )
    return n_chunks


def _params(system) -> np.ndarray:
    """The kernel's parameter vector of a system."""
    if system.dof == 2:
        return np.array([system.M1, system.M2, system.K1, system.K2, system.C2, system.g])
    return np.array([system.M, system.K, system.C, system.g])


def _exponents(logs, tau):
    """Exponents over all chunks and over the first half (last axis)."""
    n = logs.shape[-1]
    half = n // 2
    return np.sum(logs, axis=-1) / (n * tau), np.sum(logs[..., :half], axis=-1) / (half * tau)


def two_trajectory_batch(
    K2, h, duration, dt=1e-3, d0=1e-8, renormalize_every=0.5, M1=10.0, M2=1.0, K1=1000.0,
    g=9.81,
):  # fmt: skip
    """:func:`finite_time_lyapunov` (mode tested at every stage, linear
    contact law, no damping) for many two-DOF drops at once: K2 and h are
    equal-length arrays. Returns the arrays (exponent, exponent over the
    first half), bit-identical to single calls."""
    from .models import TwoDOF

    tau = check_positive("renormalize_every", renormalize_every)
    n_chunks = _chunks(duration, tau)
    stiffest = TwoDOF(K2=float(np.max(K2)), M1=M1, M2=M2, K1=K1, g=g)
    _, dt, steps = check_step(stiffest, tau, dt)
    params = np.array([_params(TwoDOF(K2=float(k), M1=M1, M2=M2, K1=K1, g=g)) for k in K2])
    v0s = np.array([-release_velocity(float(x), g) for x in h])
    logs = np.empty((len(K2), n_chunks))
    _kernels.two_trajectory_batch(params, v0s, d0, dt, steps, True, False, logs)
    return _exponents(logs, tau)


#: Exponent (1/s) above which a run counts as chaotic (over T and T/2 alike).
CHAOTIC_ABOVE = 0.05
#: Exponent (1/s) below which a run counts as regular. Between the two lies
#: an "undecided" band: within ~1000 s, linear (shear) separation growth on a
#: torus and weak chaos give exponents of the same size there.
REGULAR_BELOW = 0.025


#: The thesis's words for the labels (it calls a regular orbit "repeated bouncing").
THESIS_WORDS = {"chaotic": "chaotic", "regular": "repeated bouncing", "undecided": "undecided"}


def classify(exponent, exponent_half, chaotic_above=CHAOTIC_ABOVE, regular_below=REGULAR_BELOW):
    """Label a largest exponent (1/s) over T and T/2 ``"chaotic"``,
    ``"regular"`` or ``"undecided"``: chaotic when both exceed
    ``chaotic_above`` (a converged positive exponent), regular when the
    exponent over T is below ``regular_below``, undecided otherwise. The same
    thresholds apply to every case and every estimator."""
    if exponent > chaotic_above and exponent_half > chaotic_above:
        return "chaotic"
    if exponent < regular_below:
        return "regular"
    return "undecided"


def verdict(estimate: LyapunovEstimate, chaotic_above=CHAOTIC_ABOVE, regular_below=REGULAR_BELOW):
    """Label a :class:`LyapunovEstimate` with :func:`classify`."""
    return classify(estimate.exponent, estimate.exponent_half, chaotic_above, regular_below)
