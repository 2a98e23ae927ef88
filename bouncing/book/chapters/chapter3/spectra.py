"""Chapter 3: the dominant frequencies of the separated modes (Tables 3.2-3.26),
through the one analysis setting of :mod:`bouncing.book.dominant`."""

from __future__ import annotations

import numpy as np

from ....spectrum import BIN_HZ
from ... import thesis
from ...comparisons import Comparison, Inference, register, register_inference
from ...dominant import (
    BIN_TOLERANCE,
    RUN_DT,
    SYMBOL,
    best_setting,
    book_frequencies,
    dominant_tables,
    score,
    within,
)
from ...held_out import fft_setting_folds
from ...peak_checks import peak_check

__all__ = ["spectra_comparisons", "compare_lines", "sensitivity", "accurate_score"]


def _listed(table, mode, row, mine) -> dict:
    """Note and cause of one listed value (a missing one measured by
    :mod:`bouncing.book.peak_checks`)."""
    notes, cause = [], None
    if row.get("corrected"):
        notes.append(
            f"thesis value corrected from the printed {row['printed']} ({row['correction_id']})"
        )
    if within(mine, row["f_hz"], BIN_TOLERANCE) and not within(mine, row["f_hz"], 0):
        ours, theirs = round(mine / BIN_HZ), round(row["f_hz"] / BIN_HZ)
        notes.append(
            f"this book's nearest peak is bin {ours} ({mine:.4f} Hz), the thesis's bin "
            f"{theirs}: one bin ({BIN_HZ:.4f} Hz) {'above' if ours > theirs else 'below'}"
        )
    if not within(mine, row["f_hz"], BIN_TOLERANCE):
        check = peak_check(table, mode, row["f_hz"])
        notes.append(f"not among this book's {check.n_listed} strongest peaks; {check.text()}")
        if any(check.found.values()):
            cause = "chaos sensitivity"
        else:
            # a local maximum of ours, ranked lower: the thesis states no rule for its
            # list (said once on the page, not on every row)
            cause = "thesis unclear"
    return {"note": "; ".join(notes), "cause": cause}


def _correction(row) -> tuple:
    """The transcription's correction a thesis value rests on, if any."""
    return (row["correction_id"],) if row.get("corrected") else ()


@register(
    "chapter3_spectra",
    title="Chapter 3: dominant frequencies",
    page="chapter3",
    label="table-3-2",
)
def spectra_comparisons() -> list[Comparison]:
    """Every frequency of the dominant-frequency tables, and each starred one.

    Returns
    -------
    list of Comparison
    """
    # 1 % slack: the values are compared as printed, to 4 decimals
    tol = round((BIN_TOLERANCE + 0.01) * BIN_HZ, 6)
    reason = "the same FFT bin (100/1024 Hz) or a neighbouring one"
    items = []
    for table in dominant_tables():
        ours = book_frequencies(table)
        tab = table["table"].replace(".", "_")
        system = "two-DOF" if table["system"] == "2dof" else "one-DOF (M = 11 kg, K = K2)"
        case = f"K2 = {table['K2']:g} N/m, h = {table['h']} m"
        for mode, data in table["modes"].items():
            sym = SYMBOL[(table["system"], mode)]
            for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
                items.append(
                    Comparison(
                        key=f"table_{tab}.{mode}.{sym}{row['i']}",
                        where=f"Table {table['table']}",
                        quantity=f"{system} {mode} dominant frequency {sym}{row['i']} ({case})",
                        unit="Hz",
                        thesis=row["f_hz"],
                        book=float(mine),
                        tolerance=tol,
                        decimals=4,
                        tolerance_reason=reason,
                        thesis_printed=row["printed"] if row.get("corrected") else None,
                        **_listed(table, mode, row, mine),
                        depends_on=("fft_setting",) + _correction(row),
                        # the 0 Hz term: the mean of the data, a peak of every spectrum
                        evidence="trivial" if row["f_hz"] == 0.0 else "independent",
                    )
                )  # fmt: skip
            star = next(f"table_{tab}.{mode}.{sym}{row['i']}" for row in data["rows"]
                        if row.get("most_dominant"))  # fmt: skip
            items.append(
                Comparison(
                    key=f"table_{tab}.{mode}.most_dominant",
                    where=f"Table {table['table']}",
                    quantity=f"{system} {mode} most dominant frequency ({case})",
                    unit="Hz",
                    thesis=data["star"],
                    book=float(ours[mode]["most"]),
                    tolerance=tol,
                    decimals=4,
                    tolerance_reason=reason,
                    # the starred row of the same table: the same thesis number
                    evidence="derived",
                    derived_from=star,
                    depends_on=("fft_setting",),
                )
            )
    return items


def compare_lines(table: dict) -> list[str]:
    """Text lines: each listed thesis frequency beside this book's.

    Parameters
    ----------
    table : dict
        One of :func:`bouncing.book.dominant.dominant_tables`.

    Returns
    -------
    list of str
    """
    ours = book_frequencies(table)
    lines = []
    for mode, data in table["modes"].items():
        sym = SYMBOL[(table["system"], mode)]
        for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
            star = "*" if row.get("most_dominant") else " "
            ok = "ok" if within(mine, row["f_hz"], BIN_TOLERANCE) else "differs"
            lines.append(
                f"Table {table['table']:5s} {mode:6s} {sym}{row['i']:<3d}{star} thesis "
                f"{row['f_hz']:8.4f}  book {mine:8.4f} Hz  {ok}"
            )
        lines.append(
            f"Table {table['table']:5s} {mode:6s} most dominant: thesis {data['star']:.4f}, "
            f"book {ours[mode]['most']:.4f} Hz"
        )
    return lines


def sensitivity() -> list[dict]:
    """Do the most dominant frequencies survive a halved step and a nudged height?

    Returns
    -------
    list of dict
        One row per table and mode: ``base``, ``half_dt`` and ``nudged``
        (h + 1e-9 m) in Hz and whether any moved (``fragile``).
    """
    setting = best_setting()
    rows = []
    for table in dominant_tables():
        base = book_frequencies(table, setting)
        half = book_frequencies(table, setting, dt=RUN_DT / 2)
        nudged = book_frequencies(table, setting, dh=1e-9)
        for mode in table["modes"]:
            b, d, n = base[mode]["most"], half[mode]["most"], nudged[mode]["most"]
            rows.append(
                {
                    "table": table["table"],
                    "mode": mode,
                    "base": b,
                    "half_dt": d,
                    "nudged": n,
                    "fragile": not (within(b, d, 0) and within(b, n, 0)),
                }
            )
    return rows


def accurate_score() -> dict:
    """The chosen setting applied to RK4 at 10 us, sampled on the same grid.

    Returns
    -------
    dict
        As :func:`~bouncing.book.dominant.score`.
    """
    return score(best_setting(), dt=1e-5)


@register_inference("chapter3_spectra")
def setting_inference() -> list[Inference]:
    """The spectrum setting, chosen leave-one-case-out.

    Returns
    -------
    list of Inference
    """
    folds = fft_setting_folds()
    n = folds.total
    fitted_on = [
        f"table_{t['table'].replace('.', '_')}.{mode}.{key}"
        for t in dominant_tables()
        for mode, data in t["modes"].items()
        for key in [f"{SYMBOL[(t['system'], mode)]}{r['i']}" for r in data["rows"]
                    if r["f_hz"] != 0.0] + ["most_dominant"]
    ]  # fmt: skip
    return [
        Inference(
            name="fft_setting",
            question="Chapter 3: the spectrum setting (1 of 96), for every case",
            chosen=best_setting().label(),
            in_sample=folds.in_sample / n,
            held_out=folds.held_out / n,
            chance=folds.chance / n,
            n=n,
            detail=(
                f"{n} values (starred and listed, 0 Hz terms left out); in sample "
                f"{folds.in_sample}, held out {folds.held_out}, another case's spectrum "
                f"{folds.chance:.1f}; "
                + (
                    "every fold chose the same setting"
                    if folds.same_every_fold
                    else "folds chose: " + "; ".join(sorted(set(folds.chosen)))
                )
            ),
            fitted_on=fitted_on,
        )
    ]


def _candidates(correction: dict) -> list:
    """The FFT bins the transcription's reason leaves possible for a corrected value."""
    k = correction["k"]
    if correction["id"] == "FFT-02":  # "k=91, 92, 94 cannot be excluded"
        return [91, 92, 93, 94]
    return [k]


@register_inference("chapter3_spectra")
def correction_inference() -> list[Inference]:
    """The transcription's corrections of misprinted frequencies, against this book's peaks.

    Returns
    -------
    list of Inference
    """
    records = [c for c in spectra_comparisons() if c.thesis_printed]
    items = []
    for cid in sorted({d for c in records for d in c.depends_on if d.startswith("FFT-")}):
        corr = thesis.correction(cid)
        recs = [c for c in records if cid in c.depends_on]
        ks = _candidates(corr)

        def score(k, recs=recs):
            return float(np.mean([round(c.book / BIN_HZ) == k for c in recs]))

        items.append(Inference(
            name=f"correction_{cid}",
            question=f"Chapter 3: the printed {corr['printed']} Hz read as {corr['corrected_hz']} "
            f"Hz ({cid})",
            chosen=corr["corrected_hz"],
            in_sample=score(corr["k"]),
            held_out=None,
            chance=float(np.mean([score(k) for k in ks])),
            n=len(recs),
            consistent_range=(ks[0] * BIN_HZ, ks[-1] * BIN_HZ),
            detail=(
                f"{corr['reason']}; scored in the same bin as this book's value, as printed; "
                f"chance: the mean over the bins the digits leave possible "
                f"({', '.join(str(k) for k in ks)})"
            ),
            fitted_on=[c.key for c in recs] if len(ks) > 1 else [],
        ))  # fmt: skip
    return items
