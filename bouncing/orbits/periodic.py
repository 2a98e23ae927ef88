"""Periodic orbits of the touchdown map by Newton's method.

A period-``k`` orbit is a fixed point of ``P^k``
(:func:`~bouncing.orbits.touchdown.touchdown_map`).
Without damping the energy is conserved, so the search runs on the energy
surface of a drop from height ``h``: the unknowns are the body's ``x1`` and
``v1`` at touchdown, and ``v2 < 0`` follows from the energy. The multipliers
are the eigenvalues of the Jacobian of ``P^k`` in those coordinates; for a
volume-preserving map they come as a reciprocal pair. With damping every
drop loses energy at each bounce, so there is no bouncing periodic orbit and
the search says so.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .._validation import check_array, check_positive
from ..models import OneDOF, check_system, drop_state
from .touchdown import has_kernel, touchdown_map, touchdown_steps

__all__ = ["PeriodicOrbit", "periodic_orbit", "drop_energy", "stability_of", "TOLERANCE"]

#: Relative residual at which Newton stops.
TOLERANCE = 1e-12
#: Most Newton steps before the search gives up.
MAX_STEPS = 40


class PeriodicOrbit(NamedTuple):
    """A periodic bouncing orbit, given by its state at a foot touchdown.

    Attributes
    ----------
    x : ndarray
        Displacements (m), length ``system.dof``.
    v : ndarray
        Velocities (m/s), length ``system.dof``.
    period : float
        Time to return to the state, in s.
    touchdowns : int
        Touchdowns per period.
    multipliers : ndarray
        Eigenvalues of the Jacobian of ``P^touchdowns`` on the energy surface
        (two for the two-DOF system, none for the one-DOF system, whose
        energy surface meets the section in one point).
    residual : float
        Relative residual ``|P^k(w) - w| / |w|`` at the solution.
    stability : str
        "elliptic" (multipliers on the unit circle), "hyperbolic" (real,
        positive, one outside), "flip" (real, negative, one outside), or
        "neutral" (none: the one-DOF orbit).
    steps : int
        Newton steps taken.
    lowest : float
        The foot's lowest point over the period (m).
    """

    x: np.ndarray
    v: np.ndarray
    period: float
    touchdowns: int
    multipliers: np.ndarray
    residual: float
    stability: str
    steps: int
    lowest: float


def drop_energy(system, h: float) -> float:
    """Mechanical energy of a drop from height ``h`` (reference: every x = 0).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    h : float
        Dropping height in m.

    Returns
    -------
    float
        ``(total mass) g h`` in J.
    """
    return system.total_mass * system.g * h


def _foot_speed(system, energy, x1, v1):
    """Speed v2 < 0 at touchdown (x2 = 0) of the state with this energy, or None."""
    rest = (
        energy - 0.5 * system.M1 * v1 * v1 - 0.5 * system.K1 * x1 * x1 - system.M1 * system.g * x1
    )
    if rest <= 0.0:
        return None
    return -math.sqrt(2.0 * rest / system.M2)


def stability_of(multipliers, tol: float = 1e-7) -> str:
    """Name the stability of a fixed point of an area-preserving map.

    Parameters
    ----------
    multipliers : array_like
        Its two multipliers (empty for the one-DOF orbit).
    tol : float, optional
        Slack on ``|trace| = 2``.

    Returns
    -------
    str
        "elliptic", "hyperbolic", "flip" or "neutral".
    """
    m = np.asarray(multipliers)
    if m.size == 0:
        return "neutral"
    trace = float(np.sum(m).real)
    if abs(trace) < 2.0 - tol:
        return "elliptic"
    return "hyperbolic" if trace > 0 else "flip"


def _compose(system, y, k):
    """P^k from y: the end state, the Jacobian product, the period and the lowest foot."""
    if has_kernel(system):  # one compiled call: the k steps' Python overhead was 3/4 of it
        return touchdown_steps(system, y, k)
    jac = np.eye(y.size)
    period, lowest = 0.0, math.inf
    for _ in range(k):
        step = touchdown_map(system, y)
        jac = step.jacobian @ jac
        period += step.ground_time + step.flight_time
        lowest = min(lowest, step.lowest)
        y = step.state
    return y, jac, period, lowest


def periodic_orbit(
    system, h, touchdowns: int = 1, guess=None, *, max_steps: int = MAX_STEPS
) -> PeriodicOrbit:
    """Find a periodic orbit at the energy of a drop from ``h`` by Newton's method.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        An undamped bouncing system.
    h : float
        Dropping height in m: fixes the energy as a drop from ``h`` does.
    touchdowns : int, optional
        Touchdowns per period (``k`` of ``P^k``), at least 1.
    guess : array_like, optional
        A state at touchdown ``(x..., v...)`` to start from; by default the
        drop's own first touchdown. Only ``x1`` and ``v1`` are used (the
        energy fixes ``v2``).
    max_steps : int, optional
        Newton steps before giving up.

    Returns
    -------
    PeriodicOrbit

    Raises
    ------
    ValueError
        For bad arguments, a damped system (no periodic bouncing orbit), a
        Newton iterate that leaves the section or the energy surface, or no
        convergence within MAX_STEPS.
    """
    check_system(system)
    h = check_positive("h", h)
    if isinstance(touchdowns, bool) or not isinstance(touchdowns, (int, np.integer)):
        raise ValueError(f"touchdowns must be an integer >= 1, got {touchdowns!r}")
    if touchdowns < 1:
        raise ValueError(f"touchdowns must be >= 1, got {touchdowns!r}")
    damping = system.contact_spring[1]
    if damping > 0.0:
        raise ValueError(
            f"no periodic bouncing orbit with damping (C = {damping:g} N s/m > 0): every drop "
            "loses energy at each bounce and comes to rest; use touchdown_map for its multipliers"
        )
    energy = drop_energy(system, h)
    if isinstance(system, OneDOF):
        return _one_dof(system, h, int(touchdowns))
    y0 = drop_state(system, h) if guess is None else check_array("guess", guess)
    if y0.shape != (4,):
        raise ValueError(f"guess must be 4 finite numbers (x1, x2, v1, v2), got {guess!r}")
    w = np.array([y0[0], y0[2]])
    if _foot_speed(system, energy, w[0], w[1]) is None:
        raise ValueError(
            f"guess leaves the section: at x1 = {w[0]:.6g} m, v1 = {w[1]:.6g} m/s no foot speed "
            f"gives the energy of a drop from h = {h:g} m"
        )
    return _newton(system, energy, w, int(touchdowns), int(max_steps))


def _state(system, energy, w):
    v2 = _foot_speed(system, energy, w[0], w[1])
    if v2 is None:
        raise ValueError(
            f"Newton left the energy surface: no foot speed gives the drop's energy at "
            f"x1 = {w[0]:.6g} m, v1 = {w[1]:.6g} m/s (the orbit search diverged)"
        )
    return np.array([w[0], 0.0, w[1], v2])


def _embedding(system, w, y):
    """d y / d w: the touchdown state as a function of (x1, v1) on the energy
    surface (v2 follows from the energy)."""
    emb = np.zeros((4, 2))
    emb[0, 0] = emb[2, 1] = 1.0
    emb[3, 0] = -(system.K1 * w[0] + system.M1 * system.g) / (system.M2 * y[3])
    emb[3, 1] = -(system.M1 * w[1]) / (system.M2 * y[3])
    return emb


def _newton(system, energy, w, k, max_steps):
    for steps in range(1, max_steps + 1):
        y = _state(system, energy, w)
        end, jac, period, lowest = _compose(system, y, k)
        resid = np.array([end[0], end[2]]) - w
        rel = float(np.linalg.norm(resid) / max(np.linalg.norm(w), 1e-300))
        # Jacobian on the energy surface: w -> y (v2 from the energy) -> P^k -> w
        jw = jac[[0, 2], :] @ _embedding(system, w, y)
        if rel <= TOLERANCE:
            mult = np.linalg.eigvals(jw)
            return PeriodicOrbit(
                x=y[:2].copy(), v=y[2:].copy(), period=period, touchdowns=k,
                multipliers=mult, residual=rel, stability=stability_of(mult), steps=steps,
                lowest=lowest,
            )  # fmt: skip
        try:
            delta = np.linalg.solve(jw - np.eye(2), -resid)
        except np.linalg.LinAlgError:
            raise ValueError(
                "Newton's matrix is singular (a multiplier at 1): the orbit is degenerate"
            ) from None
        w = w + delta
        if not np.all(np.isfinite(w)) or np.linalg.norm(delta) > 10.0:
            raise ValueError(
                f"Newton diverged at step {steps} (step of {np.linalg.norm(delta):.3g}): "
                "try another guess or touchdowns"
            )
    raise ValueError(
        f"Newton did not converge in {max_steps} steps (relative residual {rel:.2e} > "
        f"{TOLERANCE:g})"
    )


def _one_dof(system, h, k):
    """The one-DOF orbit: the drop itself, which returns to its touchdown state."""
    y = drop_state(system, h)
    end, _, period, lowest = _compose(system, y, k)
    rel = float(abs(end[1] - y[1]) / abs(y[1]))
    return PeriodicOrbit(
        x=y[:1].copy(), v=y[1:].copy(), period=period, touchdowns=k,
        multipliers=np.array([]), residual=rel, stability="neutral", steps=0, lowest=lowest,
    )  # fmt: skip
