"""Tests of bouncing.comparisons.tables and .format: how results are written for readers."""

import pytest

from bouncing import comparisons
from bouncing.comparisons import Comparison, Table, TabSet
from bouncing.comparisons.format import as_printed, math_text, printed_decimals


def _c(thesis, book, tol=0.05, **kw):
    fields = dict(key="k", where="Table 9.9", quantity="q", unit="Hz", tolerance_reason="r")
    return Comparison(thesis=thesis, book=book, tolerance=tol, **(fields | kw))


def test_values_round_half_up_as_the_thesis_prints():
    """0.78125 prints as 0.7813 (the thesis's rounding), not round-half-even's 0.7812."""
    assert as_printed(0.78125, 4) == "0.7813" and as_printed(3.90625, 4) == "3.9063"
    assert as_printed(14, 0) == "14"


@pytest.mark.parametrize(
    "value, printed, decimals",
    [(0.7813, None, 4), (14, None, 0), (20.0, None, 0), (2.832, "2.8320", 4)],
)
def test_printed_decimals(value, printed, decimals):
    """Decimals come from the printed value; integers stored as floats have none."""
    assert printed_decimals(value, printed) == decimals


def test_symbols_become_math():
    """The thesis's symbols are written as MyST math."""
    text = math_text("Omega_dg2 ~= omega_c (K2 = 570 N/m), C_cr")
    assert text == r"$\Omega_{dg2}$ ≈ $\omega_{c}$ ($K_2$ = 570 N/m), $C_{cr}$"


def test_numbered_table_shows_printed_digits_and_numbered_notes():
    """A comparison table writes values at the thesis's digits and numbers its notes."""
    rows = [_c(2.832, 2.8320001, decimals=4, note="a note"), _c(14, 15, tol=0.0, unit="")]
    md = (
        comparisons.ComparisonTable(rows).numbered("tab-x", "Thesis Table 9.9: x")._repr_markdown_()
    )
    assert ":name: tab-x" in md and "2.8320 Hz" in md and "\n  - 15\n" in md
    assert "q [1]" in md and "1. a note" in md and "exact" in md


def test_long_tables_are_grouped_and_collapsed():
    """More than LONG_TABLE rows: a labelled count per group, each group in a dropdown."""
    rows = [_c(1.0, 1.0, where=f"Table {i % 3}") for i in range(30)]
    md = comparisons.ComparisonTable(rows).numbered("tab-y", "caption")._repr_markdown_()
    assert md.count("{dropdown}") == 3 and ":name: tab-y" in md


def test_pivot_makes_a_grid():
    """A pivot writes one cell per (row, column)."""
    rows = [
        _c(1.0, 1.0, key=f"a.{k}", quantity=f"q ({r})") for r in ("r1", "r2") for k in ("x", "y")
    ]
    pivot = (lambda c: c.quantity, lambda c: c.key.split(".")[1])
    md = comparisons.ComparisonTable(rows).numbered("tab-z", "c", pivot=pivot)._repr_markdown_()
    assert md.count("1.0 / 1.0 ✓") == 0 and md.count("1 / 1 ✓") == 4


def test_table_and_tabs_render_text_and_myst():
    """Table gives aligned text and a MyST list-table; TabSet a sphinx-design tab-set."""
    t = Table(["a", "b"], [[1, "x"], [22, "y"]], caption="cap", name="tab-t", collapse="more")
    assert str(t).splitlines()[1].startswith("a ") and "{dropdown} more" in t.markdown()
    tabs = TabSet([("one", "body 1"), ("two", "body 2")])
    assert tabs._repr_markdown_().count("{tab-item}") == 2 and str(tabs) == "[tab] one\n[tab] two"
