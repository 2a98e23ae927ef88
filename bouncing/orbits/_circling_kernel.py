"""Compiled first test of :func:`bouncing.orbits.islands.circles`: whether the
touchdowns turn one way round a centre by at least one full turn.

The island searches call it a million times a page on short sections, where
numpy's per-call overhead was most of the cost. The arithmetic is numpy's, in
its order: the population standard deviation of each column summed row by row
(numpy reduces a C-ordered array's first axis so), ``arctan2`` of the scaled
offsets, and ``numpy.unwrap``'s correction of each step, accumulated in
sequence. ``tests/test_search.py`` checks it against the numpy expression.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["column_scale", "turns"]


@njit(cache=True)
def column_scale(sec):
    """Per column, the population standard deviation (1 where it is 0)."""
    n = sec.shape[0]
    out = np.empty(2)
    for j in range(2):
        total = 0.0
        for i in range(n):
            total += sec[i, j]
        mean = total / n
        sq = 0.0
        for i in range(n):
            d = sec[i, j] - mean
            sq += d * d
        s = math.sqrt(sq / n)
        out[j] = 1.0 if s == 0.0 else s
    return out


@njit(cache=True)
def turns(sec, cx, cy, share):
    """Whether at least ``share`` of the angular steps of ``sec`` about ``(cx, cy)``
    (in units of each column's spread) have one sign and the unwrapped angle
    changes by at least 2 pi from the first point to the last."""
    n = sec.shape[0]
    if n < 2:
        return False
    scale = column_scale(sec)
    ang = np.empty(n)
    for i in range(n):
        ang[i] = math.atan2((sec[i, 1] - cy) / scale[1], (sec[i, 0] - cx) / scale[0])
    # numpy.unwrap: a step's correction is (step + pi) mod 2 pi - pi - step where
    # |step| >= pi (pi, not -pi, for a positive step landing on -pi); the
    # corrections are summed in order and added to the raw angles
    up = np.empty(n)
    up[0] = ang[0]
    correction = 0.0
    two_pi = 2.0 * math.pi
    for i in range(1, n):
        dd = ang[i] - ang[i - 1]
        fix = 0.0
        if abs(dd) >= math.pi:
            mod = (dd + math.pi) % two_pi - math.pi
            if mod == -math.pi and dd > 0.0:
                mod = math.pi
            fix = mod - dd
        correction += fix
        up[i] = ang[i] + correction
    positive = negative = 0
    for i in range(1, n):
        step = up[i] - up[i - 1]
        positive += step > 0.0
        negative += step < 0.0
    same = max(positive / (n - 1), negative / (n - 1))
    return same >= share and abs(up[n - 1] - up[0]) >= two_pi
