"""Section 4.3: a foot damper to remove chaos. Critical damping (Table 4.1),
the C2 sweep at K2 = 1860 N/m, h = 0.5 m (Figures 4.4-4.8), and the
trade-off between bounce count and time to rest."""

from __future__ import annotations

from functools import cache

import numpy as np

from .. import thesis
from ..comparisons import Comparison, register
from ..damping import count_bounces, critical_damping, settling_time, step_error
from ..models import CONTACT_LAWS, TwoDOF
from ..solvers import simulate

__all__ = [
    "DURATION",
    "BRACKET",
    "TOLERANCE",
    "VISIBLE_HOP",
    "table_4_1",
    "critical_example",
    "critical_checks",
    "sweep_cases",
    "bounce_summary",
    "tradeoff",
    "step_error",
    "comparisons",
]

#: Length of each damped run in s; C_cr does not change at 28 s. The lightest
#: dampings of the sweep (5 and 10 N s/m) have not come to rest by its end.
DURATION = 30.0
#: Search bracket for C_cr in N s/m (its top is well inside RK4's stability
#: limit at 1 ms for these springs).
BRACKET = (0.0, 1500.0)
#: Bisection tolerance for C_cr in N s/m, finer than any printed digit.
TOLERANCE = 0.01
#: Relative tolerance for comparing C_cr with Table 4.1, the thesis states no
#: search resolution; its values carry two or three significant figures.
RELATIVE_TOLERANCE = 0.05
#: A bounce whose foot clearance stays below this (m) is counted separately
#: as a "hop": the thesis's plots could not show it.
VISIBLE_HOP = 1e-3


@cache
def _critical(K2, h, law, dt=1e-3, duration=14.0):
    return critical_damping(
        TwoDOF(K2=K2, contact_law=law), h, bracket=BRACKET, tol=TOLERANCE, dt=dt,
        duration=duration,
    )  # fmt: skip


def _critical_or_none(K2, h, law):
    try:
        return _critical(K2, h, law)
    except ValueError:
        return None  # no critical damping inside the bracket


def table_4_1() -> list[dict]:
    """Rows of Table 4.1 with this book's C_cr under both contact laws.

    Returns
    -------
    list of dict
        ``K2``, ``h``, ``thesis`` and per law the critical damping (N s/m, None
        outside the bracket) and whether the bracket was monotone.
    """
    rows = []
    for row in thesis.table("4.1")["rows"]:
        out = {"K2": row["K2_N_per_m"], "h": row["h_m"], "thesis": row["C_cr_N_s_per_m"]}
        for law in CONTACT_LAWS:
            res = _critical_or_none(float(row["K2_N_per_m"]), float(row["h_m"]), law)
            out[law] = None if res is None else res.value
            out[f"{law} monotone"] = None if res is None else res.monotone
        rows.append(out)
    return rows


def critical_example() -> dict:
    """The thesis's worked example of Section 4.3 (C2 above which the drop never
    leaves the ground).

    Returns
    -------
    dict
        ``K2`` (N/m), ``h`` (m) and ``C2`` (N s/m), from the thesis's values.
    """
    ex = thesis.values()["chapter_4_damping_study"]["critical_example"]
    return {
        "K2": float(ex["K2_N_per_m"]),
        "h": float(ex["h_m"]),
        "C2": float(ex["C2_threshold_N_s_per_m"]),
    }


def critical_checks(K2: float, h: float, law: str = "linear") -> dict:
    """C_cr of one case at the default step and run, at 0.1 ms and over 28 s.

    Parameters
    ----------
    K2, h : float
        Foot stiffness (N/m) and dropping height (m).
    law : {"linear", "no-tension"}, optional
        The contact law.

    Returns
    -------
    dict
        ``default``, ``fine_step`` and ``long_run`` in N s/m.
    """
    return {
        "default": _critical(K2, h, law).value,
        "fine_step": _critical(K2, h, law, dt=1e-4).value,
        "long_run": _critical(K2, h, law, duration=28.0).value,
    }


def sweep_cases() -> list[dict]:
    """The C2 values of Figures 4.4-4.8 with the thesis's bounce counts.

    Returns
    -------
    list of dict
        ``C2``, ``figure``, ``cycles`` (None where the thesis gives none),
        ``K2`` and ``h``.
    """
    sweep = thesis.values()["chapter_4_damping_study"]["sweep"]
    return [
        {
            "C2": float(c["C2_N_s_per_m"]),
            "figure": c["figure"],
            "cycles": c.get("bouncing_cycles"),
            "K2": float(sweep["K2_N_per_m"]),
            "h": float(sweep["h_m"]),
        }
        for c in sweep["cases"]
    ]


def bounce_summary(system, h, duration=DURATION) -> dict:
    """Bounces and time to rest of one damped drop.

    Parameters
    ----------
    system : TwoDOF
        The damped system.
    h : float
        Dropping height in m.
    duration : float, optional
        Length of the run in s.

    Returns
    -------
    dict
        ``bounces`` (every lift-off), ``visible`` (those whose foot clears
        VISIBLE_HOP), ``clearances`` (m), ``settling`` (s; energy within 1 % of
        equilibrium, NaN when not reached) and the ``trajectory``.
    """
    traj = simulate(system, h, duration)
    x2 = traj.x[:, 1]
    c = traj.contact
    lift = np.flatnonzero(c[:-1] & ~c[1:]) + 1
    land = np.flatnonzero(~c[:-1] & c[1:]) + 1
    heights = []
    for start in lift:
        after = land[land > start]
        stop = after[0] if after.size else traj.n
        heights.append(float(x2[start:stop].max()))
    heights = np.array(heights)
    return {
        "bounces": count_bounces(traj),
        "visible": int(np.count_nonzero(heights >= VISIBLE_HOP)),
        "clearances": heights,
        "settling": settling_time(traj),
        "trajectory": traj,
    }


def tradeoff(C2_values, K2=1860.0, h=0.5, law="linear", duration=DURATION) -> dict:
    """Bounce count and settling time against foot damping.

    Parameters
    ----------
    C2_values : sequence of float
        Foot damping values in N s/m.
    K2, h : float, optional
        Foot stiffness (N/m) and dropping height (m).
    law : {"linear", "no-tension"}, optional
        The contact law.
    duration : float, optional
        Length of each run in s.

    Returns
    -------
    dict
        Arrays ``C2``, ``bounces``, ``visible`` and ``settling``.
    """
    bounces, visible, settle = [], [], []
    for c in C2_values:
        s = bounce_summary(TwoDOF(K2=K2, C2=float(c), contact_law=law), h, duration)
        bounces.append(s["bounces"])
        visible.append(s["visible"])
        settle.append(s["settling"])
    return {
        "C2": np.asarray(C2_values, dtype=float),
        "bounces": np.array(bounces),
        "visible": np.array(visible),
        "settling": np.array(settle),
    }


def _reading(law, key) -> dict:
    """The no-tension law is a second reading of the same thesis number."""
    if law == "linear":
        return {}
    return {"evidence": "derived", "derived_from": f"{key}.linear"}


def _ccr_note(row, law) -> str:
    monotone = (
        "bracket checked monotone"
        if row[f"{law} monotone"]
        else ("bounce count not monotone in C2 over the bracket")
    )
    book = row[law]
    note = f"bisection to {TOLERANCE:g} N s/m, {monotone}"
    if book is not None and abs(book - row["thesis"]) > RELATIVE_TOLERANCE * row["thesis"]:
        # measured here, for this case: does the threshold move with the arithmetic?
        checks = critical_checks(float(row["K2"]), float(row["h"]), law)
        note += (
            f"; with a 0.1 ms step it is {checks['fine_step']:.2f}, over a 28 s run "
            f"{checks['long_run']:.2f} N s/m; "
            "the thesis states neither its search resolution nor its contact law, so the "
            "gap may be its resolution or a difference between the models"
        )
    return note


def _count_note(summary, case) -> str:
    note = (
        f"{summary['visible']} of them lift the foot by {VISIBLE_HOP * 1e3:g} mm or more; "
        "the thesis does not define a bouncing cycle"
    )
    if summary["bounces"] != case["cycles"] and summary["visible"] == case["cycles"]:
        note += ", and counting only those gives its number"
    return note


@register(
    "damping_study",
    title="Section 4.3: foot damping",
    page="damping_study",
    label="tab-damping",
)
def comparisons() -> list[Comparison]:
    """Table 4.1 and the bounce counts of Section 4.3, under both contact laws.

    Returns
    -------
    list of Comparison
    """
    items = []
    for row in table_4_1():
        for law in CONTACT_LAWS:
            book = row[law]
            note = ""
            if book is None:
                note = (
                    f"no critical damping up to {BRACKET[1]:g} N s/m: with the ground unable "
                    "to pull, a stiff damper makes the foot leave as soon as it rebounds"
                )
            items.append(
                Comparison(
                    key=f"table_4_1.K2_{row['K2']}.C_cr.{law}",
                    where="Table 4.1",
                    quantity=(
                        f"critical damping C_cr, {law} contact (K2 = {row['K2']} N/m, "
                        f"h = {row['h']} m)"
                    ),
                    unit="N s/m",
                    thesis=float(row["thesis"]),
                    book=f"none up to {BRACKET[1]:g}" if book is None else round(book, 2),
                    tolerance=round(RELATIVE_TOLERANCE * row["thesis"], 3),
                    tolerance_reason="5 %: the thesis gives two or three significant figures "
                    "and no search resolution",
                    note=note or _ccr_note(row, law),
                    **_reading(law, f"table_4_1.K2_{row['K2']}.C_cr"),
                ).explained("thesis unclear")  # no search resolution or contact law stated
            )
    for case in sweep_cases():
        if case["cycles"] is None:
            continue
        for law in CONTACT_LAWS:
            s = bounce_summary(TwoDOF(K2=case["K2"], C2=case["C2"], contact_law=law), case["h"])
            items.append(
                Comparison(
                    key=f"section_4_3.C2_{case['C2']:g}.bounces.{law}",
                    where=f"Section 4.3 (Figure {case['figure']})",
                    quantity=(
                        f"bouncing cycles, {law} contact (K2 = {case['K2']:g} N/m, "
                        f"h = {case['h']} m, C2 = {case['C2']:g} N s/m)"
                    ),
                    unit="",
                    thesis=float(case["cycles"]),
                    book=float(s["bounces"]),
                    tolerance=0.0,
                    tolerance_reason="a count: every lift-off after the first touchdown",
                    note=_count_note(s, case),
                    **_reading(law, f"section_4_3.C2_{case['C2']:g}.bounces"),
                ).explained("thesis unclear")  # it does not define a bouncing cycle
            )
    ex = thesis.values()["chapter_4_damping_study"]["critical_example"]
    res = _critical_or_none(float(ex["K2_N_per_m"]), float(ex["h_m"]), "linear")
    items.append(
        Comparison(
            key="section_4_3.K2_570.C2_threshold",
            where="Section 4.3",
            quantity="damping above which K2 = 570 N/m, h = 0.2 m never leaves the ground "
            "(linear contact)",
            unit="N s/m",
            thesis=float(ex["C2_threshold_N_s_per_m"]),
            book=None if res is None else round(res.value, 2),
            tolerance=round(RELATIVE_TOLERANCE * ex["C2_threshold_N_s_per_m"], 3),
            tolerance_reason="as Table 4.1",
            evidence="derived",  # the same number as Table 4.1's first row
            derived_from=f"table_4_1.K2_{ex['K2_N_per_m']}.C_cr.linear",
            note="the same quantity as Table 4.1's first row; "
            + _ccr_note(
                {
                    "K2": ex["K2_N_per_m"],
                    "h": ex["h_m"],
                    "thesis": float(ex["C2_threshold_N_s_per_m"]),
                    "linear": None if res is None else res.value,
                    "linear monotone": None if res is None else res.monotone,
                },
                "linear",
            ),
        ).explained("thesis unclear")
    )
    return items
