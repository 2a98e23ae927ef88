"""The touchdown map and its exact Jacobian.

``P`` maps the state at one foot touchdown (``x2 = 0``, ``v2 < 0``; for the
one-DOF system ``x = 0``, ``v < 0``) to the state at the next, along the
exact flow (:class:`~bouncing.solvers.modes.ModeFlow`, switches located by
:func:`~bouncing.solvers.switches.next_switch`): a ground phase, a lift-off,
a flight, a touchdown.

Its Jacobian is assembled from exact pieces. Each mode is affine,
``y' = A y + b``, so its state-transition matrix over ``tau`` is
``expm(A tau)``. At lift-off the saltation matrix

    S = I + (f_flight - f_ground) grad(g)^T / (grad(g) . f_ground)

carries a perturbation across the switch; it is the identity without
damping (the foot force ``K2 x2`` vanishes where the switch happens) and not
with ``C2 > 0``. At the next touchdown the perturbation is projected onto
the section along the arriving flow,

    Pi = I - f grad(g)^T / (grad(g) . f).
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache
from typing import NamedTuple

import numpy as np
from scipy.linalg import expm

from .._validation import check_array, check_positive
from ..models import TwoDOF, check_system, mode_matrix
from ..solvers.modes import ModeFlow
from ..solvers.switches import contact_parts, next_switch, scan_spacing
from . import _touchdown_kernel

__all__ = [
    "difference_jacobian",
    "TouchdownStep",
    "touchdown_map",
    "section_coordinates",
    "interior_extrema",
    "HORIZON",
]

#: Longest ground or flight phase searched, in s (far longer than any bounce).
HORIZON = 60.0


class TouchdownStep(NamedTuple):
    """One application of the touchdown map.

    Attributes
    ----------
    state : ndarray
        The state ``(x..., v...)`` at the next touchdown.
    jacobian : ndarray
        ``d state / d start`` for perturbations of the start within the section
        (full ``(2 dof, 2 dof)`` matrix; its rows satisfy ``d x_c = 0``).
    ground_time : float
        Duration of the ground phase in s.
    flight_time : float
        Duration of the flight phase in s.
    lowest : float
        The foot's lowest point in the ground phase (m; ``x`` for one DOF).
    """

    state: np.ndarray
    jacobian: np.ndarray
    ground_time: float
    flight_time: float
    lowest: float


def section_coordinates(system) -> list[int]:
    """Indices of the state that are free on the touchdown section.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    list of int
        Every index but the contact coordinate's (``x2``, or ``x``).
    """
    c = system.dof - 1
    return [i for i in range(2 * system.dof) if i != c]


@lru_cache(maxsize=1024)
def _field(system, ground):
    # remembered per system (frozen, so hashable): an orbit search applies the
    # map to one system hundreds of times; read-only, since the arrays are shared
    a = mode_matrix(system, ground)
    b = np.zeros(2 * system.dof)
    b[system.dof :] = -system.g
    a.flags.writeable = b.flags.writeable = False
    return a, b


def _gradient(system, lift_off: bool):
    """Gradient of the switch function: x_c, or x_c + (C/K) v_c at a no-tension lift-off."""
    k, c, clip = contact_parts(system)
    grad = np.zeros(2 * system.dof)
    grad[system.dof - 1] = 1.0
    if clip and lift_off:
        grad[2 * system.dof - 1] = c / k
    return grad


def _no_switch(ground, y) -> ValueError:
    """The error for a phase from ``y`` that does not end within HORIZON."""
    what = "lift off" if ground else "touch down"
    return ValueError(
        f"the foot does not {what} within {HORIZON:g} s of the state {list(map(float, y))}: "
        "the state is not on a bouncing orbit"
    )


def _phase(system, ground, y, scan):
    """The phase that starts at ``y``: its end state, duration and flow."""
    k, c, clip = contact_parts(system)
    flow = ModeFlow(system, ground, y)
    tau = next_switch(flow, HORIZON, k, c, clip, scan)
    if tau is None:
        raise _no_switch(ground, y)
    return flow.state([tau])[0], float(tau), flow


def touchdown_map(system, y, compiled: bool = True) -> TouchdownStep:
    """Apply the touchdown map once, with its exact Jacobian.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    y : array_like
        A state at touchdown: contact coordinate 0 and its velocity < 0.
    compiled : bool, optional
        Use the compiled closed form of the undamped two-DOF system where it
        applies (``False`` forces the general path, its independent check).

    Returns
    -------
    TouchdownStep

    Raises
    ------
    ValueError
        When ``y`` is not at a touchdown, or a phase does not end.
    """
    check_system(system)
    y = check_array("y", y)
    dof = system.dof
    if y.shape != (2 * dof,):
        raise ValueError(f"y must be {2 * dof} finite numbers (x..., v...), got {y!r}")
    if abs(y[dof - 1]) > 1e-9 or y[2 * dof - 1] >= 0.0:
        raise ValueError(
            f"y must lie on the touchdown section (contact coordinate 0, its velocity < 0), "
            f"got x_c = {float(y[dof - 1])!r} m, v_c = {float(y[2 * dof - 1])!r} m/s"
        )
    y = y.copy()
    y[dof - 1] = 0.0  # on the section exactly
    if compiled and has_kernel(system):
        return _compiled(system, y)
    scan = scan_spacing(system)
    a_g, b_g = _field(system, True)
    a_f, b_f = _field(system, False)
    y_l, t_g, flow = _phase(system, True, y, scan)
    taus = np.linspace(0.0, t_g, 64)
    lowest = float(np.min(flow.contact_rows(taus)[0]))
    y_t, t_f, _ = _phase(system, False, y_l, scan)
    # ground flow, then the lift-off saltation, then the flight flow
    grad_l = _gradient(system, lift_off=True)
    f_minus = a_g @ y_l + b_g
    f_plus = a_f @ y_l + b_f
    salt = np.eye(2 * dof) + np.outer(f_plus - f_minus, grad_l) / (grad_l @ f_minus)
    phi = expm(a_f * t_f) @ salt @ expm(a_g * t_g)
    # the next touchdown: project along the arriving (flight) flow
    grad_t = _gradient(system, lift_off=False)
    f_t = a_f @ y_t + b_f
    proj = np.eye(2 * dof) - np.outer(f_t, grad_t) / (grad_t @ f_t)
    return TouchdownStep(y_t, proj @ phi, t_g, t_f, lowest)


def has_kernel(system) -> bool:
    """Whether the compiled touchdown map applies: the undamped two-DOF system.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    bool
    """
    return isinstance(system, TwoDOF) and system.C2 == 0.0


def touchdown_steps(system, y, k: int, K2: float | None = None) -> tuple:
    """``k`` touchdown maps from ``y`` in one compiled call (:func:`has_kernel`
    systems): what ``k`` calls of :func:`touchdown_map` give, without their
    checks and their Python overhead on each step.

    Parameters
    ----------
    system : TwoDOF
        An undamped two-DOF system.
    y : ndarray
        A state at touchdown (as for :func:`touchdown_map`).
    k : int
        Touchdowns, at least 1.
    K2 : float, optional
        Foot stiffness (N/m, > 0) in place of ``system.K2``: a continuation in K2
        evaluates many without building a system for each.

    Returns
    -------
    tuple
        ``(state, jacobian, time, lowest)``: the state after ``k`` touchdowns, the
        product of the steps' Jacobians, the total time (s) and the foot's lowest
        point (m).
    """
    s = system
    k2 = s.K2 if K2 is None else check_positive("K2", K2)
    state, jac = np.empty(4), np.empty((4, 4))
    time, lowest, status = _touchdown_kernel.touchdown_steps(
        s.M1, s.M2, s.K1, k2, s.g, np.asarray(y, dtype=float), int(k), HORIZON, state, jac
    )
    if status:  # the failing step's own error
        touchdown_map(dataclasses.replace(system, K2=k2), state)
        raise ValueError(f"the touchdown map failed from the state {list(map(float, state))}")
    return state, jac, time, lowest


def _compiled(system, y) -> TouchdownStep:
    """:func:`touchdown_map` for the undamped two-DOF system, compiled."""
    s = system
    state, jac = np.empty(4), np.empty((4, 4))
    t_g, t_f, lowest, status = _touchdown_kernel.touchdown_step(
        s.M1, s.M2, s.K1, s.K2, s.g, y, HORIZON, state, jac
    )
    if status:
        raise _no_switch(status == 1, y)  # 1: in the ground phase, 2: in flight
    return TouchdownStep(state, jac, t_g, t_f, lowest)


def interior_extrema(system, y, samples: int = 200) -> tuple:
    """How close the foot comes to the ground inside the phases after touchdown ``y``.

    A graze is a tangency of the foot with the ground inside a phase, where a
    new pair of switches is about to appear.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    y : array_like
        A state at touchdown.
    samples : int, optional
        Points per phase at which the contact coordinate is evaluated.

    Returns
    -------
    tuple of float
        ``(ground_max, flight_min)``: the largest interior local maximum of the
        contact coordinate in the ground phase (-inf if none) and the smallest
        interior local minimum in the flight phase (+inf if none), in m.
    """
    y = np.asarray(y, dtype=float)
    scan = scan_spacing(system)
    out = []
    for ground in (True, False):
        end, tau, flow = _phase(system, ground, y, scan)
        xc = flow.contact_rows(np.linspace(0.0, tau, samples))[0]
        inner = xc[1:-1]
        if ground:
            peak = (inner > xc[:-2]) & (inner > xc[2:])
            out.append(float(inner[peak].max()) if peak.any() else -np.inf)
        else:
            dip = (inner < xc[:-2]) & (inner < xc[2:])
            out.append(float(inner[dip].min()) if dip.any() else np.inf)
        y = end
    return tuple(out)


def difference_jacobian(system, y, eps: float = 1e-7) -> np.ndarray:
    """Central differences of the touchdown map in the section's coordinates,
    the independent check of :func:`touchdown_map`'s exact Jacobian.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    y : array_like
        A state at touchdown.
    eps : float, optional
        Relative step (absolute for entries below 1).

    Returns
    -------
    ndarray
        Square, rows and columns :func:`section_coordinates`.
    """
    y = np.asarray(y, dtype=float)
    free = section_coordinates(system)
    cols = []
    for i in free:
        d = np.zeros_like(y)
        d[i] = eps * max(1.0, abs(y[i]))
        plus, minus = touchdown_map(system, y + d).state, touchdown_map(system, y - d).state
        cols.append((plus - minus) / (2 * d[i]))
    return np.column_stack(cols)[free, :]
