"""Tests of bouncing.events: switch times and mode intervals."""

import numpy as np
import pytest

from bouncing import OneDOF, Trajectory, analytic, mode_intervals, simulate, switch_times


def _synthetic(times, dt=0.01, duration=1.0):
    """A one-DOF 'trajectory' whose contact coordinate is a piecewise-linear
    zigzag crossing zero exactly at ``times`` (first interval: ground)."""
    t = np.arange(int(round(duration / dt)) + 1) * dt
    edges = np.concatenate([[0.0], times, [duration + 1.0]])
    x = np.empty_like(t)
    v = np.empty_like(t)
    for k in range(len(edges) - 1):
        inside = (t >= edges[k]) & (t < edges[k + 1])
        s = -1.0 if k % 2 == 0 else 1.0  # ground first
        # a tent between consecutive crossings, slope +-1 at the crossings
        mid = 0.5 * (edges[k] + edges[k + 1])
        half = 0.5 * (edges[k + 1] - edges[k])
        x[inside] = s * (half - np.abs(t[inside] - mid))
        v[inside] = -s * np.sign(t[inside] - mid)
    x[0] = 0.0
    return Trajectory(
        t=t,
        x=x[:, None],
        v=v[:, None],
        contact=x <= 0.0,
        system=OneDOF(M=1.0, K=1.0),
        h=None,
        dt=dt,
    )


def test_synthetic_intervals_are_recovered():
    """Known crossing times are found to within the interpolation error."""
    crossings = np.array([0.2345, 0.5012, 0.7777])
    tr = _synthetic(crossings)
    times, to_ground = switch_times(tr)
    assert times == pytest.approx(crossings, abs=1e-3)
    assert list(to_ground) == [False, True, False]
    iv = mode_intervals(tr)
    assert list(iv.ground) == [True, False, True, False]
    assert list(iv.complete) == [True, True, True, False]  # starts at x = 0 moving down


def test_one_dof_switch_times_match_closed_form():
    """Simulated switch times equal the closed-form ones to 1e-5 s at dt = 1 ms."""
    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 5.0)
    tg, tf = analytic.ground_period(s, 0.2), analytic.flight_period(0.2)
    times, to_ground = switch_times(tr)
    n = len(times)
    k = np.arange(1, n + 1)
    expected = (k // 2) * (tg + tf) + np.where(k % 2 == 1, tg, 0.0)
    assert not to_ground[0]
    assert times == pytest.approx(expected, abs=1e-5)


def test_switch_times_are_not_rounded_to_the_step():
    """Interpolated switch times fall between samples, not on them."""
    tr = simulate(OneDOF(M=11.0, K=570.0), 0.2, 2.0)
    times, _ = switch_times(tr)
    frac = np.mod(times / tr.dt, 1.0)
    assert np.all((frac > 1e-6) & (frac < 1 - 1e-6))


def test_first_interval_of_a_drop_is_complete():
    """A drop starts exactly at touchdown, so its first ground interval counts."""
    iv = mode_intervals(simulate(OneDOF(M=11.0, K=570.0), 0.2, 3.0))
    assert iv.ground[0] and iv.complete[0] and not iv.complete[-1]
    g = iv.periods(True)
    assert g[0] == pytest.approx(analytic.ground_period(OneDOF(M=11.0, K=570.0), 0.2), abs=1e-5)


def test_switch_times_rejects_non_trajectories():
    """switch_times needs a Trajectory."""
    with pytest.raises(ValueError, match="traj must be"):
        switch_times(np.zeros(3))
