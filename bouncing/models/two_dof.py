"""The two-degree-of-freedom system: body, leg, foot and foot spring (thesis Figure 2.5)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import check_choice, check_nonnegative, check_positive
from .contact import CONTACT_LAWS, G, _in_contact
from .one_dof import OneDOF

__all__ = ["TwoDOF"]


@dataclass(frozen=True)
class TwoDOF:
    """Two-degree-of-freedom body + foot bouncing system (thesis Figure 2.5).

    Parameters
    ----------
    K2 : float
        Foot stiffness in N/m (> 0); acts only in ground mode (``x2 <= 0``).
    M1 : float, optional
        Body mass in kg (> 0).
    M2 : float, optional
        Foot mass in kg (> 0).
    K1 : float, optional
        Leg stiffness between body and foot in N/m (> 0).
    C2 : float, optional
        Foot damper parallel to the foot spring in N s/m (>= 0); acts only in
        ground mode (thesis Section 4.3).
    g : float, optional
        Gravitational acceleration in m/s^2 (> 0).
    contact_law : {"linear", "no-tension"}, optional
        Whether the ground may pull on the foot (see ``CONTACT_LAWS``).
    """

    K2: float  # foot stiffness [N/m], acts only while x2 <= 0
    M1: float = 10.0  # body mass [kg]
    M2: float = 1.0  # foot mass [kg]
    K1: float = 1000.0  # leg stiffness [N/m]
    C2: float = 0.0  # foot damper [N s/m], ground mode only
    g: float = G  # gravitational acceleration [m/s^2]
    contact_law: str = "linear"  # "linear" or "no-tension" (see CONTACT_LAWS)

    def __post_init__(self):
        for name in ("K2", "M1", "M2", "K1", "g"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        object.__setattr__(self, "C2", check_nonnegative("C2", self.C2))
        check_choice("contact_law", self.contact_law, CONTACT_LAWS)

    def in_contact(self, x2, v2):
        """Ground-mode mask.

        Parameters
        ----------
        x2, v2 : array_like
            Foot displacements (m) and velocities (m/s).

        Returns
        -------
        ndarray of bool
            True where the system is in ground mode.
        """
        return _in_contact(x2, v2, self.K2, self.C2, self.contact_law)

    dof = 2
    #: Names of the displacements and of the velocities (the signals of a run).
    coordinates = ("x1", "x2")
    velocities = ("v1", "v2")

    @property
    def contact_spring(self) -> tuple:
        """The spring and damper that act in ground mode, ``(K2, C2)`` in N/m and N s/m."""
        return self.K2, self.C2

    @property
    def total_mass(self) -> float:
        """All the mass that falls, in kg."""
        return self.M1 + self.M2

    def parameter_vector(self) -> np.ndarray:
        """The parameters in the compiled kernels' order.

        Returns
        -------
        ndarray
            ``(M1, M2, K1, K2, C2, g)``.
        """
        return np.array([self.M1, self.M2, self.K1, self.K2, self.C2, self.g])

    def energy(self, x, v, contact):
        """Mechanical energy of states (gravity, the leg, the foot spring while in
        contact, motion).

        Parameters
        ----------
        x, v : ndarray
            Shape (n, 2): displacements (m) and velocities (m/s) of body and foot.
        contact : array_like of bool
            Ground mode per state.

        Returns
        -------
        ndarray
            Energy in J, relative to the masses at rest at x = 0 with unstretched springs.
        """
        g = self.g
        x1, x2 = x[:, 0], x[:, 1]
        v1, v2 = v[:, 0], v[:, 1]
        leg = 0.5 * self.K1 * (x1 - x2) ** 2
        foot = np.where(contact, 0.5 * self.K2 * x2 * x2, 0.0)
        kinetic = 0.5 * self.M1 * v1 * v1 + 0.5 * self.M2 * v2 * v2
        return kinetic + self.M1 * g * x1 + self.M2 * g * x2 + leg + foot

    def static_equilibrium(self) -> np.ndarray:
        """Rest on the ground: ``(x1, x2)`` with ``x2 = -(M1 + M2) g / K2`` and
        ``x1 = x2 - M1 g / K1``, in m.

        Returns
        -------
        ndarray
        """
        x2 = -(self.M1 + self.M2) * self.g / self.K2
        return np.array([x2 - self.M1 * self.g / self.K1, x2])

    def flight_split(self, y) -> tuple:
        """A flight state as the free fall of the centre of mass plus the leg oscillation.

        Parameters
        ----------
        y : array_like
            The state ``(x1, x2, v1, v2)``.

        Returns
        -------
        tuple
            ``(xc, vc, w, r0, u0, share)``: the centre of mass's position and
            velocity, the leg's angular frequency ``sqrt(K1 (M1 + M2) / (M1 M2))``,
            the leg stretch ``r = x1 - x2`` and its rate, and ``share = (a, b)``
            with ``x1 = xc + a r``, ``x2 = xc - b r``.
        """
        x1, x2, v1, v2 = y
        m = self.M1 + self.M2
        return (
            (self.M1 * x1 + self.M2 * x2) / m,
            (self.M1 * v1 + self.M2 * v2) / m,
            math.sqrt(self.K1 * m / (self.M1 * self.M2)),
            x1 - x2,
            v1 - v2,
            (self.M2 / m, self.M1 / m),
        )

    def flight_state(self, xc, vc, r, u, share) -> np.ndarray:
        """States from :meth:`flight_split`'s parts at several times.

        Parameters
        ----------
        xc, vc, r, u : ndarray
            Centre of mass and leg stretch, and their rates, per time.
        share : tuple of float
            As :meth:`flight_split` returns.

        Returns
        -------
        ndarray
            Shape (n, 4), rows ``(x1, x2, v1, v2)``.
        """
        a, b = share
        return np.column_stack([xc + a * r, xc - b * r, vc + a * u, vc - b * u])

    def matrices(self, ground: bool):
        """Mass, stiffness and damping matrices of one mode.

        Parameters
        ----------
        ground : bool
            True for ground mode, False for flight mode.

        Returns
        -------
        tuple of ndarray
            ``(M, K, C)``, each 2x2 (Eqs. 2.3-2.6).
        """
        k2 = self.K2 if ground else 0.0
        c2 = self.C2 if ground else 0.0
        mass = np.diag([self.M1, self.M2])
        stiffness = np.array([[self.K1, -self.K1], [-self.K1, self.K1 + k2]])
        damping = np.array([[0.0, 0.0], [0.0, c2]])
        return mass, stiffness, damping

    @property
    def masses(self) -> np.ndarray:
        """Masses per degree of freedom in kg."""
        return np.array([self.M1, self.M2])

    def one_dof_equivalent(self) -> OneDOF:
        """System c of the thesis: M = M1 + M2 on the foot spring K = K2 (Section 3.2).

        Returns
        -------
        OneDOF
            With the foot damper, gravity and contact law of this system.
        """
        return OneDOF(
            M=self.M1 + self.M2, K=self.K2, C=self.C2, g=self.g, contact_law=self.contact_law
        )
