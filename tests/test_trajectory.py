"""Tests of bouncing.trajectory: energy bookkeeping and representation."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, analytic, simulate


def test_one_dof_energy_of_exact_motion_is_constant():
    """Trajectory.energy() is constant on the closed-form one-DOF motion."""
    s = OneDOF(M=10.0, K=575.0)
    tr = simulate(s, 0.2, 3.0)
    xa, va = analytic.one_dof_motion(s, 0.2, tr.t)
    exact = type(tr)(
        t=tr.t, x=xa[:, None], v=va[:, None], contact=xa <= 0.0, system=s, h=0.2, dt=tr.dt
    )
    e = exact.energy()
    assert np.max(np.abs(e - e[0])) < 1e-10 * e[0]
    assert e[0] == pytest.approx(0.5 * s.M * 2 * s.g * 0.2, rel=1e-14)


def test_two_dof_energy_at_release():
    """At release the energy is the kinetic energy of the falling pair."""
    s = TwoDOF(K2=570.0)
    tr = simulate(s, 0.2, 0.01)
    assert tr.energy()[0] == 0.5 * (s.M1 + s.M2) * math.sqrt(2 * s.g * 0.2) ** 2


def test_repr_is_short_and_stable():
    """repr names the system and run, with no memory address (safe for nbval)."""
    r = repr(simulate(TwoDOF(K2=570.0), 0.2, 0.1))
    assert r.startswith("Trajectory(TwoDOF(K2=570.0") and "0x" not in r
