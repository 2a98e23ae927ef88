"""Tests of bouncing.orbits.grazes: a branch's grazing end followed over the height."""

import dataclasses

import numpy as np
import pytest

from bouncing import THESIS_TWO_DOF, TwoDOF
from bouncing.orbits import branches, continue_orbit, periodic_orbit
from bouncing.orbits.grazes import INSIDE, grazing_curve


@pytest.fixture(scope="module")
def flight_graze():
    """The period-1 branch at h = 0.5 m whose low end grazes in flight near 386.27 N/m."""
    (branch,) = [b for b in branches(THESIS_TWO_DOF, 0.5, (300.0, 500.0), 1)
                 if any(abs(e.K2 - 386.273) < 0.01 for e in b.ends)]  # fmt: skip
    (end,) = [e for e in branch.ends if abs(e.K2 - 386.273) < 0.01]
    return branch, end


@pytest.fixture(scope="module")
def upward(flight_graze):
    """The graze followed from 0.5 to 0.6 m in steps of 0.05 m."""
    branch, end = flight_graze
    return grazing_curve(THESIS_TWO_DOF, branch, end, (0.5, 0.6), 0.05)


def test_a_curve_starts_at_the_branch_end_and_rises_with_the_height(upward, flight_graze):
    """The curve's first point is the branch's own end; it reaches 0.6 m in whole steps
    with K2 rising, each point an end of its kind."""
    _, end = flight_graze
    assert upward.h[0] == 0.5 and upward.K2[0] == end.K2 and upward.h[-1] == pytest.approx(0.6)
    assert np.all(np.diff(upward.h) > 0) and np.all(np.diff(upward.K2) > 0)
    assert upward.kind == "grazing in flight" and upward.period == 1
    assert upward.stops == ("range", "range") and np.round(upward.h, 9).tolist() == [0.5, 0.55, 0.6]
    assert upward.at_height(0.5) == end.K2 and np.isnan(upward.at_height(0.7))


def test_following_back_down_returns_to_the_branch_end(upward, flight_graze):
    """From the orbit the curve keeps at 0.6 m, the branch there is continued again and
    its graze followed back down to 0.5 m: it ends at the first branch's end to 2e-3 N/m
    (both located to 1e-3 N/m, by different steps and Newton starts)."""
    _, end = flight_graze
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(upward.inner[-1]))
    orbit = periodic_orbit(system, 0.6, 1, upward.states[-1], max_steps=15)
    there = continue_orbit(system, 0.6, orbit, (350.0, 450.0))
    (top,) = [e for e in there.ends if abs(e.K2 - upward.K2[-1]) < 1e-6]
    down = grazing_curve(THESIS_TWO_DOF, there, top, (0.5, 0.6), 0.02)
    assert down.h[0] == pytest.approx(0.5) and abs(down.K2[0] - end.K2) < 2e-3


def test_each_point_keeps_an_orbit_inside_the_branch_that_closes(upward):
    """At every height the kept state is a period-1 orbit at its K2 (Newton from it
    takes it back to itself to 1e-9), solved INSIDE (8 N/m) inside the graze."""
    for h, k2, inner, y in zip(upward.h, upward.K2, upward.inner, upward.states, strict=True):
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(inner))
        again = periodic_orbit(system, float(h), 1, y, max_steps=15)
        assert np.max(np.abs(np.concatenate([again.x, again.v]) - y)) < 1e-9
        assert inner - k2 == pytest.approx(INSIDE, abs=1e-9)


@pytest.mark.parametrize(
    "change, match",
    [
        ({"template": TwoDOF(K2=500.0, C2=5.0)}, "template must be an undamped TwoDOF"),
        ({"end": "last"}, "end must be one of the branch's ends"),
        ({"kind": "end of the interval"}, "end must be a graze"),
        ({"h_range": (0.6, 0.8)}, r"h_range must hold the branch's height 0.5 m"),
        ({"h_range": (0.6, 0.4)}, "h_range must have low < high"),
        ({"dh": 0.0}, "dh must be > 0"),
    ],
)
def test_bad_input_names_the_argument(flight_graze, change, match):
    """A damped template, an end not of the branch or not a graze, a range without the
    branch's height or reversed, and a step that is not positive raise ValueError."""
    branch, end = flight_graze
    args = {"template": THESIS_TWO_DOF, "branch": branch, "end": end, "h_range": (0.4, 0.6),
            "dh": 0.05}  # fmt: skip
    if "kind" in change:
        (other,) = [e for e in branch.ends if e is not end] or [end]
        args["end"] = other if other.kind == change["kind"] else end._replace(kind=change["kind"])
        branch = branch._replace(ends=(args["end"], *branch.ends[1:]))
        args["branch"] = branch
    else:
        args |= change
    with pytest.raises(ValueError, match=match):
        grazing_curve(**args)


def test_at_height_interpolates_inside_and_gives_nan_outside(upward):
    """At the last height the curve's last K2; halfway between two points their mean."""
    assert upward.at_height(float(upward.h[-1])) == upward.K2[-1]
    mid = 0.5 * (upward.h[1] + upward.h[2])
    assert upward.at_height(float(mid)) == pytest.approx(0.5 * (upward.K2[1] + upward.K2[2]))
    assert np.isnan(upward.at_height(0.49))


def test_both_ways_in_order_and_a_high_end_followed_from_below():
    """Followed both ways from 0.5 m the heights increase through the start. The stance
    graze at the high end of the 386-3388 N/m branch keeps its orbits below it in K2."""
    (branch,) = [b for b in branches(THESIS_TWO_DOF, 0.5, (300.0, 3500.0), 1)
                 if any(abs(e.K2 - 3388.311) < 0.01 for e in b.ends)]  # fmt: skip
    (end,) = [e for e in branch.ends if abs(e.K2 - 3388.311) < 0.01]
    curve = grazing_curve(THESIS_TWO_DOF, branch, end, (0.495, 0.5), 0.005)
    assert curve.kind == "grazing in stance" and np.all(np.diff(curve.h) > 0)
    # in steps of 0.025 m down the graze climbs 22 to 34 N/m per 1/8 step (3388 N/m at
    # 0.5 m, 3821 N/m at 0.45 m): past the first step the secant predicts it within the
    # 25 N/m window, where the last point alone found none of its kind ("lost") below
    # 0.496875 m; a step once halved (here to 1/8) stays so
    far = grazing_curve(THESIS_TWO_DOF, branch, end, (0.45, 0.5), 0.025)
    assert far.stops == ("range", "range") and np.allclose(np.diff(far.h), 0.003125)
    assert far.h[0] == pytest.approx(0.45) and far.K2[-1] == end.K2
    assert far.K2[-2] == pytest.approx(3410.507, abs=1e-2)
    assert far.K2[0] == pytest.approx(3820.99, abs=1e-1) and np.all(np.diff(far.K2) < 0)
    assert 0.5 in curve.h and np.all(
        (0.0 < curve.K2 - curve.inner) & (curve.K2 - curve.inner < 2 * INSIDE)
    )


def test_a_curve_that_cannot_leave_its_end_says_why():
    """At 0.2 m the stance graze at 3386.79 N/m: at every step down to 1/8 of it, the
    branch a step lower has no graze of its kind within the window ("lost"), and a step
    higher Newton finds no orbit inside it, however deep ("newton"); the curve is its own
    end."""
    (branch,) = [b for b in branches(THESIS_TWO_DOF, 0.2, (3000.0, 3500.0), 1)
                 if any(abs(e.K2 - 3386.793) < 0.01 for e in b.ends)]  # fmt: skip
    (end,) = [e for e in branch.ends if abs(e.K2 - 3386.793) < 0.01]
    curve = grazing_curve(THESIS_TWO_DOF, branch, end, (0.15, 0.25), 0.02)
    assert curve.h.tolist() == [0.2] and curve.K2.tolist() == [end.K2]
    assert curve.stops == ("lost", "newton")


def test_messages_name_the_argument_in_full(flight_graze):
    """The refusals' messages in full, and a range that starts at or below zero."""
    branch, end = flight_graze
    with pytest.raises(ValueError, match=r"^end must be one of the branch's ends \(OrbitBranch"
                                         r"\.ends\)$"):  # fmt: skip
        grazing_curve(THESIS_TWO_DOF, branch, end._replace(K2=1.0))
    with pytest.raises(ValueError, match=r"^h_range\[0\] must be > 0"):
        grazing_curve(THESIS_TWO_DOF, branch, end, (-0.1, 0.6))
    other = end._replace(kind="lost")
    bad = branch._replace(ends=(other, *branch.ends[1:]))
    with pytest.raises(ValueError, match=r"^end must be a graze \(grazing in flight or grazing "
                                         r"in stance\), got 'lost'$"):  # fmt: skip
        grazing_curve(THESIS_TWO_DOF, bad, other)
    with pytest.raises(ValueError, match=r"^h_range must be a pair \(low, high\) in m, got "):
        grazing_curve(THESIS_TWO_DOF, branch, end, (0.5,))


def test_steps_are_whole_steps_up_and_down_and_the_range_ends_are_reached(flight_graze):
    """From 0.5 m in steps of 0.05 m both ways within 0.4-0.6 m: whole steps up, where
    Newton did not fail, half steps down from where it did (a step once halved stays so),
    both ends of the range included."""
    branch, end = flight_graze
    curve = grazing_curve(THESIS_TWO_DOF, branch, end, (0.4, 0.6), 0.05)
    assert curve.h[0] == pytest.approx(0.4) and curve.h[-1] == pytest.approx(0.6)
    assert curve.stops == ("range", "range")
    assert np.round(curve.h, 9).tolist() == [0.4, 0.425, 0.45, 0.475, 0.5, 0.55, 0.6]
    default = grazing_curve(THESIS_TWO_DOF, branch, end, (0.48, 0.52))  # steps of 0.02 m
    assert np.round(default.h, 9).tolist() == [0.48, 0.5, 0.52]


def test_next_takes_the_nearest_end_of_its_kind_strictly_inside_the_window(monkeypatch):
    """Of two grazes of the kind near the predicted K2 the nearer is taken (not the lower,
    not the first listed), with the branch's point nearest INSIDE from it among those at
    least INSIDE / 2 inside (where Newton cannot solve the orbit at INSIDE itself); the
    branch is continued over the window about both the prediction and Newton's start; an
    end exactly 0.9 WINDOW away is outside, so the end is lost."""
    import types

    from bouncing.orbits import BranchEnd, grazes, periodic_orbit

    s = TwoDOF(K2=3080.0)
    orbit = periodic_orbit(s, 0.5)
    y = np.concatenate([orbit.x, orbit.v])
    kind = "grazing in flight"
    k2s = np.array([3060.0, 3070.0, 3080.0, 3088.0, 3100.0])
    fake, intervals = {"ends": []}, []

    def continued(system, h, orbit, interval):
        intervals.append(interval)
        # scalar "states": Newton at INSIDE from one of them fails, so the point stands
        return types.SimpleNamespace(ends=fake["ends"], K2=k2s, states=np.arange(5.0), h=h,
                                     period=1)  # fmt: skip

    monkeypatch.setattr(grazes, "continue_orbit", continued)
    fake["ends"] = [BranchEnd(3070.0, kind), BranchEnd(3085.0, "fold"), BranchEnd(3085.0, kind)]
    # 3088 N/m is nearer 3093 but only 3 N/m inside 3085: 3100 N/m
    assert grazes._next(s, 1, kind, +1, 0.5, 3080.0, y, 3088.0) == (3085.0, 3100.0, 4.0)
    assert intervals == [(3080.0 - grazes.WINDOW, 3088.0 + grazes.WINDOW)]
    fake["ends"] = [BranchEnd(3080.0 + 0.9 * grazes.WINDOW, kind)]
    assert grazes._next(s, 1, kind, +1, 0.5, 3080.0, y, 3080.0) == "lost"


def test_a_steep_graze_is_followed_from_an_orbit_inside_it_not_at_its_edge():
    """The stance graze at 3240.44 N/m at 1 m climbs 12-13 N/m per 3 mm down: followed from
    the orbit solved INSIDE (8 N/m) inside it (the branch's nearest point lies 0.9 N/m
    inside, and Newton from there diverged at the first step), it reaches 0.95 m, 3434.9
    N/m; up, Newton finds no orbit at any depth tried."""
    (branch,) = [b for b in branches(THESIS_TWO_DOF, 1.0, (3000.0, 3600.0), 1)
                 if any(abs(e.K2 - 3240.437) < 0.01 for e in b.ends)]  # fmt: skip
    (end,) = [e for e in branch.ends if abs(e.K2 - 3240.437) < 0.01]
    curve = grazing_curve(THESIS_TWO_DOF, branch, end, (0.95, 1.05), 0.025)
    assert curve.stops == ("range", "newton") and curve.h[-1] == 1.0
    assert curve.h[0] == pytest.approx(0.95) and curve.K2[0] == pytest.approx(3434.94, abs=0.05)
    assert np.all(np.diff(curve.K2) < 0)


@pytest.mark.parametrize(
    "k2s, chosen",
    [
        ([3070.0, 3085.0, 3086.0, 3089.0, 3100.0], 3089.0),  # exactly INSIDE / 2 in: kept
        ([3070.0, 3085.0, 3089.0, 3093.5, 3100.0], 3093.5),  # the nearest INSIDE in
        ([3070.0, 3080.0, 3085.0, 3086.0, 3088.0], 3088.0),  # none INSIDE / 2 in: any point
    ],
)
def test_the_inner_point_is_the_one_nearest_inside_at_least_half_of_it_in(k2s, chosen):
    """Where Newton cannot solve the orbit INSIDE (8 N/m) from the end (here the states are
    scalars), the branch's point nearest it stands, among those at least INSIDE / 2 inside
    (exactly 4 N/m counts), or among all points where none is."""
    import types

    from bouncing.orbits import BranchEnd, grazes

    branch = types.SimpleNamespace(K2=np.array(k2s), states=np.arange(5.0), h=0.5, period=1)
    end = BranchEnd(3085.0, "grazing in flight")
    k2, state = grazes._inner(TwoDOF(K2=3080.0), branch, end, +1.0)
    assert k2 == chosen and state == k2s.index(chosen)


def test_a_newton_start_that_lands_far_away_is_no_orbit(monkeypatch):
    """An orbit Newton finds more than CLOSE (scaled: 1 cm in x1, 0.1 m/s in v1) from its
    start is another branch's: _next answers "newton", as where Newton fails; at CLOSE
    itself it is the same branch."""
    import types

    from bouncing.orbits import grazes

    s = TwoDOF(K2=3080.0)
    y = np.array([0.03, 0.0, -3.1, -1.0])

    def landed(dx1, v1=-3.1):
        monkeypatch.setattr(grazes, "periodic_orbit", lambda *a, **k: types.SimpleNamespace(
            x=np.array([0.03 + dx1, 0.0]), v=np.array([v1, -1.0])))  # fmt: skip
        monkeypatch.setattr(grazes, "continue_orbit", lambda *a: types.SimpleNamespace(
            ends=(), K2=np.array([3080.0]), states=y[None, :], h=0.5, period=1))  # fmt: skip
        return grazes._next(s, 1, "grazing in flight", +1, 0.5, 3080.0, y, 3088.0)

    assert landed(0.011) == "newton"
    assert landed(0.009) == "lost"  # close enough: the branch is continued (here no end)
    y[2] = 0.0
    assert landed(0.0, 0.1) == "lost"  # exactly CLOSE (0.1 m/s in v1) away: close enough


def test_the_secant_prediction_lands_on_the_same_curve(flight_graze, monkeypatch, newton_steps):
    """Where Newton from the last point fails, the graze, its orbit and the inner point
    are predicted along the secant of the last two points: with every such first try
    made to fail, each step's second try starts exactly on the secant and the curve is
    the one followed from the last points (K2 to END_TOL, 1e-3 N/m, to which each end
    is located); every Newton of the curve has at most 15 steps."""
    from bouncing.orbits import grazes
    from bouncing.orbits.branches import END_TOL

    branch, end = flight_graze
    plain = grazing_curve(THESIS_TWO_DOF, branch, end, (0.5, 0.6), 0.025)
    real_next = grazes._next
    kept, calls = [], []

    def next_(template, period, kind, side, h, k2, y, start):
        if any(k2 == k for k in kept):  # the try from the last point itself
            return "newton"
        calls.append((h, k2, y, start))
        found = real_next(template, period, kind, side, h, k2, y, start)
        kept.append(found[0])
        return found

    monkeypatch.setattr(grazes, "_next", next_)
    steps = newton_steps(grazes)
    curve = grazing_curve(THESIS_TWO_DOF, branch, end, (0.5, 0.6), 0.025)
    np.testing.assert_allclose(curve.h, plain.h, rtol=0, atol=1e-12)
    np.testing.assert_allclose(curve.K2, plain.K2, rtol=0, atol=END_TOL)
    assert len(curve.h) == 5 and len(calls) == 4 and steps and set(steps) == {15}
    for i, (h, k2, y, start) in enumerate(calls[1:], start=2):  # each from two points
        share = (curve.h[i] - curve.h[i - 1]) / (curve.h[i - 1] - curve.h[i - 2])
        assert h == curve.h[i]
        assert k2 == curve.K2[i - 1] + share * (curve.K2[i - 1] - curve.K2[i - 2])
        np.testing.assert_array_equal(
            y, curve.states[i - 1] + share * (curve.states[i - 1] - curve.states[i - 2])
        )
        assert start == curve.inner[i - 1] + share * (curve.inner[i - 1] - curve.inner[i - 2])
