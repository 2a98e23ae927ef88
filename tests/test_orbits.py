"""Tests of bouncing.orbits: the touchdown map, its exact Jacobian and periodic orbits."""

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, analytic, integrate
from bouncing.models import THESIS_TWO_DOF, drop_state
from bouncing.orbits import (
    continue_orbit,
    difference_jacobian,
    periodic_orbit,
    section_coordinates,
    touchdown_map,
)

REGULAR = [(3080.0, 0.5), (1900.0, 0.2), (550.0, 0.5), (3775.0, 1.0)]


@pytest.mark.parametrize(
    "system, h",
    [
        (TwoDOF(K2=3080.0), 0.5),  # regular
        (TwoDOF(K2=1860.0), 0.5),  # chaotic
        (TwoDOF(K2=1860.0, C2=25.0), 0.5),  # damped: the saltation matrix is not the identity
        (TwoDOF(K2=1860.0, C2=25.0, contact_law="no-tension"), 0.5),  # lifts off at zero force
        (OneDOF(M=11.0, K=570.0, C=5.0), 0.2),
    ],
)
def test_jacobian_matches_central_differences(system, h):
    """The exact Jacobian equals central finite differences of P to 1e-6 (relative)."""
    y = touchdown_map(system, drop_state(system, h)).state  # one bounce into the drop
    free = section_coordinates(system)
    exact = touchdown_map(system, y).jacobian[np.ix_(free, free)]
    fd = difference_jacobian(system, y)
    assert np.max(np.abs(exact - fd)) <= 1e-6 * np.max(np.abs(exact))


def test_saltation_is_the_identity_without_damping():
    """Without damping the lift-off saltation is the identity: J is the flows' product."""
    from scipy.linalg import expm

    from bouncing.models import mode_matrix

    s = TwoDOF(K2=3080.0)
    y = drop_state(s, 0.5)
    step = touchdown_map(s, y)
    phi = expm(mode_matrix(s, False) * step.flight_time) @ expm(
        mode_matrix(s, True) * step.ground_time
    )
    # the Jacobian is the projection of the product of the two flows
    f = mode_matrix(s, False) @ step.state + np.array([0.0, 0.0, -s.g, -s.g])
    proj = np.eye(4) - np.outer(f, np.eye(4)[1]) / f[1]
    assert np.allclose(step.jacobian, proj @ phi, rtol=0, atol=1e-12 * np.abs(phi).max())
    assert np.allclose(step.jacobian[1], 0.0, atol=1e-12)  # d x2 = 0 on the section


@pytest.mark.parametrize("k2, h", REGULAR)
def test_orbit_multipliers_are_a_reciprocal_pair(k2, h):
    """Undamped: the two multipliers on the energy surface multiply to 1 (to 1e-9)."""
    orbit = periodic_orbit(TwoDOF(K2=k2), h)
    assert orbit.residual <= 1e-12
    assert abs(np.prod(orbit.multipliers) - 1.0) < 1e-9


@pytest.mark.parametrize("k2, h", REGULAR[:2])
def test_orbit_returns_after_one_period(k2, h):
    """Propagated on the exact flow for one period, the orbit returns to its state (1e-9 m)."""
    s = TwoDOF(K2=k2)
    orbit = periodic_orbit(s, h)
    run = integrate(s, orbit.x, orbit.v, orbit.period, dt=orbit.period / 1000, method="exact")
    end = np.concatenate([run.x[-1], run.v[-1]])
    start = np.concatenate([orbit.x, orbit.v])
    assert run.t[-1] == pytest.approx(orbit.period, abs=1e-12)
    assert np.max(np.abs(end[:2] - start[:2])) < 1e-9


def test_one_dof_period_is_appendix_b():
    """The one-DOF orbit's period is Appendix B's ground plus flight period (to 1e-12 s)."""
    s = OneDOF(M=11.0, K=570.0)
    orbit = periodic_orbit(s, 0.2)
    closed = analytic.ground_period(s, 0.2) + analytic.flight_period(0.2)
    assert abs(orbit.period - closed) < 1e-12
    assert orbit.stability == "neutral" and orbit.multipliers.size == 0


def test_one_dof_orbit_is_the_drop_itself_with_its_lowest_point():
    """Over two touchdowns the one-DOF orbit starts at the ground at -sqrt(2 g h), takes no
    Newton step, closes to 1e-12, lasts two Appendix B periods, and its lowest point
    (taken at 64 points of the ground phase) lies less than 1 mm above the spring's
    closed form x_e - sqrt(x_e^2 + 2 M g h / K), x_e = -M g / K."""
    import math

    s, h = OneDOF(M=11.0, K=570.0), 0.2
    o = periodic_orbit(s, h, 2)
    assert o.x.tolist() == [0.0] and o.v.shape == (1,)
    assert o.v[0] == pytest.approx(-math.sqrt(2.0 * s.g * h), rel=1e-15)
    assert o.touchdowns == 2 and o.steps == 0 and o.residual < 1e-12
    y = drop_state(s, h)
    back = touchdown_map(s, touchdown_map(s, y).state).state
    assert o.residual == abs(back[1] - y[1]) / abs(y[1])  # the relative speed change
    one = analytic.ground_period(s, h) + analytic.flight_period(h)
    assert o.period == pytest.approx(2.0 * one, abs=1e-12)
    xe = -s.M * s.g / s.K
    exact = xe - math.sqrt(xe**2 + 2.0 * s.M * s.g * h / s.K)
    assert exact <= o.lowest < exact + 1e-3


def test_energy_conserved_on_the_orbit():
    """The orbit's touchdown state has the drop's energy."""
    from bouncing.orbits import drop_energy

    s = TwoDOF(K2=3080.0)
    o = periodic_orbit(s, 0.5)
    e = 0.5 * s.M1 * o.v[0] ** 2 + 0.5 * s.M2 * o.v[1] ** 2 + 0.5 * s.K1 * o.x[0] ** 2
    e += s.M1 * s.g * o.x[0]
    assert e == pytest.approx(drop_energy(s, 0.5), rel=1e-12)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"h": -0.5}, "h"),
        ({"h": 0.5, "touchdowns": 0}, "touchdowns"),
        ({"h": 0.5, "touchdowns": 1.5}, "touchdowns"),
        ({"h": 0.5, "guess": [0.0, 0.0, 5.0, -1.0]}, "guess leaves the section"),
    ],
)
def test_bad_input_is_refused(kwargs, match):
    """Bad heights, touchdown counts and guesses raise a ValueError naming the problem."""
    with pytest.raises(ValueError, match=match):
        periodic_orbit(TwoDOF(K2=3080.0), **kwargs)


def test_damped_system_has_no_periodic_orbit():
    """With damping the search refuses: every drop loses energy at each bounce."""
    with pytest.raises(ValueError, match="damping"):
        periodic_orbit(TwoDOF(K2=1860.0, C2=10.0), 0.5)


def test_damped_map_contracts_volume():
    """With damping each bounce contracts volume on the section: det J equals
    exp(-(C2/M2) t_ground) v2(start) / v2(end), below 1 (Liouville plus the flux through
    the section; the lift-off saltation has determinant 1)."""
    s = TwoDOF(K2=1860.0, C2=25.0)
    y = drop_state(s, 0.5)
    free = section_coordinates(s)
    for _ in range(3):
        step = touchdown_map(s, y)
        det = np.linalg.det(step.jacobian[np.ix_(free, free)])
        expected = np.exp(-s.C2 / s.M2 * step.ground_time) * y[3] / step.state[3]
        assert det == pytest.approx(expected, rel=1e-9)
        assert abs(det) < 1.0
        y = step.state


@pytest.mark.parametrize("k2, h", [(3080.0, 0.5), (1860.0, 0.5), (430.0, 1.0), (3670.0, 0.2)])
def test_compiled_touchdown_map_is_the_general_path(k2, h):
    """The compiled map of the undamped two-DOF system and the general path agree over
    ten touchdowns: states to 1e-10 m, Jacobians to 1e-9 (relative), times to 1e-12 s."""
    s = TwoDOF(K2=k2)
    y = drop_state(s, h)
    for _ in range(10):
        fast, general = touchdown_map(s, y), touchdown_map(s, y, compiled=False)
        assert np.max(np.abs(fast.state - general.state)) <= 1e-10
        scale = np.max(np.abs(general.jacobian))
        assert np.max(np.abs(fast.jacobian - general.jacobian)) <= 1e-9 * scale
        assert abs(fast.ground_time - general.ground_time) <= 1e-12
        assert abs(fast.flight_time - general.flight_time) <= 1e-12
        assert abs(fast.lowest - general.lowest) <= 1e-12
        assert -1e-12 <= fast.state[1] <= 0.0  # on the section, on its ground side
        y = general.state


@pytest.mark.parametrize("compiled", [True, False])
def test_touchdown_map_refuses_a_foot_that_never_lifts_off(compiled):
    """A touchdown too slow to lift the foot again is refused on both paths, by name."""
    s = TwoDOF(K2=3080.0)
    with pytest.raises(ValueError, match="^the foot does not lift off within 60 s"):
        touchdown_map(s, [0.0, 0.0, -1e-6, -1e-6], compiled=compiled)


@pytest.mark.parametrize("compiled", [True, False])
def test_touchdown_map_refuses_a_flight_that_never_ends(compiled):
    """A touchdown at 400 m/s throws the foot up for longer than 60 s: refused on both
    paths, saying the foot does not touch down and the state is not on a bouncing orbit."""
    with pytest.raises(
        ValueError,
        match=r"^the foot does not touch down within 60 s of the "
        r"state \[.*\]: the state is not on a bouncing orbit$",
    ):
        touchdown_map(TwoDOF(K2=3080.0), [0.0, 0.0, -400.0, -400.0], compiled=compiled)


def test_difference_jacobian_of_an_integer_state_is_that_of_its_floats():
    """A state given as integers is read as floats (its steps would round to 0 otherwise)."""
    s = TwoDOF(K2=3080.0)
    as_int = difference_jacobian(s, [0, 0, -3, -3])
    np.testing.assert_array_equal(as_int, difference_jacobian(s, [0.0, 0.0, -3.0, -3.0]))
    assert np.all(np.isfinite(as_int))


def test_touchdown_map_refuses_off_section_states():
    """A state that is not at a touchdown is refused by name."""
    with pytest.raises(ValueError, match="touchdown section"):
        touchdown_map(TwoDOF(K2=3080.0), [0.0, 0.01, -1.0, -1.0])


def test_zero_one_separates_regular_from_chaotic():
    """The 0-1 test gives K near 0 for a regular drop and near 1 for a chaotic one."""
    from bouncing.orbits.diagram import touchdown_sequence
    from bouncing.orbits.zero_one import zero_one_k

    regular = touchdown_sequence(TwoDOF(K2=3080.0), 0.5, 1000)[:, 0]
    chaotic = touchdown_sequence(TwoDOF(K2=1860.0), 0.5, 1000)[:, 0]
    assert abs(zero_one_k(regular)) < 0.1
    assert zero_one_k(chaotic) > 0.9


def test_zero_one_on_known_sequences():
    """A quasi-periodic sequence scores near 0, independent noise near 1; short input is refused."""
    from bouncing.orbits.zero_one import zero_one_k

    n = np.arange(2000)
    assert abs(zero_one_k(np.cos(0.7 * n) + 0.5 * np.cos(np.sqrt(2) * n))) < 0.1
    rng = np.random.default_rng(0)
    assert zero_one_k(rng.standard_normal(2000)) > 0.9
    with pytest.raises(ValueError, match="at least 100"):
        zero_one_k(np.ones(10))


def _zero_one_by_definition(phi, frequencies):
    """Gottwald and Melbourne's K written out: loops over c and n, no FFT."""
    n_total = phi.size
    j = np.arange(1, n_total + 1)
    lags = np.arange(1, n_total // 10 + 1)
    kcs = []
    for c in frequencies:
        p, q = np.cumsum(phi * np.cos(j * c)), np.cumsum(phi * np.sin(j * c))
        m = np.array([np.mean((p[n:] - p[:-n]) ** 2 + (q[n:] - q[:-n]) ** 2) for n in lags])
        d = m - phi.mean() ** 2 * (1.0 - np.cos(lags * c)) / (1.0 - np.cos(c))
        kcs.append(np.corrcoef(lags, d)[0, 1])
    return float(np.median(kcs))


@pytest.mark.parametrize("n, seed", [(200, 3), (517, 4)])
def test_zero_one_equals_its_definition(n, seed):
    """K equals the test written out by its definition (mean square displacement by
    loops, the oscillatory correction, the correlation with n, the median over c) to
    1e-9, on a random walk and on noise with a mean; the label is chaotic above 0.5 only."""
    from bouncing.orbits.zero_one import FREQUENCIES, zero_one_k, zero_one_label

    rng = np.random.default_rng(seed)
    for phi in (np.cumsum(rng.standard_normal(n)) / 10.0, 2.0 + rng.standard_normal(n)):
        assert zero_one_k(phi) == pytest.approx(_zero_one_by_definition(phi, FREQUENCIES),
                                                abs=1e-9)  # fmt: skip
    assert zero_one_label(0.5) == "regular" and zero_one_label(0.5000001) == "chaotic"


def test_zero_one_of_a_constant_zero_sequence_is_zero_without_warnings():
    """All-zero input (no displacement, zero correlation norm) gives K = 0 exactly and
    no division warning."""
    import warnings

    from bouncing.orbits.zero_one import zero_one_k

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert zero_one_k(np.zeros(300)) == 0.0


def test_zero_one_does_not_depend_on_the_sequence_scale():
    """K is a correlation: scaling the sequence by 1e-4 (tiny norms) leaves it unchanged."""
    from bouncing.orbits.zero_one import zero_one_k

    phi = 2.0 + np.random.default_rng(5).standard_normal(400)
    assert zero_one_k(1e-4 * phi) == pytest.approx(zero_one_k(phi), abs=1e-9)
    assert zero_one_k(phi) > 0.9  # noise: far from the 0 that a tiny norm would give


def test_zero_one_reads_frequencies_in_double_precision():
    """Single-precision frequencies give K bit for bit as their double-precision values."""
    from bouncing.orbits.zero_one import FREQUENCIES, zero_one_k

    phi = np.random.default_rng(6).standard_normal(300)
    single = FREQUENCIES.astype(np.float32)
    assert zero_one_k(phi, single) == zero_one_k(phi, single.astype(float))


def test_zero_one_names_a_short_sequence():
    """Too short a sequence is refused naming phi and the 100 values it needs."""
    from bouncing.orbits.zero_one import zero_one_k

    with pytest.raises(ValueError, match=r"^phi must hold at least 100 values, got 99$"):
        zero_one_k(np.ones(99))


def test_zero_one_phases_are_computed_once_and_give_the_same_bits():
    """The cached cos(jc), sin(jc) give K bit for bit as computed afresh, per length and c."""
    from bouncing.orbits import zero_one
    from bouncing.orbits.zero_one import FREQUENCIES, zero_one_k

    phi = np.random.default_rng(1).standard_normal(500)
    c, j = FREQUENCIES[:, None], np.arange(1, 501)[None, :]
    zero_one._phases.cache_clear()
    k_first, k_again = zero_one_k(phi), zero_one_k(phi)
    assert zero_one._phases.cache_info().hits == 1
    cos_jc, sin_jc = zero_one._phases(500, tuple(FREQUENCIES))
    assert np.array_equal(cos_jc, np.cos(j * c)) and np.array_equal(sin_jc, np.sin(j * c))
    assert k_first == k_again
    assert zero_one_k(phi, FREQUENCIES[:50]) != k_first  # other frequencies, other phases


def test_section_grid_lies_on_the_energy_surface_and_the_search_uses_it():
    """The nine grid states have the drop's energy room (v2 follows), and starting from
    them too finds every orbit the drop's starts find, and at 3080 N/m, 0.5 m one more."""
    from bouncing.orbits.periodic import drop_energy
    from bouncing.orbits.search import find_orbits, section_grid

    s = TwoDOF(K2=3080.0)
    grid = section_grid(s, 0.5)
    energy = drop_energy(s, 0.5)
    assert len(grid) == 9
    for y in grid:
        body = 0.5 * s.M1 * y[2] ** 2 + 0.5 * s.K1 * y[0] ** 2 + s.M1 * s.g * y[0]
        assert y[1] == 0.0 and y[3] < 0.0 and body < energy
    plain = find_orbits(s, 0.5, (1,), seeds=4, max_steps=15)
    more = find_orbits(s, 0.5, (1,), seeds=4, max_steps=15, grid=True)
    assert len(more) == len(plain) + 1
    assert all(any(np.allclose(p.x, q.x) for q in more) for p in plain)


def test_find_orbits_keeps_each_orbit_once_at_its_minimal_period():
    """At 1000 N/m, 0.5 m the drop's six starts and the grid find one orbit each of
    period 1, 2 and 3, in that order, though most period-2 solves land on the period-1
    orbit: each returns to its state after its period on the exact flow (1e-10) and not
    before, no two share a touchdown state (asked for one period, the solves that land
    on a lower period are dropped); with five Newton steps the period-3 orbit is not
    reached, one seed is the release alone, and the defaults are six starts, ten steps,
    periods 1-6, no grid."""
    import inspect

    from bouncing.orbits.search import find_orbits, orbit_states

    s = TwoDOF(K2=1000.0)
    found = find_orbits(s, 0.5, (1, 2, 3), grid=True)
    assert [o.touchdowns for o in found] == [1, 2, 3]
    states = [orbit_states(s, o) for o in found]
    for ys in states:
        assert np.max(np.abs(touchdown_map(s, ys[-1]).state - ys[0])) < 1e-10
        assert len(ys) == 1 or np.min(np.linalg.norm(ys[1:] - ys[0], axis=1)) > 1e-3
    every = np.vstack(states)
    gaps = np.linalg.norm(every[:, None] - every[None], axis=2) + np.eye(len(every))
    assert np.min(gaps) > 1e-3
    assert [o.touchdowns for o in find_orbits(s, 0.5, (1, 2, 3), grid=True, max_steps=5)] == [1, 2]
    # one period alone: the solves that land on an orbit of lower period are dropped
    assert [o.touchdowns for o in find_orbits(s, 0.5, (2,), grid=True)] == [2]
    assert find_orbits(s, 0.5, (4,), grid=True) == []  # period 4 lands on 1 and 2 only
    # the drop's first touchdown alone reaches none; the second reaches the period-2 orbit
    assert find_orbits(s, 0.5, (1, 2, 3), seeds=1) == []
    assert [o.touchdowns for o in find_orbits(s, 0.5, (1, 2, 3), seeds=2)] == [2]
    params = inspect.signature(find_orbits).parameters
    assert {k: p.default for k, p in params.items() if k not in ("system", "h")} == {
        "periods": range(1, 7),
        "seeds": 6,
        "max_steps": 10,
        "grid": False,
    }


def test_find_orbits_starts_newton_from_the_drops_own_touchdowns():
    """With one seed and no grid the only start is the drop's release state: the one
    orbit found is, to the bit, Newton's from that state with the same steps."""
    from bouncing.orbits.diagram import touchdown_sequence
    from bouncing.orbits.search import find_orbits

    s = TwoDOF(K2=3080.0)
    (found,) = find_orbits(s, 0.5, (1,), seeds=1, max_steps=12)
    start = touchdown_sequence(s, 0.5, 1)[0]
    direct = periodic_orbit(s, 0.5, 1, start, max_steps=12)
    assert np.array_equal(found.x, direct.x) and np.array_equal(found.v, direct.v)


def test_section_grid_is_the_lattice_over_the_sections_reach():
    """The nine states: x1 at 1/4, 1/2, 3/4 between the roots of 1/2 K1 x^2 + M1 g x = E,
    and at each v1 = -1/2, 0, +1/2 of sqrt(2 (E - 1/2 K1 x1^2 - M1 g x1) / M1); the foot at
    the ground with the placeholder speed -1 that Newton replaces from the energy."""
    import math

    from bouncing.orbits.periodic import drop_energy
    from bouncing.orbits.search import section_grid

    s, h = TwoDOF(K2=3080.0, M1=12.0, K1=900.0), 0.4
    e = drop_energy(s, h)
    a, b, c = 0.5 * s.K1, s.M1 * s.g, -e
    lo, hi = sorted(((-b - math.sqrt(b * b - 4 * a * c)) / (2 * a),
                     (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)))  # fmt: skip
    want = []
    for f in (0.25, 0.5, 0.75):
        x1 = lo + f * (hi - lo)
        top = math.sqrt(2.0 * (e - 0.5 * s.K1 * x1**2 - s.M1 * s.g * x1) / s.M1)
        want += [[x1, 0.0, fv * top, -1.0] for fv in (-0.5, 0.0, 0.5)]
    np.testing.assert_allclose(np.array(section_grid(s, h)), np.array(want), rtol=1e-12,
                               atol=1e-15)  # fmt: skip


def test_touchdown_sequence_starts_at_the_drop():
    """The sequence starts at the drop's own touchdown and every row is on the section."""
    from bouncing.orbits.diagram import touchdown_sequence

    seq = touchdown_sequence(TwoDOF(K2=1860.0), 0.5, 50)
    assert seq.shape == (50, 4)
    assert np.array_equal(touchdown_sequence(TwoDOF(K2=1860.0), 0.5)[:50], seq)  # 300 by default
    assert touchdown_sequence(TwoDOF(K2=1860.0), 0.5).shape == (300, 4)
    assert np.array_equal(seq[0], drop_state(TwoDOF(K2=1860.0), 0.5))
    assert np.all(np.abs(seq[:, 1]) < 1e-12) and np.all(seq[:, 3] < 0)


def test_orbit_diagram_on_threads_is_the_serial_loop():
    """The diagram's drops spread over threads give the bits of the plain loop, in order."""
    from bouncing.orbits.diagram import orbit_diagram, touchdown_sequence

    k2 = [600.0, 1860.0, 3080.0, 3670.0, 575.0]
    d = orbit_diagram(k2, 0.5, 40)
    serial = [touchdown_sequence(TwoDOF(K2=k), 0.5, 40) for k in k2]
    assert np.array_equal(d.x1, np.array([s[:, 0] for s in serial]))
    assert np.array_equal(d.v1, np.array([s[:, 2] for s in serial]))
    ints = orbit_diagram(np.array([600, 1860]), 0.5, 5)  # an integer grid, its height as given
    assert ints.K2.dtype == np.float64 and ints.h == 0.5 and isinstance(ints.h, float)
    assert np.array_equal(ints.x1, d.x1[:2, :5])
    assert orbit_diagram([600.0], 0.5).x1.shape == (1, 300)  # 300 touchdowns by default


def test_ordered_map_keeps_the_order_and_the_single_thread_loop():
    """ordered_map returns func(x) in the items' order on any number of threads."""
    from bouncing._parallel import ordered_map

    items = list(range(23))
    for workers in (None, 1, 2, 5):
        assert ordered_map(lambda x: x * x, items, workers) == [x * x for x in items]
    assert ordered_map(abs, [], 2) == []


def test_branch_finds_the_period_doubling():
    """Continued over 700-900 N/m at h = 0.5 m, the period-1 orbit turns from elliptic to flip
    once, where its trace passes -2."""
    from bouncing.orbits.diagram import continue_branch

    b = continue_branch(np.arange(700.0, 900.1, 5.0), 0.5, 800.0)
    assert len(b.changes) == 1
    at, before, after = b.changes[0]
    assert (before, after) == ("elliptic", "flip") and 805.0 < at < 820.0
    i = int(np.searchsorted(b.K2, at))
    assert b.trace[i - 1] > -2.0 > b.trace[i]


def test_branch_records_each_orbit_and_ends_where_newton_fails_at_its_graze():
    """Continued up from 3310 N/m at h = 0.5 m on a 10 N/m grid, the period-1 branch keeps
    its orbits' traces, foot's lowest points, periods and touchdown states (to 1e-7),
    elliptic throughout; it grazes in stance at 3380 N/m and Newton fails at 3390 N/m,
    which ends it; downward it reaches the grid's end. A first step through trace -2
    is a change too, at the interpolated crossing."""
    from bouncing.orbits.diagram import continue_branch

    b = continue_branch(np.arange(3300.0, 3421.0, 10.0), 0.5, 3310.0)
    np.testing.assert_array_equal(b.K2, np.arange(3300.0, 3381.0, 10.0))
    assert b.ends[0] == "end of the range"
    assert b.ends[1].startswith("Newton fails at 3390 N/m: Newton left the energy surface")
    assert b.grazes == [3380.0] and b.changes == [] and set(b.stability) == {"elliptic"}
    expected = {"trace": [1.77694951, 1.75776005, 1.73156643],
                "lowest": [-0.1731393, -0.17395103, -0.1745366],
                "period": [1.07459634, 1.07259563, 1.07047103],
                "x1": [-0.01257169, -0.01503009, -0.01744281],
                "v1": [-3.04496249, -3.02497481, -3.00600833]}  # fmt: skip
    for name, values in expected.items():
        np.testing.assert_allclose(getattr(b, name)[[0, 4, 8]], values, atol=1e-7, err_msg=name)
    c = continue_branch(np.array([810.0, 815.0]), 0.5, 810.0)
    assert [(s1, s2) for _, s1, s2 in c.changes] == [("elliptic", "flip")]
    a, z = abs(c.trace[0]) - 2.0, abs(c.trace[1]) - 2.0
    assert c.changes[0][0] == pytest.approx(810.0 + 5.0 * a / (a - z), abs=1e-9)
    assert 812.0 < c.changes[0][0] < 812.2


def test_branch_starts_at_its_start_and_grazes_at_each_orbits_own_spring():
    """Continued from 3775 N/m at h = 1 m over 3000-4000 N/m, the branch runs from 3250 N/m
    (Newton fails at 3225) to the grid's end, its orbit at 3775 N/m the drop's own; from
    550 N/m at 0.5 m down to 380 N/m it grazes nowhere on the 10 N/m grid (the foot's
    turning points read at each orbit's own spring: at the template's 1000 N/m, 510 N/m
    would graze)."""
    from bouncing.orbits.diagram import continue_branch

    b = continue_branch(np.arange(3000.0, 4001.0, 25.0), 1.0, 3775.0)
    assert b.K2[0] == 3250.0 and b.K2[-1] == 4000.0
    assert b.ends[0].startswith("Newton fails at 3225 N/m") and b.ends[1] == "end of the range"
    own = periodic_orbit(TwoDOF(K2=3775.0), 1.0)
    i = int(np.flatnonzero(b.K2 == 3775.0)[0])
    assert (b.x1[i], b.v1[i]) == pytest.approx((own.x[0], own.v[0]), abs=1e-12)
    c = continue_branch(np.arange(380.0, 561.0, 10.0), 0.5, 550.0)
    assert c.K2[0] == 390.0 and c.grazes == []
    ints = continue_branch(np.arange(3300, 3321, 10), 0.5, 3310)  # an integer grid
    assert ints.K2.dtype == np.float64 and ints.K2.tolist() == [3300.0, 3310.0, 3320.0]


def test_walk_follows_its_seed_where_newton_from_the_drop_fails():
    """Seeded on the elliptic period-1 orbit at 675 N/m, h = 1 m (x1 = -0.176 m at touchdown),
    the walk over 675-775 N/m stays on that branch, each orbit from the last; Newton from the
    drop's own first touchdown finds no orbit there."""
    from bouncing.orbits.diagram import _walk

    seed = periodic_orbit(TwoDOF(K2=675.0), 1.0, 1, [-0.17629124, 0.0, 1.04970539, -14.43298052])
    with pytest.raises(ValueError):
        periodic_orbit(TwoDOF(K2=700.0), 1.0)
    out, reason = _walk(THESIS_TWO_DOF, 1.0, np.arange(675.0, 776.0, 25.0),
                        np.concatenate([seed.x, seed.v]))  # fmt: skip
    assert reason == "end of the range" and [k for k, _ in out] == [
        675.0,
        700.0,
        725.0,
        750.0,
        775.0,
    ]
    x1 = np.array([o.x[0] for _, o in out])
    assert x1[0] == pytest.approx(seed.x[0], abs=1e-12)
    assert np.all(np.abs(np.diff(x1)) < 0.02) and np.all(x1 < -0.1)  # 0.01 m per 25 N/m


@pytest.mark.parametrize(
    "periods, stop",
    [
        ([20.0, 20.2, 20.0], None),  # 1 % a step: the same branch
        ([20.0, 21.0, 20.0], None),  # exactly 5 %: still the same
        ([20.0, 22.0, 20.0], 1),  # 10 %: another branch, at the second spring
    ],
)
def test_walk_stops_where_the_period_jumps_by_more_than_five_percent(monkeypatch, periods, stop):
    """Along the grid the walk takes each orbit whose period is within 5 % of the last one's
    (5 % itself included) and stops, naming the spring, where it jumps by more."""
    import types

    from bouncing.orbits import diagram

    calls = iter(periods)
    monkeypatch.setattr(diagram, "periodic_orbit", lambda *a, **k: types.SimpleNamespace(
        period=next(calls), x=np.zeros(2), v=np.zeros(2)))  # fmt: skip
    out, reason = diagram._walk(THESIS_TWO_DOF, 0.5, np.array([500.0, 510.0, 520.0]), None)
    if stop is None:
        assert [k for k, _ in out] == [500.0, 510.0, 520.0] and reason == "end of the range"
    else:
        assert [k for k, _ in out] == [500.0]
        assert reason == "the orbit jumps to another branch at 510 N/m"


def test_interior_extrema_find_the_foots_turning_points_inside_each_phase():
    """On the 0.5 m period-1 orbits: at 3080 N/m the foot turns once in stance, 2.5 cm
    below the ground, and nowhere in flight (+inf); at 3380 N/m, next to the stance graze,
    it turns 0.6 mm below the ground in stance and 0.44 m above it in flight; the samples
    set the resolution; an orbit of the 380-420 N/m branch turns in neither (-inf, +inf)."""
    from bouncing.orbits import branches
    from bouncing.orbits.search import orbit_states
    from bouncing.orbits.touchdown import interior_extrema

    def at(k2, samples=200):
        s = TwoDOF(K2=k2)
        return interior_extrema(s, orbit_states(s, periodic_orbit(s, 0.5))[0], samples)

    assert at(3080.0) == (pytest.approx(-0.0249389224, abs=1e-9), np.inf)
    assert at(3080.0, 50)[0] == pytest.approx(-0.0258499688, abs=1e-9)
    assert at(3380.0) == pytest.approx((-0.0006411404, 0.4435562174), abs=1e-9)
    b = branches(TwoDOF(K2=400.0), 0.5, (380.0, 420.0), 1)[0]
    i = len(b.K2) // 2
    assert interior_extrema(TwoDOF(K2=float(b.K2[i])), b.states[i]) == (-np.inf, np.inf)


def test_circles_a_curve_not_a_cloud():
    """Points on a closed curve circle its centre; a cloud around it does not."""
    from bouncing.orbits.islands import circles

    t = 0.37 * np.arange(300)
    ring = np.column_stack([np.cos(t), 2 * np.sin(t)])
    assert circles(ring, (0.0, 0.0))
    rng = np.random.default_rng(1)
    cloud = rng.standard_normal((300, 2))
    assert not circles(cloud, (0.0, 0.0))
    assert not circles(ring + (5.0, 0.0), (0.0, 0.0))  # a curve that does not enclose it


def _drop_section(k2, h, n=300):
    from bouncing.orbits.diagram import touchdown_sequence

    return touchdown_sequence(TwoDOF(K2=k2), h, n)[:, [0, 2]]


def test_island_orbit_of_a_regular_drop_is_its_period_one_orbit():
    """The drop at 3080 N/m, 0.5 m circles the period-1 orbit that Newton finds from its
    touchdown: the island search finds the same orbit (to 1e-9 m, m/s)."""
    from bouncing.orbits.search import island_orbit

    found = island_orbit(TwoDOF(K2=3080.0), 0.5, _drop_section(3080.0, 0.5))
    orbit = periodic_orbit(TwoDOF(K2=3080.0), 0.5)
    assert found.touchdowns == 1 and found.stability == "elliptic"
    assert np.allclose(np.concatenate([found.x, found.v]),
                       np.concatenate([orbit.x, orbit.v]), rtol=0, atol=1e-9)  # fmt: skip


def test_island_orbit_finds_a_period_three_island_that_closes_on_the_exact_flow():
    """At 690 N/m, 0.5 m the drop circles an elliptic period-3 orbit (minimal period 3),
    which returns to its state after three touchdowns of the exact flow to 1e-10."""
    from bouncing.orbits.search import island_orbit, orbit_states

    s = TwoDOF(K2=690.0)
    found = island_orbit(s, 0.5, _drop_section(690.0, 0.5))
    assert found.touchdowns == 3 and found.stability == "elliptic"
    states = orbit_states(s, found)
    assert np.min(np.linalg.norm(states[1:] - states[0], axis=1)) > 1e-3  # not period 1
    back = touchdown_map(s, states[-1]).state
    assert np.max(np.abs(back - states[0])) < 1e-10


def test_island_orbit_of_a_chaotic_drop_is_none():
    """The chaotic drop at 1860 N/m, 0.5 m circles no elliptic orbit of period 1-6."""
    from bouncing.orbits.search import island_orbit

    assert island_orbit(TwoDOF(K2=1860.0), 0.5, _drop_section(1860.0, 0.5)) is None


def test_island_orbit_found_at_a_multiple_period_comes_back_at_its_minimal_one():
    """Asked for period 2 only, the 3080 N/m drop at 0.5 m gives its period-1 orbit (Newton
    from the centres lands on it, which returns after one touchdown): touchdowns 1, the
    state of the period-1 orbit found directly."""
    from bouncing.orbits.search import island_orbit

    section = _drop_section(3080.0, 0.5)
    two = island_orbit(TwoDOF(K2=3080.0), 0.5, section, periods=(2,))
    one = island_orbit(TwoDOF(K2=3080.0), 0.5, section, periods=(1,))
    assert two.touchdowns == one.touchdowns == 1
    np.testing.assert_allclose(np.concatenate([two.x, two.v]), np.concatenate([one.x, one.v]),
                               atol=1e-9)  # fmt: skip
    ten = island_orbit(TwoDOF(K2=3080.0), 0.5, section[:10], periods=(1,))  # 10 rows suffice
    assert ten is None or ten.touchdowns == 1


def test_island_orbit_found_at_twice_a_period_two_comes_back_at_period_two():
    """The regular drop at 1000 N/m, 1 m circles an elliptic period-2 orbit; asked for
    period 4 only, the search lands on it traversed twice and gives it at period 2,
    from the same touchdown as asked for period 2 (to 1e-9 m, m/s)."""
    from bouncing.orbits.search import island_orbit, orbit_states

    s, section = TwoDOF(K2=1000.0), _drop_section(1000.0, 1.0)
    two = island_orbit(s, 1.0, section, periods=(2,))
    four = island_orbit(s, 1.0, section, periods=(4,))
    assert two.touchdowns == four.touchdowns == 2 and four.stability == "elliptic"
    np.testing.assert_allclose(np.concatenate([four.x, four.v]),
                               np.concatenate([two.x, two.v]), atol=1e-9)  # fmt: skip
    states = orbit_states(s, four)
    assert np.linalg.norm(states[1] - states[0]) > 1e-3  # two distinct points


def _period_three_at_690():
    """The drop at 690 N/m, 0.5 m, its section, its period-1 and period-3 orbits."""
    from bouncing.orbits.search import island_orbit

    s, section = TwoDOF(K2=690.0), _drop_section(690.0, 0.5)
    return s, section, periodic_orbit(s, 0.5), island_orbit(s, 0.5, section, periods=(3,))


def test_island_orbit_goes_on_past_failed_unstable_repeated_and_uncircled_starts(monkeypatch):
    """Of five centres, Newton fails from the first, lands on an unstable orbit from the
    second, on an elliptic orbit the drop does not circle from the third and on that one
    again from the fourth (not tested again), and on the circled one from the fifth:
    the search goes on past each and returns the fifth's; every start has at most 15
    Newton steps."""
    from bouncing.orbits import search

    s, section, one, three = _period_three_at_690()
    assert one.stability == three.stability == "elliptic"
    answers = [ValueError("no convergence"), one._replace(stability="hyperbolic"), one, one,
               three]  # fmt: skip
    steps, tested = [], []

    def newton(system, h, k, guess, max_steps):
        steps.append(max_steps)
        answer = answers[len(steps) - 1]
        if isinstance(answer, Exception):
            raise answer
        return answer

    def circled(sec, centres, strides):
        tested.append(len(centres))
        return len(centres) == 3

    monkeypatch.setattr(search, "periodic_orbit", newton)
    monkeypatch.setattr(search, "circles_any", circled)
    found = search.island_orbit(s, 0.5, section, periods=(5,))
    assert found is three
    assert steps == [15] * 5 and tested == [1, 3]


def test_circled_orbit_of_a_period_three_branch(newton_steps):
    """A branch point of period 3 at 690 N/m, 0.5 m gives the drop's period-3 orbit, with
    its three touchdowns from the drop's own system; Newton has at most 15 steps."""
    import types

    from bouncing.orbits import search

    s, section, _, three = _period_three_at_690()
    states = np.array([np.zeros(4), np.r_[three.x, three.v]])
    branch = types.SimpleNamespace(K2=np.array([680.0, 690.0]), period=3, states=states)
    found = search.circled_orbit(TwoDOF(K2=100.0), 0.5, 690.0, section, branch)
    assert found.touchdowns == 3 and found.stability == "elliptic"
    np.testing.assert_allclose(np.r_[found.x, found.v], np.r_[three.x, three.v], atol=1e-9)
    steps = newton_steps(search)
    assert search.circled_orbit(TwoDOF(K2=100.0), 0.5, 690.0, section, branch) is not None
    assert steps == [15]


def test_return_distances_of_a_rotation_vanish_at_its_period_only():
    """Points turned by 3/7 of a turn each step come back exactly every 7 steps: the scaled
    distance is 2 sqrt(2) |sin(3 pi k / 7)|, zero at k = 7 and 14 only, so those are the
    strides returned (7 first); noise returns at no stride."""
    from bouncing.orbits.returns import return_distances, return_strides

    j = np.arange(
        700
    )  # whole periods: each coordinate's spread is exactly 1/sqrt(2) of its amplitude
    ring = np.column_stack([np.cos(2 * np.pi * 3 * j / 7), 5.0 * np.sin(2 * np.pi * 3 * j / 7)])
    k = np.arange(1, 21)
    expected = 2 * np.sqrt(2) * np.abs(np.sin(3 * np.pi * k / 7))
    np.testing.assert_allclose(return_distances(ring, 20), expected, atol=1e-9)
    assert return_strides(ring, 20) == [7, 14]
    assert return_strides(ring, 20, most=1) == [7]
    assert return_strides(np.random.default_rng(2).standard_normal((400, 2))) == []


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda f: f.return_distances(np.zeros((10, 2)), 10), "more than longest = 10"),
        (lambda f: f.return_distances(np.zeros((30, 3)), 10), r"section must be \(x1, v1\)"),
        (lambda f: f.return_distances(np.zeros((30, 2)), 0), "longest must be an integer >= 1"),
        (lambda f: f.return_distances(np.zeros((30, 2)), True), "longest must be an integer"),
        (lambda f: f.return_strides(np.zeros((30, 2)), 5, near=0.0), "near must be > 0"),
        (lambda f: f.return_strides(np.zeros((30, 2)), 5, most=0), "most must be an integer"),
    ],
)
def test_return_strides_refuse_bad_input_by_name(call, match):
    """Too few touchdowns, other columns, a stride below 1, a non-positive distance or
    count: ValueError naming the parameter."""
    from bouncing.orbits import returns

    with pytest.raises(ValueError, match=match):
        call(returns)


def test_return_strides_order_ties_by_stride_and_keep_the_default_four():
    """Touchdowns alternating between two points return exactly at every even stride:
    tied strides come smallest first, at most four by default, the count must be an
    integer, and one stride suffices as the longest."""
    from bouncing.orbits.returns import return_distances, return_strides

    j = np.arange(200)
    two = np.column_stack([j % 2 * 1.0, j % 2 * 2.0])
    assert return_strides(two) == [2, 4, 6, 8]
    assert return_strides(two, most=30) == list(range(2, 61, 2))
    assert return_distances(two, 1).shape == (1,)
    for most in (2.5, True):
        with pytest.raises(ValueError, match="most must be an integer"):
            return_strides(two, most=most)


def test_return_distances_of_a_constant_coordinate_count_the_other_only():
    """A coordinate that never changes (spread 0) adds nothing: the distances are those
    of the other coordinate alone, finite; a distance equal to near is not a return."""
    from bouncing.orbits.returns import return_distances, return_strides

    j = np.arange(700)
    v = np.cos(2 * np.pi * 3 * j / 7)
    flat = np.column_stack([np.zeros(j.size), v])  # spread exactly 0 (0.3 would leave 5e-17)
    d = return_distances(flat, 20)
    alone = [np.median(np.abs(v[k:] - v[:-k])) / np.std(v) for k in range(1, 21)]
    np.testing.assert_allclose(d, alone, rtol=1e-12, atol=1e-12)
    assert np.all(np.isfinite(d)) and d[6] < 1e-12 < d[0]
    assert 1 not in return_strides(flat, 20, near=d[0], most=20)
    assert 1 in return_strides(flat, 20, near=np.nextafter(d[0], np.inf), most=20)


def test_returns_name_the_section_they_refuse():
    """Text, or a section of one dimension, is refused naming section."""
    from bouncing.orbits.returns import long_island_orbit, return_distances

    with pytest.raises(ValueError, match=r"^section must be a number"):
        return_distances(["a"] * 40, 5)
    with pytest.raises(ValueError, match=r"^section must be 2-dimensional"):
        return_distances(np.zeros(40), 5)
    with pytest.raises(ValueError, match=r"^section must be a number"):
        long_island_orbit(TwoDOF(K2=135.0), 1.0, ["a"] * 40)


def test_long_island_orbit_finds_a_period_thirteen_island():
    """The regular drop at 135 N/m, 1 m circles no elliptic orbit of period 1-6 over the
    exponent's 1000 s, but returns every 13 touchdowns: the orbit found there is elliptic
    of minimal period 13, closes on the exact flow to 1e-10, and the drop circles it every
    13 touchdowns; a chaotic drop (1860 N/m, 0.5 m) returns at no stride."""
    from bouncing.orbits.diagram import touchdowns_within
    from bouncing.orbits.islands import circles, circles_any
    from bouncing.orbits.returns import long_island_orbit, return_strides
    from bouncing.orbits.search import island_orbit, orbit_states

    s = TwoDOF(K2=135.0)
    sec = touchdowns_within(s, 1.0, 1000.0)[:, [0, 2]]
    assert island_orbit(s, 1.0, sec) is None
    assert return_strides(sec)[0] == 13
    orbit, stride = long_island_orbit(s, 1.0, sec)
    assert (orbit.touchdowns, stride, orbit.stability) == (13, 13, "elliptic")
    states = orbit_states(s, orbit)
    assert np.min(np.linalg.norm(states[1:] - states[0], axis=1)) > 1e-3  # not shorter
    assert np.max(np.abs(touchdown_map(s, states[-1]).state - states[0])) < 1e-10
    assert circles_any(sec, states[:, [0, 2]], [13])
    assert not circles(sec, states[0, [0, 2]])  # every touchdown: the 13 islands in turn
    chaotic = touchdowns_within(TwoDOF(K2=1860.0), 0.5, 1000.0)[:, [0, 2]]
    assert long_island_orbit(TwoDOF(K2=1860.0), 0.5, chaotic) == (None, 0)
    assert long_island_orbit(s, 1.0, sec, near=1e-9) == (None, 0)  # no return that close


def test_circles_needs_a_turning_curve_round_its_centre_wherever_it_lies():
    """Round a centre as far from the origin as the ring is wide: a ring (an ellipse,
    axes 1:2) circles its centre and a point inside it off the centre (the radius then
    varies along the ring, so the curve test must order the points by angle), and still
    does with its radius jittered by 5 %; jittered by 10 % or 30 % it turns the same way
    but is no curve (the median jump exceeds 5 % of the radius), and is refused."""
    from bouncing.orbits._circling_kernel import turns
    from bouncing.orbits.islands import circles

    c = np.array([2.0, 2.0])
    t = 0.37 * np.arange(300)
    shape = np.column_stack([np.cos(t), 2.0 * np.sin(t)])
    assert circles(c + shape, c) and circles(c + shape, c + (0.3, 0.0))
    u = np.random.default_rng(2).uniform(-1.0, 1.0, 300)[:, None]
    assert circles(c + shape * (1.0 + 0.05 * u), c)
    noisy = c + shape * (1.0 + 0.3 * u)
    assert turns(noisy, c[0], c[1], 0.9) and not circles(noisy, c)
    ten = c + shape * (1.0 + 0.1 * u)  # a median jump of 6 % of the radius: no curve
    assert turns(ten, c[0], c[1], 0.9) and not circles(ten, c)


def test_circles_any_needs_the_stride_of_the_islands():
    """Touchdowns alternating between two rings circle their centres every second
    touchdown, not every one: stride 2 accepts them, every touchdown does not circle
    either centre, and stride 1 accepts them only through the island's returns."""
    from bouncing.orbits.islands import circles, circles_any, island_returns

    t = 0.37 * np.arange(150)
    ring = np.column_stack([np.cos(t), 2 * np.sin(t)])
    sec = np.empty((300, 2))
    sec[0::2], sec[1::2] = ring, ring + (10.0, 0.0)
    centres = [(0.0, 0.0), (10.0, 0.0)]
    assert circles_any(sec, centres, [2]) and circles_any(sec, centres, [1, 2])
    assert not any(circles(sec, c) for c in centres)
    np.testing.assert_array_equal(island_returns(sec, centres[0]), ring)
    assert circles_any(sec, centres, [1])
    assert not circles_any(sec, [(5.0, 30.0)], [2])  # a point neither ring encloses


def _cut_ring():
    """200 touchdowns round (0, 0) and, after some of them (by a fixed rule that repeats
    at no period), one or two on an arc beyond a gap: the ring's points and all of them
    in order."""
    t = 0.37 * np.arange(200)
    ring = np.column_stack([np.cos(t), 2 * np.sin(t)])
    rows = []
    for i, p in enumerate(ring):
        rows.append(p)
        f = (i * 0.6180339887498949) % 1.0  # the golden ratio's turns: never periodic
        for j in range(int(f < 0.35) + int(f < 0.5)):  # 0, 1 or 2 detours
            a = 0.3 * (i + j)
            rows.append((4.0 + 0.2 * np.cos(a), 6.0 + np.sin(a)))
    return ring, np.array(rows)


def test_island_returns_are_the_touchdowns_in_the_island_between_detours():
    """A drop that circles a point but takes one or two touchdowns elsewhere on some
    turns (a cut island) circles it at no stride 1-6; its returns to the island are
    exactly the ring's touchdowns, in order, and circle the point (not with the strides
    alone); a point between ring and arc is circled by neither, a cloud is no curve."""
    from bouncing.orbits.islands import circles, circles_any, island_returns

    ring, sec = _cut_ring()
    assert sec.shape[0] > 300
    assert not any(circles(sec[i::k], (0.0, 0.0)) for k in range(1, 7) for i in range(k))
    np.testing.assert_array_equal(island_returns(sec, (0.0, 0.0)), ring)
    assert circles_any(sec, [(0.0, 0.0)], [1])
    assert not circles_any(sec, [(0.0, 0.0)], range(1, 7), returns=False)  # strides alone
    assert not circles_any(sec, [(2.0, 3.0)], [1])  # between the ring and the arc
    cloud = np.random.default_rng(1).normal(size=(400, 2))
    assert not circles_any(cloud, [(0.0, 0.0)], range(1, 7))


def test_island_returns_of_too_few_touchdowns_is_empty():
    """Below 20 touchdowns (twice the least island, 10 points) no island is taken:
    an empty (0, 2) array, and circles_any falls back on the strides alone."""
    from bouncing.orbits.islands import circles_any, island_returns

    ring, _ = _cut_ring()
    assert island_returns(ring[:19], (0.0, 0.0)).shape == (0, 2)
    assert island_returns(ring[:20], (0.0, 0.0)).shape[0] >= 10
    assert circles_any(ring[:19], [(0.0, 0.0)], [1])  # a whole ring needs no island


def test_island_returns_seeks_the_gap_past_the_nearest_five_percent():
    """The widest gap is sought past the nearest ISLAND_LEAST of the touchdowns: 12 of
    440 very near the centre (a gap of 10x to the ring) are not an island by themselves,
    and the island is those 12 with the ring, up to the 5x gap before the far arc."""
    from bouncing.orbits.islands import ISLAND_LEAST, island_returns

    assert ISLAND_LEAST == 0.05
    a = 2.1 * np.arange(12)
    inner = 0.1 * np.column_stack([np.cos(a), np.sin(a)])
    t = 7.3 * np.linspace(0.0, 2 * np.pi, 388, endpoint=False)
    ring = np.column_stack([np.cos(t), np.sin(t)])
    b = np.linspace(0.0, 0.5, 40)
    arc = 5.0 * np.column_stack([np.cos(b), np.sin(b)])
    sec = np.vstack([inner, ring, arc])
    np.testing.assert_array_equal(island_returns(sec, (0.0, 0.0)), sec[:400])


def test_island_returns_of_a_column_of_one_value_and_of_integers():
    """A coordinate that does not vary keeps unit scale (no division by zero): touchdowns
    on a line split at their gap; integer touchdowns come back as floats."""
    from bouncing.orbits.islands import island_returns

    y = np.r_[np.linspace(1.0, 2.0, 40), np.linspace(6.0, 7.0, 20)]
    line = np.column_stack([np.zeros(60), y])
    np.testing.assert_array_equal(island_returns(line, (0.0, 0.0)), line[:40])
    a = 0.7 * np.arange(40)
    ring = np.column_stack([np.round(10 * np.cos(a)), np.round(10 * np.sin(a))]).astype(int)
    ints = np.vstack([ring, np.full((5, 2), 50)])
    isl = island_returns(ints, (0, 0))
    assert isl.dtype == np.float64 and np.array_equal(isl, ring)


def test_island_returns_count_an_offset_along_a_constant_coordinate_in_its_own_units():
    """Touchdowns at 0.02, 0.06 and 0.15 (30, 30, 40 of them) from the centre along v1,
    x1 constant: from a centre on their line the widest ratio gap is the inner one (30
    touchdowns); from a centre 0.3 off in x1 (unit scale, not the spread of zero) the
    offset narrows the inner gap's ratio below the outer's (60)."""
    from bouncing.orbits.islands import island_returns

    v = np.r_[np.tile([0.02, -0.02], 15), np.tile([0.06, -0.06], 15), np.tile([0.15, -0.15], 20)]
    sec = np.column_stack([np.zeros(v.size), v])
    assert len(island_returns(sec, (0.0, 0.0))) == 30
    np.testing.assert_array_equal(island_returns(sec, (0.3, 0.0)), sec[:60])


@pytest.mark.parametrize("k2, h, k", [(3080.0, 0.5, 2), (2500.0, 0.2, 3)])
def test_island_orbit_returns_an_orbit_at_its_minimal_period(k2, h, k):
    """The drops at 3080 N/m, 0.5 m and 2500 N/m, 0.2 m circle a period-1 orbit: searched
    at period 2 or 3 alone, Newton from the island centres lands on it, and island_orbit
    returns it as the period-1 orbit (one touchdown), the period-1 search's orbit."""
    from bouncing.orbits.diagram import touchdowns_within
    from bouncing.orbits.search import island_orbit

    s = TwoDOF(K2=k2)
    sec = touchdowns_within(s, h, 200.0)[:, [0, 2]]
    one = island_orbit(s, h, sec, [1])
    assert one is not None and one.touchdowns == 1 and one.stability == "elliptic"
    orbit = island_orbit(s, h, sec, [k])
    assert orbit.touchdowns == 1
    np.testing.assert_allclose(orbit.x, one.x, atol=1e-9)
    np.testing.assert_allclose(orbit.v, one.v, atol=1e-9)


def test_the_drop_at_3045_n_per_m_circles_a_cut_period_one_island():
    """At 0.2 m and 3045 N/m the drop circles the elliptic period-1 orbit near (-0.039 m,
    -1.97 m/s) between detours of one to three touchdowns (two arcs near the section's
    edge): no stride 1-6 circles it, the drop's returns to the island do, and they are
    more than half of its touchdowns over 1000 s."""
    from bouncing.orbits.diagram import touchdowns_within
    from bouncing.orbits.islands import circles, circles_any, island_returns

    s = TwoDOF(K2=3045.0)
    orbit = periodic_orbit(s, 0.2, 1, [-0.039, 0.0, -1.97, -1.0], max_steps=15)
    assert orbit.stability == "elliptic"
    c = (orbit.x[0], orbit.v[0])
    assert abs(c[0] + 0.039) < 1e-3 and abs(c[1] + 1.972) < 1e-3
    sec = touchdowns_within(s, 0.2, 1000.0)[:, [0, 2]]
    assert not any(circles(sec[i::k], c) for k in range(1, 7) for i in range(k))
    isl = island_returns(sec, c)
    assert 0.5 * len(sec) < len(isl) < 0.7 * len(sec)
    assert circles(isl, c) and circles_any(sec, [c], [1])


TEMPLATE = TwoDOF(K2=3080.0)  # a template: circled_orbit replaces its K2


def _one_point_branch(k2, h):
    """A branch of one point: the period-1 orbit Newton finds from the drop at (k2, h)."""
    from types import SimpleNamespace

    from bouncing.orbits.search import orbit_states

    s = TwoDOF(K2=k2)
    orbit = periodic_orbit(s, h)
    return SimpleNamespace(K2=np.array([k2]), period=1, states=orbit_states(s, orbit)), orbit


def test_circled_orbit_is_the_elliptic_orbit_the_drop_goes_round():
    """The 3080 N/m drop at 0.5 m circles its branch's period-1 orbit: circled_orbit gives
    that orbit (to 1e-9) and circles_branch says so; the chaotic 1860 N/m drop's
    touchdowns do not circle it."""
    from bouncing.orbits.search import circled_orbit, circles_branch

    branch, orbit = _one_point_branch(3080.0, 0.5)
    found = circled_orbit(TEMPLATE, 0.5, 3080.0, _drop_section(3080.0, 0.5), branch)
    assert found.stability == "elliptic"
    np.testing.assert_allclose(np.concatenate([found.x, found.v]),
                               np.concatenate([orbit.x, orbit.v]), atol=1e-9)  # fmt: skip
    assert circles_branch(TEMPLATE, 0.5, 3080.0, _drop_section(3080.0, 0.5), branch)
    other = _drop_section(1860.0, 0.5)
    assert circled_orbit(TEMPLATE, 0.5, 3080.0, other, branch) is None
    assert not circles_branch(TEMPLATE, 0.5, 3080.0, other, branch)


def test_circled_orbit_is_found_by_its_own_touchdown_far_from_the_origin():
    """Touchdowns iterated from 2 mm off the elliptic period-1 orbit at 675 N/m, 1 m
    (x1 = -0.176 m at touchdown) circle it: circled_orbit gives that orbit. Its island's
    centre is its own (x1, v1), not (x2, v1) = (0, v1), which the touchdowns do not circle."""
    from types import SimpleNamespace

    from bouncing.orbits import touchdown_map
    from bouncing.orbits.periodic import _state, drop_energy
    from bouncing.orbits.search import circled_orbit

    s = TwoDOF(K2=675.0)
    orbit = periodic_orbit(s, 1.0, 1, [-0.17629124, 0.0, 1.04970539, -14.43298052])
    assert orbit.stability == "elliptic"
    y = np.concatenate([orbit.x, orbit.v])
    branch = SimpleNamespace(K2=np.array([675.0]), period=1, states=y[None, :])
    # a touchdown on the drop's energy surface 2 mm from the orbit's
    z = _state(s, drop_energy(s, 1.0), np.array([orbit.x[0] + 0.002, orbit.v[0]]))
    section = []
    for _ in range(300):
        section.append((z[0], z[2]))
        z = touchdown_map(s, z).state
    found = circled_orbit(TEMPLATE, 1.0, 675.0, np.array(section), branch)
    assert found is not None and found.x[0] == pytest.approx(orbit.x[0], abs=1e-9)


def test_touchdowns_within_are_the_drops_first_touchdowns():
    """The touchdowns within 30 s are the first n of touchdown_sequence, bit for bit, and
    a longer run has more; a duration of 0 or below is refused by name."""
    from bouncing.orbits.diagram import touchdown_sequence, touchdowns_within

    s = TwoDOF(K2=3080.0)
    within = touchdowns_within(s, 0.5, 30.0)
    assert 20 < within.shape[0] < touchdowns_within(s, 0.5, 60.0).shape[0]
    np.testing.assert_array_equal(within, touchdown_sequence(s, 0.5, within.shape[0]))
    assert np.all(np.abs(within[:, 1]) < 1e-12) and np.all(within[:, 3] < 0.0)  # it lands
    with pytest.raises(ValueError, match="^duration must be > 0"):
        touchdowns_within(s, 0.5, 0.0)


@pytest.mark.parametrize(
    "section, periods, match",
    [(np.zeros((5, 2)), (1,), "^section"), (np.zeros(20), (1,), "^section"),
     (np.zeros((20, 3)), (1,), "section"),
     (np.full((20, 2), np.nan), (1,), "section"), (np.zeros((20, 2)), (0, 1), "periods")],
)  # fmt: skip
def test_island_orbit_refuses_bad_input_by_name(section, periods, match):
    """A malformed section or a period below 1 raises a ValueError naming it."""
    from bouncing.orbits.search import island_orbit

    with pytest.raises(ValueError, match=match):
        island_orbit(TwoDOF(K2=3080.0), 0.5, section, periods)


@pytest.mark.parametrize("c2", [10.0, 25.0, 100.0])
def test_map_counts_the_simulated_bounces(c2):
    """Iterated to rest, the damped touchdown map makes as many bounces as the simulation."""
    from bouncing.damping import count_bounces
    from bouncing.solvers import simulate

    s = TwoDOF(K2=1860.0, C2=c2)
    y, n = drop_state(s, 0.5), 0
    while True:
        try:
            y = touchdown_map(s, y).state
        except ValueError:
            break
        n += 1
    assert n == count_bounces(simulate(s, 0.5, 30.0))


# Property tests (hypothesis: fixed seed, bounded examples; tests/conftest.py)
from hypothesis import assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=10)
@given(k2=st.floats(300.0, 4000.0), h=st.floats(0.1, 1.2))
def test_period_one_multipliers_are_a_reciprocal_pair_for_any_spring(k2, h):
    """Wherever Newton finds the period-1 orbit, its two multipliers multiply to 1
    (the undamped touchdown map preserves area on the energy surface)."""
    try:
        orbit = periodic_orbit(TwoDOF(K2=k2), h)
    except ValueError:  # no period-1 orbit from this drop's touchdown
        assume(False)
    m = np.asarray(orbit.multipliers)
    assert m.shape == (2,)
    assert abs(m[0] * m[1] - 1.0) < 1e-7
    if np.all(np.abs(m.imag) > 0):  # elliptic: on the unit circle, conjugate
        assert np.allclose(np.abs(m), 1.0, atol=1e-7)


def test_section_portrait_steps_the_map_from_a_lattice_on_the_energy_surface():
    """Each orbit of the portrait starts one touchdown after a lattice start (the
    2 x 2 lattice's first: a quarter into the reach, v1 at -1/2 of its largest) and
    stays on the drop's energy surface; the same call gives the same points."""
    import math

    from bouncing.orbits import drop_energy, touchdown_map
    from bouncing.orbits.search import section_portrait

    s, h = TwoDOF(K2=3700.0), 0.5
    portrait = section_portrait(s, h, grid=2, n=20)
    assert len(portrait) == 4 and all(p.shape == (20, 2) for p in portrait)
    energy = drop_energy(s, h)
    disc = math.sqrt((s.M1 * s.g) ** 2 + 2.0 * s.K1 * energy)
    x_lo, x_hi = (-s.M1 * s.g - disc) / s.K1, (-s.M1 * s.g + disc) / s.K1
    x1 = x_lo + 0.25 * (x_hi - x_lo)
    v1 = -0.5 * math.sqrt(2.0 * (energy - 0.5 * s.K1 * x1**2 - s.M1 * s.g * x1) / s.M1)
    v2 = -math.sqrt(
        2.0 * (energy - 0.5 * s.M1 * v1**2 - 0.5 * s.K1 * x1**2 - s.M1 * s.g * x1) / s.M2
    )
    first = touchdown_map(s, np.array([x1, 0.0, v1, v2])).state
    np.testing.assert_array_equal(portrait[0][0], first[[0, 2]])
    for p in portrait:
        body = 0.5 * s.M1 * p[:, 1] ** 2 + 0.5 * s.K1 * p[:, 0] ** 2 + s.M1 * s.g * p[:, 0]
        assert np.all(body < energy + 1e-9)  # the foot's share is what is left
    again = section_portrait(s, h, grid=2, n=20)
    assert all(np.array_equal(a, b) for a, b in zip(portrait, again, strict=True))
    default = section_portrait(s, h)  # an 8 x 8 lattice, 200 touchdowns from each start
    assert len(default) == 64 and all(p.shape == (200, 2) for p in default)


def test_section_portrait_keeps_a_start_whose_map_fails_and_goes_on(monkeypatch):
    """A start whose touchdown map fails after m steps keeps its m touchdowns and the
    portrait goes on with the next start; a start that fails at once is left out."""
    from bouncing.orbits import search

    real, calls = search.touchdown_map, []

    def failing(system, y):
        calls.append(1)
        if len(calls) in (3, 4):  # the first start's third step; the second start's first
            raise ValueError("no touchdown")
        return real(system, y)

    monkeypatch.setattr(search, "touchdown_map", failing)
    portrait = search.section_portrait(TwoDOF(K2=3700.0), 0.5, grid=2, n=18)
    assert [p.shape for p in portrait] == [(2, 2), (18, 2), (18, 2)]


def test_difference_jacobian_steps_relative_above_one_absolute_below(monkeypatch):
    """Each coordinate is stepped by eps * max(1, |y_i|): relative for |y_i| > 1 (v1 of
    -3.1 m/s), absolute for |y_i| < 1 (x1 of 0.02 m), as its docstring says."""
    from bouncing.orbits import touchdown

    s = TwoDOF(K2=3080.0)
    orbit = periodic_orbit(s, 0.5)
    y = np.concatenate([orbit.x, orbit.v])
    real, seen = touchdown.touchdown_map, []

    def spy(system, state, *args, **kwargs):
        seen.append(np.array(state, dtype=float))
        return real(system, state, *args, **kwargs)

    monkeypatch.setattr(touchdown, "touchdown_map", spy)
    touchdown.difference_jacobian(s, y, eps=1e-6)
    free = touchdown.section_coordinates(s)
    steps = [np.abs(seen[2 * n] - y) for n in range(len(free))]
    for n, i in enumerate(free):
        assert steps[n][i] == pytest.approx(1e-6 * max(1.0, abs(y[i])), rel=1e-9)
        assert np.count_nonzero(steps[n]) == 1
    assert abs(y[free[0]]) < 1.0 < abs(y[free[1]])  # one step of each kind


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"system": TwoDOF(K2=3700.0, C2=5.0)}, "system must be an undamped TwoDOF"),
        ({"h": -0.5}, "^h"),
        ({"grid": 1}, "grid must be an integer >= 2, got 1"),
        ({"grid": 2.0}, "grid must be an integer >= 2, got 2.0"),
        ({"n": 0}, "n must be an integer >= 1, got 0"),
        ({"n": True}, "n must be an integer >= 1, got True"),
    ],
)
def test_section_portrait_refuses_bad_input_by_name(kwargs, match):
    """A damped system, a negative height, or a lattice or count that is not a
    positive integer raise ValueError naming it."""
    from bouncing.orbits.search import section_portrait

    args = {"system": TwoDOF(K2=3700.0), "h": 0.5, "grid": 2, "n": 2} | kwargs
    with pytest.raises(ValueError, match=match):
        section_portrait(**args)


def test_stability_is_named_by_the_trace_with_its_slack():
    """|trace| below 2 - tol is elliptic; at or above it, hyperbolic for a positive trace
    and flip for a negative one; no multipliers is neutral (the one-DOF orbit)."""
    from bouncing.orbits.periodic import stability_of

    def pair(trace):
        return [trace / 2 + 0j, trace / 2 + 0j]  # two multipliers with this sum

    assert stability_of([]) == "neutral"
    assert stability_of(pair(1.0)) == stability_of(pair(-1.9999)) == "elliptic"
    assert stability_of(pair(2.0 - 1e-7)) == "hyperbolic"  # at the slack: not elliptic
    assert stability_of(pair(-(2.0 - 1e-7))) == "flip"
    assert stability_of(pair(2.0 - 1e-7), tol=1e-8) == "elliptic"  # less slack
    assert stability_of(pair(2.5)) == "hyperbolic" and stability_of(pair(-2.5)) == "flip"


def test_the_embedding_is_the_derivative_of_the_touchdown_state_on_the_energy_surface():
    """d y / d (x1, v1) of the touchdown state at the drop's energy (v2 following from it)
    equals central differences to 1e-7; where no foot speed is left, there is none."""
    from bouncing.orbits.periodic import _embedding, _foot_speed, _state, drop_energy

    s = TwoDOF(K2=3080.0)
    energy = drop_energy(s, 0.5)
    w = np.array([0.01, -2.5])
    y = _state(s, energy, w)
    eps = 1e-6
    fd = np.column_stack([(_state(s, energy, w + e) - _state(s, energy, w - e)) / (2 * eps)
                          for e in np.eye(2) * eps])  # fmt: skip
    np.testing.assert_allclose(_embedding(s, w, y), fd, atol=1e-7)
    body = 0.5 * s.M1 * w[1] ** 2 + 0.5 * s.K1 * w[0] ** 2 + s.M1 * s.g * w[0]
    assert _foot_speed(s, body + 0.5 * s.M2 * 4.0, *w) == pytest.approx(-2.0, rel=1e-12)
    assert _foot_speed(s, body, *w) is None  # exactly no energy left for the foot
    with pytest.raises(ValueError, match="^Newton left the energy surface"):
        _state(s, body - 1.0, w)


@pytest.mark.parametrize("k2, h", [(3080.0, 0.5), (1860.0, 0.5), (430.0, 1.0)])
def test_compiled_touchdowns_are_the_steps_one_by_one(k2, h):
    """Seven touchdowns in one compiled call give the seven single steps' states and
    times bit for bit, and their Jacobians' product to 1e-12 (relative)."""
    from bouncing.orbits.touchdown import touchdown_steps

    s = TwoDOF(K2=k2)
    y = touchdown_map(s, drop_state(s, h)).state
    state, jac, time, lowest = touchdown_steps(s, y, 7)
    z, product, total, low = y.copy(), np.eye(4), 0.0, np.inf
    for _ in range(7):
        step = touchdown_map(s, z)
        product = step.jacobian @ product
        total += step.ground_time + step.flight_time
        low = min(low, step.lowest)
        z = step.state
    assert np.array_equal(state, z)
    assert (time, lowest) == (total, low)
    assert np.max(np.abs(jac - product)) <= 1e-12 * np.max(np.abs(product))
    assert np.max(np.abs(jac - product)) > 0.0 or k2 == 430.0  # summed in its own order


@pytest.mark.parametrize(
    "y, message",
    [
        ([0.0, 0.0, -1e-6, -1e-6], "^the foot does not lift off within 60 s"),
        ([0.0, 0.0, -400.0, -400.0], "^the foot does not touch down within 60 s"),
        ([0.0, 1e-6, -1.0, -1.0], "^y must lie on the touchdown section"),
        ([0.0, 0.0, -1.0, 1.0], "^y must lie on the touchdown section"),
        ([np.nan, 0.0, -1.0, -1.0], "^y must be finite"),
    ],
)
def test_compiled_touchdowns_refuse_what_one_step_refuses(y, message):
    """A start that one touchdown map refuses is refused by the compiled k steps with
    the same error."""
    from bouncing.orbits.touchdown import touchdown_steps

    s = TwoDOF(K2=3080.0)
    with pytest.raises(ValueError, match=message):
        touchdown_map(s, y)
    with pytest.raises(ValueError, match=message):
        touchdown_steps(s, np.array(y, dtype=float), 3)


def _numpy_turns(sec, centre, share=0.9):
    """The turning test of ``circles`` as numpy computes it (before it was compiled)."""
    d = sec - np.asarray(centre, dtype=float)
    scale = np.std(sec, axis=0)
    scale[scale == 0.0] = 1.0
    ang = np.unwrap(np.arctan2(d[:, 1] / scale[1], d[:, 0] / scale[0]))
    step = np.diff(ang)
    same = max(np.mean(step > 0), np.mean(step < 0))
    return bool(same >= share and abs(ang[-1] - ang[0]) >= 2 * np.pi), scale


@pytest.mark.parametrize("k2, h", [(3080.0, 0.5), (1860.0, 0.5), (970.0, 1.0), (3670.0, 0.2)])
def test_compiled_turning_test_is_numpys(k2, h):
    """The compiled turning test of ``circles`` gives numpy's verdict, for every
    interleaved subsequence of a drop's touchdowns (strides 1-5) about its own mean
    and about an offset point, and numpy's column spreads bit for bit where numpy
    sums row by row (a C-ordered array; over a column of a Fortran-ordered one numpy
    sums pairwise, so its bits depended on the layout, and the kernel's do not)."""
    from bouncing.orbits._circling_kernel import column_scale, turns

    sec = _drop_section(k2, h)
    assert sec.flags.f_contiguous  # as the searches pass it: the columns of a run
    verdicts = []
    for k in range(1, 6):
        for j in range(k):
            sub = sec[j::k]
            rows = np.ascontiguousarray(sub)
            for c in (sub.mean(axis=0), sub[0] + 0.01):
                expected, scale = _numpy_turns(rows, c)
                assert np.array_equal(column_scale(sub), scale)
                assert np.array_equal(column_scale(rows), scale)
                assert turns(sub, float(c[0]), float(c[1]), 0.9) == expected
                assert _numpy_turns(sub, c)[0] == expected
                verdicts.append(expected)
    assert len(verdicts) == 30


def test_compiled_turning_test_at_its_edges():
    """Fewer than two points never turn; a constant column is scaled by 1 (numpy's
    verdict); a ring turned exactly once counts, a ring short of it does not."""
    from bouncing.orbits._circling_kernel import turns

    assert not turns(np.zeros((1, 2)), 0.0, 0.0, 0.9)
    flat = np.column_stack([np.linspace(-1.0, 1.0, 50), np.zeros(50)])
    assert turns(flat, 0.0, 0.5, 0.9) == _numpy_turns(flat, (0.0, 0.5))[0]
    for n, expected in ((400, True), (300, False)):
        t = 2 * np.pi * np.arange(n) / 360.0  # 1 degree a step: 399 or 299 degrees
        ring = np.column_stack([np.cos(t), np.sin(t)])
        ring = np.vstack([ring, ring[:1]]) if expected else ring
        assert turns(ring, 0.0, 0.0, 0.9) == _numpy_turns(ring, (0.0, 0.0))[0]


def test_compiled_touchdowns_at_another_foot_stiffness_are_that_systems():
    """The K2 given in place of the system's gives that system's touchdowns bit for bit,
    and a K2 that is not positive and finite is refused by name."""
    from bouncing.orbits.touchdown import touchdown_steps

    y = touchdown_map(TwoDOF(K2=1860.0), drop_state(TwoDOF(K2=1860.0), 0.5)).state
    moved = touchdown_steps(TwoDOF(K2=3080.0), y, 4, K2=1860.0)
    own = touchdown_steps(TwoDOF(K2=1860.0), y, 4)
    assert all(np.array_equal(a, b) for a, b in zip(moved, own, strict=True))
    for bad in (0.0, -5.0, np.nan, np.inf):
        with pytest.raises(ValueError, match="^K2 must be"):
            touchdown_steps(TwoDOF(K2=3080.0), y, 4, K2=bad)


def test_compiled_touchdowns_take_a_state_of_integers_as_floats():
    """A touchdown state given as integers gives the same floats' touchdowns bit for
    bit (the compiled steps run on floats, not on a copy truncated to integers)."""
    from bouncing.orbits.touchdown import touchdown_steps

    s = TwoDOF(K2=3080.0)
    ints = touchdown_steps(s, [0, 0, -3, -3], 3)
    floats = touchdown_steps(s, [0.0, 0.0, -3.0, -3.0], 3)
    assert all(np.array_equal(a, b) for a, b in zip(ints, floats, strict=True))
    assert not np.array_equal(ints[0], np.round(ints[0]))


def test_compiled_touchdowns_report_the_error_at_the_given_foot_stiffness():
    """A step that fails only at the K2 given in place of the system's (a foot spring
    of 1e-3 N/m does not lift off within 60 s; the system's 3080 N/m does) is refused
    with that step's own error, not the generic one."""
    from bouncing.orbits.touchdown import touchdown_steps

    y = [0.0, 0.0, -1.0, -1.0]
    touchdown_steps(TwoDOF(K2=3080.0), y, 1)
    with pytest.raises(ValueError, match="^the foot does not lift off within 60 s"):
        touchdown_steps(TwoDOF(K2=3080.0), y, 1, K2=1e-3)


def test_circled_orbit_starts_from_the_branchs_nearest_point_at_the_drops_stiffness():
    """On the branch through 3080 N/m (0.5 m, followed over 2900-3300 N/m) the drop at
    3150 N/m circles the orbit that Newton finds at 3150 N/m from the branch's nearest
    point: the same bits and Newton steps (from the branch's first point it takes 6
    steps, not 4), whatever the template's own K2."""
    from bouncing.orbits.search import circled_orbit

    s = TwoDOF(K2=3080.0)
    branch = continue_orbit(s, 0.5, periodic_orbit(s, 0.5), K2=(2900.0, 3300.0))
    found = circled_orbit(TwoDOF(K2=1000.0), 0.5, 3150.0, _drop_section(3150.0, 0.5), branch)
    near = int(np.argmin(np.abs(branch.K2 - 3150.0)))
    expected = periodic_orbit(TwoDOF(K2=3150.0), 0.5, 1, branch.states[near], max_steps=15)
    assert near not in (0, len(branch.K2) - 1)
    assert np.array_equal(np.r_[found.x, found.v], np.r_[expected.x, expected.v])
    assert (found.steps, found.period) == (expected.steps, expected.period)
    first = periodic_orbit(TwoDOF(K2=3150.0), 0.5, 1, branch.states[0], max_steps=15)
    assert first.steps != expected.steps


def test_a_drops_touchdowns_are_its_start_and_the_switches_with_the_foot_moving_down(monkeypatch):
    """Of a run's switches, those with v2 < 0 are touchdowns: a lift-off (v2 > 0) and a
    graze with the foot at rest (v2 exactly 0) are not."""
    import types

    from bouncing.orbits import diagram

    events = np.array([[0.1, 0.0, -1.0, -2.0], [0.2, 0.0, 1.0, 2.0], [0.3, 0.0, 0.5, 0.0]])
    run = types.SimpleNamespace(event_states=events)
    monkeypatch.setattr(diagram, "simulate_exact", lambda system, y0, duration, sample: run)
    y0 = np.array([0.0, 0.0, -3.0, -3.0])
    got = diagram._touchdowns(THESIS_TWO_DOF, y0, 5.0)
    assert np.array_equal(got, np.vstack([y0, events[:1]]))


@pytest.mark.parametrize(
    "args, kwargs, message",
    [
        ((TwoDOF(K2=800.0, C2=0.5), 0.5), {},
         "no periodic bouncing orbit with damping (C = 0.5 N s/m > 0): every drop loses energy "
         "at each bounce and comes to rest; use touchdown_map for its multipliers"),
        ((THESIS_TWO_DOF, 0.5), {"guess": [np.nan, 0, 0, 0]}, "guess must be finite, got nan"),
        ((THESIS_TWO_DOF, 0.5), {"guess": [0, 0, 0]},
         "guess must be 4 finite numbers (x1, x2, v1, v2), got [0, 0, 0]"),
        ((THESIS_TWO_DOF, 0.5), {"guess": [0.5, 0.0, 20.0, -1.0]},
         "guess leaves the section: at x1 = 0.5 m, v1 = 20 m/s no foot speed gives the energy "
         "of a drop from h = 0.5 m"),
        ((THESIS_TWO_DOF, -0.5), {}, "h must be > 0 (allowed range (0, inf)), got -0.5"),
    ],
)  # fmt: skip
def test_periodic_orbit_refusals_in_full(args, kwargs, message):
    """Damping (however light), a guess that is not finite, not 4 numbers or off the
    section, and a bad height are each refused with the whole message."""
    with pytest.raises(ValueError) as refused:
        periodic_orbit(*args, **kwargs)
    assert str(refused.value) == message


def test_newton_stops_at_its_tolerance_and_refuses_a_singular_diverging_or_slow_search(
    monkeypatch,
):
    """With P^k made by hand (Jacobian 2I, so each step is minus the residual): the
    relative residual is over |w| where |w| < 1 too, TOLERANCE itself converges; a step of
    exactly 10 is taken (off the energy surface here) and 10.5 diverges, as does one that is
    not finite; a Jacobian of I
    is singular; and a residual left after the last step is refused with its size."""
    from bouncing.orbits import periodic as P

    energy = P.drop_energy(THESIS_TWO_DOF, 0.5)

    def run(w, *residuals, jac=None, max_steps=3):
        offsets, jac = iter(residuals), 2.0 * np.eye(4) if jac is None else jac

        def compose(system, y, k):
            r = next(offsets, (0.0, 0.0))
            return y + np.array([r[0], 0.0, r[1], 0.0]), jac, 1.0, 0.0

        monkeypatch.setattr(P, "_compose", compose)
        return P._newton(THESIS_TWO_DOF, energy, np.array(w), 1, max_steps)

    assert run([0.0, 1.0], (P.TOLERANCE, 0.0)).steps == 1  # |w| = 1: rel is TOLERANCE
    assert run([0.0, 0.1], (0.5 * P.TOLERANCE, 0.0)).steps == 2  # rel 5 TOLERANCE
    with pytest.raises(ValueError, match="^Newton left the energy surface"):  # not diverged
        run([0.0, 1.0], (-10.0, 0.0))  # to x1 = 10 m
    with pytest.raises(ValueError, match=r"^Newton diverged at step 1 \(step of 10\.5\): try "
                                         r"another guess or touchdowns$"):  # fmt: skip
        run([0.0, 1.0], (-10.5, 0.0))
    with pytest.raises(ValueError, match=r"^Newton diverged at step 1 \(step of nan\)"):
        run([0.0, 1.0], (np.nan, 0.0))
    with pytest.raises(ValueError) as singular:
        run([0.0, 1.0], (1.0, 0.0), jac=np.eye(4))
    assert str(singular.value) == (
        "Newton's matrix is singular (a multiplier at 1): the orbit is degenerate"
    )
    with pytest.raises(ValueError) as slow:
        run([0.0, 1.0], (1e-3, 0.0), (1e-3, 0.0), max_steps=2)
    assert (
        str(slow.value) == "Newton did not converge in 2 steps (relative residual 1.00e-03 > 1e-12)"
    )


def test_the_foot_speed_at_touchdown_needs_energy_left_and_shares_it_by_the_foots_mass():
    """v2 = -sqrt(2 rest / M2), and no speed where the rest is exactly 0; off the surface,
    the state is refused naming x1 and v1."""
    from bouncing.orbits import periodic as P

    heavy = TwoDOF(K2=800.0, M2=2.0)
    assert P._foot_speed(heavy, 5.0 + 4.0, 0.0, 1.0) == -np.sqrt(2.0 * 4.0 / 2.0)
    assert P._foot_speed(heavy, 5.0, 0.0, 1.0) is None  # 0.5 M1 v1^2 is all of it
    with pytest.raises(ValueError) as off:
        P._state(heavy, 5.0, np.array([0.25, 7.0]))
    assert str(off.value) == (
        "Newton left the energy surface: no foot speed gives the drop's energy at x1 = 0.25 m, "
        "v1 = 7 m/s (the orbit search diverged)"
    )


def test_stability_names_by_the_trace_against_its_tolerance_and_a_two_touchdown_one_dof_orbit():
    """Outside |trace| < 2 - tol the sign names it (with a tolerance of 1.5, a trace of
    0.7 is hyperbolic, -0.7 a flip; with 2, a trace of 0 is a flip); a one-DOF orbit of two
    touchdowns is the drop twice over."""
    from bouncing.orbits.periodic import stability_of

    assert stability_of([0.35, 0.35], tol=1.5) == "hyperbolic"
    assert stability_of([-0.35, -0.35], tol=1.5) == "flip"
    assert stability_of([0.0, 0.0], tol=2.0) == "flip"
    one = periodic_orbit(OneDOF(M=11.0, K=570.0), 0.5)
    two = periodic_orbit(OneDOF(M=11.0, K=570.0), 0.5, 2)
    assert two.period == pytest.approx(2.0 * one.period) and two.stability == "neutral"


def test_touchdown_map_takes_the_section_to_its_edges_and_names_what_it_refuses():
    """The contact coordinate may be off 0 by up to 1e-9 m (equality included: the map
    starts at 0 exactly), its velocity must be below 0 (0 and 0.5 m/s are refused); the
    refusals give x_c and v_c, or the length a state must have."""
    s = TwoDOF(K2=3080.0)
    y = drop_state(s, 0.5)
    on = touchdown_map(s, y)
    edge = touchdown_map(s, y + [0.0, 1e-9, 0.0, 0.0])
    assert np.array_equal(edge.state, on.state) and np.array_equal(edge.jacobian, on.jacobian)
    for v_c in (0.0, 0.5):
        with pytest.raises(ValueError, match="^y must lie on the touchdown section"):
            touchdown_map(s, [y[0], 0.0, y[2], v_c])
    with pytest.raises(ValueError) as off:
        touchdown_map(s, [0.1, 0.01, -1.0, -2.0])
    assert str(off.value) == (
        "y must lie on the touchdown section (contact coordinate 0, its velocity < 0), "
        "got x_c = 0.01 m, v_c = -2.0 m/s"
    )
    with pytest.raises(ValueError, match=r"^y must be 4 finite numbers \(x\.\.\., v\.\.\.\), got"):
        touchdown_map(s, [0.0, 0.0, -1.0])
    with pytest.raises(ValueError, match=r"^y must be 2 finite numbers \(x\.\.\., v\.\.\.\), got"):
        touchdown_map(OneDOF(M=11.0, K=570.0), [0.0, 0.0, -1.0])
