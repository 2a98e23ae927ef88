"""Parameter sweeps: many two-DOF drops integrated as one batch.

:func:`sweep` runs one drop per foot stiffness and returns the phase-plane
measures of each (:mod:`bouncing.measures`). The batch is split across the
machine's cores by numba; every trajectory runs the very same scalar RK4 code
as :func:`bouncing.simulate` and the very same measure code as
:func:`bouncing.measures.phase_plane_measures`, with no reduction across the
batch, so a value's result is bit-identical whether it runs alone or in a
batch of thousands, on one thread or many.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ._kernels import _rk4_two_dof_into
from ._validation import check_choice, check_positive, check_positive_values
from .integrators import MODE_SELECTIONS, check_step, release_velocity
from .measures import SPACING, _grid, _section_measures, thesis_band
from .models import TwoDOF

__all__ = ["SweepResult", "sweep", "parse_range"]


@dataclass(frozen=True, eq=False)
class SweepResult:
    """Measures of a batch of drops, one entry per foot stiffness.

    Attributes
    ----------
    K2 : ndarray
        Foot stiffness values in N/m.
    h : float
        Dropping height in m.
    sum_std : ndarray
        Sum of standard deviations of the body phase plane (m).
    area : ndarray
        Phase-plane area over the band (m^2/s).
    band : (float, float)
        v1 band in m/s.
    spacing : float
        Velocity grid spacing in m/s.
    duration, dt : float
        Simulated time and time step in s.
    """

    K2: np.ndarray
    h: float
    sum_std: np.ndarray
    area: np.ndarray
    band: tuple
    spacing: float
    duration: float
    dt: float

    def __repr__(self) -> str:
        return (
            f"SweepResult(h={self.h}, n={self.K2.size}, K2={self.K2[0]:g}..{self.K2[-1]:g} N/m, "
            f"band={self.band}, duration={self.duration} s, dt={self.dt} s)"
        )


@njit(cache=True, parallel=True)
def _sweep_kernel(
    k2s, M1, M2, K1, g, v0, dt, n_steps, per_stage, lo, spacing, n_grid, split, out_std, out_area
):
    for j in prange(k2s.shape[0]):
        buf = np.empty((n_steps + 1, 4))
        _rk4_two_dof_into(
            buf, M1, M2, K1, k2s[j], 0.0, g, 0.0, 0.0, v0, v0, dt, n_steps, per_stage, False, 1
        )
        ground = buf[:, 1] <= 0.0
        s, a = _section_measures(
            np.ascontiguousarray(buf[:, 0]),
            np.ascontiguousarray(buf[:, 2]),
            ground,
            lo,
            spacing,
            n_grid,
            split,
        )
        out_std[j] = s
        out_area[j] = a


def sweep(
    K2,
    h,
    duration=14.0,
    dt=1e-3,
    band=None,
    spacing=SPACING,
    mode_selection="stage",
    split_branches=True,
    M1=10.0,
    M2=1.0,
    K1=1000.0,
    g=9.81,
    chunk=None,
    progress=None,
) -> SweepResult:
    """Drop the two-DOF system once per foot stiffness in ``K2``.

    Parameters
    ----------
    K2 : array_like
        Foot stiffness values in N/m (each > 0).
    h : float
        Dropping height in m.
    duration, dt : float, optional
        Simulated time and RK4 step in s (the thesis's period diagrams span
        about 14 s; its step is 1 ms).
    band : (float, float), optional
        v1 band of the measures; default :func:`bouncing.measures.thesis_band`.
    spacing : float, optional
        Velocity grid spacing of the measures in m/s.
    mode_selection : {"stage", "step"}, optional
        As for :func:`bouncing.simulate`.
    split_branches : bool, optional
        As for :func:`bouncing.measures.phase_plane_measures`.
    M1, M2, K1, g : float, optional
        The fixed parameters of the thesis's two-DOF system.
    chunk : int, optional
        Values per batch handed to the compiled kernel (default: all at once);
        results do not depend on it.
    progress : callable, optional
        Called as ``progress(done, total)`` after each chunk.
    """
    try:
        k2 = np.atleast_1d(np.asarray(K2, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"K2 must be a sequence of stiffness values in N/m, got {K2!r}") from None
    if k2.ndim != 1 or k2.size == 0:
        raise ValueError(f"K2 must be a non-empty 1-D sequence of stiffness values, got {K2!r}")
    check_positive_values("K2", k2)
    h = check_positive("h", h)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    # the stiffest spring has the fastest mode: check the step against it
    stiffest = TwoDOF(K2=float(k2.max()), M1=M1, M2=M2, K1=K1, g=g)
    duration, dt, n_steps = check_step(stiffest, duration, dt)
    if band is None:
        band = thesis_band(h)
    lo, hi, spacing, n_grid = _grid(band, spacing)
    out_std = np.empty(k2.size)
    out_area = np.empty(k2.size)
    v0 = -release_velocity(h, stiffest.g)
    chunk = k2.size if chunk is None else int(check_positive("chunk", chunk))
    per_stage = mode_selection == "stage"
    for start in range(0, k2.size, chunk):
        stop = min(start + chunk, k2.size)
        _sweep_kernel(
            k2[start:stop],
            stiffest.M1,
            stiffest.M2,
            stiffest.K1,
            stiffest.g,
            v0,
            dt,
            n_steps,
            per_stage,
            lo,
            spacing,
            n_grid,
            bool(split_branches),
            out_std[start:stop],
            out_area[start:stop],
        )
        if progress is not None:
            progress(stop, k2.size)
    return SweepResult(
        K2=k2,
        h=h,
        sum_std=out_std,
        area=out_area,
        band=(lo, hi),
        spacing=spacing,
        duration=duration,
        dt=dt,
    )


def parse_range(text: str) -> np.ndarray:
    """Parse ``start:stop:step`` (stop included) into an array of values.

    Raises ``ValueError`` with a clear message for malformed or empty ranges.
    """
    parts = str(text).split(":")
    if len(parts) != 3:
        raise ValueError(f"range must be start:stop:step (e.g. 100:4000:5), got {text!r}")
    try:
        start, stop, step = (float(p) for p in parts)
    except ValueError:
        raise ValueError(
            f"range must contain three numbers start:stop:step, got {text!r}"
        ) from None
    if not all(math.isfinite(x) for x in (start, stop, step)):
        raise ValueError(f"range values must be finite, got {text!r}")
    if step <= 0:
        raise ValueError(f"range step must be > 0, got {step!r} in {text!r}")
    if stop < start:
        raise ValueError(f"range stop must be >= start, got {text!r} (an empty range)")
    n = int(math.floor((stop - start) / step + 1e-9)) + 1
    return start + step * np.arange(n)


def text_progress(stream=sys.stderr):
    """A progress callback drawing a one-line bar on ``stream``."""

    def report(done, total):
        width = 40
        filled = int(width * done / total)
        stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} drops")
        if done == total:
            stream.write("\n")
        stream.flush()

    return report
