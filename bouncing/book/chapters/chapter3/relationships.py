"""Section 3.6: the static correction (Eqs. 3.4-3.6), the relationships the
thesis states for each case, and its two verification cases, as comparisons."""

from __future__ import annotations

import re

import numpy as np

from ....spectrum import BIN_HZ
from ... import thesis
from ...comparisons import (
    Comparison,
    ComparisonTable,
    Inference,
    Table,
    collect,
    register,
    register_inference,
)
from ...comparisons.format import as_printed, math_text
from ...dominant import SYMBOL, dominant_tables
from ...held_out import interval_fit
from ...relationships import (
    APPROX_BINS,
    CASE_KEYS,
    EQUAL_BINS,
    case_symbols,
    omega_g,
    relationships,
    static_correction,
    verification,
)

__all__ = ["relationship_comparisons", "stated_table", "section_table"]


def _verification_note(row) -> str:
    note = (
        f"Omega_dg - omega_c = {row['Omega_dg'] - row['omega_c']:+.4f} Hz, "
        f"omega_c - Omega_g/2 = {row['omega_c'] - row['Omega_g'] / 2:+.4f} Hz"
    )
    if row["relationship_1"] != row["thesis_relationship_1"]:
        # the thesis states no threshold for '~='; which thresholds fit all its verdicts?
        gaps, verdicts = _band_verdicts("~=", "book")
        lo, hi = interval_fit(gaps, verdicts, APPROX_BINS).consistent_range
        if lo < hi:
            note += (
                f"; the thesis states no band for '~=': any band from {lo:.2f} to {hi:.2f} "
                f"bins gives all {len(gaps)} of its '~=' verdicts, this book's fixed "
                f"{APPROX_BINS}-bin band gives {sum(g <= APPROX_BINS for g in gaps)} 'holds' "
                f"where it has {sum(verdicts)}"
            )
        else:
            note += (
                f"; no band gives all {len(gaps)} of the thesis's '~=' verdicts on this "
                f"book's numbers (largest accepted gap {lo:.2f} bins, smallest rejected "
                f"{hi:.2f})"
            )
    return note


def _omega_g_note(K2, h, printed) -> str:
    """What the thesis's rounding of the travel time does to Eq. 3.6, computed."""
    # the thesis's arithmetic: frequency and travel time each rounded to 4
    # decimals, as printed, before Eq. 3.6
    most = float(as_printed(case_symbols(K2, h)["Omega_sg_most"], 4))
    rounded = omega_g(most, K2, h, t_st_decimals=4)
    same = as_printed(rounded, 4) == as_printed(printed, 4)
    return (
        "this book applies Eq. 3.6 unrounded; with the frequency and the travel time "
        f"each rounded to 4 decimals first, as the thesis prints them, it gives "
        f"{as_printed(rounded, 4)} Hz" + (", the thesis's value" if same else "")
    )


def _symbol_keys(K2, h) -> dict:
    """Record key of each tabulated symbol of one case (its dominant frequencies)."""
    keys = {"Omega_g": f"section_3_6.K2_{K2:g}.Omega_g"}
    for table in dominant_tables():
        if (table["K2"], table["h"]) != (K2, h):
            continue
        tab = table["table"].replace(".", "_")
        for mode, data in table["modes"].items():
            sym = SYMBOL[(table["system"], mode)]
            for row in data["rows"]:
                keys[f"{sym}{row['i']}"] = f"table_{tab}.{mode}.{sym}{row['i']}"
            if sym == "Omega_sg":
                keys["most_sg"] = f"table_{tab}.{mode}.most_dominant"
    return keys


def _derived_from(expr, keys) -> dict:
    """A relationship evaluated on the book's peaks is derived from the first
    tabulated symbol it uses (the peaks are chosen nearest the thesis's values)."""
    for name in re.findall(r"Omega_\w+", expr):
        if name in keys:
            return {"evidence": "derived", "derived_from": keys[name]}
    raise ValueError(f"relationship {expr!r} uses no tabulated symbol")


@register(
    "chapter3_relationships",
    title="Section 3.6: corrections and relationships",
    page="chapter3",
    label="tab-ch3-relationships",
)
def relationship_comparisons() -> list[Comparison]:
    """Eq. 3.6 results, the stated relationships, and the verification cases.

    Returns
    -------
    list of Comparison
    """
    items = []
    summary = thesis.values()["section_3_6_summary"]["cases"]
    sc = static_correction()
    values_570 = summary["K2_570_h_0.2"]["values"]
    for name, unit, what in (
        ("delta_st", "m", "static displacement (Eq. 3.4)"),
        ("t_st", "s", "static-displacement travel time (Eq. 3.5)"),
    ):
        items.append(
            Comparison(
                key=f"section_3_6.K2_570.{name}",
                where="Section 3.6",
                quantity=f"{what}, M = 11 kg, K = 570 N/m, h = 0.2 m",
                unit=unit,
                thesis=values_570[f"{name}_{unit}"],
                book=round(sc[name], 6),
                tolerance=5e-5,
                tolerance_reason="printed to 4 decimals: half a unit of the last digit",
                depends_on=("g",),
            )
        )  # fmt: skip
    for (K2, h), key in CASE_KEYS.items():
        printed = summary[key]["values"].get("Omega_g_hz")
        if printed is None:
            continue
        ours = case_symbols(K2, h)["Omega_g"]
        items.append(
            Comparison(
                key=f"section_3_6.K2_{K2:g}.Omega_g",
                where="Section 3.6, Eq. 3.6",
                quantity=f"corrected one-DOF ground frequency (K2 = {K2:g} N/m, h = {h} m)",
                unit="Hz",
                thesis=printed,
                book=round(ours, 4),
                tolerance=0.0015,
                tolerance_reason="the thesis rounds the travel time to 4 decimals first "
                "(up to 0.0012 Hz), from the same FFT bin",
                note=_omega_g_note(K2, h, printed),
                # Eq. 3.6 applied to the most dominant one-DOF ground frequency
                evidence="derived",
                derived_from=_symbol_keys(K2, h)["most_sg"],
            )
        )
    for row in relationships():
        items.append(
            Comparison(
                key=f"section_3_6.K2_{row['K2']:g}.relationship_{row['k']}",
                where="Section 3.6",
                quantity=f"{row['expr']} (K2 = {row['K2']:g} N/m, h = {row['h']} m)",
                unit="",
                thesis="holds",
                book="holds" if row["holds"] else "does not hold",
                tolerance=None,
                tolerance_reason=f"'~=' within {APPROX_BINS} FFT bins, '=' within {EQUAL_BINS}",
                note=(
                    f"this book: {row['book_lhs']:.4f} vs {row['book_rhs']:.4f} Hz; thesis: "
                    f"{row['thesis_lhs']:.4f} vs {row['thesis_rhs']:.4f} Hz"
                    + ("" if row["thesis_holds"] else " (outside the band even with its numbers)")
                ),
                depends_on=(f"section_3_6_band_{'approx' if row['op'] == '~=' else 'equal'}",),
                **_derived_from(row["expr"], _symbol_keys(row["K2"], row["h"])),
            )
        )
    for row in verification():
        t = row["thesis"]
        case = f"K2 = {row['K2']:g} N/m, h = {row['h']} m"
        prefix = f"section_3_6.verification.K2_{row['K2']:g}"
        for sym, name, tol in (
            ("Omega_sg", "one-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("Omega_g", "corrected ground frequency (Eq. 3.6)", 0.0015),
            ("Omega_dg", "two-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("omega_c", "natural frequency of system c", 5e-5),
        ):
            items.append(
                Comparison(
                    key=f"{prefix}.{sym}",
                    where="Section 3.6 (verification)",
                    quantity=f"{name} ({case})",
                    unit="Hz",
                    thesis=t[f"{sym}_hz"],
                    book=float(row[sym]),
                    tolerance=round(tol + 1e-6, 6),
                    decimals=4,
                    tolerance_reason=(
                        "as for the tables (one FFT bin; Eq. 3.6 rounding; 4 decimals)"
                    ),
                    **(
                        {"evidence": "derived", "derived_from": f"{prefix}.Omega_sg"}
                        if sym == "Omega_g"
                        else {}
                    ),
                )
            )
        items.append(
            Comparison(
                key=f"{prefix}.relationship_1",
                where="Section 3.6 (verification)",
                quantity=f"relationship 1, Omega_dg ~= omega_c ~= Omega_g / 2 ({case})",
                unit="",
                thesis="holds" if row["thesis_relationship_1"] else "does not hold",
                book="holds" if row["relationship_1"] else "does not hold",
                tolerance=None,
                tolerance_reason=f"each '~=' within {APPROX_BINS} FFT bins",
                note=_verification_note(row),
                evidence="derived",  # from the three frequencies above
                derived_from=f"{prefix}.Omega_dg",
                depends_on=("section_3_6_band_approx",),
            ).explained(_band_cause())
        )
    return items


def _band_cause() -> str:
    """Why a verification verdict differs: the thesis states no band for '~=', but
    when its own numbers fit every band of a range that excludes the book's, the
    difference is the book's choice of band."""
    lo, hi = interval_fit(*_band_verdicts("~=", "thesis"), APPROX_BINS).consistent_range
    return "thesis unclear" if lo <= APPROX_BINS < hi else "this book's choice"


def _band_verdicts(op: str, numbers: str) -> tuple:
    """Gaps in FFT bins and the thesis's verdicts for every relationship with ``op``.

    A chained relationship holds when its largest gap does, so that is its value.
    ``numbers`` is "book" or "thesis": whose frequencies measure the gaps.
    """
    gaps, verdicts = [], []
    for row in relationships():
        if row["op"] == op:
            gaps.append(abs(row[f"{numbers}_lhs"] - row[f"{numbers}_rhs"]) / BIN_HZ)
            verdicts.append(True)  # the thesis states every listed relationship as holding
    if op == "~=":
        for row in verification():
            t = row["thesis"]
            dg, wc, og = (
                (row["Omega_dg"], row["omega_c"], row["Omega_g"]) if numbers == "book"
                else (t["Omega_dg_hz"], t["omega_c_hz"], t["Omega_g_hz"])
            )  # fmt: skip
            gaps.append(max(abs(dg - wc), abs(wc - og / 2)) / BIN_HZ)
            verdicts.append(bool(row["thesis_relationship_1"]))
    return gaps, verdicts


def _band_keys(op: str) -> list:
    """Keys of the verdicts the band was chosen on."""
    keys = [f"section_3_6.K2_{row['K2']:g}.relationship_{row['k']}" for row in relationships()
            if row["op"] == op]  # fmt: skip
    if op == "~=":
        keys += [f"section_3_6.verification.K2_{row['K2']:g}.relationship_1"
                 for row in verification()]  # fmt: skip
    return keys


def _band_item(op: str, chosen: int) -> Inference:
    gaps, verdicts = _band_verdicts(op, "book")
    fit = interval_fit(gaps, verdicts, chosen)
    lo, hi = interval_fit(*_band_verdicts(op, "thesis"), chosen).consistent_range
    return Inference(
        name=f"section_3_6_band_{'approx' if op == '~=' else 'equal'}",
        question=f"Section 3.6: the band, in FFT bins, within which two frequencies are '{op}'",
        chosen=chosen,
        in_sample=fit.in_sample,
        held_out=fit.held_out,
        chance=fit.chance,
        n=fit.n,
        consistent_range=fit.consistent_range,
        detail=(
            f"{fit.n} thesis verdicts ({sum(verdicts)} 'holds'); gaps measured on this book's "
            f"frequencies; on the thesis's own numbers the consistent bands are "
            + (f"{lo:.2f} to {hi:.2f} bins" if np.isfinite(hi) else f"{lo:.2f} bins and wider")
            + ("; it scores no better than chance" if fit.in_sample <= fit.chance else "")
        ),
        fitted_on=_band_keys(op),
    )


@register_inference("chapter3_relationships")
def band_inference() -> list[Inference]:
    """The '~=' and '=' bands of Section 3.6, against the thesis's verdicts.

    Returns
    -------
    list of Inference
    """
    return [_band_item("~=", APPROX_BINS), _band_item("=", EQUAL_BINS)]


def stated_table() -> Table:
    """Each case's stated relationships: the thesis's numbers, this book's, the status.

    The one view of the relationship records (the rest of the section is in
    :func:`section_table`).

    Returns
    -------
    Table
    """
    records = {c.key: c for c in collect("chapter3_relationships")}
    rows = []
    for r in relationships():
        c = records[f"section_3_6.K2_{r['K2']:g}.relationship_{r['k']}"]
        mark = {"reproduced": "✓ holds", "differs": f"✗ {c.book}: {c.cause}"}[c.status]
        rows.append([f"{r['K2']:g} N/m", math_text(r["expr"]),
                     f"{r['thesis_lhs']:.4f} vs {r['thesis_rhs']:.4f}",
                     f"{r['book_lhs']:.4f} vs {r['book_rhs']:.4f}", mark])  # fmt: skip
    return Table(
        ["case (K2)", "relationship the thesis states", "thesis [Hz]", "this book [Hz]", ""],
        rows,
        caption=f"Section 3.6: each case's stated relationships ('≈' within {APPROX_BINS} FFT "
        f"bins, '=' within {EQUAL_BINS}), with the thesis's numbers and this book's",
        name="tab-ch3-stated",
    )


def section_table():
    """Section 3.6's other comparisons: Eqs. 3.4-3.6 and the verification cases.

    Returns
    -------
    NumberedTable
    """
    rows = [c for c in collect("chapter3_relationships")
            if not re.fullmatch(r"section_3_6\.K2_[\d.]+\.relationship_\d+", c.key)]  # fmt: skip
    return ComparisonTable(rows).numbered(
        "tab-ch3-relationships",
        "Section 3.6: the static correction and the verification cases",
        group=lambda c: c.where,
    )
