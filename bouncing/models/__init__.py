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

import numpy as np

from .._validation import check_positive
from .contact import CONTACT_LAWS, G
from .one_dof import OneDOF
from .two_dof import TwoDOF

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
