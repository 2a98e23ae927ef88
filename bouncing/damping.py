"""Foot damping (thesis Section 4.3): bounce counts, settling, and the
critical damping above which the system never leaves the ground."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ._validation import check_interval, check_nonnegative, check_positive
from .modal import static_equilibrium
from .models import CONTACT_LAWS, OneDOF, TwoDOF
from .solvers import THESIS_DT, simulate
from .trajectory import Trajectory

__all__ = [
    "bounce_summary",
    "tradeoff",
    "count_bounces",
    "settling_time",
    "with_damping",
    "CriticalDamping",
    "critical_damping",
    "step_error",
]


def count_bounces(traj: Trajectory) -> int:
    """Number of flight phases after the first touchdown: the lift-offs.

    A drop starts at its first touchdown, so every ground-to-flight switch of
    the run is one bounce (the last flight may be cut short by the run's end).

    Parameters
    ----------
    traj : Trajectory
        A run.

    Returns
    -------
    int
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(f"traj must be a bouncing.Trajectory, got {type(traj).__name__}")
    c = traj.contact
    return int(np.count_nonzero(c[:-1] & ~c[1:]))


def _equilibrium_energy(system) -> float:
    """Mechanical energy (same reference as Trajectory.energy) at static equilibrium."""
    x = static_equilibrium(system)[None, :]
    return float(system.energy(x, np.zeros_like(x), True)[0])


def settling_time(traj: Trajectory, fraction=0.01) -> float:
    """Time after which the energy above static equilibrium stays small.

    Parameters
    ----------
    traj : Trajectory
        A damped run.
    fraction : float, optional
        Fraction of the initial excess energy that counts as at rest.

    Returns
    -------
    float
        The time in s; NaN if the run ends before that.
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(f"traj must be a bouncing.Trajectory, got {type(traj).__name__}")
    fraction = check_positive("fraction", fraction)
    excess = traj.energy() - _equilibrium_energy(traj.system)
    above = np.flatnonzero(excess > fraction * excess[0])
    if above.size and above[-1] == traj.n - 1:
        return float("nan")
    return float(traj.t[above[-1] + 1]) if above.size else 0.0


def with_damping(system, c):
    """A copy of a system with its contact damper set.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system.
    c : float
        Contact damping in N s/m (>= 0): ``C2`` of a two-DOF system, ``C`` of a
        one-DOF system.

    Returns
    -------
    OneDOF or TwoDOF
    """
    c = check_nonnegative("C2" if isinstance(system, TwoDOF) else "C", c)
    if isinstance(system, TwoDOF):
        return dataclasses.replace(system, C2=c)
    if isinstance(system, OneDOF):
        return dataclasses.replace(system, C=c)
    raise ValueError(f"system must be a bouncing.OneDOF or bouncing.TwoDOF, got {system!r}")


@dataclass(frozen=True)
class CriticalDamping:
    """Result of :func:`critical_damping`.

    Attributes
    ----------
    value : float
        Smallest damping (N s/m) found for which the system never leaves the
        ground, to within ``tolerance``.
    tolerance : float
        Width of the final bisection interval (N s/m).
    checked : ndarray
        Damping values of the monotonicity check (N s/m).
    bounces : ndarray
        Bounce count at each checked value.
    monotone : bool
        Whether "never leaves the ground" switched on exactly once over the
        checked values (if not, ``value`` is only the switch bisection found).
    contact_law : str
        The contact law of the system.
    """

    value: float
    tolerance: float
    checked: np.ndarray
    bounces: np.ndarray
    monotone: bool
    contact_law: str


def critical_damping(
    system, h, bracket=(0.0, 1500.0), tol=0.1, duration=14.0, dt=THESIS_DT, n_check=21
) -> CriticalDamping:
    """Smallest contact damping for which the dropped system never leaves the
    ground after its first touchdown (thesis Section 4.3, "critical system
    damping for bouncing"), by bisection.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system; its damping is replaced by the trial values.
    h : float
        Dropping height in m.
    bracket : (float, float), optional
        Damping values (N s/m) known to bounce (low) and not to (high).
    tol : float, optional
        Bisection stops when the interval is narrower than ``tol`` (N s/m).
    duration, dt : float, optional
        Length and time step of each trial run (s).
    n_check : int, optional
        Number of evenly spaced values over the bracket at which the property
        is checked for monotonicity (the bisection assumes it).

    Returns
    -------
    CriticalDamping
    """
    h = check_positive("h", h)
    tol = check_positive("tol", tol)
    lo, hi = check_interval("bracket", bracket, "N s/m", nonnegative=True)
    n_check = int(n_check)
    if n_check < 2:
        raise ValueError(f"n_check must be >= 2, got {n_check!r}")

    def bounces(c):
        return count_bounces(simulate(with_damping(system, c), h, duration, dt=dt))

    if bounces(lo) == 0:
        raise ValueError(
            f"bracket = {bracket!r} does not bracket the critical damping: the system "
            f"already stays on the ground at the low end ({lo!r} N s/m)"
        )
    if bounces(hi) > 0:
        raise ValueError(
            f"bracket = {bracket!r} does not bracket the critical damping: the system "
            f"still bounces at the high end ({hi!r} N s/m)"
        )
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if bounces(mid) > 0:
            lo = mid
        else:
            hi = mid
    checked = np.linspace(float(bracket[0]), float(bracket[1]), n_check)
    counts = np.array([bounces(float(c)) for c in checked])
    stays = counts == 0
    switches = np.count_nonzero(stays[1:] != stays[:-1])
    return CriticalDamping(
        value=float(hi),
        tolerance=float(hi - lo),
        checked=checked,
        bounces=counts,
        monotone=bool(switches == 1),
        contact_law=system.contact_law,
    )


def step_error(dts, K2=1860.0, C2=25.0, h=0.5, duration=3.0, reference=1e-6) -> dict:
    """RK4's displacement error with a foot damper, per time step.

    With damping the ground force jumps at touchdown (from 0 to ``C2 |v2|``), so
    a step that straddles it is only first-order accurate.

    Parameters
    ----------
    dts : sequence of float
        RK4 steps in s (multiples of the coarsest's divisor grid).
    K2, C2, h : float, optional
        Foot stiffness (N/m), foot damping (N s/m), dropping height (m).
    duration : float, optional
        Length of each run in s.
    reference : float, optional
        Step of the reference run in s.

    Returns
    -------
    dict
        Per (contact law, mode selection), the largest displacement error (m)
        at each step, on the coarsest step's grid.
    """
    dts = np.asarray(dts, dtype=float)
    grid = float(dts.max())
    out = {"dt": dts}
    for law in CONTACT_LAWS:
        system = TwoDOF(K2=K2, C2=C2, contact_law=law)
        ref = simulate(system, h, duration, dt=reference, save_every=int(round(grid / reference)))
        for sel in ("stage", "step"):
            errs = []
            for dt in dts:
                run = simulate(
                    system,
                    h,
                    duration,
                    dt=float(dt),
                    mode_selection=sel,
                    save_every=int(round(grid / dt)),
                )
                errs.append(float(np.max(np.abs(run.x - ref.x))))
            out[(law, sel)] = np.array(errs)
    return out


def bounce_summary(system, h, duration=30.0, visible_hop=1e-3) -> dict:
    """Bounces and time to rest of one damped drop.

    Parameters
    ----------
    system : TwoDOF
        The damped system.
    h : float
        Dropping height in m.
    duration : float, optional
        Length of the run in s.
    visible_hop : float, optional
        Foot clearance (m) a lift-off needs to count as ``visible``.

    Returns
    -------
    dict
        ``bounces`` (every lift-off), ``visible`` (those whose foot clears
        ``visible_hop``), ``clearances`` (m), ``settling`` (s; energy within 1 % of
        equilibrium, NaN when not reached) and the ``trajectory``.
    """
    traj = simulate(system, h, duration)
    x2 = traj.x[:, 1]
    c = traj.contact
    lift = np.flatnonzero(c[:-1] & ~c[1:]) + 1
    land = np.flatnonzero(~c[:-1] & c[1:]) + 1
    heights = []
    for start in lift:
        after = land[land > start]
        stop = after[0] if after.size else traj.n
        heights.append(float(x2[start:stop].max()))
    heights = np.array(heights)
    return {
        "bounces": count_bounces(traj),
        "visible": int(np.count_nonzero(heights >= visible_hop)),
        "clearances": heights,
        "settling": settling_time(traj),
        "trajectory": traj,
    }


def tradeoff(C2_values, K2=1860.0, h=0.5, law="linear", duration=30.0) -> dict:
    """Bounce count and settling time against foot damping.

    Parameters
    ----------
    C2_values : sequence of float
        Foot damping values in N s/m.
    K2, h : float, optional
        Foot stiffness (N/m) and dropping height (m).
    law : {"linear", "no-tension"}, optional
        The contact law.
    duration : float, optional
        Length of each run in s.

    Returns
    -------
    dict
        Arrays ``C2``, ``bounces``, ``visible`` and ``settling``.
    """
    bounces, visible, settle = [], [], []
    for c in C2_values:
        s = bounce_summary(TwoDOF(K2=K2, C2=float(c), contact_law=law), h, duration)
        bounces.append(s["bounces"])
        visible.append(s["visible"])
        settle.append(s["settling"])
    return {
        "C2": np.asarray(C2_values, dtype=float),
        "bounces": np.array(bounces),
        "visible": np.array(visible),
        "settling": np.array(settle),
    }
