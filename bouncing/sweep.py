"""Parameter sweeps: many two-DOF drops integrated as one batch.

:func:`sweep` runs one drop per foot stiffness and returns the phase-plane
measures of each (:mod:`bouncing.measures`). The batch is split across the
machine's cores by numba, each thread stepping up to LANES drops in lockstep;
every trajectory runs the very same scalar RK4 code
as :func:`~bouncing.solvers.drop.simulate` and the very same measure code as
:func:`bouncing.measures.phase_plane_measures`, with no reduction across the
batch, so a value's result is bit-identical whether it runs alone or in a
batch of thousands, on one thread or many.
"""

from __future__ import annotations

import dataclasses
import sys
import types
from dataclasses import dataclass

import numpy as np
from numba import get_num_threads, njit, prange

from ._validation import check_array, check_choice, check_positive
from .measures import SPACING, section_measures, thesis_band, velocity_grid
from .models import THESIS_TWO_DOF, TwoDOF, release_velocity
from .solvers import MODE_SELECTIONS, THESIS_DT, get_solver
from .solvers._rk4_kernels import rk4_two_dof_lanes_into

__all__ = [
    "SweepResult",
    "sweep",
    "DURATION",
    "MAP_K2",
    "MAP_HEIGHTS",
]

#: Simulated time per drop in s (the span of the thesis's period diagrams).
DURATION = 14.0
#: The grid of the design maps over foot stiffness (N/m) and dropping height
#: (m): Section 4.2's range of K2, heights around the thesis's three.
#: (Rounded to the digits written, as ``python -m bouncing map --h 0.05:1.0:0.025``
#: makes them, so the book's maps and the command line's are the same drops.)
MAP_K2 = np.arange(100.0, 4500.1, 20.0)
MAP_HEIGHTS = np.round(np.arange(0.05, 1.0001, 0.025), 3)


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


#: Drops stepped in lockstep by one thread, as the lanes of vector instructions
#: (a lone drop waits on its own divisions); each keeps its own arithmetic.
LANES = 16
#: The most bytes of samples one thread holds at once (fewer lanes for long drops).
LANE_BYTES = 64 * 2**20


@njit(cache=True, parallel=True)
def _sweep_kernel(
    k2s, M1, M2, K1, g, v0, dt, n_steps, per_stage, lo, spacing, n_grid, split, lanes,
    threads, out_std, out_area,
):  # fmt: skip
    n = k2s.shape[0]
    blocks = (n + lanes - 1) // lanes
    workers = min(threads, blocks)
    # one worker per thread, each with one buffer for all its blocks: a buffer for
    # each block cost more than its RK4 (fresh pages of several MB every time)
    for w in prange(workers):
        buf = np.empty((lanes, n_steps + 1, 4))
        start = np.zeros((lanes, 4))
        start[:, 2] = v0
        start[:, 3] = v0
        for b in range(w, blocks, workers):
            j0 = b * lanes
            m = min(lanes, n - j0)
            rk4_two_dof_lanes_into(
                buf, M1, M2, K1, k2s[j0 : j0 + m], 0.0, g, start[:m], dt, n_steps, per_stage,
                False,
            )  # fmt: skip
            for r in range(m):
                s, a = section_measures(
                    np.ascontiguousarray(buf[r, :, 0]),
                    np.ascontiguousarray(buf[r, :, 2]),
                    buf[r, :, 1] <= 0.0,
                    lo,
                    spacing,
                    n_grid,
                    split,
                )
                out_std[j0 + r] = s
                out_area[j0 + r] = a


def sweep(
    K2,
    h,
    duration=DURATION,
    dt=THESIS_DT,
    band=None,
    spacing=SPACING,
    mode_selection="stage",
    split_branches=True,
    system=THESIS_TWO_DOF,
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
        As for :func:`~bouncing.solvers.drop.simulate`.
    split_branches : bool, optional
        As for :func:`bouncing.measures.phase_plane_measures`.
    system : TwoDOF, optional
        Template of the fixed parameters (M1, M2, K1, g; undamped); its K2
        is replaced by each value of ``K2``.
    chunk : int, optional
        Values per batch handed to the compiled kernel (default: all at once);
        results do not depend on it.
    progress : callable, optional
        Called as ``progress(done, total)`` after each chunk.

    Returns
    -------
    SweepResult
        The measures of every drop; the thesis's RK4 is the solver.
    """
    k2 = check_array("K2", K2, scalar=True, bound="positive", unit="N/m")
    h = check_positive("h", h)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    # the stiffest spring has the fastest mode: check the step against it
    if not isinstance(system, TwoDOF) or system.C2 != 0.0:
        raise ValueError(f"system must be an undamped TwoDOF template, got {system!r}")
    stiffest = dataclasses.replace(system, K2=float(k2.max()))
    duration, dt, n_steps = get_solver("rk4").steps(stiffest, duration, dt)
    if band is None:
        band = thesis_band(h)
    lo, hi, spacing, n_grid = velocity_grid(band, spacing)
    out_std = np.empty(k2.size)
    out_area = np.empty(k2.size)
    v0 = -release_velocity(h, stiffest.g)
    chunk = k2.size if chunk is None else int(check_positive("chunk", chunk))
    per_stage = mode_selection == "stage"
    lanes = max(1, min(LANES, LANE_BYTES // (32 * (n_steps + 1))))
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
            lanes,
            get_num_threads(),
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


class _SweepModule(types.ModuleType):
    """This module, callable as its :func:`sweep`: ``bouncing.sweep(K2, h)`` works
    however the module was imported (importing ``bouncing.sweep`` sets the
    package's attribute to the module, over the function)."""

    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _SweepModule
