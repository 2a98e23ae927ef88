"""The orbits page's grazing curves: the grazing ends of the period-1 and period-2
branches at the thesis's heights followed over h, and checked against the branch
search at the atlas's heights."""

from __future__ import annotations

import numpy as np

from ....diskcache import persistent
from ....models import THESIS_TWO_DOF
from ....orbits.grazes import GRAZE_KINDS, grazing_curve
from .branches import every_branch
from .chart import ATLAS_H, CHART_H, SAME_CURVE, atlas_marks

__all__ = ["chart_grazes", "graze_summary", "GRAZE_DH", "GRAZE_LOCATED", "NEAR"]

#: Step in h (m) of the grazing curves (halved where a step fails); every other
#: step is a height of the atlas (every 0.05 m), where the curve is checked.
GRAZE_DH = 0.025
#: A graze that the branch search locates within this (N/m) of a curve, at the
#: same height, is the curve's point (each is located to 1e-3 N/m).
GRAZE_LOCATED = 1e-2
#: A graze within this (N/m), beyond GRAZE_LOCATED, is the same graze located by the
#: two walks to different points (each extrapolates its end from its last steps).
NEAR = 1.0


@persistent
def chart_grazes() -> dict:
    """The grazing curves over the chart's heights, one from every grazing end of a
    period-1 or period-2 branch at the thesis's heights (:func:`.branches.every_branch`)
    that no curve followed before passes (within SAME_CURVE at its height).

    Returns
    -------
    dict
        ``curves`` (list of :class:`~bouncing.orbits.grazes.GrazingCurve`),
        ``seeds`` (per curve, the ``(K2, h)`` of its end) and ``n_ends`` (the
        grazing ends at the thesis's heights).
    """
    box = (float(CHART_H[0]), float(CHART_H[-1]))
    curves, seeds, n_ends = [], [], 0
    for e in every_branch():
        for b in e["branches"]:
            for end in b.ends if b.period <= 2 else ():
                if end.kind not in GRAZE_KINDS:
                    continue
                n_ends += 1
                if any(
                    c.kind == end.kind
                    and c.period == b.period
                    and abs(c.at_height(e["h"]) - end.K2) <= SAME_CURVE
                    for c in curves
                ):
                    continue
                curves.append(grazing_curve(THESIS_TWO_DOF, b, end, box, GRAZE_DH))
                seeds.append((float(end.K2), e["h"]))
    return {"curves": curves, "seeds": seeds, "n_ends": n_ends}


def graze_summary(grazes) -> dict:
    """The grazing curves' numbers for the page, and their check along h.

    Parameters
    ----------
    grazes : dict
        :func:`chart_grazes`.

    Returns
    -------
    dict
        ``n_ends`` (grazing ends at the thesis's heights), ``n_curves``,
        ``n_long`` (curves that span at least 0.1 m of h), ``span`` (the longest
        span, m), ``n_short`` (curves that stop within one step of their end);
        ``n_cross``: the atlas heights the curves pass, their own left out, and
        ``n_cross_located``: of them, a graze of that kind and period that the
        branch search at that height located within GRAZE_LOCATED of the curve;
        ``n_cross_near``: the others with one within NEAR.
    """
    curves = grazes["curves"]
    marks = atlas_marks()
    n_cross = located = near = 0
    for c, (_, h_seed) in zip(curves, grazes["seeds"], strict=True):
        for h in ATLAS_H:
            at = np.flatnonzero(np.abs(c.h - h) < 1e-9)
            if not at.size or abs(h - h_seed) < 1e-9:
                continue
            k2 = float(c.K2[at[0]])
            gap = min((abs(m[0] - k2) for m in marks if m[2] == c.kind and m[3] == c.period
                       and abs(m[1] - h) < 1e-9), default=np.inf)  # fmt: skip
            n_cross += 1
            located += gap <= GRAZE_LOCATED
            near += GRAZE_LOCATED < gap <= NEAR
    spans = [float(c.h[-1] - c.h[0]) for c in curves]
    return {
        "n_ends": grazes["n_ends"],
        "n_curves": len(curves),
        "n_long": sum(s >= 0.1 for s in spans),
        "span": max(spans, default=0.0),
        "n_short": sum(s < GRAZE_DH for s in spans),
        "n_cross": n_cross,
        "n_cross_located": int(located),
        "n_cross_near": int(near),
    }
