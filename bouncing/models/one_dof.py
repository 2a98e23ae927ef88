"""The one-degree-of-freedom system: a body on its leg spring (thesis Figure 2.1)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import check_choice, check_nonnegative, check_positive
from .contact import CONTACT_LAWS, G, _in_contact

__all__ = ["OneDOF"]


@dataclass(frozen=True)
class OneDOF:
    """One-degree-of-freedom bouncing system (thesis Figure 2.1, Eqs. 2.1-2.2).

    Parameters
    ----------
    M : float
        Body mass in kg (> 0).
    K : float
        Leg (contact) spring stiffness in N/m (> 0).
    C : float, optional
        Viscous damper parallel to the spring, in N s/m (>= 0); it acts only
        in ground mode, like the spring.
    g : float, optional
        Gravitational acceleration in m/s^2 (> 0).
    contact_law : {"linear", "no-tension"}, optional
        Whether the ground may pull on the spring's end (see ``CONTACT_LAWS``).
    """

    M: float  # body mass [kg]
    K: float  # leg spring stiffness [N/m], acts only in ground mode
    C: float = 0.0  # damper parallel to the leg spring [N s/m], ground mode only
    g: float = G  # gravitational acceleration [m/s^2]
    contact_law: str = "linear"  # "linear" or "no-tension" (see CONTACT_LAWS)

    def __post_init__(self):
        object.__setattr__(self, "M", check_positive("M", self.M))
        object.__setattr__(self, "K", check_positive("K", self.K))
        object.__setattr__(self, "C", check_nonnegative("C", self.C))
        object.__setattr__(self, "g", check_positive("g", self.g))
        check_choice("contact_law", self.contact_law, CONTACT_LAWS)

    def in_contact(self, x, v):
        """Ground-mode mask.

        Parameters
        ----------
        x, v : array_like
            Displacements (m) and velocities (m/s) of the mass.

        Returns
        -------
        ndarray of bool
            True where the system is in ground mode.
        """
        return _in_contact(x, v, self.K, self.C, self.contact_law)

    dof = 1
    #: Names of the displacements and of the velocities (the signals of a run).
    coordinates = ("x",)
    velocities = ("v",)

    @property
    def contact_spring(self) -> tuple:
        """The spring and damper that act in ground mode, ``(K, C)`` in N/m and N s/m."""
        return self.K, self.C

    @property
    def total_mass(self) -> float:
        """All the mass that falls, in kg."""
        return self.M

    def parameter_vector(self) -> np.ndarray:
        """The parameters in the compiled kernels' order.

        Returns
        -------
        ndarray
            ``(M, K, C, g)``.
        """
        return np.array([self.M, self.K, self.C, self.g])

    def energy(self, x, v, contact):
        """Mechanical energy of states (gravity, the spring while in contact, motion).

        Parameters
        ----------
        x, v : ndarray
            Shape (n, 1): displacements (m) and velocities (m/s).
        contact : array_like of bool
            Ground mode per state.

        Returns
        -------
        ndarray
            Energy in J, relative to the mass at rest at x = 0 with the spring unstretched.
        """
        x, v = x[:, 0], v[:, 0]
        spring = np.where(contact, 0.5 * self.K * x * x, 0.0)
        return 0.5 * self.M * v * v + self.M * self.g * x + spring

    def static_equilibrium(self) -> np.ndarray:
        """Rest on the ground: ``(x,)`` with ``x = -M g / K``, in m.

        Returns
        -------
        ndarray
        """
        return np.array([-self.M * self.g / self.K])

    def flight_split(self, y) -> tuple:
        """A flight state as the free fall of the centre of mass plus the leg oscillation.

        Parameters
        ----------
        y : array_like
            The state ``(x, v)``.

        Returns
        -------
        tuple
            ``(xc, vc, w, r0, u0, share)``: the mass itself, and no leg
            oscillation (``w = 1``, ``r0 = u0 = 0``, ``share = (0, 0)``).
        """
        return float(y[0]), float(y[1]), 1.0, 0.0, 0.0, (0.0, 0.0)

    def flight_state(self, xc, vc, r, u, share) -> np.ndarray:
        """States from :meth:`flight_split`'s parts at several times.

        Parameters
        ----------
        xc, vc, r, u : ndarray
            Centre of mass and leg oscillation (unused: there is none) per time.
        share : tuple of float
            As :meth:`flight_split` returns.

        Returns
        -------
        ndarray
            Shape (n, 2), rows ``(x, v)``.
        """
        return np.column_stack([xc, vc])

    @property
    def omega_n(self) -> float:
        """Undamped ground-mode natural frequency sqrt(K/M) in rad/s."""
        return float(np.sqrt(self.K / self.M))

    def matrices(self, ground: bool):
        """Mass, stiffness and damping matrices of one mode.

        Parameters
        ----------
        ground : bool
            True for ground mode, False for flight mode.

        Returns
        -------
        tuple of ndarray
            ``(M, K, C)``, each 1x1.
        """
        k = self.K if ground else 0.0
        c = self.C if ground else 0.0
        return np.array([[self.M]]), np.array([[k]]), np.array([[c]])

    @property
    def masses(self) -> np.ndarray:
        """Masses per degree of freedom in kg."""
        return np.array([self.M])
