"""The result of a simulation: samples on a uniform time grid."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Trajectory"]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Sampled motion of a bouncing system.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Sample times in s, ``t[k] = k * dt``.
    x, v : ndarray, shape (n, dof)
        Displacements (m) and velocities (m/s); column 0 is the body
        (``x1``), column 1 the foot (``x2``) for a two-DOF system.
    contact : ndarray of bool, shape (n,)
        True where the sample is in ground mode (contact coordinate <= 0).
    system : OneDOF or TwoDOF
        The simulated system.
    h : float or None
        Dropping height in m, or None for a trajectory started from an
        arbitrary state (:func:`~bouncing.solvers.drop.integrate`).
    dt : float
        Sample interval in s: the time step, or a multiple of it when only
        every ``options["save_every"]``-th step was kept.
    method : str
        Integrator name.
    options : dict
        Integrator options (for RK4: ``mode_selection``).
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    contact: np.ndarray
    system: object
    h: float | None
    dt: float
    method: str = "rk4"
    options: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        """Number of samples."""
        return self.t.shape[0]

    @property
    def contact_coordinate(self) -> np.ndarray:
        """Displacement of the contact spring's end (``x`` of one DOF, ``x2`` of two)."""
        return self.x[:, self.system.dof - 1]

    @property
    def contact_velocity(self) -> np.ndarray:
        """Velocity of the contact spring's end."""
        return self.v[:, self.system.dof - 1]

    def energy(self) -> np.ndarray:
        """Mechanical energy at every sample (gravity, springs in contact, motion).

        Returns
        -------
        ndarray
            Energy in J, relative to the masses at rest at x = 0 with unstretched
            springs.
        """
        return self.system.energy(self.x, self.v, self.contact)

    def __repr__(self) -> str:  # short and free of memory addresses (nbval-safe)
        return (
            f"Trajectory({self.system!r}, h={self.h}, n={self.n}, dt={self.dt}, "
            f"method={self.method!r})"
        )
