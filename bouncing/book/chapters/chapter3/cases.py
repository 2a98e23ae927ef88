"""Chapter 3's six chaotic cases (Sections 3.3-3.5): per case the thesis's
six figures, rebuilt, and its listed frequencies beside this book's, laid
out as one tab per case by one loop."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ....plotting import period_diagram_figure, spectra_figure, waveform_figure
from ...comparisons import collect
from ...comparisons.thesis_tables import ThesisTable
from ...dominant import SYMBOL, best_setting, run_for, table_spectra

__all__ = ["case_title", "case_figures", "frequency_tables", "period_table", "case_tab"]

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
        One of :func:`bouncing.book.dominant.cases`.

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
        One of :func:`bouncing.book.dominant.cases`.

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
            f"spectra of the separated two-DOF data, {k2}, {h} (triangles: thesis, dots: "
            "this book)",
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


_MODE_COLUMN = {"flight": "flight mode [Hz]", "ground": "ground mode [Hz]",
                "total": "without separation [Hz]"}  # fmt: skip


def _system(table) -> str:
    if table["system"] == "2dof":
        return "two-DOF system"
    return "one-DOF system (M = 11 kg, K = K2)"


def frequency_tables(case: dict) -> list:
    """The case's dominant-frequency tables, each in the thesis's layout.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.book.dominant.cases`.

    Returns
    -------
    list of ThesisTable
        One per thesis table of the case: the index i, per mode the thesis's
        frequency (its most dominant starred), this book's and the status.
    """
    records = {c.key: c for c in collect("chapter3_spectra")}
    out = []
    for table in (case["two_dof"], case["total"], case["separated"]):
        tab = table["table"].replace(".", "_")
        modes = list(table["modes"])
        n = max(len(d["rows"]) for d in table["modes"].values())
        rows, starred = [], set()
        for i in range(1, n + 1):
            cells = {}
            for mode, data in table["modes"].items():
                sym = SYMBOL[(table["system"], mode)]
                row = next((r for r in data["rows"] if r["i"] == i), None)
                key = f"table_{tab}.{mode}.{sym}{i}"
                cells[_MODE_COLUMN[mode]] = records[key] if row else None
                if row and row.get("most_dominant"):
                    starred.add(key)
            rows.append(([str(i)], cells))
        what = " and ".join(m for m in modes) + (" modes" if len(modes) > 1 else "")
        if modes == ["total"]:
            what = "total data, without separation"
        caption = (f"dominant frequencies, {_system(table)}, {what}, K2 = {table['K2']:g} N/m, "
                   f"h = {table['h']} m (* the most dominant)")  # fmt: skip
        out.append(ThesisTable(table["table"], caption, ["i"],
                               [_MODE_COLUMN[m] for m in modes], rows, starred))  # fmt: skip
    return out


def period_table(case: dict) -> ThesisTable:
    """The case's one-DOF period-diagram table, in the thesis's layout.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.book.dominant.cases`.

    Returns
    -------
    ThesisTable
        Per mode the period (s) and the frequency (Hz) beside this book's
        (compared in Appendix B).
    """
    records = {c.key: c for c in collect("appendix_b")}
    p = case["period"]
    tab = p["table"].replace(".", "_")
    rows = [([mode], {"period [s]": records[f"table_{tab}.{mode}.period"],
                      "frequency [Hz]": records[f"table_{tab}.{mode}.frequency"]})
            for mode in ("ground", "flight")]  # fmt: skip
    caption = (f"frequencies from the period diagram, one-DOF system (M = 11 kg, K = K2), "
               f"K2 = {case['K2']:g} N/m, h = {case['h']} m")  # fmt: skip
    return ThesisTable(p["table"], caption, ["mode"], ["period [s]", "frequency [Hz]"], rows)


def case_tab(case: dict, figures: dict) -> str:
    """The MyST body of one case's tab.

    Parameters
    ----------
    case : dict
        One of :func:`bouncing.book.dominant.cases`.
    figures : dict
        :func:`case_figures` of the case, glued in the notebook under
        ``fig-<number>`` (e.g. ``fig-3-5``).

    Returns
    -------
    str
        The six figures (``{glue:figure}``), then the case's thesis tables, open:
        its three dominant-frequency tables and its period-diagram table.
    """
    parts = []
    for number, (_, caption) in figures.items():
        key = "fig-" + number.replace(".", "-")
        parts.append(f"```{{glue:figure}} {key}\n:name: {key}\n\n{caption}\n```")
    for table in [*frequency_tables(case), period_table(case)]:
        parts.append(table.markdown())
        parts.append(f"Table {table.number}: {table.summary()}.")
    return "\n\n".join(parts)
