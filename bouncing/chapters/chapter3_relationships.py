"""Section 3.6: the static correction (Eqs. 3.4-3.6), the relationships the
thesis states for each case, and its two verification cases, as comparisons."""

from __future__ import annotations

from .. import thesis
from ..comparisons import Comparison, register
from ..relationships import (
    APPROX_BINS,
    CASE_KEYS,
    EQUAL_BINS,
    case_symbols,
    relationships,
    static_correction,
    verification,
)
from ..spectrum import BIN_HZ

__all__ = ["relationship_comparisons"]


def _verification_note(row) -> str:
    note = (
        f"Omega_dg - omega_c = {row['Omega_dg'] - row['omega_c']:+.4f} Hz, "
        f"omega_c - Omega_g/2 = {row['omega_c'] - row['Omega_g'] / 2:+.4f} Hz"
    )
    if row["relationship_1"] != row["thesis_relationship_1"]:
        # the thesis states no threshold for '~='; which thresholds fit its verdicts?
        s1860 = case_symbols(1860.0, 0.5)
        accepted = abs(s1860["omega_c"] - s1860["Omega_dg2"]) / BIN_HZ
        rejected = abs(row["Omega_dg"] - row["omega_c"]) / BIN_HZ
        if accepted < rejected:
            note += (
                f"; the thesis accepts {accepted:.2f} bins as '~=' at 1860 N/m and rejects "
                f"{rejected:.2f} bins here: any threshold between the two gives both of its "
                f"verdicts, this book's fixed {APPROX_BINS}-bin band does not"
            )
        else:
            note += (
                f"; the thesis accepts {accepted:.2f} bins as '~=' at 1860 N/m but rejects "
                f"{rejected:.2f} bins here: no single threshold gives both verdicts"
            )
    return note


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
            )
        )
    for row in verification():
        t = row["thesis"]
        case = f"K2 = {row['K2']:g} N/m, h = {row['h']} m"
        for sym, name, tol in (
            ("Omega_sg", "one-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("Omega_g", "corrected ground frequency (Eq. 3.6)", 0.0015),
            ("Omega_dg", "two-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("omega_c", "natural frequency of system c", 5e-5),
        ):
            items.append(
                Comparison(
                    key=f"section_3_6.verification.K2_{row['K2']:g}.{sym}",
                    where="Section 3.6 (verification)",
                    quantity=f"{name} ({case})",
                    unit="Hz",
                    thesis=t[f"{sym}_hz"],
                    book=round(row[sym], 4),
                    tolerance=round(tol + 1e-6, 6),
                    decimals=4,
                    tolerance_reason=(
                        "as for the tables (one FFT bin; Eq. 3.6 rounding; 4 decimals)"
                    ),
                )
            )
        items.append(
            Comparison(
                key=f"section_3_6.verification.K2_{row['K2']:g}.relationship_1",
                where="Section 3.6 (verification)",
                quantity=f"relationship 1, Omega_dg ~= omega_c ~= Omega_g / 2 ({case})",
                unit="",
                thesis="holds" if row["thesis_relationship_1"] else "does not hold",
                book="holds" if row["relationship_1"] else "does not hold",
                tolerance=None,
                tolerance_reason=f"each '~=' within {APPROX_BINS} FFT bins",
                note=_verification_note(row),
            )
        )
    return items
