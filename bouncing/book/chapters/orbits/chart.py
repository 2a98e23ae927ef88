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
from ....orbits import continue_orbit, periodic_orbit
from ....orbits.curves import bifurcation_curve, crossings
from ....sweep import MAP_HEIGHTS
from .branches import every_branch, searched_branches
from .diagrams import DIAGRAM_K2

__all__ = ["CHART_K2", "CHART_H", "chart", "chart_marks", "chart_summary", "chart_curves",
           "curve_summary", "SAME_CURVE", "LOCATED", "CHECK_WINDOW"]  # fmt: skip

#: The chart's grid over K2 100-4000 N/m and h 0.1-1.5 m; every point with h <= 1 m
#: is also a drop of the Beyond page's exponent map (MAP_K2 x MAP_HEIGHTS).
CHART_K2 = np.arange(100.0, 4000.1, 100.0)
CHART_H = np.round(np.arange(0.1, 1.5001, 0.1), 3)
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
    """The located bifurcations and grazing ends of every branch at the thesis's heights.

    Returns
    -------
    list of tuple
        ``(K2, h, kind)``, for the chart.
    """
    marks = []
    for e in every_branch():
        for b in e["branches"]:
            marks += [(x.K2, e["h"], x.kind) for x in b.bifurcations]
            marks += [(x.K2, e["h"], x.kind) for x in b.ends if x.kind.startswith("grazing")]
    return marks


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


def _on_curve(curve, kind, k2, h) -> bool:
    """Whether the followed ``curve`` passes within SAME_CURVE of (k2, h)."""
    return curve.kind == kind and any(abs(k - k2) < SAME_CURVE for k, _ in curve.at_height(h))


@persistent
def chart_curves() -> dict:
    """The flip and fold curves of the period-1 orbits over the chart's box
    (:func:`bouncing.orbits.curves.bifurcation_curve`), started from every
    bifurcation of every period-1 branch that the branch search finds at the
    thesis's heights (:func:`.branches.searched_branches`), and checked where
    they cross those heights.

    Returns
    -------
    dict
        ``curves`` (list of BifurcationCurve); ``unfollowed``, the seeds
        ``(K2, h, kind)`` where no curve could be started; ``crossings``, per
        crossing of a curve with a thesis height: ``h``, ``kind``, ``K2``, the
        orbit's touchdown ``state`` (x1, v1), ``gap`` (N/m) to the nearest
        bifurcation of that kind that the branch search located there, and,
        where that is over LOCATED, ``own_gap``: the
        gap to the bifurcation found by continuing the crossing's own orbit over
        ``K2 +- CHECK_WINDOW`` with ``own_branch``, that branch's K2 range.
    """
    box = ((float(CHART_K2[0]), float(CHART_K2[-1])), (float(CHART_H[0]), float(CHART_H[-1])))
    curves, unfollowed = [], []
    for e in searched_branches():
        for b in e["one"]:
            for x in b.bifurcations:
                kind = "flip" if x.kind == "flip" else "fold"  # a tangent is trace +2 too
                if any(_on_curve(c, kind, x.K2, e["h"]) for c in curves):
                    continue
                state = b.states[int(np.argmin(np.abs(b.K2 - x.K2)))]
                try:
                    curves.append(bifurcation_curve(THESIS_TWO_DOF, kind, x.K2, e["h"], state,
                                                    1, box=box))  # fmt: skip
                except ValueError:
                    unfollowed.append((float(x.K2), e["h"], x.kind))
    checks = []
    for e in searched_branches():
        for c in curves:
            known = np.array([x.K2 for b in e["one"] for x in b.bifurcations
                              if (x.kind == "flip") == (c.kind == "flip")])  # fmt: skip
            for k2, w in crossings(THESIS_TWO_DOF, c, e["h"]):
                if any(r["h"] == e["h"] and r["kind"] == c.kind
                       and abs(r["K2"] - k2) <= LOCATED for r in checks):  # fmt: skip
                    continue  # two walks that reach one point count it once
                row = {
                    "h": e["h"],
                    "kind": c.kind,
                    "K2": k2,
                    "gap": float(np.min(np.abs(known - k2))) if known.size else math.inf,
                    "state": (float(w[0]), float(w[1])),
                }
                if row["gap"] > LOCATED:
                    row.update(_own_check(c.kind, k2, e["h"], w))
                checks.append(row)
    return {"curves": curves, "unfollowed": unfollowed, "crossings": checks}


def _own_check(kind, k2, h, w) -> dict:
    """Continue the crossing's own orbit near ``k2``: the gap to its bifurcation there."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k2))
    orbit = periodic_orbit(system, h, 1, [w[0], 0.0, w[1], -1.0])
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
