"""The walk along a branch of the touchdown map's periodic orbits (:mod:`._continuation`'s
predictor-corrector steps), to its end: the interval's edge, a graze, the doubled or
tupled orbit of a lower period, or a closed curve of orbits at one K2, which it goes
round once and then past.
"""

from __future__ import annotations

import math

import numpy as np

from ._continuation import (
    CORRECTOR_STEPS,
    DS_FIRST,
    DS_MAX,
    END_TOL,
    SAME,
    SCALE,
    WALK_MIN,
    BranchEnd,
    Point,
    correct,
    end_of,
    flip_at_collapse,
    gap,
    half_gap,
    settle,
    solve_at,
    tangent,
    try_at,
)

__all__ = ["walk", "PASSES"]

#: Closed curves of orbits at one K2 that a walk goes past before it stops there.
PASSES = 2


def walk(template, energy, k, start: Point, direction: float, bounds):
    """Follow the branch from ``start`` until it ends: its points, its end, and the
    (first, last) index of each closed curve of orbits at one K2 that it went round."""
    loops = []
    points, end = _walk(template, energy, k, start, direction, bounds, loops)
    return points, end, tuple(loops)


def _walk(template, energy, k, start, direction, bounds, loops):
    lo, hi = bounds
    points, t = [start], tangent(start)
    if t[2] * direction < 0.0:
        t = -t
    ds = DS_FIRST
    gaps = [half_gap(template, k, start)] if k % 2 == 0 else []
    # periods d with k / d >= 3: a period-k branch can run into the k/d-tupled
    # period-d orbit (the islands shrink onto it, or pass through it for k/d = 3)
    lower = {d: gap(template, d, start) for d in range(1, k) if k % d == 0 and k // d >= 3}
    passes = 0  # closed curves of orbits at one K2 passed (_past_loop)
    for _ in range(20000):
        last = points[-1]
        try:
            p, steps = correct(template, energy, k, last.z + ds * t, t)
            if np.linalg.norm(p.z - last.z) > 3.0 * ds:
                raise ValueError("the corrector jumped to another branch")
        except (ValueError, np.linalg.LinAlgError):
            ds *= 0.5
            if ds * max(abs(t[2]), 1e-2) * SCALE[2] >= WALK_MIN:
                continue
            # the branch ends within this step, or the corrector lost it: settle it in K2
            p, resumed = settle(template, energy, k, last, last.k2 + 4.0 * ds * t[2] * SCALE[2])
            if not resumed:
                if p is not last:
                    points.append(p)
                return points, end_of(template, energy, k, points)
            steps, ds = CORRECTOR_STEPS, DS_FIRST
        if not lo <= p.k2 <= hi:
            bound = hi if p.k2 > hi else lo
            if abs(bound - last.k2) > 1e-9:
                try:
                    points.append(solve_at(template, energy, k, last.z[:2] * SCALE[:2], bound))
                except ValueError:
                    pass
            return points, BranchEnd(bound, "end of the interval")
        if k % 2 == 0:
            half = half_gap(template, k, p)
            if half @ gaps[-1] < 0.0:  # through the doubled period-k/2 orbit: born at its flip
                at = flip_at_collapse(template, energy, k, last)
                if at is None:
                    return points, BranchEnd(last.k2, "lost")
                points.append(at)
                return points, BranchEnd(at.k2, "flip")
            gaps.append(half)
        for d, before in lower.items():
            now = gap(template, d, p)
            if now @ before < 0.0 or np.linalg.norm(now) < SAME:
                return points, BranchEnd(last.k2, "lower period")
            lower[d] = now
        t = tangent(p, p.z - last.z)
        points.append(p)
        if _returned(points, ds):
            first = _loop_start(points)
            loops.append((0 if first is None else first, len(points) - 1))
            past = None
            if first is not None and passes < PASSES:
                past = _past_loop(template, energy, k, points, first)
            if past is None:
                return points, BranchEnd(p.k2, "closed")
            passes += 1
            t = tangent(past, past.z - p.z)
            points.append(past)
            steps, ds = CORRECTOR_STEPS, DS_FIRST
        if steps <= 3:
            ds = min(1.5 * ds, DS_MAX)
    return points, BranchEnd(points[-1].k2, "lost")


def _returned(points, ds) -> bool:
    """Whether the last point is back within half a step of a point the walk passed
    before its last few: the branch closes on itself, and the walk would go round it
    again and again (at h = 1.35 m, 70 times round a closed curve of period-1 orbits at
    one K2, 398.824 N/m, until its 20000 steps ran out)."""
    if len(points) < 5:
        return False
    passed = np.array([q.z for q in points[:-4]])
    return bool(np.min(np.linalg.norm(passed - points[-1].z, axis=1)) < 0.5 * ds)


def _loop_start(points):
    """The index of the first point of the closed curve that the walk came back round
    (the first after the last point at another K2), or None when the walk began on it."""
    here = points[-1].k2
    before = next((i for i in range(len(points) - 1, -1, -1)
                   if abs(points[i].k2 - here) > END_TOL), None)  # fmt: skip
    return None if before is None else before + 1


def _past_loop(template, energy, k, points, first):
    """Where a walk that came back round a closed curve of orbits at one K2 goes on:
    Newton a little past that K2, on the side away from where the walk came from,
    from points spread round the curve (``points[first:]``; each must land within
    CLOSE of its start); the first point found, or None."""
    here = points[-1].k2
    side = math.copysign(1.0, here - points[first - 1].k2)
    loop = points[first:]
    for q in loop[:: max(1, len(loop) // 8)]:
        for width in (0.5, 2.0):
            p = try_at(template, energy, k, q, here + side * width)
            if p is not None:
                return p
    return None
