"""Lyapunov exponents from tangent vectors carried by the exact mode flows.

Within a mode the tangent dynamics are the mode's own linear flow, so a set
of tangent vectors is carried by the mode's state-transition matrix. At a
switch the tangent vectors jump by the saltation matrix

    S = I + (f_after - f_before) n^T / (n^T f_before),

with ``f`` the vector field on either side and ``n`` the gradient of the
switching function. Without damping the force is continuous at contact, so
``S = I``. The vectors are re-orthonormalised (QR) at every switch and at
least every ``renormalize_every`` seconds (Benettin et al.), and the logs
of the diagonal of R accumulate into the spectrum.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from ._validation import check_positive
from .exact import ModeFlow, _contact_parts, _ground_modes, _next_switch, scan_spacing
from .integrators import check_system, release_velocity
from .models import mode_matrix

__all__ = ["LyapunovSpectrum", "lyapunov_spectrum"]


@dataclass(frozen=True)
class LyapunovSpectrum:
    """Result of :func:`lyapunov_spectrum`.

    Attributes
    ----------
    exponents : ndarray
        All Lyapunov exponents (1/s), largest first, over the whole run.
    exponents_half : ndarray
        The same over the first half of the run (a convergence check).
    duration : float
        Simulated time in s.
    contact_fraction : float
        Fraction of the run spent in ground mode.
    switches : int
        Number of mode switches.
    """

    exponents: np.ndarray
    exponents_half: np.ndarray
    duration: float
    contact_fraction: float
    switches: int

    @property
    def largest(self) -> float:
        """The largest exponent (1/s)."""
        return float(self.exponents[0])


def _transition(system, ground, flow, tau):
    """State-transition matrix of one mode over ``tau``."""
    if ground:
        _, lam, vec, inv = _ground_modes(system)
        return ((vec * np.exp(lam * tau)[None, :]) @ inv).real
    return expm(mode_matrix(system, False) * tau)


def _field(system, ground, y):
    """The vector field (velocities, accelerations) of one mode at state y."""
    a = mode_matrix(system, ground)
    f = a @ y
    f[system.dof :] -= system.g
    return f


def lyapunov_spectrum(system, h, duration=200.0, renormalize_every=0.5) -> LyapunovSpectrum:
    """Lyapunov spectrum of the dropped system by tangent vectors on the
    exact flow (see the module docstring).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system (both contact laws, with or without damping).
    h : float
        Dropping height in m.
    duration : float, optional
        Simulated time in s.
    renormalize_every : float, optional
        Longest time between re-orthonormalisations in s.
    """
    check_system(system)
    h = check_positive("h", h)
    duration = check_positive("duration", duration)
    tau_r = check_positive("renormalize_every", renormalize_every)
    dof = system.dof
    n = 2 * dof
    k, c, clip = _contact_parts(system)
    v0 = -release_velocity(h, system.g)
    y = np.array([0.0] * dof + [v0] * dof)
    ground = True
    q = np.eye(n)  # tangent vectors (columns), orthonormal after each QR
    logs = np.zeros(n)
    logs_half = None
    scan = scan_spacing(system)
    t, t_contact, switches = 0.0, 0.0, 0
    half = 0.5 * duration
    while t < duration - 1e-12:
        flow = ModeFlow(system, ground, y)
        horizon = min(duration - t, tau_r, half - t if t < half else duration - t)
        tau = _next_switch(flow, horizon, k, c, clip, scan)
        step = horizon if tau is None else tau
        q = _transition(system, ground, flow, step) @ q
        y_end = flow.state([step])[0]
        if ground:
            t_contact += step
        if tau is not None:
            # saltation at the switch; n = gradient of the switching function
            grad = np.zeros(n)
            xc = y_end[dof - 1]
            if clip and xc < 0.0:  # the no-tension force vanished (x_c + (C/K) v_c = 0)
                grad[dof - 1], grad[n - 1] = 1.0, c / k
            else:
                grad[dof - 1] = 1.0
            f_before = _field(system, ground, y_end)
            f_after = _field(system, not ground, y_end)
            denom = float(grad @ f_before)
            if denom != 0.0:
                q = (np.eye(n) + np.outer(f_after - f_before, grad) / denom) @ q
            ground = not ground
            switches += 1
        q, r = np.linalg.qr(q)
        logs += np.log(np.abs(np.diag(r)))
        y = y_end
        t += step
        if logs_half is None and t >= half - 1e-12:
            logs_half = logs.copy()
    order = np.argsort(-logs)
    return (
        LyapunovSpectrum(
            exponents=np.sort(logs / duration)[::-1],
            exponents_half=np.sort((logs_half if logs_half is not None else logs) / half)[::-1],
            duration=duration,
            contact_fraction=t_contact / duration,
            switches=switches,
        )
        if order is not None
        else None
    )
