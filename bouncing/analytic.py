"""Closed-form results of the thesis (Eqs. 3.4-3.6, Appendix B) and the exact
undamped one-DOF bouncing motion, used as checks on the integrators.
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import check_array, check_positive
from .models import G, OneDOF

__all__ = [
    "static_displacement",
    "travel_time",
    "corrected_ground_frequency",
    "ground_period",
    "flight_period",
    "one_dof_motion",
]


def static_displacement(M, K, g=G) -> float:
    """Static displacement of a mass resting on its spring (thesis Eq. 3.4).

    Parameters
    ----------
    M : float
        Mass in kg.
    K : float
        Spring stiffness in N/m.
    g : float, optional
        Gravitational acceleration in m/s^2.

    Returns
    -------
    float
        ``delta_st = M g / K`` in m.
    """
    return check_positive("M", M) * check_positive("g", g) / check_positive("K", K)


def travel_time(delta_st, h, g=G) -> float:
    """Time to travel the static displacement at the touchdown speed (thesis Eq. 3.5).

    Parameters
    ----------
    delta_st : float
        Static displacement in m (Eq. 3.4).
    h : float
        Dropping height in m.
    g : float, optional
        Gravitational acceleration in m/s^2.

    Returns
    -------
    float
        ``t_st = 2 delta_st / sqrt(2 g h)`` in s: the static displacement is
        travelled at the start and at the end of a ground mode.
    """
    delta_st = check_positive("delta_st", delta_st)
    h = check_positive("h", h)
    return 2.0 * delta_st / math.sqrt(2.0 * check_positive("g", g) * h)


def corrected_ground_frequency(f_ground, delta_st, h, g=G, t_st_decimals=None) -> float:
    """Ground-mode frequency corrected for the static-displacement travel
    (thesis Eq. 3.6): ``Omega_g = 1 / (1 / f_ground - t_st)``.

    Parameters
    ----------
    f_ground : float
        Ground-mode frequency in Hz (> 0).
    delta_st : float
        Static displacement in m (Eq. 3.4).
    h : float
        Dropping height in m.
    g : float, optional
        Gravitational acceleration in m/s^2.
    t_st_decimals : int or None, optional
        Round the travel time to this many decimals before applying Eq. 3.6,
        as the thesis's printed results imply; None keeps it unrounded.

    Returns
    -------
    float
        Omega_g in Hz.
    """
    f_ground = check_positive("f_ground", f_ground)
    t_st = travel_time(delta_st, h, g)
    if t_st_decimals is not None:
        t_st = round(t_st, int(t_st_decimals))
    period = 1.0 / f_ground - t_st
    if period <= 0.0:
        raise ValueError(
            f"f_ground = {f_ground!r} Hz is too high for this correction: its period "
            f"1/f_ground must exceed the travel time t_st = {t_st:.6g} s"
        )
    return 1.0 / period


def _one_dof(system):
    if not isinstance(system, OneDOF):
        raise ValueError(f"system must be a bouncing.OneDOF, got {type(system).__name__}")
    if system.C != 0.0:
        raise ValueError(f"system.C must be 0 for this closed form, got {system.C!r}")
    return system


def ground_period(system: OneDOF, h) -> float:
    """Duration of one ground mode of the undamped one-DOF system (thesis Eqs. B.1-B.2).

    ``t_g = [pi + 2 arctan(sqrt(M g / (2 K h)))] / omega_n``. The mass enters at
    ``x = 0`` with speed ``sqrt(2 g h)``; the equilibrium is a static
    displacement ``M g / K`` lower, so the ground mode is more than half an
    oscillation.

    Parameters
    ----------
    system : OneDOF
        The undamped one-DOF system.
    h : float
        Dropping height in m.

    Returns
    -------
    float
        The ground-mode duration in s.
    """
    s = _one_dof(system)
    h = check_positive("h", h)
    return (math.pi + 2.0 * math.atan(math.sqrt(s.M * s.g / (2.0 * s.K * h)))) / s.omega_n


def flight_period(h, g=G) -> float:
    """Duration of one flight mode (thesis Eq. B.3).

    Parameters
    ----------
    h : float
        Dropping height in m (the height of every bounce without damping).
    g : float, optional
        Gravitational acceleration in m/s^2.

    Returns
    -------
    float
        ``t_f = 2 sqrt(2 h / g)`` in s.
    """
    return 2.0 * math.sqrt(2.0 * check_positive("h", h) / check_positive("g", g))


def one_dof_motion(system: OneDOF, h, t):
    """Exact displacement and velocity of the undamped one-DOF system dropped
    from ``h`` (released at ``x = 0``, ``v = -sqrt(2 g h)``, ``t = 0``).

    The motion is periodic with period ``ground_period + flight_period``:
    a cosine about the static equilibrium in ground mode, a parabola in flight.

    Parameters
    ----------
    system : OneDOF
        The undamped one-DOF system.
    h : float
        Dropping height in m.
    t : array_like
        Times in s.

    Returns
    -------
    x, v : ndarray
        Displacement (m) and velocity (m/s), of the shape of ``t``.
    """
    s = _one_dof(system)
    h = check_positive("h", h)
    t = check_array("t", t, ndim=None, bound="nonnegative", unit="s")
    tg = ground_period(s, h)
    tf = flight_period(h, s.g)
    speed = math.sqrt(2.0 * s.g * h)
    w = s.omega_n
    delta = s.M * s.g / s.K
    tau = np.mod(t, tg + tf)
    in_ground = tau <= tg
    xg = -delta + delta * np.cos(w * tau) - (speed / w) * np.sin(w * tau)
    vg = -delta * w * np.sin(w * tau) - speed * np.cos(w * tau)
    sf = tau - tg
    xf = speed * sf - 0.5 * s.g * sf * sf
    vf = speed - s.g * sf
    return np.where(in_ground, xg, xf), np.where(in_ground, vg, vf)
