"""The orbits page's (K2, h) chart: where an elliptic period-1 orbit exists,
where the drop from rest circles one, against the drops' Lyapunov labels."""

from __future__ import annotations

import numpy as np

from ....maps import cached_map
from ....sweep import MAP_HEIGHTS
from .branches import every_branch
from .diagrams import DIAGRAM_K2

__all__ = ["CHART_K2", "CHART_H", "chart", "chart_marks", "chart_summary"]

#: The chart's grid over K2 100-4000 N/m and h 0.1-1.5 m; every point with h <= 1 m
#: is also a drop of the Beyond page's exponent map (MAP_K2 x MAP_HEIGHTS).
CHART_K2 = np.arange(100.0, 4000.1, 100.0)
CHART_H = np.round(np.arange(0.1, 1.5001, 0.1), 3)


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
