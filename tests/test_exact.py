"""Tests of bouncing.exact: the event-driven closed-form solver."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, analytic, simulate
from bouncing.book import thesis
from bouncing.solvers.reference import solve_ivp_drop


def test_one_dof_matches_the_closed_form():
    """The exact one-DOF drop equals Appendix B's motion to 1e-12 m over 14 s."""
    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 14.0, method="exact")
    xa, va = analytic.one_dof_motion(s, 0.2, tr.t)
    assert np.max(np.abs(tr.x[:, 0] - xa)) < 1e-12
    ev = tr.options["events"]
    assert ev[0] == pytest.approx(analytic.ground_period(s, 0.2), abs=1e-13)


def test_energy_is_conserved_over_100_s():
    """The undamped two-DOF energy is conserved to 1e-11 relative over 100 s."""
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 100.0, method="exact")
    e = tr.energy()
    assert np.max(np.abs(e - e[0])) / e[0] < 1e-11


CASES = sorted({(t["K2_N_per_m"], t["h_m"]) for t in (thesis.table(n)["case"] for n in (
    "3.2", "3.6", "3.11", "3.15", "3.20", "3.24"))})  # fmt: skip


@pytest.mark.parametrize("k2, h", CASES)
def test_agrees_with_solve_ivp_dop853(k2, h):
    """Exact and DOP853 (rtol = atol = 1e-12, contact events) agree to 1e-8 m over 5 s."""
    s = TwoDOF(K2=float(k2))
    ex = simulate(s, h, 5.0, method="exact")
    _, ref, events = solve_ivp_drop(s, h, 5.0)
    assert np.max(np.abs(ex.x - ref[:, :2])) < 1e-8
    assert np.allclose(ex.options["events"], events, atol=1e-9)


def test_rk4_converges_to_the_exact_solution():
    """RK4's error against the exact run falls about like dt^2 across contacts."""
    s = TwoDOF(K2=1900.0)
    ex = simulate(s, 0.2, 2.0, method="exact", dt=4e-3)
    errs = []
    dts = [4e-3, 2e-3, 1e-3, 5e-4]
    for dt in dts:
        run = simulate(s, 0.2, 2.0, dt=dt, save_every=int(round(4e-3 / dt)))
        errs.append(np.max(np.abs(run.x - ex.x)))
    slope = np.polyfit(np.log(dts), np.log(errs), 1)[0]
    assert 1.6 < slope < 2.6, slope


@pytest.mark.parametrize("law", ["linear", "no-tension"])
def test_damped_runs_are_the_limit_of_fine_rk4(law):
    """With damping (both laws) RK4 converges to the exact run: within 1e-6 m at 1 us,
    at least 3x closer than at 10 us (the force jump leaves RK4 first order)."""
    s = TwoDOF(K2=1860.0, C2=25.0, contact_law=law)
    ex = simulate(s, 0.5, 3.0, method="exact")
    e10 = np.max(np.abs(simulate(s, 0.5, 3.0, dt=1e-5, save_every=100).x - ex.x))
    e1 = np.max(np.abs(simulate(s, 0.5, 3.0, dt=1e-6, save_every=1000).x - ex.x))
    assert e1 < 1e-6 and e1 < e10 / 3


def test_no_double_crossing_is_missed():
    """A foot that grazes the ground between samples is still caught."""
    s = OneDOF(M=1.0, K=1.0e4)  # a 16 Hz bounce: contacts shorter than the 50 ms grid
    tr = simulate(s, 0.01, 1.0, dt=0.05, method="exact")
    tg, tf = analytic.ground_period(s, 0.01), analytic.flight_period(0.01)
    expected = int(1.0 // (tg + tf)) * 2 + (1.0 % (tg + tf) > tg)
    assert len(tr.options["events"]) == expected


def test_exact_rejects_bad_input():
    """The exact method checks its arguments like RK4."""
    with pytest.raises(ValueError, match="dt must be > 0"):
        simulate(TwoDOF(K2=1000.0), 0.5, 1.0, dt=0.0, method="exact")
    with pytest.raises(ValueError, match="h must be > 0"):
        simulate(TwoDOF(K2=1000.0), -0.5, 1.0, method="exact")
    assert math.isfinite(simulate(TwoDOF(K2=1000.0), 0.5, 0.01, method="exact").x[-1, 0])


def test_touchdown_section():
    """The touchdown section holds the foot at x2 = 0 moving down; a regular case stays compact."""
    from bouncing.solvers.exact import touchdown_section

    regular = touchdown_section(simulate(TwoDOF(K2=3080.0), 0.5, 100.0, method="exact", dt=0.01))
    chaotic = touchdown_section(simulate(TwoDOF(K2=1860.0), 0.5, 100.0, method="exact", dt=0.01))
    assert np.all(np.abs(regular[:, 1]) < 1e-12) and np.all(regular[:, 3] < 0.0)
    assert np.std(regular[:, 0]) < 1e-3 < np.std(chaotic[:, 0])
    with pytest.raises(ValueError, match="traj must be a Trajectory from simulate"):
        touchdown_section(simulate(TwoDOF(K2=3080.0), 0.5, 1.0))


@pytest.mark.parametrize("k2, h", [(570.0, 0.2), (1860.0, 0.5), (4500.0, 1.0)])
def test_compiled_path_agrees_with_the_general_path(k2, h):
    """Compiled undamped two-DOF path = general path: states to 1e-11 m, events to 1e-12 s."""
    from bouncing.solvers.exact import simulate_exact

    v0 = -math.sqrt(2.0 * 9.81 * h)
    y0 = [0.0, 0.0, v0, v0]
    fast = simulate_exact(TwoDOF(K2=k2), y0, 5.0, 1e-3)
    slow = simulate_exact(TwoDOF(K2=k2), y0, 5.0, 1e-3, compiled=False)
    assert np.max(np.abs(fast[1] - slow[1])) < 1e-11
    assert fast[3].size == slow[3].size > 5
    assert np.max(np.abs(fast[3] - slow[3])) < 1e-12


def test_compiled_path_catches_contacts_between_coarse_samples():
    """With samples 50 ms apart, the compiled path finds every switch the general path finds."""
    from bouncing.solvers.exact import simulate_exact

    y0 = [0.0, 0.0, -0.5, -0.5]
    s = TwoDOF(K2=40000.0, M2=0.1)  # foot contacts far shorter than the grid
    fast = simulate_exact(s, y0, 3.0, 0.05)
    slow = simulate_exact(s, y0, 3.0, 0.05, compiled=False)
    assert fast[3].size == slow[3].size > 20
    assert np.max(np.abs(fast[3] - slow[3])) < 1e-9


# Property tests (hypothesis: fixed seed, bounded examples; tests/conftest.py)
from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_K2 = st.floats(100.0, 4000.0)
_H = st.floats(0.05, 1.5)


@given(k2=_K2, h=_H)
def test_undamped_exact_flow_conserves_energy_for_any_spring_and_height(k2, h):
    """Without damping the exact flow's energy stays at its start to 1e-9 of m g h."""
    run = simulate(TwoDOF(K2=k2), h, 5.0, method="exact")
    e = run.energy()
    assert np.max(np.abs(e - e[0])) <= 1e-9 * 11.0 * 9.81 * max(h, 1.0)


@given(k2=_K2, h=_H, c2=st.floats(0.5, 200.0))
def test_damped_exact_flow_loses_energy_monotonically(k2, h, c2):
    """With a foot damper the energy never rises from one sample to the next."""
    run = simulate(TwoDOF(K2=k2, C2=c2), h, 3.0, dt=5e-3, method="exact")
    e = run.energy()
    assert np.all(np.diff(e) <= 1e-9 * np.abs(e).max())
    assert e[-1] < e[0]


@given(m=st.floats(0.5, 50.0), k=st.floats(100.0, 5000.0), c=st.floats(0.1, 100.0), h=_H)
def test_one_dof_damped_energy_is_monotone_too(m, k, c, h):
    """The one-DOF system with a damper loses energy monotonically as well."""
    run = simulate(OneDOF(M=m, K=k, C=c), h, 3.0, dt=5e-3, method="exact")
    assert np.all(np.diff(run.energy()) <= 1e-9 * np.abs(run.energy()).max())
