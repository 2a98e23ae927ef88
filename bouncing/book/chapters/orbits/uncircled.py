"""Where the orbits page's regular drops that circle no elliptic orbit are: one
per height over the touchdown map's phase portrait, and how slowly their foot
lands against the drops that circle one."""

from __future__ import annotations

import dataclasses

import numpy as np

from ....models import THESIS_TWO_DOF
from ....orbits.periodic import drop_energy
from ....orbits.search import section_portrait
from .circling import circling_every, long_islands
from .diagrams import DIAGRAM_K2, HEIGHTS, diagrams

__all__ = ["uncircled_portraits", "portrait_cases", "landing_speeds"]


def portrait_cases() -> list[tuple[float, float]]:
    """The drops drawn over the touchdown map's phase portrait: per height, one of
    the regular drops that circle no elliptic orbit found, not at a long stride
    either (:func:`.circling.long_islands`), the one at the median of their stiffnesses
    (the lower middle one of an even count). Chosen by rule, not by hand, so the
    figure shows such a drop whatever the searches find.

    Returns
    -------
    list of (float, float)
        (h in m, K2 in N/m) per height that has such drops, heights in order.
    """
    out = []
    for d, c, g in zip(diagrams(), circling_every(), long_islands(), strict=True):
        at = np.flatnonzero((d["labels"] == "regular") & ~c["circles"] & (g["period"] == 0))
        if at.size:
            out.append((d["h"], float(DIAGRAM_K2[at[(at.size - 1) // 2]])))
    return out


def uncircled_portraits() -> list[dict]:
    """The drops of :func:`portrait_cases` over the touchdown map's phase portrait.

    Returns
    -------
    list of dict
        Per case: ``h``, ``K2``, the drop's exact-flow ``label``, ``period`` (of
        the elliptic orbit it circles, of period 1-6 over the orbit diagram or at
        a long stride (:func:`.circling.long_islands`), 0 for none), ``drop`` (its (x1, v1)
        at each touchdown of the orbit diagram) and ``portrait``
        (:func:`bouncing.orbits.search.section_portrait` from a 12 x 12 grid, 300
        touchdowns each).
    """
    out = []
    for h, k2 in portrait_cases():
        i_h = HEIGHTS.index(h)
        d, c, g = diagrams()[i_h], circling_every()[i_h], long_islands()[i_h]
        i = int(np.argmin(np.abs(DIAGRAM_K2 - k2)))
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(DIAGRAM_K2[i]))
        out.append({
            "h": h, "K2": float(DIAGRAM_K2[i]), "label": str(d["labels"][i]),
            "period": int(c["period"][i] or g["period"][i]),
            "drop": np.column_stack([d["diagram"].x1[i], d["diagram"].v1[i]]),
            "portrait": section_portrait(system, h, grid=12, n=300),
        })  # fmt: skip
    return out


def landing_speeds() -> dict:
    """How slowly the foot lands, by what the drops circle.

    For each drop of the diagrams, the 2nd percentile of the foot's landing speed
    over its touchdowns (from the energy: the speed the body's position and
    velocity leave it), over the speed of the release.

    Returns
    -------
    dict
        The median of that share over the regular drops that circle an elliptic
        orbit (``circling``), the regular drops that circle none, not even at a long
        stride (``none``, :func:`.circling.long_islands`) and the
        chaotic drops (``chaotic``).
    """
    groups = {"circling": [], "none": [], "chaotic": []}
    s = THESIS_TWO_DOF
    for d, c, g in zip(diagrams(), circling_every(), long_islands(), strict=True):
        x1, v1 = d["diagram"].x1, d["diagram"].v1
        rest = drop_energy(s, d["h"]) - 0.5 * s.M1 * v1**2 - 0.5 * s.K1 * x1**2 - s.M1 * s.g * x1
        foot = np.sqrt(np.maximum(2.0 * rest / s.M2, 0.0))
        slow = np.quantile(foot, 0.02, axis=1) / np.sqrt(2.0 * s.g * d["h"])
        regular = d["labels"] == "regular"
        groups["circling"].append(slow[regular & c["circles"]])
        groups["none"].append(slow[regular & ~c["circles"] & (g["period"] == 0)])
        groups["chaotic"].append(slow[d["labels"] == "chaotic"])
    return {k: float(np.median(np.concatenate(v))) for k, v in groups.items()}
