"""Modal analysis of the bouncing systems in closed form: natural
frequencies (thesis Eqs. 3.1-3.3), ground-mode shapes, static equilibrium
and the fastest mode."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .models import TwoDOF, check_system, mode_matrix

__all__ = [
    "natural_frequencies",
    "ground_mode_shapes",
    "static_equilibrium",
    "fastest_rate",
    "mode_eigenvalues",
]


def ground_mode_shapes(M1: float, M2: float, K1: float, K2: float) -> tuple:
    """Normal modes of the two-DOF system in ground mode, in closed form.

    Parameters
    ----------
    M1, M2 : float
        Body and foot mass in kg.
    K1, K2 : float
        Leg and foot stiffness in N/m.

    Returns
    -------
    tuple of float
        ``(w_a, w_b, p_a, p_b)``: the two angular frequencies (rad/s, w_a < w_b)
        and the foot/body amplitude ratios x2/x1 of the two mode shapes.

    Notes
    -----
    The one place this closed form is written in Python; the compiled exact
    flow carries a copy that ``tests/test_modal.py`` shows equal bit for bit.
    """
    s = M1 * (K1 + K2) + M2 * K1
    root = math.sqrt(s * s - 4.0 * M1 * M2 * K1 * K2)
    wa = math.sqrt((s - root) / (2.0 * M1 * M2))
    wb = math.sqrt((s + root) / (2.0 * M1 * M2))
    return wa, wb, (K1 - wa * wa * M1) / K1, (K1 - wb * wb * M1) / K1


def natural_frequencies(system: TwoDOF) -> dict:
    """Natural frequencies in Hz of the thesis's systems a, b and c.

    Parameters
    ----------
    system : TwoDOF
        The two-DOF system; its damping is ignored (undamped frequencies).

    Returns
    -------
    dict
        ``a1``, ``a2`` (system a: two-DOF in ground mode, Eq. 3.1), ``b``
        (system b: the non-zero frequency of the free two-DOF system in flight,
        Eq. 3.2) and ``c`` (system c: M1 + M2 on K2, Eq. 3.3), all in Hz.
    """
    if not isinstance(system, TwoDOF):
        raise ValueError(f"system must be a TwoDOF, got {type(system).__name__}")
    m1, m2, k1, k2 = system.M1, system.M2, system.K1, system.K2
    wa, wb, _, _ = ground_mode_shapes(m1, m2, k1, k2)
    two_pi = 2.0 * np.pi
    return {
        "a1": wa / two_pi,
        "a2": wb / two_pi,
        "b": float(np.sqrt((m1 + m2) * k1 / (m1 * m2)) / two_pi),
        "c": float(np.sqrt(k2 / (m1 + m2)) / two_pi),
    }


def static_equilibrium(system) -> np.ndarray:
    """Displacements at rest on the ground (static equilibrium of ground mode).

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    ndarray
        ``(x,)`` with ``x = -M g / K``, or ``(x1, x2)`` with
        ``x2 = -(M1 + M2) g / K2`` and ``x1 = x2 - M1 g / K1``, in m.
    """
    check_system(system)
    return system.static_equilibrium()


def fastest_rate(system) -> float:
    """Angular frequency of the fastest mode of ``system``.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.

    Returns
    -------
    float
        Largest ``|eigenvalue|`` (1/s) of the flight and ground mode matrices.
    """
    check_system(system)
    return max(float(np.max(np.abs(mode_eigenvalues(system, g)))) for g in (True, False))


@lru_cache(maxsize=4096)
def mode_eigenvalues(system, ground: bool) -> np.ndarray:
    """Eigenvalues of one mode's matrix (:func:`~bouncing.models.mode_matrix`).

    Remembered per system (systems are frozen, so hashable) and per matrix: a
    batch of drops asks for the same system's step limit or time scale at every
    drop, and the flight matrix of every foot stiffness is the same.

    Parameters
    ----------
    system : OneDOF or TwoDOF
        The bouncing system.
    ground : bool
        True for ground mode, False for flight mode.

    Returns
    -------
    ndarray
        The eigenvalues (complex), read-only since they are shared.
    """
    a = mode_matrix(check_system(system), bool(ground))
    return _eigenvalues(a.tobytes(), a.shape[0])


@lru_cache(maxsize=4096)
def _eigenvalues(matrix: bytes, n: int) -> np.ndarray:
    lams = np.linalg.eigvals(np.frombuffer(matrix).reshape(n, n))
    lams.flags.writeable = False
    return lams
