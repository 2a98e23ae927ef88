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

The tangent norm weights positions by the angular frequency of the fastest
mode (:func:`bouncing.exact.fastest_rate`), so a position error counts as
the velocity error it turns into within a bounce; in plain SI units the norm
of a tangent vector swings by a factor omega^2 within every ground phase.
The limit T -> inf does not depend on the norm; finite-time values of a
regular orbit do, as ln(c T) / T with c of order one.

:func:`largest_exponents` is the fast path for many undamped two-DOF drops
(maps and sweeps): one tangent vector carried by the compiled closed-form
flow of :mod:`bouncing._flow_kernels`, started along the release, with the
same norm. It agrees with :func:`lyapunov_spectrum` event for event on
regular orbits (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from . import _flow_kernels
from ._validation import check_positive, check_positive_values
from .exact import (
    ModeFlow,
    _contact_parts,
    _ground_modes,
    _next_switch,
    fastest_rate,
    scan_spacing,
)
from .integrators import check_system, release_velocity
from .models import TwoDOF, mode_matrix

__all__ = ["LyapunovSpectrum", "lyapunov_spectrum", "ExponentBatch", "largest_exponents"]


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

    @property
    def largest_late(self) -> float:
        """The largest exponent over the second half of the run, [T/2, T]:
        ``2 lambda(T) - lambda(T/2)`` (1/s). It drops the transient, so a
        tangent vector that grows only linearly (a regular orbit) gives
        about 2 ln(2) / T instead of ln(c T) / T."""
        return float(2.0 * self.exponents[0] - self.exponents_half[0])


def _transition(system, ground, flow, tau):
    """State-transition matrix of one mode over ``tau``."""
    if ground:
        _, lam, vec, inv = _ground_modes(system)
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
        tau = _next_switch(flow, horizon, k, c, clip, scan)
        step = horizon if tau is None else tau
        q = _scaled(_transition(system, ground, flow, step), scale) @ q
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
    return LyapunovSpectrum(
        exponents=np.sort(logs / duration)[::-1],
        exponents_half=np.sort((logs_half if logs_half is not None else logs) / half)[::-1],
        duration=duration,
        contact_fraction=t_contact / duration,
        switches=switches,
    )


@dataclass(frozen=True, eq=False)
class ExponentBatch:
    """Result of :func:`largest_exponents`, one entry per (K2, h) pair.

    Attributes
    ----------
    K2, h : ndarray
        Foot stiffness (N/m) and dropping height (m).
    exponent, exponent_half : ndarray
        Largest Lyapunov exponent (1/s) over the run and over its first half.
    contact_fraction : ndarray
        Fraction of the run in ground mode.
    switches : ndarray
        Number of mode switches (float; NaN for ``"rk4"``, as is the contact
        fraction).
    duration : float
        Simulated time in s.
    method : str
        ``"exact"`` (tangent vector on the exact flow) or ``"rk4"``
        (two-trajectory estimate, :func:`bouncing.indicators.finite_time_lyapunov`).
    """

    K2: np.ndarray
    h: np.ndarray
    exponent: np.ndarray
    exponent_half: np.ndarray
    contact_fraction: np.ndarray
    switches: np.ndarray
    duration: float
    method: str

    @property
    def exponent_late(self) -> np.ndarray:
        """Exponent over the second half of the run, ``2 exponent - exponent_half``
        (see :attr:`LyapunovSpectrum.largest_late`)."""
        return 2.0 * self.exponent - self.exponent_half

    def __repr__(self) -> str:
        n, T = self.K2.size, self.duration
        return f"ExponentBatch(n={n}, duration={T} s, method={self.method!r})"


def _pairs(K2, h):
    """K2 and h as equal-length 1-D float arrays (scalars broadcast)."""
    try:
        k2, hh = np.broadcast_arrays(
            np.atleast_1d(np.asarray(K2, dtype=float)), np.atleast_1d(np.asarray(h, dtype=float))
        )
    except (TypeError, ValueError):
        raise ValueError(
            f"K2 and h must be numbers or equal-length sequences, got K2={K2!r}, h={h!r}"
        ) from None
    k2, hh = np.ascontiguousarray(k2.ravel()), np.ascontiguousarray(hh.ravel())
    if k2.size == 0:
        raise ValueError("K2 and h must not be empty")
    return check_positive_values("K2", k2), check_positive_values("h", hh)


def largest_exponents(
    K2,
    h,
    duration=1000.0,
    method="exact",
    dt=1e-3,
    M1=10.0,
    M2=1.0,
    K1=1000.0,
    g=9.81,
    chunk=None,
    progress=None,
) -> ExponentBatch:
    """Largest Lyapunov exponent of many undamped two-DOF drops at once.

    Parameters
    ----------
    K2, h : float or array_like
        Foot stiffness values (N/m) and dropping heights (m), broadcast
        against each other.
    duration : float, optional
        Simulated time in s.
    method : {"exact", "rk4"}, optional
        ``"exact"``: one tangent vector on the exact flow (module docstring).
        ``"rk4"``: the two-trajectory estimate with RK4 at ``dt``, the
        thesis's own integrator (as :func:`bouncing.indicators.finite_time_lyapunov`,
        renormalised every 0.5 s, mode tested at every stage).
    dt : float, optional
        RK4 step in s (``method="rk4"`` only).
    M1, M2, K1, g : float, optional
        The fixed parameters of the thesis's two-DOF system.
    chunk : int, optional
        Pairs per call of the compiled kernel (default: all at once); results
        do not depend on it.
    progress : callable, optional
        Called as ``progress(done, total)`` after each chunk.
    """
    from .indicators import two_trajectory_batch

    k2, hh = _pairs(K2, h)
    duration = check_positive("duration", duration)
    if method not in ("exact", "rk4"):
        raise ValueError(f"method must be one of 'exact', 'rk4', got {method!r}")
    for name, value in (("M1", M1), ("M2", M2), ("K1", K1), ("g", g)):
        check_positive(name, value)
    chunk = k2.size if chunk is None else int(check_positive("chunk", chunk))
    out = np.empty((k2.size, 4))
    for start in range(0, k2.size, chunk):
        part = slice(start, min(start + chunk, k2.size))
        if method == "exact":
            scales = np.array(
                [fastest_rate(TwoDOF(K2=k, M1=M1, M2=M2, K1=K1, g=g)) for k in k2[part]]
            )
            _flow_kernels.largest_exponents(
                float(M1), float(M2), float(K1), k2[part], float(g), hh[part], duration, scales,
                out[part],
            )  # fmt: skip
        else:
            out[part, 0], out[part, 1] = two_trajectory_batch(
                k2[part], hh[part], duration, dt, M1=M1, M2=M2, K1=K1, g=g
            )
            out[part, 2:] = np.nan  # not tracked by the two-trajectory estimate
        if progress is not None:
            progress(part.stop, k2.size)
    return ExponentBatch(
        K2=k2,
        h=hh,
        exponent=out[:, 0].copy(),
        exponent_half=out[:, 1].copy(),
        contact_fraction=out[:, 2].copy(),
        switches=out[:, 3].copy(),
        duration=duration,
        method=method,
    )
