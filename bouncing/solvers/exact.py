"""Exact event-driven simulation.

Each mode is linear with constant forcing, so within a mode the motion has a
closed form: in ground mode a sum of exponentials about the static
equilibrium (eigen-decomposition of the mode matrix), in flight a free fall
of the centre of mass plus the leg oscillation (two-DOF) or a parabola
(one-DOF). A switch happens where the contact function

    e = x_c                              (linear contact law, or no damping)
    e = max(x_c, x_c + (C / K) v_c)      (no-tension law with a damper)

changes sign (ground mode is e <= 0; x_c is the contact coordinate, x or
x2). Switch times are found by scanning the closed form on a fine grid and
bisecting to machine precision. No double crossing is missed: between two
scan points where e keeps its sign, e cannot reach zero when the scan
points lie farther from zero than ``a_max * delta**2 / 8``, with ``a_max`` a
bound on |e''| over the interval taken from the closed form; otherwise the
segment is refined.
"""

from __future__ import annotations

import cmath
import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from .._validation import check_positive
from ..models import fastest_rate, mode_matrix, sample_count
from ..trajectory import Trajectory
from . import _exact_kernels
from ._exact_kernels import MIN_GAP
from .registry import Solver, register_solver

__all__ = [
    "ExactRun",
    "simulate_exact",
    "ModeFlow",
    "ground_modes",
    "contact_parts",
    "next_switch",
    "scan_spacing",
    "touchdown_section",
    "MIN_GAP",
    "EXACT",
]

_EPS = np.finfo(float).eps


@lru_cache(maxsize=256)
def ground_modes(system):
    """Static equilibrium and eigen-decomposition of the ground-mode matrix.

    The general (damped or undamped) form; the undamped two-DOF system's
    compiled path uses the real closed form of
    :func:`bouncing.models.ground_mode_shapes` instead.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system (hashable: the result is cached).

    Returns
    -------
    tuple
        ``(y_eq, lam, vec, inv)``: equilibrium state, eigenvalues,
        eigenvectors (columns) and their inverse.
    """
    a = mode_matrix(system, True)
    b = np.zeros(2 * system.dof)
    b[system.dof :] = -system.g
    lam, vec = np.linalg.eig(a)
    return -np.linalg.solve(a, b), lam, vec, np.linalg.inv(vec)


class ModeFlow:
    """Closed-form flow of one mode of a system, started from a state ``y0``.

    ``state(tau)`` returns the states (rows: x..., v...) at the times ``tau``
    (an array, s, from the start); ``curvature_bound(T)`` bounds the second
    derivative of the contact function's parts over ``[0, T]``.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    ground : bool
        True for ground mode, False for flight mode.
    y0 : array_like
        The state ``(x..., v...)`` at the start of the mode.
    """

    def __init__(self, system, ground: bool, y0):
        self.system = system
        self.ground = ground
        self.dof = system.dof
        self.y0 = np.asarray(y0, dtype=float)
        s = system
        if ground:
            self.y_eq, self.lam, self.vec, inv = ground_modes(s)
            d = self.y0 - self.y_eq
            n = 2 * self.dof
            # modal coordinates, summed in a fixed order (no BLAS)
            self.coef = np.array(
                [sum(inv[i, j] * d[j] for j in range(n)) for i in range(n)], dtype=complex
            )
        else:
            # flight: free fall of the centre of mass, plus (two-DOF) the leg
            # oscillation r = x1 - x2 at omega_b; one-DOF has no oscillation
            if self.dof == 2:
                x1, x2, v1, v2 = self.y0
                self.m = s.M1 + s.M2
                self.xc = (s.M1 * x1 + s.M2 * x2) / self.m
                self.vc = (s.M1 * v1 + s.M2 * v2) / self.m
                self.w = math.sqrt(s.K1 * self.m / (s.M1 * s.M2))
                self.r0, self.u0 = x1 - x2, v1 - v2
                self.share = (s.M2 / self.m, s.M1 / self.m)  # x1 = xc + a r, x2 = xc - b r
            else:
                self.xc, self.vc = float(self.y0[0]), float(self.y0[1])
                self.w, self.r0, self.u0, self.share = 1.0, 0.0, 0.0, (0.0, 0.0)

    def _flight(self, tau, sin, cos):
        """Centre-of-mass position and velocity and the leg oscillation
        (r, dr/dt) in flight; ``sin``/``cos`` from math (scalars) or numpy."""
        g = self.system.g
        sn, cs = sin(self.w * tau), cos(self.w * tau)
        return (
            self.xc + self.vc * tau - 0.5 * g * tau * tau,
            self.vc - g * tau,
            self.r0 * cs + self.u0 / self.w * sn,
            -self.r0 * self.w * sn + self.u0 * cs,
        )

    def _ground_rows(self, tau, rows):
        """Rows of the ground-mode state at the times ``tau`` (an array)."""
        ex = np.exp(self.lam[:, None] * tau[None, :])
        out = []
        for row in rows:
            w = self.vec[row, :] * self.coef
            acc = np.zeros(tau.size, dtype=complex)
            for k in range(2 * self.dof):  # fixed order, elementwise: no BLAS
                acc = acc + w[k] * ex[k]
            out.append(self.y_eq[row] + acc.real)
        return out

    def contact_at(self, tau: float):
        """Contact coordinate and velocity at one time, in plain Python floats
        (the root finder's hot path: no array overhead)."""
        c = self.dof - 1
        if self.ground:
            if not hasattr(self, "_wl"):
                self._wl = [
                    (complex(self.vec[c, k] * self.coef[k]),
                     complex(self.vec[c + self.dof, k] * self.coef[k]), complex(self.lam[k]))
                    for k in range(2 * self.dof)
                ]  # fmt: skip
            xs = vs = 0.0
            for wx, wv, lam in self._wl:  # fixed order
                ex = cmath.exp(lam * tau)
                xs += (wx * ex).real
                vs += (wv * ex).real
            return float(self.y_eq[c]) + xs, float(self.y_eq[c + self.dof]) + vs
        xc, vc, r, u = self._flight(tau, math.sin, math.cos)
        return xc - self.share[1] * r, vc - self.share[1] * u

    def contact_rows(self, tau):
        """Contact coordinate and its velocity at times ``tau``: only the two
        rows the switch test needs (the scan's hot path)."""
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        c = self.dof - 1
        if self.ground:
            return tuple(self._ground_rows(tau, (c, c + self.dof)))
        xc, vc, r, u = self._flight(tau, np.sin, np.cos)
        return xc - self.share[1] * r, vc - self.share[1] * u

    def state(self, tau) -> np.ndarray:
        """States at times ``tau`` (s), shape (len(tau), 2 dof)."""
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        if self.ground:
            return np.column_stack(self._ground_rows(tau, range(2 * self.dof)))
        xc, vc, r, u = self._flight(tau, np.sin, np.cos)
        if self.dof == 1:
            return np.column_stack([xc, vc])
        a, b = self.share
        return np.column_stack([xc + a * r, xc - b * r, vc + a * u, vc - b * u])

    def curvature_bound(self, T: float, order: int = 2) -> float:
        """Bound on |d^order x_c / dt^order| over [0, T]."""
        c = self.dof - 1
        if self.ground:
            amp = np.abs(self.vec[c, :] * self.coef) * np.abs(self.lam) ** order
            grow = np.exp(np.maximum(self.lam.real, 0.0) * T)
            return float(np.sum(amp * grow))
        amp = math.hypot(self.r0, self.u0 / self.w) * self.share[1]  # zero for one DOF
        return (self.system.g if order == 2 else 0.0) + amp * self.w**order


def contact_parts(system):
    """The contact spring of a system and whether its law clips.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    tuple
        ``(stiffness, damping, clip)``: N/m, N s/m, and True for the
        no-tension law with a damper.
    """
    if system.dof == 1:
        k, c = system.K, system.C
    else:
        k, c = system.K2, system.C2
    return k, c, system.contact_law == "no-tension" and c > 0.0


def scan_spacing(system) -> float:
    """Spacing of the switch scan.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    float
        A quarter of 1/omega of the fastest mode, in s; refinement near zeros
        of the contact function does the rest.
    """
    return 0.25 / fastest_rate(system)


def _ef(flow, taus, k, c, clip):
    """Contact function along a flow at times ``taus``: ground mode is <= 0
    (the same condition as ``system.in_contact``)."""
    xc, vc = flow.contact_rows(taus)
    if not clip:
        return xc
    return np.maximum(xc, xc + (c / k) * vc)


def next_switch(flow, horizon, k, c, clip, scan):
    """First time at which the contact function leaves the current mode.

    Parameters
    ----------
    flow : ModeFlow
        The current mode's flow.
    horizon : float
        Latest time searched, in s from the start of ``flow``.
    k, c, clip
        The contact spring, as :func:`contact_parts` returns it.
    scan : float
        Scan spacing in s (:func:`scan_spacing`).

    Returns
    -------
    float or None
        The switch time in (0, horizon], or None when there is none.
    """
    ground = flow.ground
    a2 = flow.curvature_bound(horizon, 2)
    a3 = flow.curvature_bound(horizon, 3) if clip else 0.0
    bound = a2 + (c / k) * a3 if clip else a2  # bounds |f''| of both parts

    def wrong(vals):  # on the other mode's side
        return vals > 0.0 if ground else vals <= 0.0

    def safe(lo_v, hi_v, width):
        """Segments proven free of a crossing (arrays or scalars)."""
        margin = bound * width * width / 8.0
        if ground:
            return np.maximum(lo_v, hi_v) + margin < 0.0
        return np.minimum(lo_v, hi_v) - margin > 0.0

    # a short first step, proven on the right side from the initial slope of
    # x_c; two switches closer than MIN_GAP are not resolved
    e0 = _ef(flow, [0.0], k, c, clip)[0]
    slope = abs(float(flow.contact_rows([0.0])[1][0]))
    start = 0.0
    if abs(e0) < 1e-9:
        start = min(scan, slope / bound) if (bound > 0.0 and slope > 0.0) else 0.0
        start = max(start, MIN_GAP)
    t0 = start
    while t0 < horizon:
        n = 256
        taus = t0 + scan * np.arange(n + 1)
        if taus[-1] >= horizon:  # the last chunk ends exactly at the horizon
            taus = np.append(taus[taus < horizon], horizon)
        vals = _ef(flow, taus, k, c, clip)
        bad = np.flatnonzero(wrong(vals))
        first_bad = bad[0] if bad.size else None
        stop = first_bad if first_bad is not None else vals.size - 1
        # segments before the first sign change must be proven free of crossings
        ok = safe(vals[:stop], vals[1 : stop + 1], np.diff(taus[: stop + 1]))
        for j in np.flatnonzero(~ok):
            found = _refine(flow, taus[j], taus[j + 1], k, c, clip, wrong, safe, 0)
            if found is not None:
                return _bisect(flow, found[0], found[1], k, c, clip, wrong)
        if first_bad is not None:
            if first_bad == 0:
                return _bisect(flow, 0.0, taus[0], k, c, clip, wrong) if taus[0] > 0 else 0.0
            return _bisect(flow, taus[first_bad - 1], taus[first_bad], k, c, clip, wrong)
        t0 = taus[-1]
        if taus[-1] >= horizon:
            break
    return None


def _refine(flow, a, b, k, c, clip, wrong, safe, depth):
    """Search [a, b] for a point on the wrong side; return a bracket or None."""
    taus = np.linspace(a, b, 9)
    vals = _ef(flow, taus, k, c, clip)
    bad = np.flatnonzero(wrong(vals))
    if bad.size:
        i = bad[0]
        return (taus[i - 1], taus[i]) if i > 0 else (a, taus[0])
    if depth >= 30:
        return None  # a grazing contact closer than the refinement resolves
    ok = safe(vals[:-1], vals[1:], np.diff(taus))
    for j in np.flatnonzero(~ok):
        found = _refine(flow, taus[j], taus[j + 1], k, c, clip, wrong, safe, depth + 1)
        if found is not None:
            return found
    return None


def _bisect(flow, a, b, k, c, clip, wrong):
    """Locate the switch in [a, b] (a on the right side, b on the wrong one)
    to machine precision: one 64-section, then Brent's method on the closed
    form; return the first time found on the wrong side."""
    taus = np.linspace(a, b, 65)
    bad = np.flatnonzero(wrong(_ef(flow, taus, k, c, clip)))
    i = bad[0] if bad.size else 64
    if i == 0:
        return a
    a, b = taus[i - 1], taus[i]

    ratio = c / k

    def f(tau):
        xc, vc = flow.contact_at(float(tau))
        return max(xc, xc + ratio * vc) if clip else xc

    fa, fb = f(a), f(b)
    if fa == 0.0 or fb == 0.0 or np.sign(fa) == np.sign(fb):
        root = b  # touching zero: the wrong-side end is the switch
    else:
        root = brentq(f, a, b, xtol=1e-16, rtol=4.0 * _EPS, maxiter=200)
    # step to the first float on the wrong side (at most a few ulps away)
    for _ in range(64):
        if wrong(f(root)) or root >= b:
            return min(root, b)
        root = np.nextafter(root, np.inf)
    return b


class ExactRun(NamedTuple):
    """Result of :func:`simulate_exact`.

    Attributes
    ----------
    t : ndarray
        Sample times in s.
    states : ndarray
        States at the samples, rows ``(x..., v...)``.
    contact : ndarray
        Ground-mode flags at the samples.
    events : ndarray
        Switch times in s (the first switch of a drop is a lift-off;
        touchdowns and lift-offs alternate).
    event_states : ndarray
        States at the switches, rows ``(x..., v...)``.
    """

    t: np.ndarray
    states: np.ndarray
    contact: np.ndarray
    events: np.ndarray
    event_states: np.ndarray


def simulate_exact(system, y0, duration, dt, compiled=True) -> ExactRun:
    """Exact event-driven run sampled every ``dt`` from state ``y0``.

    The undamped two-DOF system runs on the compiled closed form of
    :mod:`bouncing.solvers._exact_kernels` (``compiled=False`` forces the
    general path below, which the tests compare it with).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    y0 : array_like
        Initial state ``(x..., v...)``.
    duration : float
        Simulated time in s; the last sample is at ``floor(duration / dt) * dt``.
    dt : float
        Sampling interval in s (switch times do not depend on it).
    compiled : bool, optional
        Use the compiled path where it applies.

    Returns
    -------
    ExactRun
    """
    if compiled and system.dof == 2 and system.C2 == 0.0:
        return _simulate_compiled(system, y0, duration, dt)
    dof = system.dof
    k, c, clip = contact_parts(system)
    n = sample_count(duration, dt)
    t_grid = np.arange(n + 1) * dt
    states = np.empty((n + 1, 2 * dof))
    y = np.asarray(y0, dtype=float).copy()
    ground = bool(system.in_contact(y[dof - 1], y[2 * dof - 1]))
    scan = scan_spacing(system)
    t = 0.0
    events = []
    event_states = []
    filled = 0
    while True:
        flow = ModeFlow(system, ground, y)
        tau = next_switch(flow, t_grid[-1] - t, k, c, clip, scan)
        end = t_grid[-1] if tau is None else t + tau
        # samples in [t, end): by the closed form of this mode
        upto = int(np.searchsorted(t_grid, end, side="left"))
        if tau is None:
            upto = n + 1
        if upto > filled:
            states[filled:upto] = flow.state(t_grid[filled:upto] - t)
            filled = upto
        if tau is None:
            break
        y = flow.state([tau])[0]
        t = end
        events.append(t)
        event_states.append(y.copy())
        ground = not ground
    contact = system.in_contact(states[:, dof - 1], states[:, 2 * dof - 1])
    return ExactRun(
        t_grid, states, contact, np.array(events), np.array(event_states).reshape(-1, 2 * dof)
    )


def _simulate_compiled(system, y0, duration, dt):
    """:func:`simulate_exact` for the undamped two-DOF system, compiled."""
    s = system
    n = sample_count(duration, dt)
    states = np.empty((n + 1, 4))
    y0 = np.asarray(y0, dtype=float)
    room = 64 + int(8 * duration)  # about four bounces a second; grown when short
    while True:
        event_t, event_y = np.empty(room), np.empty((room, 4))
        count = _exact_kernels.sample_run(
            s.M1, s.M2, s.K1, s.K2, s.g, y0, dt, states, event_t, event_y
        )
        if count >= 0:
            break
        room *= 4
    contact = system.in_contact(states[:, 1], states[:, 3])
    return ExactRun(
        np.arange(n + 1) * dt, states, contact, event_t[:count].copy(), event_y[:count].copy()
    )


def touchdown_section(traj):
    """Poincare section at foot touchdown (x_c = 0, moving down).

    Parameters
    ----------
    traj : Trajectory
        A run of ``simulate(..., method="exact")``.

    Returns
    -------
    ndarray
        The state at every touchdown of the run, rows ``(x..., v...)``.
    """
    if not isinstance(traj, Trajectory) or traj.method != "exact":
        raise ValueError("traj must be a Trajectory from simulate(..., method='exact')")
    states = traj.options["event_states"]
    dof = traj.system.dof
    falling = states[:, 2 * dof - 1] < 0.0  # touchdowns: contact point moving down
    return states[falling]


def _steps(system, duration, dt):
    """Sampling settings of an exact run: ``(duration, dt, n_samples)``."""
    duration = check_positive("duration", duration)
    dt = check_positive("dt", dt)
    if dt > duration:
        raise ValueError(f"dt must be <= duration ({duration!r} s), got {dt!r}")
    return duration, dt, sample_count(duration, dt)


def _run(system, y0, n_steps, dt, mode_selection, save_every):
    step = dt * save_every
    run = simulate_exact(system, y0, n_steps * dt, step)
    dof = system.dof
    return Trajectory(
        t=run.t,
        x=np.ascontiguousarray(run.states[:, :dof]),
        v=np.ascontiguousarray(run.states[:, dof:]),
        contact=run.contact,
        system=system,
        h=None,
        dt=step,
        method="exact",
        options={
            "events": run.events,
            "event_states": run.event_states,
            "save_every": save_every,
            "step": dt,
        },
    )


#: Closed-form propagation of each mode, switches to machine precision.
EXACT = register_solver(
    Solver(
        name="exact",
        summary="closed-form modes, switch times to machine precision, sampled every dt",
        steps=_steps,
        run=_run,
    )
)
