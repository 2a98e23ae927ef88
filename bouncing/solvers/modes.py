"""Closed-form flow of one linear mode of a bouncing system.

Each mode is linear with constant forcing, so within a mode the motion has a
closed form: in ground mode a sum of exponentials about the static
equilibrium (eigen-decomposition of the mode matrix, damped or not), in
flight a free fall of the centre of mass plus the leg oscillation (two-DOF)
or a parabola (one-DOF).
"""

from __future__ import annotations

import cmath
import math
from functools import lru_cache

import numpy as np

from ..models import mode_matrix

__all__ = ["ground_modes", "ModeFlow"]


@lru_cache(maxsize=256)
def ground_modes(system):
    """Static equilibrium and eigen-decomposition of the ground-mode matrix.

    The general (damped or undamped) form; the undamped two-DOF system's
    compiled path uses the real closed form of
    :func:`bouncing.modal.ground_mode_shapes` instead.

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
            self.xc, self.vc, self.w, self.r0, self.u0, self.share = s.flight_split(self.y0)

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
        """Contact coordinate and velocity at one time, in plain Python floats.

        The root finder's hot path: no array overhead.

        Parameters
        ----------
        tau : float
            Time in s from the start of the mode.

        Returns
        -------
        tuple of float
            ``(x_c, v_c)``.
        """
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
        """Contact coordinate and its velocity at several times (the scan's hot path).

        Parameters
        ----------
        tau : array_like
            Times in s from the start of the mode.

        Returns
        -------
        tuple of ndarray
            ``(x_c, v_c)``.
        """
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        c = self.dof - 1
        if self.ground:
            return tuple(self._ground_rows(tau, (c, c + self.dof)))
        xc, vc, r, u = self._flight(tau, np.sin, np.cos)
        return xc - self.share[1] * r, vc - self.share[1] * u

    def state(self, tau) -> np.ndarray:
        """States at several times.

        Parameters
        ----------
        tau : array_like
            Times in s from the start of the mode.

        Returns
        -------
        ndarray
            Shape (len(tau), 2 dof), rows ``(x..., v...)``.
        """
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        if self.ground:
            return np.column_stack(self._ground_rows(tau, range(2 * self.dof)))
        xc, vc, r, u = self._flight(tau, np.sin, np.cos)
        return self.system.flight_state(xc, vc, r, u, self.share)

    def curvature_bound(self, T: float, order: int = 2) -> float:
        """Bound on a derivative of the contact coordinate over an interval.

        Parameters
        ----------
        T : float
            The interval [0, T] in s.
        order : int, optional
            Order of the derivative (2 or 3).

        Returns
        -------
        float
            A bound on ``|d^order x_c / dt^order|`` over [0, T].
        """
        c = self.dof - 1
        if self.ground:
            amp = np.abs(self.vec[c, :] * self.coef) * np.abs(self.lam) ** order
            grow = np.exp(np.maximum(self.lam.real, 0.0) * T)
            return float(np.sum(amp * grow))
        amp = math.hypot(self.r0, self.u0 / self.w) * self.share[1]  # zero for one DOF
        return (self.system.g if order == 2 else 0.0) + amp * self.w**order
