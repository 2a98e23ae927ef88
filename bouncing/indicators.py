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

from ._validation import check_choice, check_positive
from .integrators import MODE_SELECTIONS, check_step, check_system, propagate, release_velocity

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
    n_chunks = int(round(duration / tau))
    if n_chunks < 2 or abs(n_chunks * tau - duration) > 1e-9 * duration:
        raise ValueError(
            f"duration = {duration!r} s must be a multiple (>= 2) of renormalize_every = {tau!r} s"
        )
    _, dt, steps = check_step(system, tau, dt)
    per_stage = mode_selection == "stage"
    dof = system.dof
    v0 = -release_velocity(h, system.g)
    ref = np.array([0.0] * dof + [v0] * dof)
    # the perturbation starts along the release: a higher drop, same contact point
    direction = np.zeros(2 * dof)
    direction[dof:] = -1.0 / math.sqrt(dof)
    other = ref + d0 * direction
    logs = np.empty(n_chunks)
    for k in range(n_chunks):
        xa, va = propagate(system, ref[:dof], ref[dof:], dt, steps, per_stage)
        xb, vb = propagate(system, other[:dof], other[dof:], dt, steps, per_stage)
        ref = np.concatenate([xa[-1], va[-1]])
        sep = np.concatenate([xb[-1], vb[-1]]) - ref
        d = math.sqrt(float(np.sum(sep * sep)))
        if d == 0.0:
            raise ValueError("the two runs coincided; increase d0")
        logs[k] = math.log(d / d0)
        other = ref + sep * (d0 / d)
    half = n_chunks // 2
    return LyapunovEstimate(
        exponent=float(np.sum(logs) / (n_chunks * tau)),
        exponent_half=float(np.sum(logs[:half]) / (half * tau)),
        duration=duration,
        regular_bound=math.log(duration) / duration,
    )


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
