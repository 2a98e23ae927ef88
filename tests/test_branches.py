"""Tests of bouncing.orbits.branches: every periodic branch over the foot stiffness,
its ends and its bifurcations."""

import dataclasses
import importlib
import itertools
import math
from typing import NamedTuple

import numpy as np
import pytest

from bouncing import THESIS_TWO_DOF, TwoDOF
from bouncing.orbits import branches, continue_orbit, periodic_orbit

#: The module bouncing.orbits.branches (the package's `branches` is the function), to patch.
B = importlib.import_module("bouncing.orbits.branches")


def _orbit(k2, h, k=1):
    return periodic_orbit(dataclasses.replace(THESIS_TWO_DOF, K2=k2), h, k)


def _trace(k2, h, guess, k=1):
    system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
    return float(np.sum(periodic_orbit(system, h, k, guess).multipliers).real)


@pytest.fixture(scope="module")
def flip_branch():
    """The period-1 branch through 800 N/m at h = 0.5 m, over 700-900 N/m."""
    o = _orbit(800.0, 0.5)
    return continue_orbit(dataclasses.replace(THESIS_TWO_DOF, K2=800.0), 0.5, o, (700.0, 900.0))


def test_the_flip_is_located_where_the_trace_is_minus_two(flip_branch):
    """One flip on 700-900 N/m at 0.5 m, near 812 N/m, where Newton's orbit has trace -2
    to 1e-7 (the location to 1e-6 N/m: the trace moves about 0.01 per N/m)."""
    flips = [b for b in flip_branch.bifurcations if b.kind == "flip"]
    assert len(flips) == 1 and 811.0 < flips[0].K2 < 813.0
    i = int(np.argmin(np.abs(flip_branch.K2 - flips[0].K2)))
    assert abs(_trace(flips[0].K2, 0.5, flip_branch.states[i]) + 2.0) < 1e-7
    before = flip_branch.trace[flip_branch.K2 < flips[0].K2]
    after = flip_branch.trace[flip_branch.K2 > flips[0].K2]
    assert np.all(before > -2.0) and np.all(after < -2.0)
    assert [e.kind for e in flip_branch.ends] == ["end of the interval"] * 2


def test_a_period_two_branch_starts_at_the_flip(flip_branch):
    """The period-2 branch seeded next to the flip ends on it: at the same K2 to 1e-6 N/m,
    found from the period-2 branch's own last point."""
    (flip,) = [b for b in flip_branch.bifurcations if b.kind == "flip"]
    doubled = branches(THESIS_TWO_DOF, 0.5, (790.0, 840.0), 2, seeds=0, parents=[flip_branch])
    born = [e for b in doubled for e in b.ends if e.kind == "flip"]
    assert born, [b.ends for b in doubled]
    assert min(abs(e.K2 - flip.K2) for e in born) < 1e-6


def test_a_period_two_branch_has_no_tangent_at_its_birth():
    """At 1 m a period-1 branch flips near 2464.8 N/m; the period-2 branch born there
    ends at that flip, and its trace of +2 there (the doubled orbit's) is no tangent."""
    one = branches(THESIS_TWO_DOF, 1.0, (100.0, 4000.0), 1)
    (parent,) = [b for b in one if any(2464 < x.K2 < 2466 for x in b.bifurcations)]
    (flip,) = [x.K2 for x in parent.bifurcations if 2464 < x.K2 < 2466]
    doubled = branches(THESIS_TWO_DOF, 1.0, (100.0, 4000.0), 2, seeds=0, parents=[parent])
    born = [b for b in doubled if any(abs(e.K2 - flip) < 1e-6 for e in b.ends if e.kind == "flip")]
    assert len(born) == 1, [b.ends for b in doubled]
    assert [x for x in born[0].bifurcations if abs(x.K2 - flip) <= 1e-3] == []


def test_every_crossing_of_the_trace_between_two_points_is_located():
    """Along every branch of periods 1 and 2 at 0.5 m, each pair of neighbouring points
    whose trace lies on both sides of -2 has a flip between them, and of +2 a fold or
    a tangent (but at a flip end, where the doubled orbit's trace is +2 by birth):
    among them the period-2 tangent near 623.78 N/m, which a bracket along the
    tangent at the first point lost (its far end landed off the second point)."""
    found = branches(THESIS_TWO_DOF, 0.5, (100.0, 4000.0), 1)
    found += branches(THESIS_TWO_DOF, 0.5, (100.0, 4000.0), 2, seeds=0, parents=found)
    tangents = []
    for b in found:
        flips = [e.K2 for e in b.ends if e.kind == "flip"]
        for i in range(len(b.K2) - 1):
            lo, hi = sorted(b.K2[i : i + 2])
            for level, kinds in ((-2.0, ("flip",)), (2.0, ("fold", "tangent"))):
                if (b.trace[i] - level) * (b.trace[i + 1] - level) > 0.0:
                    continue
                if level > 0 and any(lo - 1e-3 <= f <= hi + 1e-3 for f in flips):
                    continue
                # a fold is located at the turn, which may lie just beyond both points
                slack = 1.0 if level > 0 else 1e-6
                assert any(x.kind in kinds and lo - slack <= x.K2 <= hi + slack
                           for x in b.bifurcations), (b.period, lo, hi, b.bifurcations)  # fmt: skip
        tangents += [x.K2 for x in b.bifurcations if x.kind == "tangent" and b.period == 2]
    assert any(abs(k - 623.78) < 0.01 for k in tangents), tangents


def test_a_period_three_branch_never_runs_onto_the_tripled_period_one_orbit():
    """Every point of every period-3 branch at 0.5 m is of minimal period 3: one touchdown
    moves the orbit's state by more than 1e-6 (a period-3 walk used to cross into the
    tripled period-1 branch, taking the period-1 flips at 812 and 2109 N/m with it)."""
    from bouncing.orbits import touchdown_map

    three = branches(THESIS_TWO_DOF, 0.5, (100.0, 4000.0), 3)
    assert three
    for b in three:
        for k2, y in zip(b.K2, b.states, strict=True):
            step = touchdown_map(dataclasses.replace(THESIS_TWO_DOF, K2=float(k2)), y).state
            assert np.linalg.norm((step - y)[[0, 2]]) > 1e-6, (b.K2[0], b.K2[-1], k2)
    kinds = {e.kind for b in three for e in b.ends}
    assert kinds <= {"grazing in flight", "grazing in stance", "end of the interval",
                     "lower period", "lost"}  # fmt: skip


def test_a_guess_starts_its_branch_and_a_known_branch_is_not_found_again(flip_branch):
    """A guess on the 800 N/m orbit alone (no other seeds) gives that branch, its flip at
    the same K2 to 1e-6 N/m; with the branch given as known, the same guess gives none."""
    i = int(np.argmin(np.abs(flip_branch.K2 - 800.0)))
    guess = (float(flip_branch.K2[i]), flip_branch.states[i][[0, 2]])
    (found,) = branches(THESIS_TWO_DOF, 0.5, (700.0, 900.0), 1, seeds=0, guesses=[guess])
    assert guess[0] in found.K2  # the walk starts at the guess's own stiffness
    (flip,) = [b.K2 for b in flip_branch.bifurcations if b.kind == "flip"]
    assert [abs(b.K2 - flip) < 1e-6 for b in found.bifurcations if b.kind == "flip"] == [True]
    again = branches(THESIS_TWO_DOF, 0.5, (700.0, 900.0), 1, seeds=0, guesses=[guess],
                     known=[found])  # fmt: skip
    assert again == ()


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"guesses": [(5000.0, (0.0, -3.0))]}, r"guesses K2 must lie in the interval \[700"),
        ({"guesses": [1.0]}, r"guesses must be \(K2, \(x1, v1\)\) pairs"),
        ({"guesses": [(800.0, (float("nan"), -3.0))]}, "guesses x1"),
        ({"guesses": [(800.0, (0.0, float("nan")))]}, "guesses v1"),
        ({"guesses": [(-800.0, (0.0, -3.0))]}, "^guesses K2 must be > 0"),
        ({"guesses": [(699.999, (0.0, -3.0))]}, r"guesses K2 must lie in the interval"),
        ({"known": ["branch"]}, "known must hold period-1 OrbitBranch"),
    ],
)
def test_bad_guesses_and_known_branches_name_the_argument(kwargs, match):
    """Guesses outside the interval or malformed, and known branches that are not
    branches of this period, raise ValueError naming the argument."""
    with pytest.raises(ValueError, match=match):
        branches(THESIS_TWO_DOF, 0.5, (700.0, 900.0), 1, seeds=0, **kwargs)


def test_known_branches_of_another_period_or_height_are_refused(flip_branch):
    """A known branch must have both the period and the height asked for: the period-1
    branch at 0.5 m is refused for period 2 at 0.5 m and for period 1 at 0.6 m."""
    with pytest.raises(ValueError, match=r"^known must hold period-2 OrbitBranch objects"):
        branches(THESIS_TWO_DOF, 0.5, (700.0, 900.0), 2, seeds=0, known=[flip_branch])
    with pytest.raises(ValueError, match=r"^known must hold period-1 .* at h = 0\.6 m$"):
        branches(THESIS_TWO_DOF, 0.6, (700.0, 900.0), 1, seeds=0, known=[flip_branch])


def test_guesses_at_the_interval_ends_are_taken():
    """A guess exactly at either end of the interval is inside it: no error, and what it
    finds stays in the interval."""
    found = branches(THESIS_TWO_DOF, 0.5, (700.0, 900.0), 1, seeds=0,
                     guesses=[(700.0, (0.0, -3.0)), (900.0, (0.0, -3.0))])  # fmt: skip
    assert isinstance(found, tuple)
    assert all(700.0 <= b.K2.min() and b.K2.max() <= 900.0 for b in found)


def test_a_graze_end_does_not_depend_on_where_the_walk_started():
    """Walking down from 500 N/m at 0.5 m, or from the branch's own point nearest
    420 N/m, the branch ends where the foot grazes the ground in flight, at the same
    K2 to 1e-3 N/m."""
    first = continue_orbit(dataclasses.replace(THESIS_TWO_DOF, K2=500.0), 0.5,
                           _orbit(500.0, 0.5), (300.0, 600.0))  # fmt: skip
    i = int(np.argmin(np.abs(first.K2 - 420.0)))
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(first.K2[i]))
    again = continue_orbit(system, 0.5, periodic_orbit(system, 0.5, 1, first.states[i]),
                           (300.0, 600.0))  # fmt: skip
    ends = [first.ends[0], again.ends[0]]
    assert all(e.kind == "grazing in flight" for e in ends)
    assert 385.0 < ends[0].K2 < 388.0
    assert abs(ends[0].K2 - ends[1].K2) < 1e-3


def test_a_fold_is_where_the_branch_turns_and_the_trace_is_two():
    """The short branch below 450 N/m at 0.5 m folds: K2 has its maximum there, and the
    trace at the located fold is +2 to 1e-6."""
    found = branches(THESIS_TWO_DOF, 0.5, (400.0, 460.0), 1, seeds=3)
    folds = [(b, f) for b in found for f in b.bifurcations if f.kind == "fold"]
    assert folds, [b.bifurcations for b in found]
    b, fold = folds[0]
    assert fold.K2 >= b.K2.max() - 1e-9
    i = int(np.argmax(b.K2))
    assert abs(_trace(b.K2[i], 0.5, b.states[i]) - 2.0) < 0.05  # the nearest point
    assert np.sum(b.K2 < fold.K2 - 1.0) >= 2  # both halves come back down


def test_a_branch_that_grazes_at_its_fold_ends_there_once():
    """At h = 0.9 m a period-1 branch grazes in stance where it folds (3658.7 N/m): the walk
    ends there, every point once and the fold once (it had added one point 20,000 times)."""
    system = TwoDOF(K2=3658.6989174978635)
    orbit = periodic_orbit(system, 0.9, 1, [-0.000835877, 0.0, -4.337459, -1.0])
    b = continue_orbit(system, 0.9, orbit, K2=(3600.0, 3700.0))
    assert len(b.K2) < 200
    assert not np.any(np.all(np.diff(b.states, axis=0) == 0.0, axis=1))
    assert [e.kind for e in b.ends] == ["grazing in stance", "grazing in stance"]
    folds = [x.K2 for x in b.bifurcations if x.kind == "fold"]
    assert len(folds) == 1 and abs(folds[0] - 3658.699) < 1e-3


def test_two_period_one_branches_coexist_at_one_metre():
    """At h = 1.0 m, around 1500 N/m, the elliptic branch and a mostly flip-unstable one
    coexist: different orbits at the same stiffness."""
    found = branches(THESIS_TWO_DOF, 1.0, (1450.0, 1550.0), 1, seeds=2)
    assert len(found) >= 2
    shares = sorted(np.mean([s == "elliptic" for s in b.stability]) for b in found)
    assert shares[0] < 0.5 and shares[-1] == 1.0


def test_branch_json_has_the_command_lines_fields(flip_branch):
    """to_json gives period, K2, trace, stability, ends and bifurcations as plain values."""
    out = flip_branch.to_json()
    assert set(out) >= {"period", "h", "K2", "trace", "stability", "ends", "bifurcations"}
    assert out["h"] == flip_branch.h and out["bifurcations"][0]["kind"] == "flip"
    assert all(set(e) == {"K2", "kind"} for e in out["ends"] + out["bifurcations"])
    assert [e["K2"] for e in out["ends"]] == [e.K2 for e in flip_branch.ends]
    assert len(out["K2"]) == len(out["trace"]) == len(out["stability"])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"h": -1.0}, "h must be > 0"),
        ({"K2": (500.0, 400.0)}, "K2 must have low < high"),
        ({"K2": "wide"}, r"^K2 must be a pair \(low, high\) in N/m, got 'wide'$"),
        ({"K2": (0.0, 500.0)}, r"^K2\[0\] must be > 0 \(allowed range \(0, inf\)\), got 0.0$"),
        ({"period": 0}, "period must be an integer in 1..6"),
        ({"period": 2.0}, "period must be an integer in 1..6"),
        ({"period": 7}, r"^period must be an integer in 1\.\.6, got 7$"),
        (
            {"system": TwoDOF(K2=500.0, C2=5.0)},
            r"^system must be an undamped TwoDOF \(periodic orbits need C2 = 0\)$",
        ),
    ],
)
def test_bad_input_names_the_parameter(kwargs, match):
    """Bad heights, intervals (with their unit; a low end of 0), periods and damped
    systems raise ValueError naming them."""
    args = {"system": THESIS_TWO_DOF, "h": 0.5, "K2": (400.0, 500.0), "period": 1}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        branches(args["system"], args["h"], args["K2"], args["period"], seeds=1)


def test_elliptic_cover_marks_only_stiffnesses_between_elliptic_points():
    """The cover is True between consecutive elliptic points of a branch and False across
    a bifurcation or an unstable stretch."""
    from bouncing.orbits import Bifurcation, OrbitBranch
    from bouncing.orbits.branches import elliptic_cover

    k2 = np.array([100.0, 200.0, 300.0, 400.0, 500.0])
    stab = ("elliptic", "elliptic", "flip", "elliptic", "elliptic")
    b = OrbitBranch(1, 0.5, k2, np.zeros((5, 4)), np.ones(5), np.zeros((5, 2)), np.zeros(5),
                    stab, np.zeros(5), (), (Bifurcation(450.0, "flip"),))  # fmt: skip
    grid = np.array([150.0, 250.0, 350.0, 420.0, 480.0, 600.0])
    assert elliptic_cover([b], grid).tolist() == [True, False, False, False, False, False]


def test_bifurcation_figure_draws_every_branch(flip_branch):
    """The figure has one line per branch and stability, and marks the flip."""
    from bouncing.orbits.diagram import orbit_diagram
    from bouncing.plotting import bifurcation_figure

    diagram = orbit_diagram(np.arange(700.0, 900.1, 50.0), 0.5, 20)
    fig = bifurcation_figure(diagram, [flip_branch])
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "flip (trace -2)" in labels and "period 1: stable" in labels


def test_an_orbit_found_at_its_graze_is_a_branch_of_one_point():
    """Continued from its point nearest the 386.27 N/m graze at 0.5 m (within the 1 mm
    graze margin, so no step is taken either way), an orbit gives a branch of its own
    point with two graze ends, not an error."""
    (b,) = [b for b in branches(THESIS_TWO_DOF, 0.5, (300.0, 500.0), 1)
            if any(abs(e.K2 - 386.273) < 0.01 for e in b.ends)]  # fmt: skip
    i = int(np.argmin(np.abs(b.K2 - 386.273)))
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(b.K2[i]))
    orbit = periodic_orbit(system, 0.5, 1, b.states[i], max_steps=15)
    one = continue_orbit(system, 0.5, orbit, (350.0, 450.0))
    assert one.K2.size >= 1 and one.K2.min() <= b.K2[i] <= one.K2.max()
    assert [e.kind for e in one.ends] == ["grazing in flight"] * 2


def test_flip_seeds_try_both_sides_of_a_flip_and_find_the_doubled_orbit_past_it():
    """Beside the flip of the 0.5 m period-1 branch near 812 N/m, 0.5 N/m to either side,
    Newton starts from the period-1 orbit pushed +-0.02 along the eigenvector of the
    multiplier -1: before the flip it falls back on the period-1 orbit, past it it finds
    the period-2 orbit (its touchdowns 0.272 apart); the same with the parents searched
    for; a seed at the interval's end is inside it, one beyond it is not."""
    from bouncing.orbits.branches import _flip_seeds
    from bouncing.orbits.search import orbit_states

    t = TwoDOF(K2=800.0)
    one = branches(t, 0.5, (790.0, 830.0), 1)
    f = next(x.K2 for b in one for x in b.bifurcations if x.kind == "flip")
    assert 812.0 < f < 812.1
    seeds = list(_flip_seeds(t, 0.5, 2, 790.0, 830.0, one))
    assert [s.K2 for s, _ in seeds] == [f - 0.5, f - 0.5, f + 0.5, f + 0.5]
    gaps = [float(np.linalg.norm(np.diff(orbit_states(s, o), axis=0))) for s, o in seeds]
    assert max(gaps[:2]) < 1e-9 and gaps[2:] == pytest.approx([0.27243] * 2, rel=1e-5)
    assert all(o.touchdowns == 2 and o.stability == "elliptic" for _, o in seeds)
    np.testing.assert_allclose([seeds[2][1].x[0], seeds[2][1].v[0]],
                               [0.0143060118, -3.1469950164], atol=1e-8)  # fmt: skip
    searched = list(_flip_seeds(t, 0.5, 2, 790.0, 830.0, None))
    assert [(s.K2, o.x[0]) for s, o in searched] == [(s.K2, o.x[0]) for s, o in seeds]
    ends = list(_flip_seeds(t, 0.5, 2, f - 0.5, f + 0.5, one))
    assert [s.K2 for s, _ in ends] == [f - 0.5, f - 0.5, f + 0.5, f + 0.5]
    assert [s.K2 for s, _ in _flip_seeds(t, 0.5, 2, f - 0.4, 830.0, one)] == [f + 0.5] * 2
    assert [s.K2 for s, _ in _flip_seeds(t, 0.5, 2, 790.0, f + 0.4, one)] == [f - 0.5] * 2


def _fake_branch(k2, stability, bifurcations=()):
    """A branch of only the fields elliptic_cover reads."""
    from types import SimpleNamespace

    from bouncing.orbits._continuation import Bifurcation

    return SimpleNamespace(
        K2=np.asarray(k2, dtype=float),
        stability=tuple(stability),
        bifurcations=tuple(Bifurcation(k, "flip") for k in bifurcations),
    )


def test_elliptic_cover_spans_consecutive_elliptic_points_without_a_bifurcation_between():
    """Between two consecutive elliptic points the grid is covered, ends included; a
    bifurcation strictly between them uncovers that stretch, one at a point does not; the
    cover of two branches is their union, in either order along K2."""
    from bouncing.orbits import elliptic_cover

    grid = np.arange(0.0, 10.5, 1.0)
    a = _fake_branch([2.0, 4.0, 6.0, 8.0], ["elliptic", "elliptic", "flip", "elliptic"])
    assert np.flatnonzero(elliptic_cover([a], grid)).tolist() == [2, 3, 4]
    b = _fake_branch([9.0, 7.0], ["elliptic", "elliptic"])  # folded back: K2 decreasing
    assert np.flatnonzero(elliptic_cover([a, b], grid)).tolist() == [2, 3, 4, 7, 8, 9]
    cut = _fake_branch([2.0, 4.0, 6.0], ["elliptic"] * 3, bifurcations=[3.0])
    assert np.flatnonzero(elliptic_cover([cut], grid)).tolist() == [4, 5, 6]
    at = _fake_branch([2.0, 4.0, 6.0], ["elliptic"] * 3, bifurcations=[4.0, 2.0])
    assert np.flatnonzero(elliptic_cover([at], grid)).tolist() == [2, 3, 4, 5, 6]


def test_a_walk_round_a_closed_curve_of_orbits_goes_past_it():
    """At h = 1.35 m the period-1 branch through 414 N/m meets, at 398.824 N/m, a closed
    curve of period-1 orbits at one K2 (trace +2 along it). The walk goes round it once
    (it went round 70 times, 20000 points) and on below it, to the graze at 226.35 N/m
    past the tangent bifurcation at 252.749 N/m; the trace passes +2 across the curve
    (hyperbolic below, elliptic above), one tangent bifurcation there (the rounding round
    it gave a fold and three tangents); with the interval ending at 390 N/m it stops at
    that end."""
    s = TwoDOF(K2=414.0)
    orbit = periodic_orbit(s, 1.35, 1, [-5.3758e-4, 0.0, -5.30055, -3.24103])
    b = continue_orbit(s, 1.35, orbit, K2=(200.0, 430.0))
    assert [e.kind for e in b.ends] == ["grazing in flight", "end of the interval"]
    assert b.ends[0].K2 == pytest.approx(226.352, abs=1e-2)
    assert any(x.kind == "tangent" and abs(x.K2 - 252.749) < 1e-3 for x in b.bifurcations)
    at_curve = [x for x in b.bifurcations if abs(x.K2 - 398.824) < 0.1]
    assert [x.kind for x in at_curve] == ["tangent"]
    assert at_curve[0].K2 == pytest.approx(398.8239588, abs=1e-5)
    assert len(b.K2) < 300
    loop = np.abs(b.K2 - 398.823959) < 1e-3
    assert np.ptp(b.K2[loop]) < 1e-4 and np.ptp(b.states[loop, 0]) > 0.1  # x1 round it
    assert np.all(np.abs(b.trace[loop] - 2.0) < 1e-6)
    short = continue_orbit(s, 1.35, orbit, K2=(390.0, 430.0))
    assert [e.kind for e in short.ends] == ["end of the interval", "end of the interval"]


def test_a_walk_that_began_on_a_closed_curve_stops_when_it_is_back():
    """A walk started on the closed curve of period-1 orbits at 398.824 N/m, h = 1.35 m,
    has no side to go on to: it goes round once and ends "closed"."""
    s = TwoDOF(K2=398.8239588)
    orbit = periodic_orbit(s, 1.35, 1, [0.049063, 0.0, -4.806875, -6.947165])
    b = continue_orbit(s, 1.35, orbit, K2=(390.0, 430.0))
    assert "closed" in [e.kind for e in b.ends]
    assert len(b.K2) < 300
    assert b.bifurcations == ()  # trace +2 all round: no crossing to report


class _AtK2(NamedTuple):
    """A stand-in for a continuation point: the loop's helpers read only its K2."""

    k2: float


@pytest.mark.parametrize(
    "k2s, first",
    [
        ([398.8241, 398.824, 398.8239, 398.824], None),  # began on the curve
        ([400.0, 398.824, 398.8241, 398.824], 1),  # the only point off it is the first
        ([400.0, 399.0, 398.824, 398.8241, 398.824], 2),  # the last off it, an odd way back
        ([398.8252, 398.8245, 398.824], 1),  # 1.2e-3 off the last point: off the curve
        ([0.001, 0.0, 0.0], None),  # exactly END_TOL off: on it
    ],
)
def test_a_loop_starts_after_the_last_point_more_than_end_tol_from_the_last(k2s, first):
    """The closed curve the walk came back round starts after its last point more than
    END_TOL (1e-3 N/m) in K2 from the walk's last point (None: the walk began on it)."""
    from bouncing.orbits._walk import _loop_start

    assert _loop_start([_AtK2(k) for k in k2s]) == first


@pytest.mark.parametrize("n", [8, 16, 18])
def test_past_a_loop_newton_is_tried_at_half_and_two_n_per_m_from_spread_points(monkeypatch, n):
    """Past a closed curve at one K2 the walk tries 0.5 and then 2 N/m beyond it, on the side
    away from the point it arrived from (not the one before, which lay on the other side),
    from every (n // 8)-th of the curve's n points in order, and goes on from the first that
    lands; None if none does."""
    from bouncing.orbits import _walk

    tried = []

    def try_at(template, energy, k, good, k2):
        tried.append((good.k2, round(k2 - 398.824, 9)))
        return None

    monkeypatch.setattr(_walk, "try_at", try_at)
    loop = [398.824 - 1e-5 * i for i in range(n - 1)]  # round the curve, then back
    points = [_AtK2(k) for k in (398.0, 399.0, *loop, 398.824)]  # came down from 399 N/m
    assert _walk._past_loop(None, None, 1, points, 2) is None
    starts = [q.k2 for q in points[2 :: max(1, n // 8)]]
    assert tried == [(s, w) for s in starts for w in (-0.5, -2.0)]
    monkeypatch.setattr(_walk, "try_at", lambda *a: a[3] if a[4] < 398.0 else None)
    assert _walk._past_loop(None, None, 1, points, 2) == points[2]  # lands at 2 N/m on


class _OnBranch(NamedTuple):
    """A stand-in for a continuation point: K2 and the trace are what the loop reads."""

    k2: float
    trace: float


def test_the_bifurcations_at_a_closed_curve_are_one_where_the_trace_passes_two():
    """Bifurcations located on a closed curve of orbits at one K2, or between it and the
    points either side, are dropped; one stands at the curve's median K2 where the trace
    passes +2 across it: "tangent" if the branch goes on past it, "fold" if it comes back
    on its own side, none if the trace stays on one side; those elsewhere stay, in order.
    A curve the walk began on (its first point) stands for nothing."""
    from bouncing.orbits._continuation import Bifurcation
    from bouncing.orbits.branches import _through_loops

    def branch(after_k2, after_trace):
        ks = [396.0, 397.0, 398.0, 398.824, 398.82401, 398.82399, 398.824, after_k2, 401.0]
        trace = [2.2, 2.1, 2.05, 2.0, 2.0, 2.0, 2.0, after_trace, 1.9]
        return [_OnBranch(k, t) for k, t in zip(ks, trace, strict=True)]

    found = [(1, Bifurcation(396.5, "flip"), None), (4, Bifurcation(398.8241, "fold"), None),
             (6, Bifurcation(398.8239, "tangent"), None), (7, Bifurcation(399.0, "tangent"), None),
             (8, Bifurcation(400.5, "flip"), None)]  # fmt: skip
    out = _through_loops(branch(399.5, 1.95), [(3, 6)], found)
    assert out == [Bifurcation(396.5, "flip"), Bifurcation(398.824, "tangent"),
                   Bifurcation(400.5, "flip")]  # fmt: skip
    back = _through_loops(branch(398.0, 1.95), [(3, 6)], found)  # back below the curve
    assert [b.kind for b in back] == ["flip", "fold", "flip"]
    same = _through_loops(branch(399.5, 2.05), [(3, 6)], found)  # the trace stays above 2
    assert same == [Bifurcation(396.5, "flip"), Bifurcation(400.5, "flip")]
    began = _through_loops(branch(399.5, 1.95), [(0, 6)], found)
    assert began == [Bifurcation(400.5, "flip")]


@pytest.mark.parametrize("name, guess", [("x1", (np.nan, 0.0)), ("v1", (0.0, np.inf))])
def test_a_guess_that_is_not_finite_is_refused_by_its_coordinate(name, guess):
    """A guess (K2, (x1, v1)) with a coordinate that is not finite is refused with a
    ValueError naming that coordinate of the guesses."""
    with pytest.raises(ValueError, match=rf"^guesses {name} must be finite"):
        branches(TwoDOF(K2=1000.0), 0.5, (900.0, 1100.0), 1, seeds=0, guesses=[(1000.0, guess)])


def test_on_branch_takes_the_branchs_own_range_ends_included(flip_branch):
    """An orbit of the branch at either end of its K2 grid, or between two grid points,
    lies on it; the same orbit continued half a N/m past the grid's ends does not (the
    branch was not followed there)."""
    from bouncing.orbits.branches import _on_branch
    from bouncing.orbits.periodic import drop_energy
    from bouncing.orbits.search import orbit_states

    b = flip_branch
    assert (b.K2[0], b.K2[-1]) == (700.0, 900.0)

    def on(k2, period=1):
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k2))
        guess = b.states[int(np.argmin(np.abs(b.K2 - k2)))]
        orbit = periodic_orbit(system, 0.5, period, guess)
        return _on_branch(THESIS_TWO_DOF, drop_energy(system, 0.5), 1, b, float(k2),
                          orbit_states(system, orbit))  # fmt: skip

    assert on(700.0) and on(900.0) and on(0.5 * (b.K2[3] + b.K2[4]))
    assert not on(699.5) and not on(900.5)


def test_settle_goes_past_a_lost_point_or_bisects_to_the_branch_end():
    """From the period-1 point at 800 N/m, 0.5 m: where the branch goes on (810 N/m)
    settle returns the point there and True; past the low fold at 109.1668 N/m (from
    108 N/m towards 110) it bisects to the last point that exists, within END_TOL of the
    fold and below it, and False."""
    from bouncing.orbits._continuation import END_TOL, settle, solve_at
    from bouncing.orbits.periodic import drop_energy

    energy = drop_energy(THESIS_TWO_DOF, 0.5)
    good = solve_at(THESIS_TWO_DOF, energy, 1, _orbit(800.0, 0.5).x[:1].tolist()
                    + _orbit(800.0, 0.5).v[:1].tolist(), 800.0)  # fmt: skip
    past, resumed = settle(THESIS_TWO_DOF, energy, 1, good, 810.0)
    assert resumed and past.k2 == 810.0
    low = _orbit(108.0, 0.5)
    start = solve_at(THESIS_TWO_DOF, energy, 1, [low.x[0], low.v[0]], 108.0)
    last, resumed = settle(THESIS_TWO_DOF, energy, 1, start, 110.0)
    assert not resumed and 109.1668 - END_TOL < last.k2 < 109.1669


def test_gap_is_the_state_d_touchdowns_on_in_units_of_0_1_m_and_1_m_per_s():
    """On the period-2 orbit at 1000 N/m, 1 m, the gap one touchdown on is the second
    point less the first, x1 in units of 0.1 m and v1 of 1 m/s; two touchdowns on, 0."""
    from bouncing.orbits._continuation import gap, solve_at
    from bouncing.orbits.diagram import touchdown_sequence
    from bouncing.orbits.periodic import drop_energy
    from bouncing.orbits.search import island_orbit, orbit_states

    system = dataclasses.replace(THESIS_TWO_DOF, K2=1000.0)
    section = touchdown_sequence(system, 1.0, 300)[:, [0, 2]]
    orbit = island_orbit(system, 1.0, section, periods=(2,))  # the drop circles it
    states = orbit_states(system, orbit)
    p = solve_at(THESIS_TWO_DOF, drop_energy(system, 1.0), 2, states[0][[0, 2]], 1000.0)
    d = (states[1] - states[0])[[0, 2]]
    np.testing.assert_allclose(gap(THESIS_TWO_DOF, 1, p), [d[0] / 0.1, d[1]], atol=1e-9)
    assert np.max(np.abs(gap(THESIS_TWO_DOF, 2, p))) < 1e-9 < np.max(np.abs(d))


def test_flip_seeds_come_from_the_given_parents_with_20_newton_steps(flip_branch, newton_steps):
    """With an empty list of parents and no other seeds nothing is found; with the period-1
    branch as parent the period-2 branch born at its flip is found, Newton having 20 steps
    from each of the flip's four seeds (two sides, two amplitudes) and 15 from the grid's."""
    (flip,) = [b.K2 for b in flip_branch.bifurcations if b.kind == "flip"]
    assert branches(THESIS_TWO_DOF, 0.5, (790.0, 840.0), 2, seeds=0, parents=[]) == ()
    steps = newton_steps(B)
    doubled = branches(THESIS_TWO_DOF, 0.5, (790.0, 840.0), 2, seeds=1, parents=[flip_branch])
    assert any(abs(e.K2 - flip) < 1e-6 for b in doubled for e in b.ends if e.kind == "flip")
    assert steps[:4] == [20] * 4 and set(steps[4:]) == {15}  # two sides, two amplitudes


def test_branches_default_to_period_one_from_nine_seed_stiffnesses(monkeypatch):
    """Asked without a period, branches are of period 1; without a seed count, the seeds
    come from 9 stiffnesses across the interval (the drops' first touchdowns and the
    section grid at each)."""
    counts, seeds = [], B._seeds

    def counted(template, h, k, lo, hi, n_k2):
        counts.append(n_k2)
        return seeds(template, h, k, lo, hi, n_k2)

    monkeypatch.setattr(B, "_seeds", counted)
    found = branches(THESIS_TWO_DOF, 0.5, (700.0, 720.0))
    assert found and {b.period for b in found} == {1} and counts == [9]


def test_end_of_extrapolates_the_last_margin_to_zero_or_says_lost(monkeypatch):
    """With margins made by hand: none computable, or the nearest graze a whole margin
    away (1.0 included), is "lost" at the last point (of two or three); from margins 0.6
    then 0.4 over 100 -> 101 N/m the graze is extrapolated to 103 N/m, from the last
    point alone (or an equal or unknown margin before) it is the last point's K2, and a
    root over ten steps away (10.5) is not taken."""
    from bouncing.orbits import _continuation as C
    from bouncing.orbits.branches import BranchEnd

    def point(k2):
        return C.Point(np.array([0.0, -3.0, k2 / C.SCALE[2]]), None, None, np.zeros(4), 1.0, 0.0)

    def end(*values, at=(100.0, 101.0)):
        table = dict(zip(at, values, strict=False))

        def fake(template, k, p):
            m = table[p.k2]
            if m is None:
                raise ValueError("no margins")
            return {"grazing in flight": m, "grazing in stance": 5.0}

        monkeypatch.setattr(C, "margins", fake)
        pts = [point(k) for k in table]
        return C.end_of(THESIS_TWO_DOF, 1.0, 1, pts)

    assert end(0.6, None) == BranchEnd(101.0, "lost")
    assert end(0.6, 1.0) == BranchEnd(101.0, "lost") == end(0.6, 1.5)
    three = (99.0, 100.0, 101.0)  # "lost" at the last of three points, not the second
    assert end(0.7, 0.6, None, at=three) == BranchEnd(101.0, "lost") == end(0.7, 0.6, 1.0, at=three)
    assert end(0.6, 0.4).K2 == pytest.approx(103.0, abs=1e-9)
    assert end(0.6, 0.4).kind == "grazing in flight"
    assert end(0.4) == BranchEnd(100.0, "grazing in flight")
    assert end(0.4, 0.4).K2 == end(None, 0.4).K2 == 101.0
    assert end(0.4 + 0.4 / 10.5, 0.4).K2 == 101.0
    assert end(0.4 + 0.4 / 9.5, 0.4).K2 == pytest.approx(110.5, abs=1e-9)


def test_margins_far_from_a_graze_are_the_two_phases_durations():
    """At 800 N/m, 0.5 m the foot has no dip inside the flight and no rise inside the
    ground phase: each margin is the other phase's duration over GRAZE_TIME, so their
    sum is the orbit's period (to 1e-12 s)."""
    from bouncing.orbits._continuation import GRAZE_TIME, margins, solve_at
    from bouncing.orbits.periodic import drop_energy

    o = _orbit(800.0, 0.5)
    p = solve_at(THESIS_TWO_DOF, drop_energy(THESIS_TWO_DOF, 0.5), 1, [o.x[0], o.v[0]], 800.0)
    m = margins(THESIS_TWO_DOF, 1, p)
    assert sum(m.values()) * GRAZE_TIME == pytest.approx(o.period, abs=1e-12)
    assert min(m.values()) > 100.0  # over 0.1 s of each phase: no graze near


def test_solve_at_gives_newton_15_steps(newton_steps):
    """A branch point is solved by Newton with at most 15 steps."""
    from bouncing.orbits import _continuation as C
    from bouncing.orbits.periodic import drop_energy

    steps = newton_steps(C)
    o = _orbit(800.0, 0.5)
    p = C.solve_at(THESIS_TWO_DOF, drop_energy(THESIS_TWO_DOF, 0.5), 1, [o.x[0], o.v[0]], 800.0)
    assert steps == [15] and p.k2 == 800.0


def test_locate_refuses_coinciding_points_and_a_bracket_without_a_sign_change():
    """locate needs two distinct points with g of opposite signs (zero counts as a
    change): the same point twice, or g of one sign at both, is a ValueError saying so."""
    from bouncing.orbits._bifurcations import locate
    from bouncing.orbits._continuation import solve_at
    from bouncing.orbits.periodic import drop_energy

    energy = drop_energy(THESIS_TWO_DOF, 0.5)
    a, b = (solve_at(THESIS_TWO_DOF, energy, 1, [o.x[0], o.v[0]], k2)
            for k2, o in ((800.0, _orbit(800.0, 0.5)), (801.0, _orbit(801.0, 0.5))))  # fmt: skip
    with pytest.raises(ValueError, match="^the two points coincide$"):
        locate(THESIS_TWO_DOF, energy, 1, a, a, lambda p: p.k2 - 800.5)
    with pytest.raises(ValueError, match="^g has the same sign at both points$"):
        locate(THESIS_TWO_DOF, energy, 1, a, b, lambda p: p.k2 - 801.5)  # g's product 0.75
    changes = (lambda p: p.k2 - 800.5, lambda p: 0.6 * (p.k2 - 800.0), lambda p: p.k2 - 801.0)
    for g in changes:  # a change inside, a zero at either end
        at = locate(THESIS_TWO_DOF, energy, 1, a, b, g)
        assert abs(g(at)) < 1e-6


@pytest.mark.parametrize("offset", [3.3, -7.5])
def test_flip_at_collapse_widens_its_bracket_side_by_side_and_locates_the_flip(monkeypatch, offset):
    """With the half-period orbit's trace + 2 made by hand (0.1 cbrt(K2 - flip), its
    products under 1): Newton starts halfway between the point's touchdown and the one
    half a period on; the bracket's far end tries 0.5, 1, 2, 4, 8 N/m below then above
    the point, back at the point between tries, until the trace + 2 changes sign; brentq
    is asked for BIFURCATION_TOL / 10 and the flip is solved there, to that."""
    from bouncing.orbits import _continuation as C

    last_k2 = 2000.0
    flip = last_k2 + offset + 1 / 3
    calls = []

    class Mapped(NamedTuple):
        state: np.ndarray

    def solve_at(template, energy, k, w, k2):
        calls.append((k, tuple(w), k2))
        f = 0.1 * np.cbrt(k2 - flip)
        y = np.array([w[0], 0.0, w[1], 0.0])
        return C.Point(np.array([0.0, 0.0, k2 / C.SCALE[2]]), np.diag([f - 2.0, 0.0]), None, y,
                       1.0, 0.0)  # fmt: skip

    tolerances = []
    scipy_brentq = C.brentq

    def brentq(f, a, b, **kw):
        tolerances.append(kw["xtol"])
        return scipy_brentq(f, a, b, **kw)

    monkeypatch.setattr(C, "brentq", brentq)
    monkeypatch.setattr(C, "solve_at", solve_at)
    monkeypatch.setattr(C, "touchdown_map", lambda system, y: Mapped(y + [0.2, 9.0, 0.4, 9.0]))
    monkeypatch.setattr(C, "evaluate", lambda template, energy, k, z: (None, (k, z[2])))
    last = C.Point(np.array([0.0, 0.0, last_k2 / C.SCALE[2]]), None, None,
                   np.array([0.3, -1.0, 0.5, -2.0]), 1.0, 0.0)  # fmt: skip

    k, at = C.flip_at_collapse(THESIS_TWO_DOF, 1.0, 2, last)
    assert k == 2 and calls[0] == (1, (0.4, 0.7), last_k2)
    assert {c[0] for c in calls} == {1}
    tried = []
    for width in (0.5, 1.0, 2.0, 4.0, 8.0):
        for side in (-1.0, 1.0):
            tried += [last_k2 + side * width, last_k2]
            if (side * width - (flip - last_k2)) * offset > 0.0:  # past the flip
                break
        else:
            continue
        break
    assert [c[2] for c in calls[1 : len(tried)]] == tried[:-1]
    assert tolerances == [C.BIFURCATION_TOL / 10]
    assert abs(at * C.SCALE[2] - flip) <= C.BIFURCATION_TOL / 10
    assert calls[-1][2] / C.SCALE[2] == at


def test_on_branch_starts_newton_from_the_nearer_end_of_each_segment_holding_k2(monkeypatch):
    """With Newton made by hand, on a branch over 100, 110, 120, 130 N/m: at 103 N/m it
    starts from the 100 N/m point, at 107 from the 110 one, halfway (105) from the lower;
    at 110, held by two segments, it goes on to the second past a failed Newton; an orbit
    within 1e3 SAME (1e-3) of the one found lies on the branch, one 1.0005e-3 away not."""
    from types import SimpleNamespace

    from bouncing.orbits._continuation import SAME

    states = np.array([[i, 0.0, 10.0 * i, 0.0] for i in range(4)])
    branch = SimpleNamespace(K2=np.array([100.0, 110.0, 120.0, 130.0]), states=states)
    calls, failing = [], []

    def solve_at(template, energy, k, w, k2):
        calls.append(int(w[0]))  # the branch point Newton starts from
        if len(calls) in failing:
            raise ValueError("Newton did not converge")
        return SimpleNamespace(y=np.array([w[0], 0.0, w[1], 0.0]))

    monkeypatch.setattr(B, "solve_at", solve_at)

    def on(k2, state, fail=()):
        calls.clear()
        failing[:] = fail
        return B._on_branch(THESIS_TWO_DOF, 1.0, 1, branch, k2, np.array([state])), calls

    assert on(103.0, states[0]) == (True, [0])
    assert on(107.0, states[1]) == (True, [1])
    assert on(105.0, states[0]) == (True, [0])
    assert on(110.0, states[1], fail=[1]) == (True, [1, 1])
    shift = np.array([1e3 * SAME, 0.0, 0.0, 0.0])
    assert on(103.0, states[0] + 0.9995 * shift) == (True, [0])
    assert on(103.0, states[0] + 1.0005 * shift) == (False, [0])


def test_flip_seeds_perturb_along_the_flip_eigenvector_on_both_sides_of_every_flip(monkeypatch):
    """With Newton made by hand: each flip of each parent (a fold starts nothing) is tried
    0.5 N/m below and above it, from the parent's nearest point (a side outside the
    interval or a failed Newton skipped, the other side still tried); the period-k start
    is the half-period orbit +- 0.02 along the eigenvector of multiplier -1 (scaled to
    0.02 in units of 0.1 m and 1 m/s), a failed start skipped; without parents they are
    the branches of half the period."""
    from types import SimpleNamespace

    from bouncing.orbits._continuation import Bifurcation

    jw = np.array([[0.5, -1.5], [0.0, -1.0]])  # 0.5 along (1, 0), -1 along (1, 1)
    solves, starts = [], []

    def solve_at(template, energy, k, w, k2):
        solves.append((k, *w, k2))
        if len(solves) == 2:
            raise ValueError("Newton did not converge")
        return SimpleNamespace(jw=jw, y=np.array([w[0], 0.0, w[1], 0.0]))

    def periodic_orbit(system, h, k, y, max_steps):
        starts.append((system.K2, k, y[0], y[2]))
        if len(starts) == 1:
            raise ValueError("Newton did not converge")
        return len(starts)

    def parent(bifs, k2s):
        states = np.array([[0.1 * i, 0.0, -1.0 - i, 0.0] for i in range(len(k2s))])
        return SimpleNamespace(bifurcations=[Bifurcation(*b) for b in bifs],
                               K2=np.array(k2s), states=states)  # fmt: skip

    one = parent([(500.0, "fold"), (100.2, "flip"), (800.0, "flip")], [100.0, 500.0, 800.0])
    two = parent([(2000.0, "flip")], [1900.0, 2001.0])
    monkeypatch.setattr(B, "solve_at", solve_at)
    monkeypatch.setattr(B, "periodic_orbit", periodic_orbit)
    out = list(B._flip_seeds(THESIS_TWO_DOF, 0.5, 2, 100.0, 4000.0, [one, two]))
    assert solves == [(1, 0.0, -1.0, 100.7), (1, 0.2, -3.0, 799.5), (1, 0.2, -3.0, 800.5),
                      (1, 0.1, -2.0, 1999.5), (1, 0.1, -2.0, 2000.5)]  # fmt: skip
    e = 0.02 * np.array([1.0, 1.0]) / np.sqrt(101.0)
    solved = [s for i, s in enumerate(solves) if i != 1]
    for (_, x1, v1, k2), pair in zip(solved, np.reshape(starts, (4, 2, 4)), strict=True):
        assert {tuple(s) for s in pair} == {(k2, 2, x1 + d * e[0], v1 + d * e[1]) for d in (1, -1)}
    assert [system.K2 for system, _ in out] == [100.7, 800.5, 800.5, 1999.5, 1999.5, 2000.5, 2000.5]
    assert [orbit for _, orbit in out] == list(range(2, 9))

    periods = []
    monkeypatch.setattr(B, "branches", lambda template, h, K2, k: periods.append(k) or ())
    assert list(B._flip_seeds(THESIS_TWO_DOF, 0.5, 4, 100.0, 4000.0, None)) == []
    assert periods == [2]


def test_locate_bisects_until_the_bracket_is_a_tenth_of_bifurcation_tol(monkeypatch):
    """With the corrector made exact on the chord: from a bracket 0.95 x 2^10 times
    BIFURCATION_TOL / 10 in K2, locate halves it 10 times (not an 11th) and lands within
    that of the sign change."""
    from bouncing.orbits import _bifurcations as Bif
    from bouncing.orbits import _continuation as C

    def at(k2):
        return C.Point(np.array([0.0, -3.0, k2 / C.SCALE[2]]), None, None, None, 1.0, 0.0)

    monkeypatch.setattr(Bif, "correct", lambda template, energy, k, z, t, steps: (at(z[2] * 1e3),))
    tol = C.BIFURCATION_TOL / 10
    zero, evaluations = 2000.0 + 0.3 * 0.95 * 2**10 * tol, []

    def g(p):
        evaluations.append(p.k2)
        return p.k2 - zero

    found = Bif.locate(THESIS_TWO_DOF, 1.0, 1, at(2000.0), at(2000.0 + 0.95 * 2**10 * tol), g)
    assert len(evaluations) == 2 + 10
    assert abs(found.k2 - zero) <= tol


def test_try_at_keeps_the_orbit_found_only_within_close_of_the_start(monkeypatch):
    """With Newton made by hand: an orbit 0.0999 (scaled) from the start is the same
    branch's, one 0.1001 away is not (None), and a failed Newton is None."""
    from bouncing.orbits import _continuation as C

    good = C.Point(np.array([0.3, -3.0, 2.0]), None, None, np.array([0.03, 0.0, -3.0, 0.0]),
                   1.0, 0.0)  # fmt: skip

    def found_at(d):
        def solve_at(template, energy, k, w, k2):
            if d is None:
                raise np.linalg.LinAlgError("singular")
            return good._replace(z=good.z + [0.6 * d, 0.8 * d, 0.001])

        monkeypatch.setattr(C, "solve_at", solve_at)
        return C.try_at(THESIS_TWO_DOF, 1.0, 1, good, 2001.0)

    assert found_at(0.0999 * C.CLOSE / 0.1).z[0] == pytest.approx(0.3 + 0.6 * 0.0999)
    assert found_at(0.1001 * C.CLOSE / 0.1) is None
    assert found_at(None) is None


def test_seeds_are_four_first_touchdowns_then_the_section_grid_at_each_stiffness():
    """At each of n stiffnesses across the interval the starts are the drop's first four
    touchdowns, then the 3 x 3 section grid of the height's energy."""
    from bouncing.orbits.diagram import touchdown_sequence
    from bouncing.orbits.search import section_grid

    seeds = list(B._seeds(THESIS_TWO_DOF, 0.5, 1, 700.0, 720.0, 2))
    grid = section_grid(THESIS_TWO_DOF, 0.5)
    assert [s.K2 for s, _ in seeds] == [700.0] * 13 + [720.0] * 13
    for i, k2 in enumerate((700.0, 720.0)):
        drops = touchdown_sequence(dataclasses.replace(THESIS_TWO_DOF, K2=k2), 0.5, 4)
        ys = np.array([y for _, y in seeds[13 * i : 13 * (i + 1)]])
        assert np.array_equal(ys, np.concatenate([drops, grid]))


def test_a_period_six_search_is_allowed_and_a_repeating_orbit_starts_no_branch(monkeypatch):
    """Period 6 is the largest searched (with no seeds and no parents: nothing found); a
    period-4 orbit whose third touchdown is its first (a doubled period 2) starts no
    branch, one with four distinct touchdowns does."""
    assert branches(THESIS_TWO_DOF, 0.5, (700.0, 720.0), 6, seeds=0, parents=[]) == ()
    started = []
    monkeypatch.setattr(B, "_seeds", lambda template, h, k, lo, hi, n: [(THESIS_TWO_DOF, None)])
    monkeypatch.setattr(B, "periodic_orbit", lambda system, h, k, y, max_steps: "orbit")
    monkeypatch.setattr(B, "continue_orbit", lambda *args: started.append(args) or "branch")
    for third, found in ((0, ()), (2, ("branch",))):
        states = np.array([[0.1 * i, 0.0, -1.0 - i, 0.0] for i in (0, 1, third, 3)])
        monkeypatch.setattr(B, "orbit_states", lambda system, orbit, s=states: s)
        assert branches(THESIS_TWO_DOF, 0.5, (700.0, 720.0), 4, parents=[]) == found
    assert len(started) == 1


def _stand_in(z, trace=0.0):
    """A stand-in point of the continuation at the scaled unknowns ``z`` whose touchdown
    map has ``trace``."""
    from bouncing.orbits import _continuation as C

    return C.Point(np.asarray(z, dtype=float), np.diag([trace, 0.0]), np.zeros(2), None, 1.0, 0.0)


def _point(k2, trace=0.0, x=0.0):
    """A stand-in point at ``k2`` (and x1 = ``x`` in units of 0.1 m) with ``trace``."""
    return _stand_in(_z(k2, x=x), trace)


def test_bifurcations_between_locates_each_kind_where_its_function_changes_sign(monkeypatch):
    """With stand-in points and a stand-in locate (which, like the real one, refuses a
    bracket of one sign): a flip where trace + 2 changes sign or is zero at an end, a
    tangent where trace - 2 does without a fold, a fold where the tangent's K2 component
    changes sign (a product of -0 is none) whatever the trace, found on the tangent
    oriented along the bracket's first; a failed flip still lets the same bracket's
    tangent be found; the last and first points are not a bracket."""
    from bouncing.orbits import _bifurcations as Bif

    traces = [1.0, 3.0, 3.0, -3.0, -3.0, 2.0]
    points = [_point(1000.0 + i, trace) for i, trace in enumerate(traces)]
    # the branch's oriented tangents, and the ones the stand-in tangent() gives before
    # orientation: at point 2 the other way round (as past a branch point)
    tangents = [np.array(t, dtype=float) for t in ((1, 0, 1), (1, 0, 1), (1, 0, -0.5), (1, 0, -1),
                                      (1, 0, 0.0), (1, 0, 1))]  # fmt: skip
    raw = {2: -tangents[2]}
    brackets = []

    def index(p):
        return next(i for i, q in enumerate(points) if q is p)

    def tangent(p, previous=None):
        t = raw.get(index(p), tangents[index(p)])
        return -t if previous is not None and t @ previous < 0.0 else t

    def locate(template, energy, k, a, b, g):
        brackets.append((index(a), index(b), g(a), g(b)))
        if g(a) * g(b) > 0.0:
            raise ValueError("g has the same sign at both points")
        if (g(a), g(b)) == (5.0, -1.0):  # the flip between points 2 and 3
            raise ValueError("the corrector did not converge")
        return _point(0.5 * (a.k2 + b.k2))

    monkeypatch.setattr(Bif, "tangent", tangent)
    monkeypatch.setattr(Bif, "locate", locate)
    found = Bif.bifurcations_between(THESIS_TWO_DOF, 1.0, 1, points, tangents)
    assert [(i, b.kind, b.K2) for i, b, _ in found] == [
        (1, "tangent", 1000.5), (2, "fold", 1001.5), (3, "tangent", 1002.5),
        (5, "flip", 1004.5), (5, "tangent", 1004.5)]  # fmt: skip
    assert [at.k2 for _, _, at in found] == [b.K2 for _, b, _ in found]
    assert brackets == [(0, 1, -1.0, 1.0), (1, 2, 1.0, -0.5), (2, 3, 5.0, -1.0),
                        (2, 3, 1.0, -5.0), (4, 5, -1.0, 4.0), (4, 5, -5.0, 0.0)]  # fmt: skip


def test_locate_tries_the_quarters_where_the_midpoint_fails_and_keeps_a_point_a_bracket_away(
    monkeypatch,
):
    """With the corrector made by hand: failing at every midpoint, locate bisects on the
    quarters; landing exactly the bracket's length off the chord, the point is still
    taken (farther is another branch); a bracket already within the tolerance is not
    bisected, and of two ends as far from the sign change, the first is given."""
    from bouncing.orbits import _bifurcations as Bif
    from bouncing.orbits import _continuation as C

    length = 2.0**-10  # scaled: about 1 N/m, and exact in binary
    zero = 2000.0 + 0.3 * length * C.SCALE[2]

    def g(p):
        return p.k2 - zero

    calls = []

    def corrector(fail_midpoints=False, off=0.0):
        def correct(template, energy, k, z, t, steps):
            calls.append(z[2])
            if fail_midpoints and len(calls) % 2 == 1:  # each round's first try: its midpoint
                raise ValueError("the corrector did not converge")
            return (_point(z[2] * C.SCALE[2], x=off),)

        return correct

    a, b = _point(2000.0), _point(2000.0 + length * C.SCALE[2])
    assert np.linalg.norm(b.z - a.z) == length
    monkeypatch.setattr(Bif, "correct", corrector(fail_midpoints=True))
    found = Bif.locate(THESIS_TWO_DOF, 1.0, 1, a, b, g)
    assert abs(found.k2 - zero) <= C.BIFURCATION_TOL / 10
    assert calls[1] - a.z[2] == pytest.approx(0.25 * length, rel=1e-9)  # the first quarter
    monkeypatch.setattr(Bif, "correct", corrector(off=length))
    found = Bif.locate(THESIS_TWO_DOF, 1.0, 1, a, b, g)
    assert abs(found.k2 - zero) <= C.BIFURCATION_TOL / 10 and found.z[0] == length
    near = _point(2000.0 + 0.5 * C.BIFURCATION_TOL / 10)
    assert Bif.locate(THESIS_TWO_DOF, 1.0, 1, a, near, lambda p: p.k2 - near.k2 / 2 - 1000.0) is a


def test_the_tangent_is_turned_only_against_the_previous_one():
    """The unit tangent at a point whose residual's Jacobian rows are along x1 and v1 is
    along K2; a previous tangent at right angles to it leaves it, one against it turns it."""
    from bouncing.orbits import _continuation as C

    jw = np.eye(2) + np.diag(1.0 / C.SCALE[:2])
    p = C.Point(np.array([0.0, -3.0, 1.0]), jw, np.zeros(2), None, 1.0, 0.0)
    assert np.array_equal(C.tangent(p), [0.0, 0.0, 1.0])
    assert np.array_equal(C.tangent(p, np.array([1.0, 0.0, 0.0])), [0.0, 0.0, 1.0])
    assert np.array_equal(C.tangent(p, np.array([1.0, 0.0, -1e-300])), [0.0, 0.0, -1.0])


def _z(k2, x=0.0, v=-3.0):
    """The scaled unknowns of a stand-in point (x1 in units of 0.1 m, as SCALE has it)."""
    return np.array([x, v, k2 / 1000.0])


class _Walk:
    """A walk along a stand-in branch: the corrector gives the script's next point (or,
    for None, fails; for "follow", lands on the predictor) and records each predictor;
    the tangent is ``raw`` turned along the previous one; the ends' and gaps' functions
    are stand-ins that record their calls."""

    ENERGY = 123.0  # the energy passed through to the ends' functions

    def __init__(self, monkeypatch, script, *, raw=(0.0, 0.0, 1.0), steps=8, gaps=(),
                 half_gaps=(), flip=True, settled=None):  # fmt: skip
        from bouncing.orbits import _walk as W

        self.W, self.script, self.raw, self.steps = W, iter(script), np.array(raw), steps
        self.gaps = iter(gaps)
        self.half_gaps = itertools.chain(half_gaps, itertools.repeat((0, 0)))  # odd: unused
        self.flip, self.settled, self.past_at = flip, settled, []
        self.predictors, self.solved, self.settles, self.ends, self.gap_periods = [], [], [], [], []
        for name in ("correct", "tangent", "solve_at", "settle", "end_of", "gap", "half_gap",
                     "flip_at_collapse", "try_at"):  # fmt: skip
            monkeypatch.setattr(W, name, getattr(self, name))

    point = staticmethod(_stand_in)

    def run(self, start, direction=1.0, bounds=(0.0, np.inf), k=1):
        loops = []
        points, end = self.W._walk(None, self.ENERGY, k, self.point(start), direction, bounds,
                                   loops)  # fmt: skip
        return [p.k2 for p in points], end, loops, points

    def correct(self, template, energy, k, zp, t, most=None):
        self.predictors.append(zp.copy())
        z = next(self.script, "ran out")
        assert not isinstance(z, str) or z == "follow", "the walk went past the script"
        if z is None:
            raise ValueError("the corrector did not converge")
        return self.point(zp if isinstance(z, str) else z), self.steps

    def tangent(self, p, previous=None):
        return -self.raw if previous is not None and self.raw @ previous < 0.0 else self.raw

    def solve_at(self, template, energy, k, w, k2):
        self.solved.append(k2)
        return self.point([w[0] / 0.1, w[1], k2 / 1000.0])

    def settle(self, template, energy, k, good, bad):
        self.settles.append(bad)
        return (good, False) if self.settled is None else self.settled(good)

    def end_of(self, template, energy, k, points):
        from bouncing.orbits._continuation import BranchEnd

        self.ends.append(energy)
        return BranchEnd(points[-1].k2, "grazing in flight")

    def gap(self, template, d, p):
        self.gap_periods.append(d)
        return np.array(next(self.gaps), dtype=float)

    def half_gap(self, template, k, p):
        return np.array(next(self.half_gaps), dtype=float)

    def flip_at_collapse(self, template, energy, k, last):
        return self.point(last.z + [0.0, 0.0, 0.001]) if self.flip else None

    def try_at(self, template, energy, k, good, k2):
        self.past_at.append(len(self.predictors))  # the next predictor is the past point's
        return self.point([good.z[0], good.z[1], k2 / 1000.0])


def test_a_walk_that_never_ends_stops_as_lost_after_20000_steps(monkeypatch):
    """With the corrector landing on every predictor and the branch never coming back,
    the walk takes 20000 steps (20001 points) and ends "lost" at its last point."""
    from bouncing.orbits._continuation import BranchEnd

    walk = _Walk(monkeypatch, itertools.repeat("follow"))
    monkeypatch.setattr(walk.W, "_returned", lambda points, ds: False)
    k2s, end, loops, _ = walk.run(_z(1000.0))
    assert len(k2s) == 20001 and end == BranchEnd(k2s[-1], "lost") and loops == []


def test_a_walk_ends_at_the_interval_which_includes_its_ends(monkeypatch):
    """A point exactly at an end of the interval is inside it; the walk past an end adds
    the orbit at that end, unless its last point is there or within 1e-9 N/m of it."""
    from bouncing.orbits._continuation import BranchEnd

    up = _Walk(monkeypatch, [_z(1005.0), _z(1010.0), _z(1015.0)])
    k2s, end, _, _ = up.run(_z(1000.0), +1.0, (1000.0, 1010.0))
    assert k2s[2:] == [1010.0] and end == BranchEnd(1010.0, "end of the interval")
    assert up.solved == []
    down = _Walk(monkeypatch, [_z(1005.0), _z(1000.0), _z(995.0)])
    k2s, end, _, _ = down.run(_z(1010.0), -1.0, (1000.0, 1010.0))
    assert k2s[2:] == [1000.0] and end == BranchEnd(1000.0, "end of the interval")
    assert down.solved == [] and down.predictors[0][2] < 1.01  # turned downwards
    past = _Walk(monkeypatch, [_z(1005.0), _z(1010.0), _z(1015.0)])
    k2s, end, _, points = past.run(_z(1000.0), +1.0, (1000.0, 1010.5))
    assert k2s[2:] == [1010.0, 1010.5] and end == BranchEnd(1010.5, "end of the interval")
    assert past.solved == [1010.5] and np.array_equal(points[-1].z[:2], points[-2].z[:2])
    near = _Walk(monkeypatch, [_z(0.0), _z(5.0)])
    k2s, end, _, _ = near.run(_z(-5.0), +1.0, (-10.0, 1e-9))
    assert k2s == [-5.0, 0.0] and end == BranchEnd(1e-9, "end of the interval")
    assert near.solved == []


def test_a_walk_starts_along_its_direction_and_a_tangent_across_k2_is_kept(monkeypatch):
    """The start's tangent is turned when its K2 part is against the direction; one with
    no K2 part at all is kept either way."""
    walk = _Walk(monkeypatch, [_z(1000.0, x=0.005), _z(1010.0, x=0.005)], raw=(1.0, 0.0, 0.0))
    walk.run(_z(1000.0), +1.0, (0.0, 1005.0))
    assert walk.predictors[0][0] == pytest.approx(0.005)  # along +x1, not turned
    walk = _Walk(monkeypatch, [_z(995.0), _z(985.0)], raw=(0.0, 0.0, 1.0))
    walk.run(_z(1000.0), -1.0, (990.0, 1500.0))
    assert walk.predictors[0][2] == pytest.approx(0.995)


def test_a_corrector_landing_three_steps_away_is_kept_and_farther_is_another_branch(monkeypatch):
    """A corrected point exactly 3 steps from the last is taken; one 3.5 steps away is
    another branch's: the step is halved and the corrector tried again."""
    from bouncing.orbits._continuation import DS_FIRST

    three, more = 3.0 * DS_FIRST, 3.5 * DS_FIRST
    assert np.linalg.norm([three, 0.0, 0.0]) == three
    walk = _Walk(monkeypatch, [_z(1000.0, x=three), _z(1010.0, x=three)])
    k2s, _, _, points = walk.run(_z(1000.0), +1.0, (0.0, 1005.0))
    assert points[1].z[0] == three and len(walk.predictors) == 2
    walk = _Walk(monkeypatch, [_z(1000.0, x=more), _z(1002.5), _z(1007.0)])
    k2s, _, _, points = walk.run(_z(1000.0), +1.0, (0.0, 1005.0))
    assert k2s[1] == pytest.approx(1002.5) and points[1].z[0] == 0.0
    assert walk.predictors[1][2] - 1.0 == pytest.approx(0.5 * DS_FIRST)  # halved


def test_a_walk_whose_corrector_fails_halves_its_step_then_settles_four_steps_on(monkeypatch):
    """Failing, the step halves while it moves K2 by WALK_MIN or more (equal included), then
    the end is settled 4 steps on in K2; a settled end that is the last point is not added
    again and the end is the last point's (with the walk's energy), one past it is added,
    and where the branch goes on the walk resumes from the first step."""
    from bouncing.orbits._continuation import DS_FIRST, WALK_MIN, BranchEnd

    walk = _Walk(monkeypatch, [None] * 7)
    k2s, end, _, _ = walk.run(_z(1000.0))
    assert k2s == [1000.0] and end == BranchEnd(1000.0, "grazing in flight")
    assert walk.settles == [1000.0 + 4 * DS_FIRST / 2**7 * 1000.0] and walk.ends == [123.0]
    assert (DS_FIRST / 2 * 0.02) * 1000.0 == WALK_MIN  # at the limit after one halving
    walk = _Walk(monkeypatch, [None] * 2, raw=(1.0, 0.0, 0.02))
    walk.run(_z(1000.0))
    assert walk.settles == [pytest.approx(1000.0 + 4 * DS_FIRST / 4 * 0.02 * 1000.0)]
    on = _Walk(monkeypatch, [None] * 7, settled=lambda good: (_Walk.point(_z(1000.1)), False))
    k2s, end, _, _ = on.run(_z(1000.0))
    assert k2s == [1000.0, pytest.approx(1000.1)] and end.K2 == pytest.approx(1000.1)
    resumed = _Walk(monkeypatch, [None] * 7 + [_z(1012.0)],
                    settled=lambda good: (_Walk.point(_z(1010.0)), True))  # fmt: skip
    k2s, end, _, _ = resumed.run(_z(1000.0), +1.0, (0.0, 1011.0))
    assert k2s == pytest.approx([1000.0, 1010.0, 1011.0]) and end.kind == "end of the interval"
    assert resumed.predictors[-1][2] == pytest.approx(1.01 + DS_FIRST)


def test_an_even_walk_ends_at_the_flip_where_its_half_gap_turns_back(monkeypatch):
    """Period 2: the half-period gap at right angles to the one before goes on, against it
    ends the walk at the flip found from the last point, or "lost" where none is found."""
    from bouncing.orbits._continuation import BranchEnd

    half_gaps = [(1, 0), (0, 1), (-1, -1)]
    walk = _Walk(monkeypatch, [_z(1005.0), _z(1010.0)], half_gaps=half_gaps)
    k2s, end, _, _ = walk.run(_z(1000.0), k=2)
    assert k2s == pytest.approx([1000.0, 1005.0, 1006.0]) and end.kind == "flip"
    assert end.K2 == pytest.approx(1006.0)
    walk = _Walk(monkeypatch, [_z(1005.0), _z(1010.0)], half_gaps=half_gaps, flip=False)
    k2s, end, _, _ = walk.run(_z(1000.0), k=2)
    assert k2s == pytest.approx([1000.0, 1005.0]) and end == BranchEnd(k2s[-1], "lost")


def test_a_walk_ends_where_its_gap_to_a_tripled_lower_period_turns_back_or_vanishes(monkeypatch):
    """Period 3 watches its gap to period 1: at right angles, half along and exactly SAME
    long it goes on; against the one before it ends at the last point, "lower period".
    Period 4 watches period 1 only (period 2, doubled, is the flip's)."""
    from bouncing.orbits._continuation import SAME, BranchEnd

    gaps = [(1, 0), (0, 1), (0.2, 0.5), (SAME, 0), (-1, 0)]
    walk = _Walk(monkeypatch, [_z(1005.0), _z(1010.0), _z(1015.0), _z(1020.0)], gaps=gaps)
    k2s, end, _, _ = walk.run(_z(1000.0), k=3)
    assert len(k2s) == 4 and end == BranchEnd(k2s[-1], "lower period")
    assert walk.gap_periods == [1] * 5
    walk = _Walk(monkeypatch, [_z(1005.0), _z(1010.0)], gaps=itertools.repeat((1, 0)),
                 half_gaps=[(1, 0), (1, 0)])  # fmt: skip
    walk.run(_z(1000.0), +1.0, (0.0, 1007.0), k=4)
    assert walk.gap_periods == [1, 1]


def _loop(k2, n=8, r=0.01):
    """n steps round a closed curve of orbits at one K2, back to where they began."""
    angles = 2.0 * np.pi * (np.arange(n + 1) % n) / n
    return [_z(k2, x=r * np.cos(a), v=-3.0 + r * np.sin(a)) for a in angles]


def test_a_walk_goes_past_two_closed_curves_and_stops_at_the_third(monkeypatch):
    """Round a closed curve at one K2 back to its first point, the walk records it and goes
    on past it (the next step along the branch, away from where it came) twice; the
    third time it stops, "closed". A walk that began on the curve stops once round."""
    from bouncing.orbits._continuation import BranchEnd

    script = [_z(995.0), *_loop(1000.0), _z(1005.0), *_loop(1010.0), _z(1015.0), *_loop(1020.0)]
    walk = _Walk(monkeypatch, script, raw=np.array([0.0, -1.0, -1.0]) / np.sqrt(2.0))
    k2s, end, loops, points = walk.run(_z(990.0))
    assert loops == [(2, 10), (13, 21), (24, 32)] and end == BranchEnd(1020.0, "closed")
    assert [k2s[i] for i in (11, 22)] == [1000.5, 1010.5] and len(k2s) == 33
    for i, at in zip((11, 22), walk.past_at, strict=True):  # on past it, upwards
        assert walk.predictors[at][2] > points[i].z[2]
    walk = _Walk(monkeypatch, _loop(1000.0, n=4)[1:])
    k2s, end, loops, _ = walk.run(_loop(1000.0, n=4)[0])
    assert loops == [(0, 4)] and end == BranchEnd(1000.0, "closed") and walk.past_at == []


def test_the_corrector_stops_at_its_tolerance_scaled_by_the_state_and_its_step_limit(
    monkeypatch,
):
    """With the residual made by hand: Newton stops where |F| is at most 1e-11 times the
    scaled state's size (at least 1e-3), equality included, within ``most`` steps (a
    residual still too large at the last is a ValueError, as is a step that is not
    finite)."""
    from bouncing.orbits import _continuation as C

    def residuals(*fs, jw=None):
        calls, jw = iter(fs), 2.0 * np.eye(2) if jw is None else jw

        def evaluate(template, energy, k, z):
            f = np.array([next(calls), 0.0])
            return f, C.Point(z.copy(), jw, np.zeros(2), None, 1.0, 0.0)

        monkeypatch.setattr(C, "evaluate", evaluate)

    t = np.array([0.0, 0.0, 1.0])
    small, unit = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 1.0])  # |x1, v1| 0 and 0.1
    for z, tol in ((small, C.CORRECTOR_TOL * 1e-3), (unit, C.CORRECTOR_TOL * 0.1)):
        residuals(tol)
        assert C.correct(None, 1.0, 1, z, t)[1] == 1
        residuals(2.0 * tol, 0.0)
        assert C.correct(None, 1.0, 1, z, t)[1] == 2
    residuals(*[1.0] * 7, 0.0)
    assert C.correct(None, 1.0, 1, small, t, 8)[1] == 8
    residuals(*[1.0] * 8, 0.0)
    with pytest.raises(ValueError, match="^the corrector did not converge$"):
        C.correct(None, 1.0, 1, small, t, 8)
    residuals(1.0, 0.0, jw=np.full((2, 2), np.inf))
    with pytest.raises(ValueError, match="^the corrector did not converge$"):
        C.correct(None, 1.0, 1, small, t, 8)


def test_a_point_carries_its_orbits_period_and_lowest_foot_and_k2_must_be_positive():
    """evaluate's point has the period and lowest foot of residual's orbit; residual refuses
    a non-positive K2 by name."""
    from bouncing.orbits import _continuation as C
    from bouncing.orbits.periodic import drop_energy

    o = _orbit(800.0, 0.5)
    energy = drop_energy(THESIS_TWO_DOF, 0.5)
    z = np.array([o.x[0], o.v[0], 800.0]) / C.SCALE
    _, p = C.evaluate(THESIS_TWO_DOF, energy, 1, z)
    _, _, _, period, lowest = C.residual(THESIS_TWO_DOF, energy, 1, z[:2] * C.SCALE[:2], 800.0)
    assert (p.period, p.lowest) == (period, lowest) and period == pytest.approx(o.period)
    with pytest.raises(
        ValueError, match=r"^K2 must be > 0 \(allowed range \(0, inf\)\), got -5.0$"
    ):
        C.residual(THESIS_TWO_DOF, energy, 1, z[:2] * C.SCALE[:2], -5.0)


def test_a_walk_is_back_only_within_less_than_half_a_step_of_a_point_four_or_more_back():
    """_returned: the last point exactly half a step from a point passed is not back, just
    inside it is; the last four points before it do not count, nor does a walk of four."""
    from bouncing.orbits._walk import _returned

    ds = 0.005
    far = [_Walk.point(_z(1000.0 + 10.0 * i)) for i in range(1, 4)]
    for x, back in ((0.5 * ds, False), (0.4999 * ds, True)):
        assert _returned([_Walk.point(_z(1000.0)), *far, _Walk.point(_z(1000.0, x=x))], ds) is back
    assert not _returned([*far, _Walk.point(_z(1000.0)), _Walk.point(_z(1000.0))], ds)
    assert not _returned([_Walk.point(_z(1000.0)), *far[:2], _Walk.point(_z(1000.0))], ds)


def test_a_closed_curves_bifurcation_reads_the_points_next_to_it_and_keeps_the_order_found():
    """The curve's K2 is the median of its own points; the trace is read on the points just
    before and just after it (a product of exactly 0, or two sides below +2, is no
    crossing; the branch coming back exactly at the curve's K2 is no fold); one at the
    branch's last point is read too; a bifurcation located into the curve's first point
    is dropped; a curve the walk began on is passed over to the next; two bifurcations of
    one step keep the order they were found in."""
    from bouncing.orbits._continuation import Bifurcation
    from bouncing.orbits.branches import _through_loops

    ks = [395.0, 396.0, 397.0, 398.0, 398.824, 398.82401, 398.82402, 398.824]
    here = float(np.median(ks[4:]))

    def branch(before_trace=2.1, after_trace=1.95, after_k2=399.5):
        trace = [2.3, 2.2, 1.9, before_trace, 2.0, 2.0, 2.0, 2.0, after_trace]
        return [_OnBranch(k, t) for k, t in zip([*ks, after_k2], trace, strict=True)]

    found = [(2, Bifurcation(396.9, "flip"), None), (2, Bifurcation(396.6, "tangent"), None),
             (4, Bifurcation(398.8, "fold"), None)]  # fmt: skip
    loops = [(0, 0), (4, 7)]
    assert here == 398.824005
    kept = [Bifurcation(396.9, "flip"), Bifurcation(396.6, "tangent")]
    assert _through_loops(branch(), loops, found) == [*kept, Bifurcation(here, "tangent")]
    assert _through_loops(branch(before_trace=1.95, after_trace=1.9), loops, found)[2:] == []
    assert _through_loops(branch(after_trace=2.0), loops, found)[2:] == []
    assert _through_loops(branch(after_k2=here), loops, found)[2:] == [Bifurcation(here, "tangent")]


def test_a_branch_carries_each_points_period_multipliers_and_lowest_foot(flip_branch):
    """At each point of the branch: the period and lowest foot of its orbit, and the two
    multipliers, a reciprocal pair whose sum is the trace (checked against the orbit
    found afresh at the start, 800 N/m)."""
    b = flip_branch
    n = b.K2.size
    assert b.periods.shape == b.lowest.shape == (n,) and b.multipliers.shape == (n, 2)
    assert np.allclose(np.prod(b.multipliers, axis=1), 1.0, atol=1e-6)
    assert np.allclose(b.multipliers.sum(axis=1).real, b.trace)
    i = int(np.argmin(np.abs(b.K2 - 800.0)))
    o = _orbit(float(b.K2[i]), 0.5)
    assert b.periods[i] == pytest.approx(o.period, rel=1e-9)
    assert b.lowest[i] == pytest.approx(o.lowest, abs=1e-9)
    assert np.sort_complex(b.multipliers[i]) == pytest.approx(np.sort_complex(o.multipliers))


class _Branch:
    """continue_orbit on stand-in walks: each way's points (a list of z), ends and loops;
    records the chords the tangents were taken along, the tangents and found bifurcations
    handed on, the loops, and what _assemble was given."""

    def __init__(self, monkeypatch, down, up, ends=None, loops=((), ()), found=()):
        from bouncing.orbits._continuation import BranchEnd

        ends = ((1000.0, "lost"), (1000.0, "lost")) if ends is None else ends
        ways = zip((-1.0, +1.0), (down, up), ends, loops, strict=True)
        self.walks = {d: ([_Walk.point(z) for z in zs], BranchEnd(*e), loop)
                      for d, zs, e, loop in ways}  # fmt: skip
        self.walks[+1.0][0][0] = self.walks[-1.0][0][0]  # both ways start at one point
        self.found, self.record = list(found), {"chords": []}
        monkeypatch.setattr(B, "evaluate", lambda *a: (None, self.walks[-1.0][0][0]))
        monkeypatch.setattr(B, "walk", self.walk)
        monkeypatch.setattr(B, "tangent", self.tangent)
        monkeypatch.setattr(B, "bifurcations_between", self.between)
        monkeypatch.setattr(B, "_through_loops", self.through)
        monkeypatch.setattr(B, "_assemble", lambda *args: args)

    def tangent(self, p, chord):
        self.record["chords"].append(chord)
        return np.array([0.0, 0.0, 1.0])

    def walk(self, template, energy, k, start, direction, bounds):
        return self.walks[math.copysign(1.0, direction)]

    def between(self, template, energy, k, points, tangents):
        self.record["tangents"] = [np.array(t) for t in tangents]
        return [(1, b, None) for b in self.found]

    def through(self, points, loops, found):
        self.record["loops"] = loops
        return [b for _, b, _ in found]

    def run(self, k=1):
        import types

        orbit = types.SimpleNamespace(touchdowns=k, x=[0.0], v=[-3.0])
        system = dataclasses.replace(THESIS_TWO_DOF, K2=1000.0)
        return continue_orbit(system, 0.5, orbit, (900.0, 1100.0))


def test_a_branch_joins_its_two_walks_and_takes_its_end_tangents_along_its_end_steps(
    monkeypatch,
):
    """The points run from the downward walk's last to the upward walk's last, the start
    once; each loop is mapped to that order; the tangents are taken along the step to
    the next point, and at the two ends along the end steps themselves (unit), unless an
    end step is of length 0; the orbit's period and the template at the interval's low
    end go to the branch."""
    from bouncing.orbits._continuation import SCALE

    down = [_z(1000.0), _z(998.0, x=0.001), _z(995.0, x=0.003)]
    up = [None, _z(1002.0, v=-2.999), _z(1005.0, v=-2.997), _z(1009.0, v=-2.99)]
    branch = _Branch(monkeypatch, down, up, loops=(((1, 2),), ((1, 3),)))
    template, h, k, points, ends, bifs = branch.run(k=2)
    assert [p.k2 for p in points] == pytest.approx([995.0, 998.0, 1000.0, 1002.0, 1005.0, 1009.0])
    assert template.K2 == 900.0 and (h, k) == (0.5, 2) and bifs == []
    assert branch.record["loops"] == [(0, 1), (3, 5)]
    zs = [p.z for p in points]
    steps = [b - a for a, b in zip(zs[:-1], zs[1:], strict=True)]
    assert all(np.array_equal(c, s) for c, s in zip(branch.record["chords"], steps + steps[-1:],
                                                     strict=True))  # fmt: skip
    tangents = branch.record["tangents"]
    assert np.allclose(tangents[0], steps[0] / np.linalg.norm(steps[0]))
    assert np.allclose(tangents[-1], steps[-1] / np.linalg.norm(steps[-1]))
    assert all(np.array_equal(t, [0.0, 0.0, 1.0]) for t in tangents[1:-1])
    assert SCALE[2] == 1000.0
    still = _Branch(monkeypatch, down, [None, _z(1002.0), _z(1002.0)])
    still.run()
    assert np.array_equal(still.record["tangents"][-1], [0.0, 0.0, 1.0])  # a step of length 0


def test_a_branch_alone_at_its_start_and_its_filters_at_their_tolerances(monkeypatch):
    """No step either way: the branch is its start alone, with the template and period.
    A tangent bifurcation exactly END_TOL from a flip end is that end's (dropped); two
    of a kind exactly BIFURCATION_TOL apart are one."""
    from bouncing.orbits._continuation import BIFURCATION_TOL, END_TOL, Bifurcation

    alone = _Branch(monkeypatch, [_z(1000.0)], [None])
    template, h, k, points, ends, bifs = alone.run(k=3)
    assert template.K2 == 900.0 and k == 3 and len(points) == 1 and bifs == []
    assert END_TOL - 0.0 == END_TOL and BIFURCATION_TOL - 0.0 == BIFURCATION_TOL
    found = [Bifurcation(END_TOL, "tangent"), Bifurcation(0.5, "fold"),
             Bifurcation(0.5 + 2 * BIFURCATION_TOL, "fold"), Bifurcation(0.0, "flip"),
             Bifurcation(BIFURCATION_TOL, "flip")]  # fmt: skip
    branch = _Branch(monkeypatch, [_z(1000.0), _z(998.0)], [None, _z(1002.0)],
                     ends=((0.0, "flip"), (1002.0, "lost")), found=found)  # fmt: skip
    *_, bifs = branch.run()
    assert bifs == found[1:4]
