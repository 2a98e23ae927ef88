"""Lyapunov exponents from tangent vectors carried by the exact mode flows.

Within a mode the tangent dynamics are the mode's own linear flow, so a set
of tangent vectors is carried by the mode's state-transition matrix. At a
switch the tangent vectors jump by the saltation matrix

    S = I + (f_after - f_before) n^T / (n^T f_before),

with ``f`` the vector field on either side and ``n`` the gradient of the
switching function. Without damping the force is continuous at contact, so
``S = I``. :func:`qr_spectrum` re-orthonormalises the vectors (QR) at every
switch and at least every ``renormalize_every`` seconds (Benettin et al.),
and the logs of the diagonal of R accumulate into the spectrum.

The tangent norm weights positions by the angular frequency of the fastest
mode (:func:`~bouncing.modal.fastest_rate`), so a position error counts as
the velocity error it turns into within a bounce; in plain SI units the norm
of a tangent vector swings by a factor omega^2 within every ground phase.
The limit T -> inf does not depend on the norm; finite-time values of a
regular orbit do, as ln(c T) / T with c of order one.

:func:`compiled_largest` is the fast path for many undamped two-DOF drops
(maps and sweeps): one tangent vector carried by the compiled closed-form
flow, started along the release, with the same norm. It agrees with
:func:`qr_spectrum` event for event on regular orbits (tested).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

from ..modal import fastest_rate
from ..models import mode_matrix, release_velocity
from ..solvers.modes import ModeFlow, ground_modes
from ..solvers.switches import contact_parts, next_switch, scan_spacing
from . import _tangent_kernels

__all__ = ["qr_spectrum", "compiled_largest"]


def _transition(system, ground, flow, tau):
    """State-transition matrix of one mode over ``tau``."""
    if ground:
        _, lam, vec, inv = ground_modes(system)
        return ((vec * np.exp(lam * tau)[None, :]) @ inv).real
    return expm(mode_matrix(system, False) * tau)


def _scaled(matrix, scale):
    """A map on states written for scaled tangent vectors (D M D^-1)."""
    return matrix * scale[:, None] / scale[None, :]


def _field(system, ground, y):
    """The vector field (velocities, accelerations) of one mode at state y."""
    a = mode_matrix(system, ground)
    f = a @ y
    f[system.dof :] -= system.g
    return f


def qr_spectrum(system, h, duration, renormalize_every):
    """Full Lyapunov spectrum of one drop by QR on the exact flow.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system (both contact laws, with or without damping).
    h : float
        Dropping height in m.
    duration : float
        Simulated time in s.
    renormalize_every : float
        Longest time between re-orthonormalisations in s.

    Returns
    -------
    dict
        ``spectrum`` and ``spectrum_half`` (largest first, 1/s),
        ``contact_fraction`` and ``switches``.
    """
    tau_r = renormalize_every
    dof = system.dof
    n = 2 * dof
    k, c, clip = contact_parts(system)
    v0 = -release_velocity(h, system.g)
    y = np.array([0.0] * dof + [v0] * dof)
    ground = True
    w = fastest_rate(system)
    scale = np.array([w] * dof + [1.0] * dof)  # tangent norm: see the module docstring
    q = np.eye(n)  # scaled tangent vectors (columns), orthonormal after each QR
    logs = np.zeros(n)
    logs_half = None
    scan = scan_spacing(system)
    t, t_contact, switches = 0.0, 0.0, 0
    half = 0.5 * duration
    while t < duration - 1e-12:
        flow = ModeFlow(system, ground, y)
        horizon = min(duration - t, tau_r, half - t if t < half else duration - t)
        tau = next_switch(flow, horizon, k, c, clip, scan)
        step = horizon if tau is None else tau
        q = _scaled(_transition(system, ground, flow, step), scale) @ q
        y_end = flow.state([step])[0]
        if ground:
            t_contact += step
        if tau is not None:
            # saltation at the switch; n = gradient of the switching function
            grad = np.zeros(n)
            # a no-tension lift-off is where the force vanishes (x_c + (C/K) v_c = 0); every
            # touchdown is at x_c = 0 (testing x_c < 0 there took the lift-off's gradient
            # whenever the located touchdown lay a rounding error below the ground)
            if clip and ground:
                grad[dof - 1], grad[n - 1] = 1.0, c / k
            else:
                grad[dof - 1] = 1.0
            f_before = _field(system, ground, y_end)
            f_after = _field(system, not ground, y_end)
            denom = float(grad @ f_before)
            if denom != 0.0:
                salt = np.eye(n) + np.outer(f_after - f_before, grad) / denom
                q = _scaled(salt, scale) @ q
            ground = not ground
            switches += 1
        q, r = np.linalg.qr(q)
        logs += np.log(np.abs(np.diag(r)))
        y = y_end
        t += step
        if logs_half is None and t >= half - 1e-12:
            logs_half = logs.copy()
    return {
        "spectrum": np.sort(logs / duration)[::-1],
        "spectrum_half": np.sort((logs_half if logs_half is not None else logs) / half)[::-1],
        "contact_fraction": t_contact / duration,
        "switches": switches,
    }


def compiled_largest(systems, heights, duration, out):
    """Largest exponent of many undamped two-DOF drops on the compiled flow.

    Parameters
    ----------
    systems : sequence of TwoDOF
        Undamped systems with one M1, M2, K1 and g (K2 varies).
    heights : ndarray
        Their dropping heights in m.
    duration : float
        Simulated time in s.
    out : ndarray
        (n, 4) array filled with the exponent over T and over T/2, the
        contact fraction and the number of switches.

    Returns
    -------
    ndarray
        ``out``.
    """
    first = systems[0]
    k2 = np.array([s.K2 for s in systems])
    scales = np.array([fastest_rate(s) for s in systems])
    _tangent_kernels.largest_exponents(
        float(first.M1), float(first.M2), float(first.K1), k2, float(first.g),
        np.ascontiguousarray(heights, dtype=float), duration, scales, out,
    )  # fmt: skip
    return out
