"""Chapter 3: the natural frequencies of systems a, b and c (Tables 3.1,
3.10, 3.19)."""

from __future__ import annotations

from ....modal import natural_frequencies
from ....models import TwoDOF
from ... import thesis
from ...comparisons import Comparison, register
from ...comparisons.format import math_text
from ...comparisons.thesis_tables import ThesisTable

__all__ = ["natural_frequency_table", "natural_tables", "comparisons", "TOLERANCE_HZ"]

_SYMBOLS = {"a1": "omega_a1", "a2": "omega_a2", "b": "omega_b", "c": "omega_c"}
_NAMES = {
    "a1": "system a, first natural frequency",
    "a2": "system a, second natural frequency",
    "b": "system b, natural frequency",
    "c": "system c, natural frequency",
}
#: printed to 4 decimals, half a unit of the last digit
TOLERANCE_HZ = 5e-5


def natural_frequency_table() -> list[dict]:
    """Thesis rows of Tables 3.1, 3.10, 3.19 with this book's values.

    Returns
    -------
    list of dict
        The thesis's row with ``book``: this book's frequencies in Hz.
    """
    out = []
    for row in thesis.natural_frequency_rows():
        book = natural_frequencies(TwoDOF(K2=row["K2"]))
        out.append({**row, "book": book})
    return out


@register("chapter3", title="Chapter 3: natural frequencies", page="chapter3", label="table-3-1")
def comparisons() -> list[Comparison]:
    """Natural frequencies of systems a, b, c for the six chaotic cases.

    Returns
    -------
    list of Comparison
    """
    items, first = [], {}
    for row in natural_frequency_table():
        for name, symbol in _SYMBOLS.items():
            key = f"table_{row['table'].replace('.', '_')}.K2_{row['K2']}.{symbol}"
            # system b (the body on the leg spring) does not depend on K2, and the
            # others repeat where two tables share a K2: the same number is counted once
            same = (symbol, None if name == "b" else row["K2"])
            derived = {"evidence": "derived", "derived_from": first[same]} if same in first else {}
            first.setdefault(same, key)
            items.append(
                Comparison(
                    key=key,
                    where=f"Table {row['table']}",
                    quantity=f"{_NAMES[name]} (K2 = {row['K2']} N/m, h = {row['h']} m)",
                    unit="Hz",
                    thesis=row[name],
                    book=round(row["book"][name], 10),
                    tolerance=TOLERANCE_HZ,
                    decimals=4,
                    tolerance_reason="printed to 4 decimals: half a unit of the last digit",
                    **derived,
                )
            )
    return items


_COLUMNS = {"a1": "ω_a1 [Hz]", "a2": "ω_a2 [Hz]", "b": "ω_b [Hz]", "c": "ω_c [Hz]"}


def natural_tables() -> list:
    """Tables 3.1, 3.10 and 3.19 in the thesis's layout, this book's values beside.

    Returns
    -------
    list of ThesisTable
        One per table: a row per K2, a column per natural frequency.
    """
    records = {c.key: c for c in comparisons()}
    out = {}
    for row in thesis.natural_frequency_rows():
        tab = row["table"]
        cells = {
            math_text(_COLUMNS[n].replace("ω", "omega")): records[
                f"table_{tab.replace('.', '_')}.K2_{row['K2']}.{sym}"
            ]
            for n, sym in _SYMBOLS.items()
        }
        out.setdefault(tab, (row["h"], []))[1].append(([f"{row['K2']}"], cells))
    return [
        ThesisTable(tab, f"natural frequencies of systems a, b and c, h = {h} m", ["K2 [N/m]"],
                    list(rows[0][1]), rows)
        for tab, (h, rows) in out.items()
    ]  # fmt: skip
