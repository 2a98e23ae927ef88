"""Flip and fold curves over (K2, h): bouncing.orbits.curves against the one-parameter branches."""

import dataclasses
import re

import numpy as np
import pytest
from conftest import time_limit

from bouncing import OneDOF, TwoDOF
from bouncing.models import THESIS_TWO_DOF
from bouncing.orbits import (
    bifurcation_curve,
    continue_orbit,
    crossings,
    periodic_orbit,
)
from bouncing.orbits import curves as C

# a flip of the period-1 branch at h = 0.5 m (the orbits page's 2109 N/m)
H, NEAR = 0.5, 2105.0
BOX = ((2000.0, 2300.0), (0.47, 0.53))


def _branch_flips(h, k2, guess, width=15.0):
    """The flips that one-parameter continuation locates near ``k2`` at height ``h``."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
    orbit = periodic_orbit(system, h, 1, [guess[0], 0.0, guess[1], -1.0])
    b = continue_orbit(system, h, orbit, K2=(k2 - width, k2 + width))
    return [x.K2 for x in b.bifurcations if x.kind == "flip"], b


@pytest.fixture(scope="module")
def flip():
    flips, branch = _branch_flips(H, NEAR, (0.03, -3.1))
    assert len(flips) == 1
    i = int(np.argmin(np.abs(branch.K2 - flips[0])))
    return flips[0], branch.states[i]


@pytest.fixture(scope="module")
def curve(flip):
    k2, state = flip
    return bifurcation_curve(THESIS_TWO_DOF, "flip", k2 + 3.0, H, state, box=BOX)


def test_refine_lands_on_the_branch_flip(flip):
    """From a guess 3 N/m off, solved at the branch's height: the branch's flip to 1e-6 N/m."""
    k2, state = flip
    found, w = C.refine(THESIS_TWO_DOF, "flip", k2 + 3.0, H, state)
    assert abs(found - k2) < 1e-6
    assert w.shape == (2,) and np.allclose(w, state[[0, 2]], atol=1e-2)  # (x1, v1) near it


def test_every_point_of_the_curve_is_a_closed_orbit_with_trace_minus_two(curve):
    """At each point of the curve the orbit closes and the trace of its Jacobian is -2."""
    assert len(curve.K2) >= 5
    for k2, h, w in list(zip(curve.K2, curve.h, curve.states, strict=True))[
        :: max(1, len(curve.K2) // 6)
    ]:
        orbit = periodic_orbit(dataclasses.replace(THESIS_TWO_DOF, K2=float(k2)), float(h), 1,
                               [w[0], 0.0, w[1], -1.0])  # fmt: skip
        assert np.allclose([orbit.x[0], orbit.v[0]], w, atol=1e-7)
        assert abs(float(np.sum(orbit.multipliers).real) + 2.0) < 1e-5


def test_the_curve_reaches_the_box_and_moves_in_both_parameters(curve):
    """Followed both ways from h = 0.5 m, the curve spans the box's heights, K2 changing with h."""
    assert curve.ends == ("edge of the box", "edge of the box")
    assert curve.h.min() < 0.475 and curve.h.max() > 0.525
    assert np.ptp(curve.K2) > 1.0


def test_a_crossing_at_another_height_is_where_the_branch_there_flips(curve):
    """Where the curve crosses h = 0.52 m, continuation in K2 there finds a flip, to 1e-6 N/m."""
    ((k2, w),) = crossings(THESIS_TWO_DOF, curve, 0.52)
    flips, _ = _branch_flips(0.52, round(k2), w)
    assert min(abs(np.array(flips) - k2)) < 1e-6


def test_a_fold_curve_has_trace_plus_two():
    """The fold of the short branch at 109 N/m (h = 0.5 m), followed over h: trace +2 on it."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=105.0)
    branch = continue_orbit(system, H, periodic_orbit(system, H, 1), K2=(100.0, 115.0))
    folds = [x.K2 for x in branch.bifurcations if x.kind == "fold"]
    assert len(folds) == 1
    state = branch.states[int(np.argmin(np.abs(branch.K2 - folds[0])))]
    assert abs(C.refine(THESIS_TWO_DOF, "fold", folds[0], H, state)[0] - folds[0]) < 1e-6
    fold = bifurcation_curve(THESIS_TWO_DOF, "fold", folds[0], H, state,
                             box=((100.0, 115.0), (0.49, 0.51)))  # fmt: skip
    assert fold.h.min() < 0.495 and fold.h.max() > 0.505
    for k2, h, w in zip(fold.K2[::4], fold.h[::4], fold.states[::4], strict=True):
        orbit = periodic_orbit(dataclasses.replace(THESIS_TWO_DOF, K2=float(k2)), float(h), 1,
                               [w[0], 0.0, w[1], -1.0])  # fmt: skip
        assert abs(float(np.sum(orbit.multipliers).real) - 2.0) < 1e-4


def test_a_period_two_fold_curve_closes_after_two_touchdowns_with_trace_plus_two():
    """The fold of the period-2 branch born at the 812 N/m flip (h = 0.5 m), followed over h:
    each point is a period-2 orbit with trace +2, and the curve starts at the branch's fold."""
    from bouncing.orbits import branches

    system = dataclasses.replace(THESIS_TWO_DOF, K2=812.0)
    one = continue_orbit(system, H, periodic_orbit(system, H, 1), K2=(800.0, 830.0))
    (two,) = branches(THESIS_TWO_DOF, H, (800.0, 830.0), 2, seeds=0, parents=[one])
    folds = [x.K2 for x in two.bifurcations if x.kind == "fold"]
    assert len(folds) == 1 and abs(folds[0] - 826.301) < 1e-3
    state = two.states[int(np.argmin(np.abs(two.K2 - folds[0])))]
    fold = bifurcation_curve(THESIS_TWO_DOF, "fold", folds[0], H, state, period=2,
                             box=((800.0, 850.0), (0.49, 0.51)))  # fmt: skip
    assert fold.period == 2 and fold.h.min() < 0.495 and fold.h.max() > 0.505
    i = int(np.argmin(np.abs(fold.h - H)))
    assert abs(fold.K2[i] - folds[0]) < 0.5
    # Newton in w alone converges slowly where P^2 - I is singular: check the closing on
    # the general (uncompiled) touchdown map instead, and the trace the curve solved for
    from bouncing.orbits import touchdown_map
    from bouncing.orbits._continuation import residual
    from bouncing.orbits.periodic import drop_energy

    for k2, h, w in zip(fold.K2[::4], fold.h[::4], fold.states[::4], strict=True):
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k2))
        _, jw, y, _, _ = residual(system, drop_energy(system, float(h)), 2, w, k2)
        half = touchdown_map(system, y, compiled=False).state
        end = touchdown_map(system, half, compiled=False).state
        assert np.allclose(end, y, atol=1e-8) and not np.allclose(half, y, atol=1e-4)
        assert abs(np.trace(jw) - 2.0) < 1e-6


def test_a_curve_walks_up_to_its_grazes_and_stops_there():
    """The flip curve of period-2 orbits through 571.806 N/m at h = 1 m grazes at both ends:
    each walk comes up to its graze (in flight near 520 N/m, 0.895 m; in stance near
    630 N/m, 1.158 m) and stops at the first point within GRAZING (1 mm or 1 ms) of it,
    the point before it within 4 GRAZING: never on the far side, nor a long step short."""
    with time_limit(20):  # a walk whose steps never shrink would go on for ever (1 s here)
        curve = bifurcation_curve(THESIS_TWO_DOF, "flip", 571.8058869, 1.0,
                                  [0.03714932, -3.15273764], period=2)  # fmt: skip
    assert curve.ends == ("grazing in flight", "grazing in stance")
    assert curve.K2[0] == pytest.approx(520.03, abs=0.1) and curve.h[0] == pytest.approx(
        0.8948, abs=1e-3
    )
    assert curve.K2[-1] == pytest.approx(629.70, abs=0.1) and curve.h[-1] == pytest.approx(
        1.1584, abs=1e-3
    )

    def margin(i):
        k2, h, w = float(curve.K2[i]), float(curve.h[i]), curve.states[i]
        system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
        orbit = periodic_orbit(system, h, 2, [w[0], 0.0, w[1], -1.0])
        z = np.array([w[0], w[1], k2, h]) / C.SCALE
        return C._margin(system, 2, z, np.concatenate([orbit.x, orbit.v]))

    # its crossing of h = 1 m, refined as a period-2 flip: where it was started
    ((k2, w),) = crossings(THESIS_TWO_DOF, curve, 1.0)
    assert k2 == pytest.approx(571.8058869, abs=1e-6) and np.allclose(
        w, [0.03714932, -3.15273764], atol=1e-7
    )
    for end, inner, kind in ((0, 1, "grazing in flight"), (-1, -2, "grazing in stance")):
        (k_end, m_end), (k_in, m_in) = margin(end), margin(inner)
        assert k_end == k_in == kind
        assert 0.0 < m_end < C.GRAZING < m_in < 4.0 * C.GRAZING


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"kind": "graze"}, "kind must be one of"),
        ({"period": 0}, "period must be a positive integer"),
        ({"state": [np.nan, 1.0]}, "state (x1, v1) or a 4-state must be finite, got nan"),
        ({"state": [0.03, -3.1, 0.0]}, "state must be (x1, v1) or a 4-state"),
        ({"h": -0.5}, "h must be > 0 (allowed range (0, inf)), got -0.5"),
        ({"box": ((2300.0, 2000.0), (0.4, 0.6))}, "box[0] (K2) must have low < high"),
        ({"box": ((2000.0, 2300.0),)}, "box must be ((K2 low, K2 high), (h low, h high)), got"),
        ({"box": (5.0, (0.4, 0.6))}, "box[0] (K2) must be a pair (low, high) in N/m, got 5.0"),
        ({"box": ((-1.0, 2300.0), (0.4, 0.6))}, "box[0] (K2)[0] must be >= 0"),
        ({"box": ((2000.0, 2300.0), 0.5)}, "box[1] (h) must be a pair (low, high) in m, got 0.5"),
        ({"box": ((2000.0, 2300.0), (-0.1, 0.6))}, "box[1] (h)[0] must be >= 0"),
        ({"system": OneDOF(M=10.0, K=1000.0)}, "system must be a TwoDOF (got OneDOF)"),
        (
            {"system": TwoDOF(K2=2109.0, C2=5.0)},
            "system must be an undamped TwoDOF (periodic orbits need C2 = 0), got C2=5.0",
        ),
    ],
)
def test_bad_arguments_are_refused_by_name(kwargs, words):
    """A bad kind, period, state, height, box (its shape, each range's pair, order and
    sign, with its unit) or system (a one-DOF or a damped one) is a ValueError whose
    message starts by naming it."""
    args = {"system": THESIS_TWO_DOF, "kind": "flip", "K2": 2109.0, "h": H,
            "state": [0.03, -3.1], "period": 1, "box": BOX} | kwargs  # fmt: skip
    with pytest.raises(ValueError, match="^" + re.escape(words)):
        bifurcation_curve(args.pop("system"), args.pop("kind"), args.pop("K2"), args.pop("h"),
                          args.pop("state"), args.pop("period"), box=args["box"])  # fmt: skip


def test_a_curve_stops_at_max_points_and_says_lost(monkeypatch):
    """With MAX_POINTS at 5, each walk of the flip curve through 2109 N/m at 0.5 m stops at
    its 5th point, "lost" (the guard against a curve that circles for ever)."""
    monkeypatch.setattr(C, "MAX_POINTS", 5)
    curve = bifurcation_curve(THESIS_TWO_DOF, "flip", 2109.458, H, [0.0308, -3.1056], box=BOX)
    assert curve.ends == ("lost", "lost") and len(curve.K2) == 2 * 5 - 1


def test_refine_and_crossings_refuse_a_height_by_name():
    """refine and crossings refuse a non-positive height with a ValueError naming h."""
    w = np.array([[0.03, -3.1], [0.03, -3.1]])
    curve = C.BifurcationCurve("flip", 1, np.array([2100.0, 2110.0]), np.array([0.4, 0.6]), w,
                               ("lost", "lost"))  # fmt: skip
    with pytest.raises(ValueError, match=r"^h must be > 0"):
        C.refine(THESIS_TWO_DOF, "flip", 2109.0, -0.5, [0.03, -3.1])
    with pytest.raises(ValueError, match=r"^h must be > 0"):
        crossings(THESIS_TWO_DOF, curve, 0.0)


def test_the_corrector_refuses_a_start_from_which_it_diverges():
    """From (x1, v1) = (0, -1 m/s) at 500 N/m, h = 0.5 m, Newton for a period-1 flip at fixed h
    diverges: a ValueError, not a point."""
    z = np.array([0.0, -1.0, 500.0, 0.5]) / C.SCALE
    with pytest.raises(ValueError, match="the corrector did not converge"):
        C._correct(THESIS_TWO_DOF, 1, -2.0, z, None, fixed=z[3])


def _linear_g(monkeypatch, root, wobble=0.0):
    """Make the corrector's G linear with its root at ``root`` (x1, v1, K2 scaled): the
    orbit's closing exact, the trace's residual 1e5 per scaled K2 plus ``wobble`` of
    alternating sign (rounding that Newton cannot remove)."""
    jac = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1e5, 0.0]])
    calls = []

    def g(template, k, target, z):
        calls.append(1)
        g0 = jac @ (z - np.append(root, z[3]))
        return g0 + [0.0, 0.0, wobble * (-1) ** len(calls)], None

    monkeypatch.setattr(C, "_g", g)
    monkeypatch.setattr(C, "_jacobian", lambda template, k, target, z, g0: jac)


def test_the_corrector_converges_on_the_orbit_and_its_step_not_the_traces_residual(
    monkeypatch,
):
    """With G made by hand: a trace residual of 1e-8 that Newton cannot remove (its steps
    1e-13) does not stop convergence once the orbit closes (0.9 scaled away); a first step
    over 1.0 scaled is divergence, a ValueError, even where Newton would have gone on to
    the root."""
    z = np.array([0.0, -1.0, 2.0, 0.5])
    _linear_g(monkeypatch, [0.3, -1.9, 2.0], wobble=1e-8)
    found = C._correct(THESIS_TWO_DOF, 1, -2.0, z, None, fixed=z[3])[0]
    assert np.max(np.abs(found - [0.3, -1.9, 2.0, 0.5])) < 1e-12
    _linear_g(monkeypatch, [0.3, -2.05, 2.0])
    with pytest.raises(ValueError, match="^the corrector did not converge$"):
        C._correct(THESIS_TWO_DOF, 1, -2.0, z, None, fixed=z[3])


def test_at_height_interpolates_each_crossing_once():
    """A polyline up and down through h gives two crossings, a vertex at h one, above it none."""
    curve = C.BifurcationCurve("flip", 1, np.array([100.0, 200.0, 300.0]),
                               np.array([0.4, 0.6, 0.4]),
                               np.array([[0.0, -1.0], [1.0, -2.0], [2.0, -3.0]]),
                               ("lost", "lost"))  # fmt: skip
    (k_up, w_up), (k_down, w_down) = curve.at_height(0.5)
    assert k_up == pytest.approx(150.0) and k_down == pytest.approx(250.0)
    assert np.allclose(w_up, [0.5, -1.5]) and np.allclose(w_down, [1.5, -2.5])
    assert [k for k, _ in curve.at_height(0.6)] == [200.0]
    assert curve.at_height(0.7) == []


def test_the_chord_corrector_evaluates_no_jacobian_and_lands_on_the_same_point(curve, monkeypatch):
    """From a curve point moved off it, the corrector with a chord (the point's own
    Jacobian) evaluates G once a step and no Jacobian, and lands on the point Newton
    with fresh Jacobians finds (to 1e-8 scaled units); given no step at all it refuses
    with its message."""
    template, target, _ = C._check(THESIS_TWO_DOF, "flip", 1, curve.states[0])
    i = len(curve.K2) // 2
    z = np.array([*curve.states[i], curve.K2[i], curve.h[i]]) / C.SCALE
    g0 = C._g(template, 1, target, z)[0]
    jac = C._jacobian(template, 1, target, z, g0)
    t = C._null(jac)
    zp = z + 1e-4 * np.array([1.0, -1.0, 0.5, 0.0])
    fresh = C._correct(template, 1, target, zp, t)[0]
    calls = []
    monkeypatch.setattr(C, "_jacobian", lambda *a: calls.append(a) or jac)
    chord = C._correct(template, 1, target, zp, t, step_tol=C.WALK_TOL, chord=jac)[0]
    assert calls == []
    np.testing.assert_allclose(chord, fresh, rtol=0, atol=1e-8)
    monkeypatch.setattr(C, "STEPS", 0)
    with pytest.raises(ValueError, match="^the corrector did not converge$"):
        C._correct(template, 1, target, zp, t)


def _walk_start(curve):
    """A curve point's system, target trace, scaled unknowns and touchdown state."""
    template, target, _ = C._check(THESIS_TWO_DOF, "flip", 1, curve.states[0])
    i = len(curve.K2) // 2
    z = np.array([*curve.states[i], curve.K2[i], curve.h[i]]) / C.SCALE
    return template, target, z, C._g(template, 1, target, z)[1]


def test_a_walk_step_tries_the_chord_then_newton_from_the_same_prediction(curve, monkeypatch):
    """Each step first corrects with the last point's Jacobian as chord, along the walk's
    tangent, to WALK_TOL; where that fails, Newton with fresh Jacobians from the same
    prediction, along the same tangent, to WALK_TOL."""
    template, target, z, y = _walk_start(curve)
    real, calls = C._correct, []

    def correct(template, k, target, zp, t, step_tol=C.STEP_TOL, chord=None):
        calls.append((zp, t, step_tol, chord))
        if chord is not None and len(calls) == 1:
            raise ValueError("the chord fails once")
        return real(template, k, target, zp, t, step_tol=step_tol, chord=chord)

    monkeypatch.setattr(C, "_correct", correct)
    monkeypatch.setattr(C, "MAX_POINTS", 3)
    points, why = C._walk(template, 1, target, z, y, 1.0, BOX)
    assert len(points) == 3 and why == "lost"
    (zp0, t0, tol0, chord0), (zp1, t1, tol1, chord1), (_, t2, tol2, chord2) = calls[:3]
    assert chord0 is not None and chord1 is None and chord2 is not None
    assert t0 is not None and t1 is t0 and t2 is not None
    assert tol0 == tol1 == tol2 == C.WALK_TOL and np.array_equal(zp0, zp1)
    np.testing.assert_allclose(np.linalg.norm(zp0 - z), C.FIRST_STEP, rtol=1e-12)


def test_a_walk_refuses_a_corrected_point_three_steps_away(curve, monkeypatch):
    """A corrected point more than three steps from the last one (the corrector jumped to
    another curve) is not kept: the step is halved and tried again."""
    template, target, z, y = _walk_start(curve)
    real, tries = C._correct, []

    def correct(template, k, target, zp, t, step_tol=C.STEP_TOL, chord=None):
        tries.append(zp)
        zn, jac, yn = real(template, k, target, zp, t, step_tol=step_tol, chord=chord)
        if len(tries) == 1:  # 3.5 steps out along the same line
            return z + 3.5 * (zn - z), jac, yn
        return zn, jac, yn

    monkeypatch.setattr(C, "_correct", correct)
    monkeypatch.setattr(C, "MAX_POINTS", 2)
    points, _ = C._walk(template, 1, target, z, y, 1.0, BOX)
    np.testing.assert_allclose(np.linalg.norm(tries[1] - z), C.FIRST_STEP / 2, rtol=1e-12)
    assert np.linalg.norm(points[1] - z) < 1.5 * C.FIRST_STEP / 2


def test_a_walk_whose_corrector_always_fails_is_lost_below_the_smallest_step(curve, monkeypatch):
    """Where every correction fails, the step is halved from FIRST_STEP until it falls
    below MIN_STEP (0.01 to 7.8e-5 in 7 halvings, chord and Newton at each): the walk
    keeps its first point and says "lost"."""
    template, target, z, y = _walk_start(curve)
    steps = []

    def fail(template, k, target, zp, t, step_tol=C.STEP_TOL, chord=None):
        steps.append(float(np.linalg.norm(zp - z)))
        raise ValueError("no convergence")

    monkeypatch.setattr(C, "_correct", fail)
    points, why = C._walk(template, 1, target, z, y, 1.0, BOX)
    assert why == "lost" and len(points) == 1 and points[0] is z
    np.testing.assert_allclose(steps[::2], C.FIRST_STEP / 2.0 ** np.arange(7), rtol=1e-9)
    assert len(steps) == 14


def test_a_walk_step_that_more_than_halves_the_graze_margin_is_retried_shorter(curve, monkeypatch):
    """A step whose point is less than half as far from a graze as the last one (and not
    yet within GRAZING) is retried at half the step; one that keeps over half is kept."""
    template, target, z, y = _walk_start(curve)
    real, tries = C._correct, []
    margins = iter([10.0, 4.0, 6.0])  # the start's, then two candidates'

    def correct(template, k, target, zp, t, step_tol=C.STEP_TOL, chord=None):
        tries.append(zp)
        return real(template, k, target, zp, t, step_tol=step_tol, chord=chord)

    monkeypatch.setattr(C, "_correct", correct)
    monkeypatch.setattr(C, "_margin", lambda *a: ("grazing in flight", next(margins)))
    monkeypatch.setattr(C, "MAX_POINTS", 2)
    points, _ = C._walk(template, 1, target, z, y, 1.0, BOX)
    assert len(tries) == 2 and len(points) == 2
    np.testing.assert_allclose([np.linalg.norm(p - z) for p in tries],
                               [C.FIRST_STEP, C.FIRST_STEP / 2], rtol=1e-12)  # fmt: skip
