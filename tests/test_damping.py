"""Tests of bouncing.damping and the contact laws."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from bouncing import OneDOF, Trajectory, TwoDOF, simulate
from bouncing.damping import (
    count_bounces,
    critical_damping,
    settling_time,
    step_error,
    with_damping,
)
from bouncing.models import CONTACT_LAWS


def _damped_peak(M, K, C, h, g=9.81):
    """Highest x after the first bottom of the linear damped one-DOF ground mode,
    in closed form: x = -d + exp(-z w t) (A cos(wd t) + B sin(wd t))."""
    w = math.sqrt(K / M)
    z = C / (2.0 * math.sqrt(K * M))
    wd = w * math.sqrt(1.0 - z * z)
    d = M * g / K
    V = math.sqrt(2.0 * g * h)
    A = d
    B = (z * w * d - V) / wd
    t = np.linspace(0.0, 2.0 * math.pi / wd, 200001)
    x = -d + np.exp(-z * w * t) * (A * np.cos(wd * t) + B * np.sin(wd * t))
    bottom = int(np.argmin(x))
    return float(x[bottom:].max())


def test_critical_damping_matches_closed_form_one_dof():
    """For the linear one-DOF case C_cr is where the first rebound peak just reaches x = 0."""
    M, K, h = 10.0, 1000.0, 0.2
    exact = brentq(lambda c: _damped_peak(M, K, c, h), 1.0, 150.0, xtol=1e-6)
    found = critical_damping(OneDOF(M=M, K=K), h, bracket=(0.0, 150.0), tol=0.01, duration=5.0)
    assert found.value == pytest.approx(exact, abs=0.05)
    assert found.monotone and found.contact_law == "linear"


def test_no_tension_force_is_never_negative():
    """Under the no-tension law the ground force inferred from the motion is >= 0."""
    s = TwoDOF(K2=1860.0, C2=100.0, contact_law="no-tension")
    tr = simulate(s, 0.5, 3.0, dt=1e-4)
    x1, x2 = tr.x[:, 0], tr.x[:, 1]
    a2 = np.gradient(tr.v[:, 1], tr.t)
    ground_force = s.M2 * (a2 + s.g) - s.K1 * (x1 - x2)  # M2 a2 = -M2 g + leg + N
    inside = slice(5, -5)
    assert ground_force[inside].min() > -1e-6 * s.M2 * s.g * 1000
    lin = simulate(TwoDOF(K2=1860.0, C2=100.0), 0.5, 3.0, dt=1e-4)
    a2l = np.gradient(lin.v[:, 1], lin.t)
    lin_force = s.M2 * (a2l + s.g) - s.K1 * (lin.x[:, 0] - lin.x[:, 1])
    assert lin_force[inside].min() < -1.0  # the linear law pulls the foot down


def test_contact_laws_agree_without_damping():
    """With C2 = 0 the two laws are the same system, bit for bit."""
    a = simulate(TwoDOF(K2=1860.0), 0.5, 5.0)
    b = simulate(TwoDOF(K2=1860.0, contact_law="no-tension"), 0.5, 5.0)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.contact, b.contact)


def test_no_tension_contact_flag_ends_when_force_vanishes():
    """No-tension contact ends while the foot is still below the ground line."""
    s = TwoDOF(K2=1860.0, C2=260.0, contact_law="no-tension")
    tr = simulate(s, 0.5, 2.0)
    lift = np.flatnonzero(tr.contact[:-1] & ~tr.contact[1:])[0] + 1
    assert tr.x[lift, 1] < 0.0


def _synthetic(contact):
    n = len(contact)
    x = np.where(contact, -0.01, 0.01)
    return Trajectory(
        t=np.arange(n) * 0.1,
        x=x[:, None],
        v=np.zeros((n, 1)),
        contact=np.array(contact),
        system=OneDOF(M=1.0, K=1.0),
        h=None,
        dt=0.1,
    )


def test_count_bounces_on_a_synthetic_trajectory():
    """Three flight phases after the first touchdown count as three bounces."""
    contact = [True, True, False, False, True, False, True, True, False]
    assert count_bounces(_synthetic(contact)) == 3
    assert count_bounces(_synthetic([True] * 5)) == 0


def test_undamped_drop_bounces_every_cycle():
    """An undamped one-DOF drop bounces once per ground-plus-flight period."""
    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 10.0)
    period = 0.6038 + 0.4039
    assert count_bounces(tr) == int(10.0 // period) + (10.0 % period > 0.6038)


def test_settling_time():
    """A heavily damped drop settles; an undamped one never does."""
    assert 0.0 < settling_time(simulate(TwoDOF(K2=1860.0, C2=260.0), 0.5, 10.0)) < 5.0
    assert math.isnan(settling_time(simulate(TwoDOF(K2=1860.0), 0.5, 5.0)))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"bracket": (30.0, 1500.0)}, "does not bracket the critical damping: the system already"),
        ({"bracket": (0.0, 5.0)}, "does not bracket the critical damping: the system still"),
        ({"bracket": (10.0, 5.0)}, "bracket must have low < high"),
        ({"bracket": (-1.0, 5.0)}, r"bracket\[0\] must be >= 0"),
        ({"bracket": 5.0}, "bracket must be a pair"),
        ({"tol": 0.0}, "tol must be > 0"),
        ({"h": -0.5}, "h must be > 0"),
    ],
)
def test_critical_damping_rejects_bad_input(kwargs, message):
    """Bad brackets, tolerances and heights raise ValueError with a clear message."""
    args = {"h": 0.5} | kwargs
    with pytest.raises(ValueError, match=message):
        critical_damping(TwoDOF(K2=445.0), **args)


def test_negative_damping_is_rejected():
    """A negative damper is rejected by name, on the system and by with_damping."""
    with pytest.raises(ValueError, match="C2 must be >= 0"):
        TwoDOF(K2=1860.0, C2=-5.0)
    with pytest.raises(ValueError, match="C2 must be >= 0"):
        with_damping(TwoDOF(K2=1860.0), -5.0)
    with pytest.raises(ValueError, match="contact_law must be one of"):
        TwoDOF(K2=1860.0, contact_law="sticky")


def test_critical_damping_insensitive_to_step_and_duration():
    """C_cr of the 570 N/m case moves by < 0.2 N s/m from 1 ms to 0.1 ms and from 14 s to 28 s."""
    base = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2).value
    fine = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2, dt=1e-4).value
    long = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2, duration=28.0)
    assert abs(fine - base) < 0.2 and abs(long.value - base) < 0.2


def test_step_error_falls_with_the_step_and_is_first_order_with_the_mode_per_step():
    """RK4's error with a damper falls as the step shrinks, under both laws and mode
    selections; with the mode fixed per step (the touchdown's jump inside a step) it is
    first order."""
    r = step_error([2e-3, 1e-3, 5e-4], duration=1.0, reference=1e-5)
    assert set(r) == {"dt", *((law, sel) for law in CONTACT_LAWS for sel in ("stage", "step"))}
    assert np.array_equal(r["dt"], [2e-3, 1e-3, 5e-4])
    for key, errors in r.items():
        if key != "dt":
            assert errors.shape == (3,) and np.all(errors > 0) and np.all(np.diff(errors) < 0), key
    order = np.log2(r[("linear", "step")][:-1] / r[("linear", "step")][1:])
    assert np.all((order > 0.8) & (order < 1.5)), order
