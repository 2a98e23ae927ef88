"""The orbits page's every branch: the branches of period 1 to 4 found at each
height (by the branch search, from where the chart's bifurcation curves cross the
height on an orbit the search missed, and from the centres of the islands that
the drops circle), and which elliptic orbit each drop circles."""

from __future__ import annotations

import dataclasses

import numpy as np

from ...._parallel import ordered_map
from ....criteria import confusion
from ....diskcache import persistent
from ....lyapunov import DURATION as LYAPUNOV_DURATION
from ....models import THESIS_TWO_DOF
from ....orbits import branches, periodic_orbit
from ....orbits.branches import elliptic_cover
from ....orbits.diagram import touchdowns_within
from ....orbits.periodic import drop_energy
from ....orbits.search import (
    circled_orbit,
    circles_any,
    island_orbit,
    orbit_states,
    section_portrait,
)
from .diagrams import DIAGRAM_K2, DIAGRAM_TOUCHDOWNS, HEIGHTS, circling, diagrams, page_cover

__all__ = ["searched_branches", "followed_branches", "circling_followed", "island_orbits",
           "every_branch", "circling_every", "circling_horizon", "orbit_confusion_every",
           "named_circling", "island_periods", "period_counts", "branch_counts",
           "uncircled_portraits", "landing_speeds",
           "ISLAND_PERIODS", "CONTINUED", "PORTRAIT_CASES", "CIRCLING_RUN"]  # fmt: skip

#: Periods of the island search (:func:`bouncing.orbits.search.island_orbit`).
ISLAND_PERIODS = range(1, 7)
#: Regular drops that circle no elliptic orbit found (h in m, K2 in N/m), drawn
#: over the touchdown map's phase portrait at their spring.
PORTRAIT_CASES = ((0.5, 3700.0), (0.2, 3000.0), (1.0, 950.0))
#: The periods searched for at each height, whose island orbits are continued
#: into branches too (the periods the branch table and figures show); island
#: orbits of longer period are counted, not followed.
CONTINUED = (1, 2, 3, 4)
#: The span (s) of the exponent's run, over which the circling is tested too
#: (:func:`circling_horizon`): the two indicators judge the same touchdowns.
CIRCLING_RUN = LYAPUNOV_DURATION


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


def circling_every() -> list[dict]:
    """Per drop of the diagrams: the elliptic orbit it circles, of a followed branch
    (:func:`circling_followed`) or found from its island's centre (:func:`island_orbits`).

    Returns
    -------
    list of dict
        Per height: ``h``; ``circles`` (bool per K2 of DIAGRAM_K2); ``period`` (the
        circled orbit's period, 0 where none); ``island`` (True where the orbit was
        found from the island's centre); ``state`` (the orbit's touchdown (x1, v1),
        NaN where none).
    """
    out = []
    for c, isl in zip(circling_followed(), island_orbits(), strict=True):
        followed = c["period"] > 0
        period = np.where(followed, c["period"], isl["period"])
        state = np.where(followed[:, None], c["state"], isl["state"])
        out.append({"h": c["h"], "circles": period > 0, "period": period,
                    "island": isl["period"] > 0, "state": state})  # fmt: skip
    return out


@persistent
def circling_horizon() -> list[dict]:
    """Per drop of the diagrams that circles an elliptic orbit (:func:`circling_every`)
    over its first DIAGRAM_TOUCHDOWNS touchdowns: whether it still circles it over
    every touchdown of the exponent's run (CIRCLING_RUN s from the release).

    The test is the island search's (:func:`bouncing.orbits.search.circles_any`):
    every k-th touchdown, for some k that is a multiple of the orbit's period up to
    the longest of ISLAND_PERIODS, circles one of the orbit's points.

    Returns
    -------
    list of dict
        Per height: ``h``; ``throughout`` (bool per K2 of DIAGRAM_K2, False where
        the drop circles none); ``touchdowns`` (per K2, the touchdowns tested; 0
        where none).
    """
    out = []
    for c in circling_every():
        h = c["h"]
        at = np.flatnonzero(c["circles"])
        jobs = [(float(DIAGRAM_K2[i]), int(c["period"][i]), c["state"][i]) for i in at]
        res = ordered_map(lambda job, h=h: _throughout(h, *job), jobs)
        throughout = np.zeros(DIAGRAM_K2.size, dtype=bool)
        touchdowns = np.zeros(DIAGRAM_K2.size, dtype=int)
        for i, (keeps, n) in zip(at, res, strict=True):
            throughout[i], touchdowns[i] = keeps, n
        out.append({"h": h, "throughout": throughout, "touchdowns": touchdowns})
    return out


def _throughout(h, k2, period, state) -> tuple[bool, int]:
    """Whether the drop at (k2, h) circles its period-``period`` orbit through
    ``state`` over the exponent's run, and the touchdowns tested."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
    orbit = periodic_orbit(system, h, period, [state[0], 0.0, state[1], -1.0], max_steps=15)
    sec = touchdowns_within(system, h, CIRCLING_RUN)[:, [0, 2]]
    strides = [k for k in ISLAND_PERIODS if k % period == 0]
    return circles_any(sec, orbit_states(system, orbit)[:, [0, 2]], strides), len(sec)


def orbit_confusion_every() -> np.ndarray:
    """Circling an elliptic orbit against the Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the drop circles no
        elliptic orbit found; it circles one over its first DIAGRAM_TOUCHDOWNS
        touchdowns but not over the exponent's run (:func:`circling_horizon`); it
        circles one of a followed branch (:func:`circling_followed`) over the whole
        run; it circles one found only from its island's centre
        (:func:`island_orbits`) over the whole run.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    c = circling_every()
    island = np.concatenate([e["island"] for e in c])
    around = np.concatenate([e["circles"] for e in c])
    keeps = np.concatenate([e["throughout"] for e in circling_horizon()])
    # confusion()'s first column counts the drops of each label where the flag is set
    cols = [~around, around & ~keeps, keeps & ~island, keeps & island]
    return np.column_stack([confusion(flag, lab)[:, 0] for flag in cols])


def island_periods(label: str = "regular") -> str:
    """The periods of the orbits that the island search alone finds circled for the
    exponent's whole run (:func:`circling_horizon`), in words.

    Parameters
    ----------
    label : str, optional
        The drops' exact-flow Lyapunov label.

    Returns
    -------
    str
        For example "period 1 (307 drops), period 3 (21)"; "none" when there are none.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    c = circling_every()
    keeps = np.concatenate([t["throughout"] for t in circling_horizon()])
    period = np.concatenate([e["period"] for e in c])[
        np.concatenate([e["island"] for e in c]) & keeps & (lab == label)]  # fmt: skip
    ks, counts = np.unique(period, return_counts=True)
    words = [f"period {k} ({n}{' drops' if j == 0 else ''})"
             for j, (k, n) in enumerate(zip(ks, counts, strict=True))]  # fmt: skip
    return ", ".join(words) or "none"


def _span(k2) -> str:
    """The range "lo-hi" of stiffnesses, or its one value."""
    lo, hi = float(np.min(k2)), float(np.max(k2))
    return f"{lo:g}" if lo == hi else f"{lo:g}-{hi:g}"


def named_circling() -> dict:
    """What every branch says of the cases where the indicators disagreed, in words.

    Returns
    -------
    dict
        ``named_575`` and ``named_3670``: the drop's exact-flow label and the
        elliptic orbit it circles, if any, and for how long (:func:`circling_horizon`);
        ``chaos_circling``: where the chaotic drops that circle one for the whole
        run are; ``chaos_leaving``: where those that circle one and then leave it are.
    """
    every, horizon = circling_every(), circling_horizon()
    out = {}
    for key, keeps in (("chaos_circling", True), ("chaos_leaving", False)):
        where = [f"{int(np.sum(m))} at h = {d['h']:g} m, {_span(d['diagram'].K2[m])} N/m"
                 for d, c, t in zip(diagrams(), every, horizon, strict=True)
                 if (m := (d["labels"] == "chaotic") & c["circles"]
                     & (t["throughout"] == keeps)).any()]  # fmt: skip
        out[key] = "; ".join(where) or "none"
    i_h = HEIGHTS.index(0.2)
    d, c, t = diagrams()[i_h], every[i_h], horizon[i_h]
    for k2 in (575.0, 3670.0):
        i = int(np.argmin(np.abs(DIAGRAM_K2 - k2)))
        period = int(c["period"][i])
        how = " (found from its island's centre)" if c["island"][i] else ""
        page = " (the diagrams' branch's own)" if period == 1 and circling(d)[i] else ""
        keeps = (f"keeps circling it for all {t['touchdowns'][i]} touchdowns of the "
                 f"exponent's {CIRCLING_RUN:g} s" if t["throughout"][i] else
                 f"leaves it within the {t['touchdowns'][i]} touchdowns of the exponent's "
                 f"{CIRCLING_RUN:g} s")  # fmt: skip
        what = (f"circles an elliptic period-{period} orbit{how}{page} over its first "
                f"{DIAGRAM_TOUCHDOWNS} touchdowns and {keeps}" if period
                else "circles no elliptic orbit of period 1-6 found")  # fmt: skip
        out[f"named_{k2:g}"] = f"{k2:g} N/m at h = 0.2 m has a {d['labels'][i]} exponent and {what}"
    return out


def uncircled_portraits() -> list[dict]:
    """The drops of PORTRAIT_CASES over the touchdown map's phase portrait.

    Returns
    -------
    list of dict
        Per case: ``h``, ``K2``, the drop's exact-flow ``label``, ``period`` (of
        the elliptic orbit it circles, 0 for none), ``drop`` (its (x1, v1) at
        each touchdown of the orbit diagram) and ``portrait``
        (:func:`bouncing.orbits.search.section_portrait` from a 12 x 12 grid, 300
        touchdowns each).
    """
    out = []
    for h, k2 in PORTRAIT_CASES:
        i_h = HEIGHTS.index(h)
        d, c = diagrams()[i_h], circling_every()[i_h]
        i = int(np.argmin(np.abs(DIAGRAM_K2 - k2)))
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(DIAGRAM_K2[i]))
        out.append({
            "h": h, "K2": float(DIAGRAM_K2[i]), "label": str(d["labels"][i]),
            "period": int(c["period"][i]),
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
        orbit (``circling``), the regular drops that circle none (``none``) and the
        chaotic drops (``chaotic``).
    """
    groups = {"circling": [], "none": [], "chaotic": []}
    s = THESIS_TWO_DOF
    for d, c in zip(diagrams(), circling_every(), strict=True):
        x1, v1 = d["diagram"].x1, d["diagram"].v1
        rest = drop_energy(s, d["h"]) - 0.5 * s.M1 * v1**2 - 0.5 * s.K1 * x1**2 - s.M1 * s.g * x1
        foot = np.sqrt(np.maximum(2.0 * rest / s.M2, 0.0))
        slow = np.quantile(foot, 0.02, axis=1) / np.sqrt(2.0 * s.g * d["h"])
        regular = d["labels"] == "regular"
        groups["circling"].append(slow[regular & c["circles"]])
        groups["none"].append(slow[regular & ~c["circles"]])
        groups["chaotic"].append(slow[d["labels"] == "chaotic"])
    return {k: float(np.median(np.concatenate(v))) for k, v in groups.items()}
