"""The orbits page's every branch: the period-1 and period-2 branches found at
each height (by the branch search, and from where the chart's bifurcation
curves cross the height on an orbit the search missed), and which elliptic
orbit of any of them each drop circles."""

from __future__ import annotations

import numpy as np

from ....criteria import confusion
from ....diskcache import persistent
from ....models import THESIS_TWO_DOF
from ....orbits import branches
from ....orbits.branches import elliptic_cover
from ....orbits.search import circles_branch
from .diagrams import DIAGRAM_K2, HEIGHTS, circling, diagrams, page_cover

__all__ = ["searched_branches", "every_branch", "circling_every", "orbit_confusion_every",
           "named_circling"]  # fmt: skip


@persistent
def searched_branches() -> list[dict]:
    """The branch search at each thesis height over the diagrams' interval: every
    period-1 branch it finds and the period-2 branches born at their flips
    (:func:`bouncing.orbits.branches`).

    Returns
    -------
    list of dict
        Per height: ``h``, ``one`` and ``two`` (tuples of OrbitBranch).
    """
    lo, hi, out = float(DIAGRAM_K2[0]), float(DIAGRAM_K2[-1]), []
    for h in HEIGHTS:
        one = branches(THESIS_TWO_DOF, h, (lo, hi), 1)
        two = branches(THESIS_TWO_DOF, h, (lo, hi), 2, seeds=0, parents=one)
        out.append({"h": h, "one": one, "two": two})
    return out


@persistent
def every_branch() -> list[dict]:
    """Every branch found at each thesis height: the search's
    (:func:`searched_branches`), the period-1 branches started where a flip or fold
    curve of the chart crosses the height on an orbit the search missed
    (:func:`.chart.chart_curves`), and the period-2 branches born at their flips.

    Returns
    -------
    list of dict
        Per height: ``h``; ``branches`` (period 1 first); ``from_curves``, the
        period-1 branches started from the curves' crossings; ``cover``, per K2 of
        DIAGRAM_K2, whether some period-1 branch has an elliptic orbit there;
        ``cover_page``, the same on the one branch of :func:`.diagrams.diagrams`.
    """
    # the curves start from the search's branches; their crossings start these
    from .chart import LOCATED, chart_curves  # noqa: PLC0415

    lo, hi, out = float(DIAGRAM_K2[0]), float(DIAGRAM_K2[-1]), []
    rows = chart_curves()["crossings"]
    for s, d in zip(searched_branches(), diagrams(), strict=True):
        guesses = [(r["K2"], r["state"]) for r in rows if r["h"] == s["h"] and r["gap"] > LOCATED]
        more = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 1, seeds=0, guesses=guesses,
                        known=s["one"])  # fmt: skip
        more_two = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 2, seeds=0, parents=more,
                            known=s["two"])  # fmt: skip
        one = s["one"] + more
        out.append({
            "h": s["h"], "branches": one + s["two"] + more_two, "from_curves": more,
            "cover": elliptic_cover(one, DIAGRAM_K2),
            "cover_page": page_cover(d),
        })  # fmt: skip
    return out


@persistent
def circling_every() -> list[dict]:
    """Per drop of the diagrams: the elliptic orbit of any branch of :func:`every_branch`
    (period 1 or 2) whose island it circles.

    Returns
    -------
    list of dict
        Per height: ``h``, ``circles`` (bool per K2 of DIAGRAM_K2) and ``period``
        (the circled orbit's period per K2, 0 where none).
    """
    out = []
    for d, e in zip(diagrams(), every_branch(), strict=True):
        period = np.zeros(DIAGRAM_K2.size, dtype=int)  # 0: circles none
        for b in sorted(e["branches"], key=lambda b: b.period):
            cover = elliptic_cover([b], DIAGRAM_K2)
            for i in np.flatnonzero(cover & (period == 0)):
                sec = np.column_stack([d["diagram"].x1[i], d["diagram"].v1[i]])
                if circles_branch(THESIS_TWO_DOF, d["h"], float(DIAGRAM_K2[i]), sec, b):
                    period[i] = b.period
        out.append({"h": d["h"], "circles": period > 0, "period": period})
    return out


def orbit_confusion_every() -> np.ndarray:
    """Circling an elliptic orbit of any branch against the Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the drop circles no
        elliptic orbit found, it circles one.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    around = np.concatenate([c["circles"] for c in circling_every()])
    return confusion(~around, lab)


def named_circling() -> dict:
    """What every branch says of the cases where the indicators disagreed, in words.

    Returns
    -------
    dict
        ``named_575`` and ``named_3670``: the drop's exact-flow label and the
        elliptic orbit it circles, if any; ``chaos_circling``: where the chaotic
        drops that circle one are.
    """
    where = [f"{int(np.sum(m))} at h = {d['h']:g} m, {d['diagram'].K2[m].min():g}-"
             f"{d['diagram'].K2[m].max():g} N/m" for d, c in zip(diagrams(), circling_every(),
             strict=True) if (m := (d["labels"] == "chaotic") & c["circles"]).any()]  # fmt: skip
    out = {"chaos_circling": "; ".join(where) or "none"}
    i_h = HEIGHTS.index(0.2)
    d, c = diagrams()[i_h], circling_every()[i_h]
    for k2 in (575.0, 3670.0):
        i = int(np.argmin(np.abs(DIAGRAM_K2 - k2)))
        period = int(c["period"][i])
        what = (f"circles an elliptic period-{period} orbit" if period
                else "circles no elliptic orbit of period 1 or 2")  # fmt: skip
        page = " (the diagrams' branch's own)" if period == 1 and circling(d)[i] else ""
        out[f"named_{k2:g}"] = (f"{k2:g} N/m at h = 0.2 m has a {d['labels'][i]} exponent and "
                                f"{what}{page}")  # fmt: skip
    return out
