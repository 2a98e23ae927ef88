"""Chapter 3: the natural frequencies of systems a, b and c (Tables 3.1,
3.10, 3.19)."""

from __future__ import annotations

from .. import thesis
from ..comparisons import Comparison, register
from ..modal import natural_frequencies
from ..models import TwoDOF

__all__ = ["natural_frequency_table", "comparisons", "TOLERANCE_HZ", "PIVOT"]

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


@register("chapter3", title="Chapter 3: natural frequencies", page="chapter3", label="tab-natural")
def comparisons() -> list[Comparison]:
    """Natural frequencies of systems a, b, c for the six chaotic cases.

    Returns
    -------
    list of Comparison
    """
    items = []
    for row in natural_frequency_table():
        for name, symbol in _SYMBOLS.items():
            items.append(
                Comparison(
                    key=f"table_{row['table'].replace('.', '_')}.K2_{row['K2']}.{symbol}",
                    where=f"Table {row['table']}",
                    quantity=f"{_NAMES[name]} (K2 = {row['K2']} N/m, h = {row['h']} m)",
                    unit="Hz",
                    thesis=row[name],
                    book=round(row["book"][name], 10),
                    tolerance=TOLERANCE_HZ,
                    decimals=4,
                    tolerance_reason="printed to 4 decimals: half a unit of the last digit",
                )
            )
    return items


def _pivot_row(c) -> str:
    case = c.quantity[c.quantity.index("(") + 1 : c.quantity.rindex(")")]
    return f"{c.where}, {case}"


def _pivot_column(c) -> str:
    return c.key.rsplit(".", 1)[1]


#: Grid of the natural-frequency comparisons, one row per case, one column per frequency.
PIVOT = (_pivot_row, _pivot_column)
