"""The orbits page's every branch: the branches of period 1 to 4 found at each
height (by the branch search, from where the chart's bifurcation curves cross the
height on an orbit the search missed, and from the centres of the islands that
the drops circle), and which elliptic orbit each drop circles over the orbit
diagrams' touchdowns (:mod:`.circling` puts that against the exponent)."""

from __future__ import annotations

import dataclasses

import numpy as np

from ....diskcache import persistent
from ....models import THESIS_TWO_DOF
from ....orbits import branches
from ....orbits.branches import elliptic_cover
from ....orbits.search import circled_orbit, island_orbit
from .diagrams import DIAGRAM_K2, HEIGHTS, diagrams, page_cover

__all__ = ["searched_branches", "followed_branches", "circling_followed", "island_orbits",
           "every_branch", "period_counts", "branch_counts", "ISLAND_PERIODS",
           "CONTINUED"]  # fmt: skip

#: Periods of the island search (:func:`bouncing.orbits.search.island_orbit`).
ISLAND_PERIODS = range(1, 7)
#: The periods searched for at each height, whose island orbits are continued
#: into branches too (the periods the branch table and figures show); island
#: orbits of longer period are counted, not followed.
CONTINUED = (1, 2, 3, 4)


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
def followed_branches() -> list[dict]:
    """The branches followed from the search and the curves at each thesis height:
    the search's (:func:`searched_branches`), the period-1 and period-2 branches
    started where a flip or fold curve of the chart crosses the height on an orbit
    the search missed (:func:`.chart.chart_curves`), the period-2 branches born at
    the new period-1 branches' flips, and the search's period-3 and period-4
    branches (period 4 also from the flips of every period-2 branch).

    Returns
    -------
    list of dict
        Per height: ``h``; ``branches`` (period 1 first); ``from_curves``, the
        period-1 branches started from the curves' crossings.
    """
    # the curves start from the search's branches; their crossings start these
    from .chart import LOCATED, chart_curves  # noqa: PLC0415

    lo, hi, out = float(DIAGRAM_K2[0]), float(DIAGRAM_K2[-1]), []
    rows = chart_curves()["crossings"]
    for s in searched_branches():
        guesses = {k: [(r["K2"], r["state"]) for r in rows if r["h"] == s["h"]
                       and r["period"] == k and r["gap"] > LOCATED] for k in (1, 2)}  # fmt: skip
        more = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 1, seeds=0, guesses=guesses[1],
                        known=s["one"])  # fmt: skip
        born = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 2, seeds=0, parents=more,
                        known=s["two"])  # fmt: skip
        two = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 2, seeds=0, parents=[],
                       guesses=guesses[2], known=s["two"] + born)  # fmt: skip
        three = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 3)
        four = branches(THESIS_TWO_DOF, s["h"], (lo, hi), 4, parents=s["two"] + born + two)
        out.append({"h": s["h"], "branches": s["one"] + more + s["two"] + born + two + three
                    + four, "from_curves": more})  # fmt: skip
    return out


def _circled(branch_sets) -> list[dict]:
    """Per height: the period of the elliptic orbit of these branches that each drop
    circles (0: none), shorter periods tried first, and the orbit's touchdown (x1, v1)."""
    out = []
    for d, bs in zip(diagrams(), branch_sets, strict=True):
        period = np.zeros(DIAGRAM_K2.size, dtype=int)  # 0: circles none
        state = np.full((DIAGRAM_K2.size, 2), np.nan)
        for b in sorted(bs, key=lambda b: b.period):
            cover = elliptic_cover([b], DIAGRAM_K2)
            for i in np.flatnonzero(cover & (period == 0)):
                sec = np.column_stack([d["diagram"].x1[i], d["diagram"].v1[i]])
                orbit = circled_orbit(THESIS_TWO_DOF, d["h"], float(DIAGRAM_K2[i]), sec, b)
                if orbit is not None:
                    period[i], state[i] = b.period, (orbit.x[0], orbit.v[0])
        out.append({"h": d["h"], "period": period, "state": state})
    return out


@persistent
def circling_followed() -> list[dict]:
    """Per drop of the diagrams: the period of the elliptic orbit of a branch of
    :func:`followed_branches` (period 1 to 4) whose island it circles.

    Returns
    -------
    list of dict
        Per height: ``h``, ``period`` (per K2 of DIAGRAM_K2, 0 where none) and
        ``state`` (per K2, the orbit's touchdown (x1, v1); NaN where none).
    """
    return _circled([e["branches"] for e in followed_branches()])


@persistent
def island_orbits() -> list[dict]:
    """Per drop of the diagrams that circles no orbit of :func:`followed_branches`:
    the elliptic orbit of period 1-6 whose island it circles, found by Newton from
    the island's centre (:func:`bouncing.orbits.search.island_orbit`).

    Returns
    -------
    list of dict
        Per height: ``h``, ``period`` (per K2 of DIAGRAM_K2, the orbit's minimal
        period, 0 where none or where a followed branch's orbit is circled) and
        ``state`` (per K2, the orbit's touchdown (x1, v1); NaN where none).
    """
    out = []
    for d, c in zip(diagrams(), circling_followed(), strict=True):
        period = np.zeros(DIAGRAM_K2.size, dtype=int)
        state = np.full((DIAGRAM_K2.size, 2), np.nan)
        for i in np.flatnonzero(c["period"] == 0):
            system = dataclasses.replace(THESIS_TWO_DOF, K2=float(DIAGRAM_K2[i]))
            sec = np.column_stack([d["diagram"].x1[i], d["diagram"].v1[i]])
            orbit = island_orbit(system, d["h"], sec, ISLAND_PERIODS)
            if orbit is not None:
                period[i], state[i] = orbit.touchdowns, (orbit.x[0], orbit.v[0])
        out.append({"h": d["h"], "period": period, "state": state})
    return out


@persistent
def every_branch() -> list[dict]:
    """Every branch found at each thesis height: the followed ones
    (:func:`followed_branches`) and those continued from the island orbits of the
    periods in CONTINUED (:func:`island_orbits`) that lie on none of them.

    Returns
    -------
    list of dict
        Per height: ``h``; ``branches`` (by period); ``from_curves`` and
        ``from_islands``, the branches started from the curves' crossings and from
        the islands' centres; ``cover``, per K2 of DIAGRAM_K2, whether some
        period-1 branch has an elliptic orbit there; ``cover_page``, the same on
        the one branch of :func:`.diagrams.diagrams`.
    """
    lo, hi, out = float(DIAGRAM_K2[0]), float(DIAGRAM_K2[-1]), []
    for f, isl, d in zip(followed_branches(), island_orbits(), diagrams(), strict=True):
        found = list(f["branches"])
        from_islands = []
        for k in CONTINUED:
            at = np.flatnonzero(isl["period"] == k)
            guesses = [(float(DIAGRAM_K2[i]), tuple(isl["state"][i])) for i in at]
            if guesses:
                known = [b for b in found if b.period == k]
                from_islands += branches(THESIS_TWO_DOF, f["h"], (lo, hi), k, seeds=0,
                                         parents=[], guesses=guesses, known=known)  # fmt: skip
        found += from_islands
        one = [b for b in found if b.period == 1]
        out.append({
            "h": f["h"], "branches": sorted(found, key=lambda b: b.period),
            "from_curves": f["from_curves"], "from_islands": from_islands,
            "cover": elliptic_cover(one, DIAGRAM_K2), "cover_page": page_cover(d),
        })  # fmt: skip
    return out


def period_counts(found) -> list[int]:
    """The number of branches of each period in CONTINUED.

    Parameters
    ----------
    found : sequence of OrbitBranch
        The branches at one height (``every_branch()[i]["branches"]``).

    Returns
    -------
    list of int
        In the order of CONTINUED.
    """
    return [sum(b.period == k for b in found) for k in CONTINUED]


def branch_counts(found) -> str:
    """The number of branches of each period in CONTINUED, in words.

    Parameters
    ----------
    found : sequence of OrbitBranch
        The branches at one height (``every_branch()[i]["branches"]``).

    Returns
    -------
    str
        For example "8 of period 1, 1 of period 2, 1 of period 3 and 0 of period 4".
    """
    words = [f"{n} of period {k}" for n, k in zip(period_counts(found), CONTINUED, strict=True)]
    return ", ".join(words[:-1]) + " and " + words[-1]
