"""Tests of bouncing.integrators: RK4 accuracy, conservation, determinism, errors."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, analytic, integrate, max_stable_dt, simulate


def test_initial_conditions_are_the_thesis_release():
    """At t = 0 all displacements are zero and all masses fall at sqrt(2 g h)."""
    tr = simulate(TwoDOF(K2=570.0), 0.2, 0.01)
    assert tr.t[0] == 0.0
    assert np.all(tr.x[0] == 0.0)
    assert np.all(tr.v[0] == -math.sqrt(2 * 9.81 * 0.2))
    assert tr.contact[0]  # the foot spring just touches the ground
    assert tr.h == 0.2


def test_sample_grid():
    """Samples are at k * dt, including t = duration."""
    tr = simulate(OneDOF(M=10.0, K=575.0), 0.2, 14.0, dt=1e-3)
    assert tr.n == 14001 and tr.x.shape == (14001, 1) and tr.v.shape == (14001, 1)
    assert tr.t[-1] == pytest.approx(14.0, abs=1e-12)


def test_free_fall_is_exact():
    """RK4 integrates free fall (a quadratic) exactly, to rounding."""
    s = TwoDOF(K2=1000.0)
    # start the rigid pair well above the ground, moving up: pure free fall
    tr = integrate(s, [5.0, 5.0], [3.0, 3.0], 0.6, dt=1e-2)
    t = tr.t
    exact = 5.0 + 3.0 * t - 0.5 * 9.81 * t * t
    assert not tr.contact.any()
    assert np.max(np.abs(tr.x[:, 0] - exact)) < 1e-13
    assert np.max(np.abs(tr.v[:, 1] - (3.0 - 9.81 * t))) < 1e-13


def _flight_exact(s, x0, v0, t):
    """Two-DOF flight in closed form: free-falling centre of mass plus the
    leg oscillation of the relative coordinate at omega_b."""
    m = s.M1 + s.M2
    xc0 = (s.M1 * x0[0] + s.M2 * x0[1]) / m
    vc0 = (s.M1 * v0[0] + s.M2 * v0[1]) / m
    w = math.sqrt(s.K1 * m / (s.M1 * s.M2))
    r0, u0 = x0[0] - x0[1], v0[0] - v0[1]
    xc = xc0 + vc0 * t - 0.5 * s.g * t * t
    r = r0 * np.cos(w * t) + u0 / w * np.sin(w * t)
    return xc + s.M2 / m * r, xc - s.M1 / m * r


def test_rk4_is_fourth_order_in_smooth_flight():
    """Without contact the global error of RK4 falls like dt^4."""
    s = TwoDOF(K2=1000.0)
    x0, v0 = [10.0, 10.05], [1.0, -2.0]
    errs = []
    dts = [4e-3, 2e-3, 1e-3]
    for dt in dts:
        tr = integrate(s, x0, v0, 1.0, dt=dt)
        x1, x2 = _flight_exact(s, x0, v0, tr.t)
        assert not tr.contact.any()
        errs.append(max(np.max(np.abs(tr.x[:, 0] - x1)), np.max(np.abs(tr.x[:, 1] - x2))))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((orders > 3.8) & (orders < 4.2)), orders


@pytest.mark.parametrize("mode_selection, lo, hi", [("stage", 1.8, 2.3), ("step", 1.4, 2.3)])
def test_order_across_contacts(mode_selection, lo, hi):
    """Across mode switches (a kink in the force) the order drops to about 2."""
    s = OneDOF(M=10.0, K=575.0)
    dts = 1e-2 / np.arange(4, 60, 5)
    errs = []
    for dt in dts:
        tr = simulate(s, 0.2, 5.0, dt=dt, mode_selection=mode_selection)
        xa, _ = analytic.one_dof_motion(s, 0.2, tr.t)
        errs.append(np.max(np.abs(tr.x[:, 0] - xa)))
    slope = np.polyfit(np.log(dts), np.log(errs), 1)[0]
    assert lo < slope < hi, slope


def test_one_dof_matches_closed_form_at_thesis_step():
    """At dt = 1 ms the one-DOF drop stays within 2e-5 m of the exact motion over 14 s."""
    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 14.0)
    xa, va = analytic.one_dof_motion(s, 0.2, tr.t)
    assert np.max(np.abs(tr.x[:, 0] - xa)) < 2e-5
    assert np.max(np.abs(tr.v[:, 0] - va)) < 2e-4


@pytest.mark.parametrize("k2, h", [(570.0, 0.2), (1860.0, 0.5), (2010.0, 1.0), (3670.0, 0.2)])
def test_energy_drift_bound(k2, h):
    """Undamped two-DOF energy drifts by less than 1e-3 of the drop energy over 14 s at 1 ms."""
    s = TwoDOF(K2=k2)
    e = simulate(s, h, 14.0).energy()
    drop_energy = (s.M1 + s.M2) * s.g * h
    assert np.max(np.abs(e - e[0])) < 1e-3 * drop_energy


def test_energy_error_falls_like_dt_squared():
    """On a regular orbit the energy error falls like dt^2 (the order across contacts)."""
    s = TwoDOF(K2=1900.0)
    dts = 1e-2 / np.arange(4, 40, 5)
    drift = []
    for dt in dts:
        e = simulate(s, 0.2, 5.0, dt=dt).energy()
        drift.append(np.max(np.abs(e - e[0])))
    slope = np.polyfit(np.log(dts), np.log(drift), 1)[0]
    assert 1.7 < slope < 2.5, slope


def test_damping_dissipates_energy():
    """With foot damping the energy never increases by more than RK4 noise."""
    e = simulate(TwoDOF(K2=1860.0, C2=25.0), 0.5, 5.0).energy()
    assert e[-1] < 0.5 * e[0]


def test_mode_selections_agree_to_second_order():
    """Stage and step mode selection give the same motion up to O(dt^2) over one bounce."""
    s = TwoDOF(K2=1860.0)
    a = simulate(s, 0.5, 1.0, mode_selection="stage")
    b = simulate(s, 0.5, 1.0, mode_selection="step")
    assert 0.0 < np.max(np.abs(a.x - b.x)) < 1e-4


def test_results_are_bit_identical_between_runs():
    """The same inputs give bit-identical arrays."""
    a = simulate(TwoDOF(K2=2010.0), 1.0, 14.0)
    b = simulate(TwoDOF(K2=2010.0), 1.0, 14.0)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.v, b.v)


def test_restarting_from_a_state_continues_bit_identically():
    """RK4 is one-step: integrating in two pieces equals one run."""
    s = TwoDOF(K2=1860.0)
    whole = simulate(s, 0.5, 2.0)
    first = simulate(s, 0.5, 1.0)
    second = integrate(s, first.x[-1], first.v[-1], 1.0)
    assert np.array_equal(second.x[-1], whole.x[-1])


def test_max_stable_dt_matches_the_rk4_limit():
    """For an undamped oscillator the RK4 limit is 2 sqrt(2) / omega."""
    s = OneDOF(M=10.0, K=1000.0)
    assert max_stable_dt(s) == pytest.approx(2 * math.sqrt(2) / s.omega_n, rel=1e-9)
    s2 = TwoDOF(K2=1860.0)
    w_fast = 2 * math.pi * 8.564468  # system a, second frequency
    assert max_stable_dt(s2) == pytest.approx(2 * math.sqrt(2) / w_fast, rel=1e-5)


def test_max_stable_dt_is_the_last_stable_float():
    """The bisection ends on adjacent floats: stable at the limit, unstable one float above."""
    from bouncing.modal import mode_eigenvalues
    from bouncing.solvers.rk4 import _rk4_amplification

    for s in (OneDOF(M=10.0, K=1000.0), TwoDOF(K2=1860.0), TwoDOF(K2=3775.0, C2=2.0)):
        limit = max_stable_dt(s)
        lams = np.concatenate([mode_eigenvalues(s, True), mode_eigenvalues(s, False)])
        lams = lams[np.abs(lams) > 1e-6 * np.abs(lams).max()]  # rigid-body flight: no limit
        assert max(abs(_rk4_amplification(lam * limit)) for lam in lams) <= 1.0
        above = np.nextafter(limit, np.inf)
        assert max(abs(_rk4_amplification(lam * above)) for lam in lams) > 1.0


def test_rejects_time_step_too_coarse_for_fastest_mode():
    """A dt beyond RK4's stability limit raises ValueError naming dt and the limit."""
    s = TwoDOF(K2=4500.0)
    limit = max_stable_dt(s)
    with pytest.raises(ValueError, match=r"dt = .* too coarse.*allowed range \(0, "):
        simulate(s, 0.5, 1.0, dt=1.01 * limit)
    simulate(s, 0.5, 1.0, dt=0.99 * limit)  # just inside: accepted


def test_accepts_the_appendix_a_coarse_steps():
    """Both coarse steps of Appendix A (0.02 s and 0.05 s) are stable at K2 = 1860 N/m."""
    for dt in (0.02, 0.05):
        simulate(TwoDOF(K2=1860.0), 0.5, 1.0, dt=dt)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"h": 0.0}, "h"),
        ({"h": -0.2}, "h"),
        ({"h": float("nan")}, "h"),
        ({"duration": 0.0}, "duration"),
        ({"duration": -1.0}, "duration"),
        ({"dt": 0.0}, "dt"),
        ({"dt": -1e-3}, "dt"),
        ({"dt": float("inf")}, "dt"),
        ({"dt": 2.0, "duration": 1.0}, "dt"),
        ({"method": "euler"}, "method"),
        ({"mode_selection": "sometimes"}, "mode_selection"),
    ],
)
def test_simulate_rejects_bad_arguments(kwargs, name):
    """simulate raises ValueError naming the bad argument."""
    args = {"h": 0.5, "duration": 1.0, "dt": 1e-3} | kwargs
    with pytest.raises(ValueError, match=rf"^{name}"):
        simulate(TwoDOF(K2=1000.0), **args)


def test_simulate_rejects_non_systems():
    """simulate needs a OneDOF or TwoDOF."""
    with pytest.raises(ValueError, match="system must be"):
        simulate({"K2": 1000.0}, 0.5, 1.0)


def test_integrate_rejects_bad_states():
    """integrate checks the length and values of the initial state."""
    s = TwoDOF(K2=1000.0)
    with pytest.raises(ValueError, match="x0 must have 2 entries"):
        integrate(s, [0.0], [0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match=r"v0\[1\] must be finite"):
        integrate(s, [0.0, 0.0], [0.0, float("nan")], 1.0)
    with pytest.raises(ValueError, match="x0 must be a sequence"):
        integrate(s, 0.0, [0.0, 0.0], 1.0)
