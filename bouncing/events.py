"""Mode switches of a sampled trajectory, located between samples.

A switch happens where the contact coordinate (``x`` for the one-DOF system,
``x2`` for the two-DOF system) changes sign between two samples. Its time is
the root of the cubic Hermite interpolant built from the positions and
velocities at both samples, found by bisection to machine precision. The
interpolant's own error is O(dt^4), so switch times (and the flight and ground
intervals between them) are not rounded to the time step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .trajectory import Trajectory

__all__ = ["ModeIntervals", "switch_times", "mode_intervals"]


def _hermite(s, q0, q1, d0, d1):
    """Cubic Hermite interpolant on s in [0, 1] with end slopes d0, d1 (per unit s)."""
    s2 = s * s
    s3 = s2 * s
    return (
        (2.0 * s3 - 3.0 * s2 + 1.0) * q0
        + (s3 - 2.0 * s2 + s) * d0
        + (-2.0 * s3 + 3.0 * s2) * q1
        + (s3 - s2) * d1
    )


def _hermite_slope(s, q0, q1, d0, d1):
    """Derivative in s of :func:`_hermite`."""
    s2 = s * s
    return (
        (6.0 * s2 - 6.0 * s) * q0
        + (3.0 * s2 - 4.0 * s + 1.0) * d0
        + (-6.0 * s2 + 6.0 * s) * q1
        + (3.0 * s2 - 2.0 * s) * d1
    )


def switch_times(traj: Trajectory):
    """Times of every mode switch after ``t = 0``.

    Parameters
    ----------
    traj : Trajectory
        A run; switch times are interpolated between its samples.

    Returns
    -------
    times : ndarray
        Switch times in s, increasing.
    to_ground : ndarray of bool
        True for a touchdown (flight to ground), False for a lift-off.
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(f"traj must be a bouncing.Trajectory, got {type(traj).__name__}")
    c = traj.contact
    idx = np.nonzero(c[1:] != c[:-1])[0]
    q = traj.contact_coordinate
    dq = traj.contact_velocity * traj.dt
    q0, q1, d0, d1 = q[idx], q[idx + 1], dq[idx], dq[idx + 1]
    # bisection on the contact condition itself (the system's in_contact on
    # the interpolated position and velocity), exactly what changes between
    # the two samples
    lo = np.zeros(idx.shape)
    hi = np.ones(idx.shape)
    start_ground = c[idx]
    in_contact = traj.system.in_contact
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        qm = _hermite(mid, q0, q1, d0, d1)
        vm = _hermite_slope(mid, q0, q1, d0, d1) / traj.dt
        in_ground = in_contact(qm, vm)
        same = in_ground == start_ground
        lo = np.where(same, mid, lo)
        hi = np.where(same, hi, mid)
    times = traj.t[idx] + hi * traj.dt
    return times, ~start_ground


@dataclass(frozen=True, eq=False)
class ModeIntervals:
    """Alternating flight and ground intervals of a trajectory.

    Attributes
    ----------
    start, end : ndarray
        Interval limits in s. The first interval starts at ``t[0]``; the last
        ends at ``t[-1]`` and is usually cut short by the end of the run.
    ground : ndarray of bool
        True for a ground-mode interval.
    complete : ndarray of bool
        True where both ends are mode switches (not the start or end of the run).
    """

    start: np.ndarray
    end: np.ndarray
    ground: np.ndarray
    complete: np.ndarray

    @property
    def duration(self) -> np.ndarray:
        """Interval lengths in s."""
        return self.end - self.start

    def periods(self, ground: bool) -> np.ndarray:
        """Durations of the complete intervals of one mode.

        Parameters
        ----------
        ground : bool
            True for ground mode, False for flight mode.

        Returns
        -------
        ndarray
            Durations in s.
        """
        keep = self.complete & (self.ground == ground)
        return self.duration[keep]


def mode_intervals(traj: Trajectory) -> ModeIntervals:
    """Split a trajectory into its flight and ground intervals.

    The interval that contains ``t = 0`` counts as complete when the run
    starts exactly at a touchdown (contact coordinate zero and moving down),
    as every dropped system of the thesis does.

    Parameters
    ----------
    traj : Trajectory
        A run.

    Returns
    -------
    ModeIntervals
    """
    times, to_ground = switch_times(traj)
    start = np.concatenate([[traj.t[0]], times])
    end = np.concatenate([times, [traj.t[-1]]])
    ground = np.empty(start.shape, dtype=bool)
    ground[0] = bool(traj.contact[0])
    ground[1:] = to_ground
    complete = np.ones(start.shape, dtype=bool)
    starts_at_touchdown = traj.contact_coordinate[0] == 0.0 and traj.contact_velocity[0] < 0.0
    complete[0] = starts_at_touchdown and len(times) > 0
    complete[-1] = False
    return ModeIntervals(start=start, end=end, ground=ground, complete=complete)
