"""Chapter 3's six chaotic cases (Sections 3.3-3.5): per case the thesis's
six figures, rebuilt, and its listed frequencies beside this book's, laid
out as one tab per case by one loop."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ..comparisons import Table
from ..comparisons.format import math_text
from ..dominant import (
    BIN_TOLERANCE,
    SYMBOL,
    best_setting,
    book_frequencies,
    run_for,
    table_spectra,
    within,
)
from ..plotting import period_diagram_figure, spectra_figure, waveform_figure

__all__ = ["case_title", "case_figures", "case_tab"]

#: Per figure kind, the function that draws it and the one that computes its data.
_DRAWN = {
    "wave_forms": (waveform_figure, run_for),
    "spectrum": (spectra_figure, table_spectra),
    "period_diagram": (period_diagram_figure, run_for),
    "total_spectrum": (spectra_figure, table_spectra),
    "separated_spectrum": (spectra_figure, table_spectra),
    "one_dof_period_diagram": (period_diagram_figure, run_for),
}


def _ref(func) -> str:
    return f"{{py:func}}`~{func.__module__}.{func.__name__}`"


def case_title(case: dict) -> str:
    """The tab title of a case.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.dominant.cases`.

    Returns
    -------
    str
        E.g. "K2 = 570 N/m, h = 0.2 m (3.3.1)".
    """
    return f"$K_2$ = {case['K2']:g} N/m, h = {case['h']} m ({case['section']})"


def _thesis_peaks(table):
    return {mode: data["listed"] for mode, data in table["modes"].items()}


def case_figures(case: dict) -> dict:
    """The six figures of one case, keyed by the thesis figure they rebuild.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.dominant.cases`.

    Returns
    -------
    dict
        Thesis figure number (e.g. "3.5") to ``(figure, caption)``; the
        caption leads with the thesis number and names the functions that
        computed and drew the figure.
    """
    setting = best_setting()
    two, total, sep = case["two_dof"], case["total"], case["separated"]
    k2, h = f"$K_2$ = {case['K2']:g} N/m", f"h = {case['h']} m"
    one = f"one-DOF system ($M_1 + M_2$ = 11 kg on {k2}, {h})"
    made = {
        "wave_forms": (
            waveform_figure(run_for(two), setting),
            f"wave forms of the separated flight-mode (top) and ground-mode (bottom) body "
            f"displacement $x_1$, two-DOF system, {k2}, {h}",
        ),
        "spectrum": (
            spectra_figure(table_spectra(two, setting), _thesis_peaks(two)),
            f"spectra of the separated two-DOF data, {k2}, {h}; triangles: the frequencies "
            "the thesis lists, dots: this book's peaks",
        ),
        "period_diagram": (
            period_diagram_figure(run_for(two)),
            f"period diagram of the two-DOF system, {k2}, {h}",
        ),
        "total_spectrum": (
            spectra_figure(table_spectra(total, setting), _thesis_peaks(total)),
            f"spectrum of the {one} without separation",
        ),
        "separated_spectrum": (
            spectra_figure(table_spectra(sep, setting), _thesis_peaks(sep)),
            f"spectra of the separated data of the {one}",
        ),
        "one_dof_period_diagram": (
            period_diagram_figure(run_for(sep)),
            f"period diagram of the {one}; its periods are compared in Appendix B",
        ),
    }
    out = {}
    for kind, (fig, text) in made.items():
        plot, data = _DRAWN[kind]
        number = case["figures"][kind]
        caption = f"Thesis Figure {number}: {text}. Drawn by {_ref(plot)} from {_ref(data)}."
        out[number] = (fig, caption)
        plt.close(fig)
    return out


def _frequency_table(case: dict) -> Table:
    rows = []
    for table in (case["two_dof"], case["total"], case["separated"]):
        ours = book_frequencies(table)
        for mode, data in table["modes"].items():
            sym = SYMBOL[(table["system"], mode)]
            for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
                star = " (most dominant)" if row.get("most_dominant") else ""
                ok = "✓" if within(mine, row["f_hz"], BIN_TOLERANCE) else "✗"
                rows.append([f"Table {table['table']}", math_text(f"{sym}{row['i']}") + star,
                             f"{row['f_hz']:.4f}", f"{mine:.4f}", ok])  # fmt: skip
    return Table(["table", "symbol", "thesis [Hz]", "this book [Hz]", ""], rows)


def case_tab(case: dict, figures: dict) -> str:
    """The MyST body of one case's tab.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.dominant.cases`.
    figures : dict
        :func:`case_figures` of the case, glued in the notebook under
        ``fig-<number>`` (e.g. ``fig-3-5``).

    Returns
    -------
    str
        The six figures (``{glue:figure}``) and the frequency table, collapsed.
    """
    parts = []
    for number, (_, caption) in figures.items():
        key = "fig-" + number.replace(".", "-")
        parts.append(f"```{{glue:figure}} {key}\n:name: {key}\n\n{caption}\n```")
    tables = ", ".join(t["table"] for t in (case["two_dof"], case["total"], case["separated"]))
    table = _frequency_table(case)
    table.collapse = f"Thesis Tables {tables}: every listed frequency beside this book's"
    parts.append(table.markdown())
    return "\n\n".join(parts)
