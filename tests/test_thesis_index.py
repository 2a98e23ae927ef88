"""Tests of bouncing.book.chapters.thesis_index: every thesis figure and table has a rebuild."""

from pathlib import Path

from bouncing.book import thesis
from bouncing.book.chapters import thesis_index

BOOK = Path(__file__).resolve().parents[1] / "book"


def test_every_thesis_figure_and_table_is_rebuilt():
    """The pages' captions name every figure and table of the thesis."""
    found = thesis_index.rebuilt(BOOK)
    figures = {f["figure"] for f in thesis.values()["figures"]}
    tables = {v["table"] for k, v in thesis.values().items() if k.startswith("table_")}
    assert figures <= set(found["figures"]), sorted(figures - set(found["figures"]))
    assert tables <= set(found["tables"]), sorted(tables - set(found["tables"]))


def test_caption_numbers_expand_ranges():
    """'Thesis Tables 3.2-3.4, 3.6 and 4.1' names five tables."""
    got = thesis_index._numbers("Thesis Tables 3.2-3.4, 3.6 and 4.1: x")
    assert got == ["3.2", "3.3", "3.4", "3.6", "4.1"]
    assert thesis_index._numbers("Beyond the thesis: x") == []


def test_each_table_links_to_the_table_itself():
    """The index's link for Table N points at the table anchored table-N, not a summary."""
    for number, (_, label) in thesis_index.rebuilt(BOOK)["tables"].items():
        assert label == "table-" + number.replace(".", "-"), (number, label)


def test_index_rows_name_the_case():
    """A dominant-frequency table's row names its K2, h, system and modes."""
    table = thesis_index.index_table(BOOK, "Table")
    row = next(r for r in table.rows if r[0] == "Table 3.12")
    assert "= 445 N/m, h = 0.5 m, one-DOF" in row[1] and "total data" in row[1]
    assert "K2 = 445 N/m, h = 0.5 m" in row[2] and "<table-3-12>" in row[2]


def test_the_page_column_gives_the_sidebar_title_with_its_thesis_numbers():
    """Each row names its page as the sidebar does, thesis section numbers first."""
    found = thesis_index.rebuilt(BOOK)
    assert found["tables"]["3.12"][0] == "3.3-3.6. Spectra of the separated modes"
    assert found["figures"]["2.2"][0] == "2. Phase planes"
    assert found["tables"]["4.1"][0] == "4.3. Foot damping"
