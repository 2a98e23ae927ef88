"""The orbits page's (K2, h) chart: where an elliptic period-1 orbit exists,
where the drop from rest circles one, against the drops' Lyapunov labels, and
the flip and fold curves of the period-1 orbits followed in (K2, h)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ....diskcache import persistent
from ....maps import cached_map
from ....models import THESIS_TWO_DOF
from ....orbits import branches, continue_orbit, periodic_orbit
from ....orbits.curves import bifurcation_curve, crossings, refine
from ....sweep import MAP_HEIGHTS
from .branches import every_branch, searched_branches
from .diagrams import DIAGRAM_K2

__all__ = ["CHART_K2", "CHART_H", "ATLAS_H", "chart", "chart_marks", "chart_summary",
           "chart_curves", "curve_summary", "atlas", "atlas_marks", "atlas_summary",
           "SAME_CURVE", "LOCATED", "CHECK_WINDOW"]  # fmt: skip

#: The chart's grid over K2 100-4000 N/m and h 0.1-1.5 m; every point with h <= 1 m
#: is also a drop of the Beyond page's exponent map (MAP_K2 x MAP_HEIGHTS).
CHART_K2 = np.arange(100.0, 4000.1, 100.0)
CHART_H = np.round(np.arange(0.1, 1.5001, 0.1), 3)
#: The heights at which the branch search runs over the chart's K2 interval, so
#: that the branches' grazing ends and the period-2 branches' bifurcations, which
#: no curve follows, are located along h as well (every 0.05 m).
ATLAS_H = np.round(np.arange(0.1, 1.5001, 0.05), 3)
#: A seed within this of a curve already followed (N/m, at the seed's height) is on it.
SAME_CURVE = 1.0
#: A crossing of a curve and a bifurcation of a branch within this (N/m) are one point.
LOCATED = 1e-6
#: Half-width (N/m) of the interval over which a crossing that no branch found is
#: checked by continuing its own orbit.
CHECK_WINDOW = 20.0


def chart():
    """The "elliptic" map over CHART_H x CHART_K2 (:mod:`bouncing.maps`).

    Returns
    -------
    xarray.Dataset
        Per point: period-1 orbits found, elliptic ones, the closest-to-elliptic
        trace and whether the drop circles an elliptic one.
    """
    return cached_map("orbits_chart", "elliptic", K2=CHART_K2, h=CHART_H).dataset


def chart_marks() -> list[tuple]:
    """The located bifurcations and grazing ends of every branch of period 1 or 2 at
    the thesis's heights.

    Returns
    -------
    list of tuple
        ``(K2, h, kind)``, for the chart.
    """
    # the chart follows the curves of periods 1 and 2: the marks of those periods
    return [m[:3] for e in every_branch() for m in _marks(e["h"], e["branches"]) if m[3] <= 2]


def _marks(h, found) -> list[tuple]:
    """``(K2, h, kind, period)`` of the bifurcations and grazing ends of ``found`` branches."""
    marks = []
    for b in found:
        points = (*b.bifurcations, *(e for e in b.ends if e.kind.startswith("grazing")))
        marks += [(x.K2, h, x.kind, b.period) for x in points]
    return marks


def _gap(found, curve, k2) -> float:
    """N/m from ``k2`` to the nearest bifurcation of ``found`` branches of the curve's
    kind (a tangent counts as a fold) and period; inf if there is none."""
    known = np.array([x.K2 for b in found if b.period == curve.period for x in b.bifurcations
                      if (x.kind == "flip") == (curve.kind == "flip")])  # fmt: skip
    return float(np.min(np.abs(known - k2))) if known.size else math.inf


def chart_summary(ch, lyapunov) -> dict:
    """The chart's numbers, and its points that are also drops of the exponent map.

    Parameters
    ----------
    ch : xarray.Dataset
        :func:`chart`.
    lyapunov : xarray.Dataset
        The Beyond page's exponent map (``lyapunov`` over MAP_HEIGHTS x MAP_K2).

    Returns
    -------
    dict
        ``n``, ``exists`` and ``circled`` (shares of the chart's points, %), and
        over the ``n_common`` points with h <= 1 m: ``regular_circled`` (% of the
        circling drops whose exponent is regular), ``chaotic_not`` (% of the
        others whose exponent is chaotic), ``circled_common`` (% circling);
        ``agree_branches``: % of the chart's points at the thesis's heights where
        "an elliptic orbit found" agrees with every branch's elliptic cover
        (:func:`.branches.every_branch`).
    """
    exists = ch.elliptic.values > 0
    circled = ch.circled.values == 1
    common = ch.h.values <= float(MAP_HEIGHTS.max()) + 1e-9
    names = lyapunov.label.attrs["flag_meanings"].split()
    lab = lyapunov.label.sel(h=ch.h.values[common], K2=ch.K2.values)
    words = np.array(names)[lab.values]
    inside = circled[common]
    # the cross-check: at the thesis's heights the chart's search against every branch
    agree = []
    for e in every_branch():
        row = exists[int(np.argmin(np.abs(ch.h.values - e["h"])))]
        cover = np.interp(ch.K2.values, DIAGRAM_K2, e["cover"].astype(float)) > 0.5
        agree.append(row == cover)
    return {
        "n": int(exists.size),
        "exists": float(100 * exists.mean()),
        "circled": float(100 * circled.mean()),
        "n_common": int(inside.size),
        "circled_common": float(100 * inside.mean()),
        "regular_circled": float(100 * np.mean(words[inside] == "regular")),
        "chaotic_circled": float(100 * np.mean(words[inside] == "chaotic")),
        "chaotic_not": float(100 * np.mean(words[~inside] == "chaotic")),
        "agree_branches": float(100 * np.mean(agree)),
    }


def _on_curve(curve, kind, period, k2, h) -> bool:
    """Whether the followed ``curve`` (of that kind and period) passes within
    SAME_CURVE of (k2, h)."""
    return (curve.kind == kind and curve.period == period
            and any(abs(k - k2) < SAME_CURVE for k, _ in curve.at_height(h)))  # fmt: skip


@persistent
def chart_curves() -> dict:
    """The flip and fold curves of the period-1 and period-2 orbits over the
    chart's box (:func:`bouncing.orbits.curves.bifurcation_curve`), started from
    every bifurcation of every period-1 branch, and of every period-2 branch born
    at their flips, that the branch search finds at the thesis's heights
    (:func:`.branches.searched_branches`) and that no curve followed before
    passes, and checked where they cross those heights. (Seeded at every height
    of :func:`atlas` instead, the curves' crossings start other branches at the
    thesis's heights, and one of them, walked from its own start, steps over the
    pair of flips at 364 and 372 N/m at h = 1 m that the walk from its island's
    centre finds: the bifurcations of a branch are only as complete as its steps.)

    Returns
    -------
    dict
        ``curves`` (list of BifurcationCurve); ``seeds``, per curve the
        ``(K2, h)`` it was started from; ``unfollowed``, the seeds
        ``(K2, h, kind, period)`` where no curve could be started; ``crossings``,
        per crossing of a curve with a thesis height: ``h``, ``kind``,
        ``period``, ``K2``, the orbit's touchdown ``state`` (x1, v1), ``gap``
        (N/m) to the nearest bifurcation of that kind and period that the branch
        search located there, and, where that is over LOCATED, ``own_gap``: the
        gap to the bifurcation found by continuing the crossing's own orbit over
        ``K2 +- CHECK_WINDOW`` with ``own_branch``, that branch's K2 range.
    """
    box = ((float(CHART_K2[0]), float(CHART_K2[-1])), (float(CHART_H[0]), float(CHART_H[-1])))
    curves, seeds, unfollowed = [], [], []
    for e in searched_branches():
        for b in (*e["one"], *e["two"]):
            for x in b.bifurcations:
                kind = "flip" if x.kind == "flip" else "fold"  # a tangent is trace +2 too
                if any(_on_curve(c, kind, b.period, x.K2, e["h"]) for c in curves):
                    continue
                state = b.states[int(np.argmin(np.abs(b.K2 - x.K2)))]
                try:
                    curves.append(bifurcation_curve(THESIS_TWO_DOF, kind, x.K2, e["h"], state,
                                                    b.period, box=box))  # fmt: skip
                    seeds.append((float(x.K2), e["h"]))
                except ValueError:
                    unfollowed.append((float(x.K2), e["h"], x.kind, b.period))
    checks = []
    for e in searched_branches():
        for c in curves:
            for k2, w in crossings(THESIS_TWO_DOF, c, e["h"]):
                if any(r["h"] == e["h"] and r["kind"] == c.kind and r["period"] == c.period
                       and abs(r["K2"] - k2) <= LOCATED for r in checks):  # fmt: skip
                    continue  # two walks that reach one point count it once
                row = {
                    "h": e["h"],
                    "kind": c.kind,
                    "period": c.period,
                    "K2": k2,
                    "gap": _gap((*e["one"], *e["two"]), c, k2),
                    "state": (float(w[0]), float(w[1])),
                }
                if row["gap"] > LOCATED:
                    row.update(_own_check(c.kind, c.period, k2, e["h"], w))
                checks.append(row)
    return {"curves": curves, "seeds": seeds, "unfollowed": unfollowed, "crossings": checks}


def _own_check(kind, period, k2, h, w) -> dict:
    """Continue the crossing's own orbit near ``k2``: the gap to its bifurcation there."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k2))
    orbit = periodic_orbit(system, h, period, [w[0], 0.0, w[1], -1.0])
    b = continue_orbit(system, h, orbit, K2=(k2 - CHECK_WINDOW, k2 + CHECK_WINDOW))
    found = [x.K2 for x in b.bifurcations if (x.kind == "flip") == (kind == "flip")]
    return {"own_gap": float(min(abs(np.array(found) - k2))) if found else math.inf,
            "own_branch": (float(b.K2.min()), float(b.K2.max()))}  # fmt: skip


def curve_summary(curves) -> dict:
    """The curves' numbers for the page.

    Parameters
    ----------
    curves : dict
        :func:`chart_curves`.

    Returns
    -------
    dict
        ``n_flip``, ``n_fold`` (curves), ``n_cross`` (crossings with the thesis
        heights), ``n_located`` (of them, bifurcations the branch search found,
        within LOCATED), ``max_gap`` (their largest gap, N/m), ``n_missed``
        (the others), ``n_own`` (of those, located on their own orbit's branch
        within LOCATED), ``missed`` (the others in words) and ``n_unfollowed``.
    """
    rows = curves["crossings"]
    located = [r for r in rows if r["gap"] <= LOCATED]
    missed = [r for r in rows if r["gap"] > LOCATED]
    words = "; ".join(
        f"{r['kind']} at {r['K2']:.1f} N/m, h = {r['h']:g} m (on a branch over "
        f"{r['own_branch'][0]:.0f}-{r['own_branch'][1]:.0f} N/m)"
        for r in missed
    )  # fmt: skip
    return {
        "n_flip": sum(c.kind == "flip" for c in curves["curves"]),
        "n_fold": sum(c.kind == "fold" for c in curves["curves"]),
        "n_cross": len(rows),
        "n_located": len(located),
        "max_gap": max((r["gap"] for r in located), default=0.0),
        "n_missed": len(missed),
        "n_own": sum(r["own_gap"] <= LOCATED for r in missed),
        "missed": words or "none",
        "n_unfollowed": len(curves["unfollowed"]),
    }


@persistent
def atlas() -> list[dict]:
    """The branch search at every height of ATLAS_H over the chart's K2 interval:
    every period-1 branch and the period-2 branches born at its flips (the thesis's
    heights take the branch search's own, :func:`.branches.searched_branches`).

    Returns
    -------
    list of dict
        Per height: ``h``, ``one`` and ``two`` (tuples of OrbitBranch).
    """
    lo, hi = float(CHART_K2[0]), float(CHART_K2[-1])
    known = {s["h"]: s for s in searched_branches()}
    out = []
    for h in ATLAS_H:
        h = float(h)
        if h in known:
            out.append(known[h])
            continue
        one = branches(THESIS_TWO_DOF, h, (lo, hi), 1)
        two = branches(THESIS_TWO_DOF, h, (lo, hi), 2, seeds=0, parents=one)
        out.append({"h": h, "one": one, "two": two})
    return out


def atlas_marks() -> list[tuple]:
    """The located grazing ends and bifurcations of the atlas's branches.

    Returns
    -------
    list of tuple
        ``(K2, h, kind, period)`` per point, by height.
    """
    return [m for e in atlas() for m in _marks(e["h"], (*e["one"], *e["two"]))]


def atlas_summary(curves) -> dict:
    """The atlas's numbers, and its check of the curves at every height of ATLAS_H.

    Parameters
    ----------
    curves : dict
        :func:`chart_curves`.

    Returns
    -------
    dict
        ``n_h`` (heights), ``n_graze_flight``, ``n_graze_stance`` (grazing ends
        located), ``n_two`` (period-2 branches), ``n_two_bif`` (their
        bifurcations); ``n_cross``: crossings of the flip and fold curves with
        the heights (the curves' own starts left out), and ``n_cross_located``:
        of them, a bifurcation of that kind and period that the atlas's branches
        locate within LOCATED.
    """
    marks = atlas_marks()
    n_cross = located = 0
    for e in atlas():
        for c, (k_seed, h_seed) in zip(curves["curves"], curves["seeds"], strict=True):
            for guess, w in c.at_height(e["h"]):
                try:
                    k2 = refine(THESIS_TWO_DOF, c.kind, guess, e["h"], w, c.period)[0]
                except ValueError:
                    continue  # counted as a crossing only where it is solved at that height
                if h_seed == e["h"] and abs(k2 - k_seed) <= LOCATED:
                    continue  # the curve's own start checks nothing
                n_cross += 1
                located += _gap((*e["one"], *e["two"]), c, k2) <= LOCATED
    return {
        "n_h": len(ATLAS_H),
        "n_graze_flight": sum(m[2] == "grazing in flight" for m in marks),
        "n_graze_stance": sum(m[2] == "grazing in stance" for m in marks),
        "n_two": sum(len(e["two"]) for e in atlas()),
        "n_two_bif": sum(m[3] == 2 and not m[2].startswith("grazing") for m in marks),
        "n_cross": n_cross,
        "n_cross_located": int(located),
    }
