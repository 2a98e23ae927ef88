"""Beyond the thesis, part 2: periodic orbits of the touchdown map, their stability,
orbit diagrams over K2 with every branch found, and the 0-1 test for chaos."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from ..._parallel import ordered_map
from ...criteria import confusion
from ...diskcache import persistent
from ...lyapunov import DURATION as LYAPUNOV_DURATION
from ...lyapunov import labels, lyapunov_exponents
from ...models import THESIS_TWO_DOF, TwoDOF
from ...orbits import branches, periodic_orbit, touchdown_map
from ...orbits.branches import elliptic_cover
from ...orbits.diagram import continue_branch, orbit_diagram, touchdown_sequence
from ...orbits.search import circles, circles_branch
from ...orbits.zero_one import zero_one_k, zero_one_label
from .. import thesis
from ..comparisons import Table
from ..verdicts import SECTION_TOUCHDOWNS, ZERO_ONE_TOUCHDOWNS, case_verdicts

__all__ = [
    "DIAGRAM_K2",
    "DIAGRAM_TOUCHDOWNS",
    "ZERO_ONE_TOUCHDOWNS",
    "HEIGHTS",
    "case_orbits",
    "diagrams",
    "branch_start",
    "zero_one_confusion",
    "orbit_confusion",
    "circling",
    "damped_bounces",
    "checks",
    "case_table",
    "every_branch",
    "branch_table",
    "circling_every",
    "orbit_confusion_every",
    "named_circling",
]

#: The orbit diagrams' stiffness grid (N/m) and touchdowns per drop (as the cases').
DIAGRAM_K2 = np.arange(100.0, 4000.0 + 2.5, 5.0)
DIAGRAM_TOUCHDOWNS = SECTION_TOUCHDOWNS
#: The heights of the thesis's sweeps (Figures 3.2-3.4).
HEIGHTS = tuple(s["h_m"] for s in thesis.values()["section_3_2_sweep"]["settings"])


def branch_start(h: float) -> float:
    """Where the period-1 branch at a height is first found: the thesis's
    repeated-bouncing spring of Figures 4.1-4.3 at that height.

    Parameters
    ----------
    h : float
        Dropping height in m.

    Returns
    -------
    float
        K2 in N/m.
    """
    figs = thesis.values()["chapter_4_spring_selection"]["figures"]
    return float(next(f["K2_N_per_m"] for f in figs if f["h_m"] == h))


def case_orbits() -> tuple:
    """For every two-DOF case the thesis judges: its period-1 to period-6 orbits and
    every indicator, with the book's one verdict (:func:`bouncing.book.verdicts.case_verdicts`).

    Returns
    -------
    tuple of CaseVerdict
    """
    return case_verdicts()


@persistent
def diagrams() -> list[dict]:
    """The orbit diagram, the continued period-1 branch, the Lyapunov labels and
    the 0-1 test over DIAGRAM_K2 at each thesis height.

    Returns
    -------
    list of dict
        Per height: ``h``, ``diagram`` (OrbitDiagram), ``branch`` (Branch),
        ``labels`` (exact-flow Lyapunov labels), ``zero_one`` (K per K2) and
        the thesis's ``chaotic`` and ``repeated`` choices there.
    """
    out = []
    for h in HEIGHTS:
        diagram = orbit_diagram(DIAGRAM_K2, h, DIAGRAM_TOUCHDOWNS)
        branch = continue_branch(DIAGRAM_K2, h, branch_start(h))
        lyap = lyapunov_exponents(THESIS_TWO_DOF, h, LYAPUNOV_DURATION, K2=DIAGRAM_K2)
        k01 = np.array(ordered_map(functools.partial(_zero_one, h), DIAGRAM_K2))
        cases = [c for c in thesis.verdict_cases() if c["h"] == h]
        out.append({
            "h": h, "diagram": diagram, "branch": branch,
            "labels": labels(lyap.exponent, lyap.exponent_half), "zero_one": k01,
            "chaotic": [c["K2"] for c in cases if c["thesis"] == "chaotic"],
            "repeated": [c["K2"] for c in cases if c["thesis"] != "chaotic"],
        })  # fmt: skip
    return out


def _zero_one(h, k):
    """The 0-1 test's K of the drop of the thesis's system with foot stiffness k."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k))
    return zero_one_k(touchdown_sequence(system, h, ZERO_ONE_TOUCHDOWNS)[:, 0])


def damped_bounces() -> list[dict]:
    """The touchdown map of the damped drops of Section 4.3, iterated to rest.

    Returns
    -------
    list of dict
        Per damping with a thesis count: ``C2``, ``thesis`` (its bouncing
        cycles), ``map_bounces`` (touchdowns the map carries on to a lift-off),
        ``contraction`` (geometric mean of det J per bounce), ``radius``
        (the largest absolute multiplier of the product of the Jacobians), ``dets``
        and ``liouville`` (per bounce, det J and its prediction from Liouville's
        formula) and ``speeds`` (the foot's touchdown speeds, m/s).
    """
    from ...models import drop_state
    from ...orbits import section_coordinates

    sweep = thesis.values()["chapter_4_damping_study"]["sweep"]
    rows = []
    for case in sweep["cases"]:
        if case.get("bouncing_cycles") is None:
            continue
        s = TwoDOF(K2=float(sweep["K2_N_per_m"]), C2=float(case["C2_N_s_per_m"]))
        y = drop_state(s, float(sweep["h_m"]))
        free = section_coordinates(s)
        jac, dets, liouville, speeds = np.eye(len(free)), [], [], [float(-y[3])]
        while True:
            try:
                step = touchdown_map(s, y)
            except ValueError:  # no lift-off: the drop has come to rest on the ground
                break
            j = step.jacobian[np.ix_(free, free)]
            jac = j @ jac
            dets.append(float(np.linalg.det(j)))
            # Liouville: exp(trace A t) in the ground phase, times the flux ratio
            liouville.append(float(np.exp(-s.C2 / s.M2 * step.ground_time) * y[3] / step.state[3]))
            y = step.state
            speeds.append(float(-y[3]))
        rows.append({
            "C2": s.C2, "thesis": int(case["bouncing_cycles"]), "map_bounces": len(dets),
            "contraction": float(np.exp(np.mean(np.log(np.abs(dets))))) if dets else float("nan"),
            "dets": dets, "liouville": liouville,
            "radius": float(np.max(np.abs(np.linalg.eigvals(jac)))), "speeds": speeds,
        })  # fmt: skip
    return rows


def circling(d) -> np.ndarray:
    """For one height of :func:`diagrams`: whether each drop circles the
    branch's elliptic period-1 orbit at its K2 (False off the branch).

    Parameters
    ----------
    d : dict
        One entry of :func:`diagrams`.

    Returns
    -------
    ndarray of bool
    """
    b = d["branch"]
    where = {float(k): (x, v) for k, x, v, s in zip(b.K2, b.x1, b.v1, b.stability,
                                                    strict=True) if s == "elliptic"}  # fmt: skip
    dg = d["diagram"]
    return np.array([float(k) in where and circles(np.column_stack([dg.x1[i], dg.v1[i]]),
                     where[float(k)]) for i, k in enumerate(dg.K2)], dtype=bool)  # fmt: skip


def orbit_confusion() -> np.ndarray:
    """Circling the elliptic period-1 orbit against the Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the drop does not
        circle the orbit ("chaotic"), it does ("regular").
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    around = np.concatenate([circling(d) for d in diagrams()])
    return confusion(~around, lab)


def zero_one_confusion() -> np.ndarray:
    """The 0-1 test's verdicts against the exact-flow Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the test says
        chaotic, regular.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    says = np.concatenate([[zero_one_label(k) == "chaotic" for k in d["zero_one"]]
                           for d in diagrams()])  # fmt: skip
    return confusion(says, lab)


def checks() -> dict:
    """The checks of the touchdown map and the orbits, computed.

    Returns
    -------
    dict
        ``fd_error`` (largest relative gap of the exact Jacobian to central
        differences, regular and chaotic drops), ``product_error`` (largest
        ``|m1 m2 - 1|`` over the period-1 orbits of the repeated-bouncing
        cases), ``one_dof_gap`` (s, the one-DOF period against Appendix B) and
        ``damped`` (per bounce of a damped drop: det J and the Liouville
        prediction).
    """
    from ...analytic import flight_period, ground_period
    from ...models import OneDOF, drop_state
    from ...orbits import difference_jacobian, section_coordinates

    worst = 0.0
    for k2, h in ((3080.0, 0.5), (1860.0, 0.5)):
        s = TwoDOF(K2=k2)
        y = touchdown_map(s, drop_state(s, h)).state
        free = section_coordinates(s)
        exact = touchdown_map(s, y).jacobian[np.ix_(free, free)]
        fd = difference_jacobian(s, y)
        worst = max(worst, float(np.max(np.abs(exact - fd)) / np.max(np.abs(exact))))
    products = [
        abs(complex(np.prod(o.multipliers)) - 1.0)
        for r in case_orbits() if r.thesis != "chaotic" for o in r.orbits[:1]
    ]  # fmt: skip
    one = OneDOF(M=11.0, K=570.0)
    gap = abs(periodic_orbit(one, 0.2).period - ground_period(one, 0.2) - flight_period(0.2))
    row = next(r for r in damped_bounces() if r["C2"] == 25.0)
    damped = [{"det": d, "liouville": p} for d, p in zip(row["dets"][:3], row["liouville"][:3],
                                                         strict=True)]  # fmt: skip
    return {"fd_error": worst, "product_error": max(products), "one_dof_gap": gap,
            "damped": damped}  # fmt: skip


def case_table():
    """The periodic orbits of every case the thesis judges, with the book's verdict.

    Returns
    -------
    Table
        Per case: the thesis's verdict, the orbits found (period: stability),
        the one its drop circles, the exact-flow exponent and the book's verdict.
    """
    rows = []
    for v in case_orbits():
        found = ", ".join(f"{o.touchdowns}: {o.stability}" for o in v.orbits) or "none found"
        circled = v.readings["orbit"].removeprefix("circles ")
        mark = "✓" if v.agrees else f"✗ {v.cause()}"
        mark += " (indicators disagree)" if v.agrees and v.disagree else ""
        rows.append([v.case(), v.thesis, found, circled, f"{v.exact.median:.3f} ({v.exact.label})",
                     f"{v.words} {mark}"])  # fmt: skip
    return Table(
        ["case", "thesis", "orbits found (period: stability)", "the drop circles",
         "exponent, exact flow [1/s]", "book's verdict"],
        rows,
        caption="The periodic orbits of every case the thesis judges, beside the exponent and "
        "the book's one verdict",
        name="tab-orbit-cases",
    )  # fmt: skip


@persistent
def every_branch() -> list[dict]:
    """Every period-1 branch found over the diagrams' interval at each thesis height,
    and the period-2 branches born at their flips (:func:`bouncing.orbits.branches`).

    Returns
    -------
    list of dict
        Per height: ``h``; ``branches`` (period 1 first); ``cover``, per K2 of
        DIAGRAM_K2, whether some period-1 branch has an elliptic orbit there;
        ``cover_page``, the same on the one branch of :func:`diagrams`.
    """
    lo, hi, out = float(DIAGRAM_K2[0]), float(DIAGRAM_K2[-1]), []
    for d in diagrams():
        one = branches(THESIS_TWO_DOF, d["h"], (lo, hi), 1)
        two = branches(THESIS_TWO_DOF, d["h"], (lo, hi), 2, seeds=0, parents=one)
        page = d["branch"]
        out.append({
            "h": d["h"], "branches": one + two, "cover": elliptic_cover(one, DIAGRAM_K2),
            "cover_page": np.isin(DIAGRAM_K2, page.K2[np.asarray(page.stability) == "elliptic"]),
        })  # fmt: skip
    return out


def branch_table(every) -> Table:
    """Every branch of :func:`every_branch`: its range, its ends and its bifurcations.

    Parameters
    ----------
    every : list of dict
        :func:`every_branch`.

    Returns
    -------
    Table
    """
    short = {"grazing in flight": "grazes in flight", "grazing in stance": "grazes in stance",
             "end of the interval": "interval's end", "flip": "born at a flip",
             "lost": "lost"}  # fmt: skip
    rows = []
    for e in every:
        for b in e["branches"]:
            low, high = sorted(b.ends, key=lambda end: end.K2)
            bifs = "; ".join(f"{x.kind} {x.K2:.3f}" for x in b.bifurcations) or "none"
            share = np.mean(np.asarray(b.stability) == "elliptic")
            rows.append([f"{e['h']:g}", b.period, f"{b.K2.min():.1f}-{b.K2.max():.1f}",
                         f"{short[low.kind]}, {low.K2:.3f}", f"{short[high.kind]}, {high.K2:.3f}",
                         bifs, f"{100 * share:.0f} %"])  # fmt: skip
    return Table(
        ["h [m]", "period", "K2 [N/m]", "low end [N/m]", "high end [N/m]",
         "bifurcations [N/m]", "elliptic points"],
        rows,
        caption="Every periodic branch found at the thesis's three heights (period 1 from the "
        "drops and a grid over the section, period 2 from the flips)",
        name="tab-every-branch",
    )  # fmt: skip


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
