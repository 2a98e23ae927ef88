"""The one entry to the Lyapunov estimates: :func:`lyapunov_exponents`.

``method`` names a solver of the registry (:mod:`bouncing.solvers`); what the
solver can do chooses the estimate (:data:`ESTIMATES`, the one place):

* a solver with tangent dynamics (``"exact"``): tangent vectors on the exact
  flow (``tangent``). The largest exponent of undamped two-DOF drops runs on
  the compiled flow; damped and one-DOF systems, and ``spectrum=True``, take
  the QR path, which also gives the full spectrum.
* a solver that runs two trajectories (``"rk4"``): the two-trajectory
  estimate with that integrator at ``dt`` (``two_trajectory``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._validation import check_array, check_choice, check_positive
from ..models import TwoDOF, check_system
from ..solvers import (
    MODE_SELECTIONS,
    SOLVERS,
    TANGENT,
    TWO_TRAJECTORY,
    get_solver,
    solvers_that,
)
from .result import LyapunovResult
from .tangent import compiled_largest, qr_spectrum
from .two_trajectory import two_trajectory_exponents

__all__ = ["DURATION", "ESTIMATES", "lyapunov_exponents"]

#: Default run length in s, long enough that ln(T)/T = 0.007 1/s lies well
#: below the chaos threshold.
DURATION = 1000.0
#: The capabilities that give an estimate, in order of preference (a solver
#: uses the first of them it has).
ESTIMATES = (TANGENT, TWO_TRAJECTORY)


def _estimate(method) -> tuple:
    """The solver of ``method`` and the estimate it gives (from :data:`ESTIMATES`)."""
    solver = get_solver(method)
    for capability in ESTIMATES:
        if solver.can(capability):
            return solver, capability
    able = ", ".join(repr(s.name) for c in ESTIMATES for s in solvers_that(c))
    raise ValueError(f"a Lyapunov estimate needs method {able}, got method={solver.name!r}")


def _grid(system, K2, h):
    """The drops of a call: systems and heights as flat lists, and the shape."""
    hh = check_array("h", h, ndim=None, bound="positive", unit="m")
    k2 = None if K2 is None else check_array("K2", K2, ndim=None, bound="positive", unit="N/m")
    try:
        shape = hh.shape if k2 is None else np.broadcast_shapes(hh.shape, k2.shape)
    except ValueError:
        raise ValueError(
            f"K2 and h must be numbers or equal-length sequences, got K2={K2!r}, h={h!r}"
        ) from None
    hh = np.ascontiguousarray(np.broadcast_to(hh, shape).ravel())
    if k2 is None:
        return [system] * hh.size, hh, shape
    if not isinstance(system, TwoDOF):
        raise ValueError(f"K2 applies to a TwoDOF system, got {type(system).__name__}")
    k2 = np.broadcast_to(k2, shape).ravel()
    return [dataclasses.replace(system, K2=float(k)) for k in k2], hh, shape


def lyapunov_exponents(
    system,
    h,
    duration=DURATION,
    method="exact",
    *,
    K2=None,
    dt=None,
    spectrum=False,
    d0=1e-8,
    renormalize_every=0.5,
    mode_selection="stage",
    chunk=None,
    progress=None,
) -> LyapunovResult:
    """Largest Lyapunov exponent (or the spectrum) of one drop or many.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The system dropped, or the template whose ``K2`` the ``K2`` argument
        replaces.
    h : float or array_like
        Dropping height(s) in m (> 0), broadcast against ``K2``.
    duration : float, optional
        Simulated time in s.
    method : {"exact", "rk4"}, optional
        The solver (module docstring).
    K2 : array_like, optional
        Foot stiffness values in N/m for a batch of two-DOF drops.
    dt : float, optional
        Step in s of a fixed-step solver (``method="rk4"`` only; default the
        solver's, the thesis's 1 ms). Giving it with ``method="exact"`` is an
        error, not a silent no-op.
    spectrum : bool, optional
        Compute the full spectrum by QR on the exact flow (``"exact"`` only).
    d0 : float, optional
        Separation of the two runs (``"rk4"``).
    renormalize_every : float, optional
        Time between renormalisations in s: the two runs' (``"rk4"``, where
        ``duration`` must be a multiple of it) or the longest between QR
        steps (the QR path).
    mode_selection : {"stage", "step"}, optional
        RK4 mode selection (``"rk4"``).
    chunk : int, optional
        Drops per call of a compiled kernel; results do not depend on it.
    progress : callable, optional
        Called as ``progress(done, total)`` after each chunk.

    Returns
    -------
    LyapunovResult
        Floats for a single drop, arrays in the broadcast shape of ``h`` and
        ``K2`` otherwise.
    """
    check_system(system)
    solver, estimate = _estimate(method)
    duration = check_positive("duration", duration)
    tau = check_positive("renormalize_every", renormalize_every)
    check_choice("mode_selection", mode_selection, MODE_SELECTIONS)
    if dt is not None and not solver.fixed_step:
        fixed = ", ".join(repr(s.name) for s in SOLVERS.values() if s.fixed_step)
        raise ValueError(
            f"dt applies to a fixed-step method ({fixed}) only; method={solver.name!r} "
            "has no time step"
        )
    if spectrum:
        solver.require(TANGENT, "spectrum=True (tangent vectors, QR)")
    systems, heights, shape = _grid(system, K2, h)
    n = heights.size
    chunk = n if chunk is None else int(check_positive("chunk", chunk))
    out = np.full((n, 4), np.nan)
    full = None
    compiled = all(isinstance(s, TwoDOF) and s.C2 == 0.0 for s in systems)
    for start in range(0, n, chunk):
        part = slice(start, min(start + chunk, n))
        if estimate == TWO_TRAJECTORY:
            out[part, 0], out[part, 1] = two_trajectory_exponents(
                systems[part], heights[part], duration, solver.step(dt),
                check_positive("d0", d0), tau, mode_selection == "stage",
            )  # fmt: skip
        elif compiled and not spectrum:
            compiled_largest(systems[part], heights[part], duration, out[part])
        else:
            for i in range(part.start, part.stop):
                q = qr_spectrum(systems[i], float(heights[i]), duration, tau)
                if full is None:
                    full = np.empty((n, q["spectrum"].size)), np.empty((n, q["spectrum"].size))
                full[0][i], full[1][i] = q["spectrum"], q["spectrum_half"]
                out[i] = (
                    q["spectrum"][0],
                    q["spectrum_half"][0],
                    q["contact_fraction"],
                    q["switches"],
                )
        if progress is not None:
            progress(part.stop, n)
    k2 = np.array([getattr(s, "K2", np.nan) for s in systems])
    return _result(shape, k2, heights, out, full if spectrum else None, duration, solver.name)


def _result(shape, k2, heights, out, full, duration, method) -> LyapunovResult:
    def shaped(a):
        a = a.reshape(shape)
        return float(a) if a.ndim == 0 else a.copy()

    spec = None if full is None else tuple(f.reshape(shape + f.shape[-1:]) for f in full)
    return LyapunovResult(
        K2=shaped(k2),
        h=shaped(heights),
        exponent=shaped(out[:, 0]),
        exponent_half=shaped(out[:, 1]),
        contact_fraction=shaped(out[:, 2]),
        switches=shaped(out[:, 3]),
        duration=duration,
        method=method,
        spectrum=None if spec is None else spec[0],
        spectrum_half=None if spec is None else spec[1],
    )
