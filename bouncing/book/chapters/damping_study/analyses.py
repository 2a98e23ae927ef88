"""Section 4.3: a foot damper to remove chaos. Critical damping (Table 4.1),
the C2 sweep at K2 = 1860 N/m, h = 0.5 m (Figures 4.4-4.8), and the
trade-off between bounce count and time to rest."""

from __future__ import annotations

from functools import cache

import numpy as np

from ....damping import bounce_summary, critical_damping, step_error
from ....diskcache import persistent
from ....models import CONTACT_LAWS, TwoDOF
from ... import thesis
from ...comparisons import (
    Comparison,
    ComparisonTable,
    Inference,
    register,
    register_inference,
)
from ...comparisons.thesis_tables import ThesisTable

__all__ = [
    "DURATION",
    "BRACKET",
    "TOLERANCE",
    "VISIBLE_HOP",
    "table_4_1",
    "critical_example",
    "critical_checks",
    "sweep_cases",
    "sweep_summary",
    "step_error",
    "comparisons",
    "table_4_1_view",
    "section_table",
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


@cache
def sweep_summary(K2: float, h: float, C2: float, law: str) -> dict:
    """One drop of the damping sweep, run once per process for every use of it.

    The records, the visible-hop inference and the page's sweep table read the
    same drops.

    Parameters
    ----------
    K2, h, C2 : float
        Foot stiffness (N/m), dropping height (m) and foot damping (N s/m).
    law : str
        The contact law, "linear" or "no-tension".

    Returns
    -------
    dict
        :func:`bouncing.damping.bounce_summary` of the run of DURATION s,
        counting visible bounces at VISIBLE_HOP.
    """
    return bounce_summary(TwoDOF(K2=K2, C2=C2, contact_law=law), h, DURATION, VISIBLE_HOP)


def _reading(law, key) -> dict:
    """The book's reading is the linear law's (the inference item ``contact_law``); the
    no-tension law's reading of the same thesis number is shown beside it, counted nowhere."""
    if law == "linear":
        return {"depends_on": ("contact_law",)}
    return {"evidence": "alternative", "derived_from": f"{key}.linear"}


def _ccr_note(row, law) -> str:
    """What was measured for one critical damping; the method is in the caption."""
    book, thesis_value = row[law], row["thesis"]
    notes = [] if row[f"{law} monotone"] else ["the bounce count is not monotone in C2"]
    if book is not None and round(book) != thesis_value:
        notes.append(f"{book:.2f} N s/m before rounding, {100 * (book / thesis_value - 1):+.1f} %")
    if book is not None and abs(book - thesis_value) > RELATIVE_TOLERANCE * thesis_value:
        # measured here, for this case: does the threshold move with the arithmetic?
        checks = critical_checks(float(row["K2"]), float(row["h"]), law)
        notes.append(
            f"with a 0.1 ms step {checks['fine_step']:.2f}, over a 28 s run "
            f"{checks['long_run']:.2f} N s/m"
        )
    return "; ".join(notes)


def _count_note(summary, case) -> str:
    note = f"{summary['visible']} clear the ground by {VISIBLE_HOP * 1e3:g} mm or more"
    if summary["bounces"] != case["cycles"] and summary["visible"] == case["cycles"]:
        note += ": the thesis's count"
    return note


@persistent
def _records() -> tuple:
    """The section's records, computed once per process."""
    return tuple(_comparisons())


@register(
    "damping_study",
    title="Section 4.3: foot damping",
    page="damping_study",
    label="table-4-1",
)
def comparisons() -> list[Comparison]:
    """Table 4.1 and the bounce counts of Section 4.3, under both contact laws.

    The linear law's records are the book's reading (the inference item ``contact_law``);
    the no-tension law's stand beside them as alternatives.

    Returns
    -------
    list of Comparison
    """
    return list(_records())


def _comparisons() -> list[Comparison]:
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
            s = sweep_summary(case["K2"], case["h"], case["C2"], law)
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


@register_inference("damping_study")
def contact_law_inference() -> list[Inference]:
    """The contact law, which the thesis does not state, against its Section 4.3 numbers.

    Returns
    -------
    list of Inference
    """
    recs = [c for c in _records() if c.key.startswith(("table_4_1.", "section_4_3.C2_"))]
    score = {law: [c.status == "reproduced" for c in recs if c.key.endswith("." + law)]
             for law in CONTACT_LAWS}  # fmt: skip
    printed = {law: sum(c.status_printed == "reproduced" for c in recs if c.key.endswith("." + law))
               for law in CONTACT_LAWS}  # fmt: skip
    mean = {law: float(np.mean(v)) for law, v in score.items()}
    n = len(score["linear"])
    return [
        Inference(
            name="contact_law",
            question="Section 4.3: the foot's contact law (linear spring-damper or no tension)",
            chosen="linear",
            in_sample=mean["linear"],
            held_out=None,
            chance=float(np.mean(list(mean.values()))),
            n=n,
            detail=(
                f"{n} numbers of Table 4.1 and Section 4.3 within the tolerance: linear "
                f"{sum(score['linear'])}, no tension {sum(score['no-tension'])} (as printed: "
                f"{printed['linear']} and {printed['no-tension']}); chance: the mean of the two "
                "laws, a choice made without looking; every number was used to choose, so none "
                "is held out"
            ),
            fitted_on=[c.key for c in recs if c.key.endswith(".linear")],
        )
    ]


def table_4_1_view() -> ThesisTable:
    """Table 4.1 in the thesis's layout: the linear law's critical damping beside the
    thesis's, and the no-tension law's reading as an alternative column.

    Returns
    -------
    ThesisTable
    """
    recs = {c.key: c for c in _records()}
    rows, alt = [], {}
    for row in table_4_1():
        key = f"table_4_1.K2_{row['K2']}.C_cr"
        other = recs[f"{key}.no-tension"]
        none = f"no critical damping up to {BRACKET[1]:g} N s/m"
        alt[f"{key}.linear"] = none if isinstance(other.book, str) else f"{other.book:.1f}"
        rows.append(([f"{row['K2']}", f"{row['h']}"], {"C_cr [N s/m]": recs[f"{key}.linear"]}))
    rule = "every bracket checked monotone" if all(r["linear monotone"] for r in table_4_1()) \
        else "brackets checked for monotony"  # fmt: skip
    caption = (f"critical system damping coefficients, linear contact, by bisection to "
               f"{TOLERANCE:g} N s/m ({rule})")  # fmt: skip
    if len(set(alt.values())) == 1:  # one reading for every row: said once, not as a column
        caption += f"; under the no-tension law: {next(iter(alt.values()))} for every case"
        alt = None
    return ThesisTable("4.1", caption, ["K2 [N/m]", "h [m]"], ["C_cr [N s/m]"], rows,
                       extra={"no tension": alt} if alt else None)  # fmt: skip


def section_table():
    """The Section 4.3 comparisons that Table 4.1 does not show: the bounce counts and
    the threshold of the thesis's example.

    Returns
    -------
    NumberedTable
    """
    rows = [c for c in _records() if not c.key.startswith("table_4_1.")]
    return ComparisonTable(rows).numbered(
        "tab-damping", "Section 4.3: bounce counts and the example's damping threshold"
    )
