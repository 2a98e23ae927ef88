"""The thesis's bouncing systems as frozen parameter objects.

Both systems have two linear modes (thesis Section 2.2 and 2.4):

* **ground mode**: the contact spring touches the ground (``x <= 0`` for the
  one-DOF system, foot displacement ``x2 <= 0`` for the two-DOF system);
* **flight mode**: it does not, and gravity is the only external force.

Displacements are measured from the positions at the instant the contact
spring first touches the ground (thesis Eqs. 2.1-2.6), so the springs are
unstretched at ``x = 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import check_choice, check_nonnegative, check_positive

__all__ = [
    "G",
    "CONTACT_LAWS",
    "OneDOF",
    "TwoDOF",
    "THESIS_TWO_DOF",
    "check_system",
    "mode_matrix",
    "release_velocity",
    "drop_state",
    "sample_count",
]

#: Standard gravity used throughout; the thesis's printed numbers imply 9.81 m/s^2.
G = 9.81

#: How the ground acts on the contact spring's end while it touches (x <= 0):
#: "linear": spring and damper force whatever its sign (the damper may pull the
#: foot down just before lift-off); "no-tension": the force is clipped at zero,
#: so the ground only pushes and the foot leaves when the force vanishes. The
#: two agree when there is no damping. The thesis does not say which it used.
CONTACT_LAWS = ("linear", "no-tension")


def _in_contact(q, qd, k, c, law):
    """Ground mode: contact coordinate q <= 0, and (no-tension) a ground force >= 0."""
    q = np.asarray(q)
    touching = q <= 0.0
    if law == "no-tension" and c > 0.0:
        touching &= -(k * q + c * np.asarray(qd)) >= 0.0
    return touching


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


#: The thesis's two-DOF system with its fixed parameters (M1 = 10 kg,
#: M2 = 1 kg, K1 = 1000 N/m, no damping); batch functions take a template like
#: this and vary K2 (``dataclasses.replace``).
THESIS_TWO_DOF = TwoDOF(K2=1000.0)


def mode_matrix(system, ground: bool) -> np.ndarray:
    """First-order system matrix ``A`` of one mode, with state ``(x, v)``.

    ``d(x, v)/dt = A (x, v) + (0, -g)``. Used for stability checks and modal
    analysis, never inside the time-stepping loop.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    ground : bool
        True for ground mode, False for flight mode.

    Returns
    -------
    ndarray
        The (2 dof, 2 dof) matrix ``A``.
    """
    mass, stiffness, damping = system.matrices(ground)
    n = mass.shape[0]
    minv = np.diag(1.0 / np.diag(mass))
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -minv @ stiffness
    a[n:, n:] = -minv @ damping
    return a


def release_velocity(h: float, g: float = G) -> float:
    """Speed at first ground contact after a fall from rest.

    Parameters
    ----------
    h : float
        Dropping height in m.
    g : float, optional
        Gravitational acceleration in m/s^2.

    Returns
    -------
    float
        ``sqrt(2 g h)`` in m/s.
    """
    return math.sqrt(2.0 * g * h)


def drop_state(system, h: float) -> np.ndarray:
    """The thesis's initial state of a drop (Sections 2.3 and 2.5).

    At ``t = 0`` the contact spring just touches the ground, every
    displacement is zero and every mass moves down at ``sqrt(2 g h)``.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    h : float
        Dropping height in m (> 0).

    Returns
    -------
    ndarray
        The state ``(x..., v...)`` of length ``2 * system.dof``.
    """
    check_system(system)
    h = check_positive("h", h)
    v0 = -release_velocity(h, system.g)
    return np.array([0.0] * system.dof + [v0] * system.dof)


def sample_count(duration: float, dt: float) -> int:
    """Number of whole steps of ``dt`` in ``duration``.

    Parameters
    ----------
    duration, dt : float
        Simulated time and step in s (both > 0, checked by the caller).

    Returns
    -------
    int
        ``floor(duration / dt)``, with a tolerance of 1e-9 steps so that, for
        example, 14 s at 1 ms gives exactly 14000 steps.
    """
    return int(math.floor(duration / dt + 1e-9))


def check_system(system):
    """Raise ``ValueError`` unless ``system`` is a bouncing system.

    Parameters
    ----------
    system : object
        The value to check.

    Returns
    -------
    OneDOF or TwoDOF
        ``system`` itself.
    """
    if not isinstance(system, (OneDOF, TwoDOF)):
        raise ValueError(
            f"system must be a bouncing.OneDOF or bouncing.TwoDOF, got {type(system).__name__}"
        )
    return system
