"""Flip and fold curves over (K2, h): bouncing.orbits.curves against the one-parameter branches."""

import dataclasses

import numpy as np
import pytest

from bouncing import OneDOF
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
    found, _ = C.refine(THESIS_TWO_DOF, "flip", k2 + 3.0, H, state)
    assert abs(found - k2) < 1e-6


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


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"kind": "graze"}, "kind must be one of"),
        ({"period": 0}, "period must be a positive integer"),
        ({"state": [np.nan, 1.0]}, "state"),
        ({"state": [0.03, -3.1, 0.0]}, "state must be (x1, v1) or a 4-state"),
        ({"h": -0.5}, "h"),
        ({"box": ((2300.0, 2000.0), (0.4, 0.6))}, "box[0] (K2) must have low < high"),
        ({"system": OneDOF(M=10.0, K=1000.0)}, "system must be a TwoDOF"),
    ],
)
def test_bad_arguments_are_refused_by_name(kwargs, words):
    """A bad kind, period, state, height, box or system is a ValueError naming it."""
    args = {"system": THESIS_TWO_DOF, "kind": "flip", "K2": 2109.0, "h": H,
            "state": [0.03, -3.1], "period": 1, "box": BOX} | kwargs  # fmt: skip
    with pytest.raises(
        ValueError,
        match=words.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[").replace("]", r"\]"),
    ):
        bifurcation_curve(args.pop("system"), args.pop("kind"), args.pop("K2"), args.pop("h"),
                          args.pop("state"), args.pop("period"), box=args["box"])  # fmt: skip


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
