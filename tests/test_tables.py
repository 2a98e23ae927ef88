"""Tests of bouncing.book.comparisons.tables and .format: how results are written for readers."""

import pytest

from bouncing.book import comparisons
from bouncing.book.comparisons import Comparison, Table, TabSet
from bouncing.book.comparisons.format import as_printed, math_text, printed_decimals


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


def test_numbered_table_shows_printed_digits_and_notes_in_their_rows():
    """Values at the thesis's digits; each note in the row it explains; the label first."""
    rows = [_c(2.832, 2.8320001, decimals=4, note="a note"), _c(14, 15, tol=0.0, unit="")]
    md = (
        comparisons.ComparisonTable(rows).numbered("tab-x", "Thesis Table 9.9: x")._repr_markdown_()
    )
    assert md.startswith("(tab-x)=\n") and "2.8320 Hz" in md and "\n  - 15\n" in md
    row = md[md.index("* - q\n") :]
    assert "  - a note\n" in row.split("* - q", 2)[1]
    assert "{dropdown}" not in md and "[1]" not in md


def test_a_shared_tolerance_goes_into_the_caption():
    """A tolerance that every row shares is stated once, not repeated in a column."""
    same = [_c(1.0, 1.0, quantity=f"q{i}") for i in range(3)]
    md = comparisons.ComparisonTable(same).numbered("tab-y", "cap")._repr_markdown_()
    assert "(tolerance: ± 0.05 Hz)" in md and "  - tolerance\n" not in md
    mixed = same + [_c(1.0, 1.0, tol=0.2, quantity="q9")]
    md = comparisons.ComparisonTable(mixed).numbered("tab-y", "cap")._repr_markdown_()
    assert "  - tolerance\n" in md


def test_groups_are_open_tables():
    """With a group function, one open table per group, no count table."""
    rows = [_c(1.0, 1.0, where=f"Table {i % 3}", quantity=f"q{i}") for i in range(30)]
    md = comparisons.ComparisonTable(rows).numbered("tab-y", "cap", group=lambda c: c.where)
    md = md._repr_markdown_()
    assert md.count("```{list-table}") == 3 and "{dropdown}" not in md
    assert md.count("(tab-y)=") == 1


def test_counts_line_speaks_plainly():
    """Counts are written in words with the right number: "1 comparison", "1 differs"."""
    one = comparisons.ComparisonTable([_c(1.0, 2.0, cause="OCR")]).summary()
    assert one == "1 comparison: 1 differs"
    two = comparisons.ComparisonTable(
        [_c(1.0, 1.0, decimals=2), _c(1.0, 1.04, decimals=2)]
    ).summary()
    assert two.startswith("2 comparisons: 1 as printed, 1 within the tolerance only")


def test_thesis_table_keeps_the_thesis_layout():
    """A ThesisTable has the thesis's rows and columns, each value beside the book's, an
    anchor named after the table, the starred row marked, and no empty note column."""
    from bouncing.book.comparisons.thesis_tables import ThesisTable, anchor

    a, b = _c(2.832, 2.8320001, decimals=4, key="a"), _c(1.1719, 1.2, decimals=4, key="b")
    t = ThesisTable("3.12", "case", ["i"], ["flight [Hz]", "ground [Hz]"],
                    [(["1"], {"flight [Hz]": a, "ground [Hz]": b})], starred={"a"})  # fmt: skip
    md = t.markdown()
    assert anchor("Table 3.12") == "table-3-12" and ":name: table-3-12" in md
    assert md.startswith("```{list-table} Thesis Table 3.12: case")
    assert "2.8320*" in md and "  - 2.8320 ✓\n" in md and "  - 1.2000 ≈\n" in md
    assert "note" not in md and t.summary() == "2 values: 1 as printed, 1 within tolerance"


def test_table_and_tabs_render_text_and_myst():
    """Table gives aligned text and a MyST list-table; TabSet a sphinx-design tab-set."""
    t = Table(["a", "b"], [[1, "x"], [22, "y"]], caption="cap", name="tab-t", collapse="more")
    assert str(t).splitlines()[1].startswith("a ") and "{dropdown} more" in t.markdown()
    tabs = TabSet([("one", "body 1"), ("two", "body 2")])
    assert tabs._repr_markdown_().count("{tab-item}") == 2 and str(tabs) == "[tab] one\n[tab] two"


def test_a_cell_that_starts_like_a_list_is_escaped():
    """'2. Phase planes' in a list-table cell stays text: MyST would read a list starting at 2."""
    from bouncing.book.comparisons.format import md_cell

    assert md_cell("2. Phase planes") == "2\\. Phase planes"
    assert md_cell("- a dash") == "\\- a dash"
    assert md_cell("3.3-3.6. Spectra") == "3.3-3.6. Spectra"  # no marker: unchanged
    assert md_cell("0.7813") == "0.7813" and md_cell("a|b\nc") == "a\\|b c"


def test_thesis_table_fills_missing_cells_extra_columns_and_prefixed_notes():
    """Two value columns with an extra column each: a row missing its second value gets
    empty cells (extras too), the extra text sits beside its value ("" when the key has
    none), notes name their column when there are several, and a figure's anchor is
    figure-N-M."""
    from bouncing.book.comparisons.thesis_tables import ThesisTable, anchor

    a = _c(1.5, 1.5, key="a", note="bin")
    b = _c(2.5, 3.5, key="b", note="window")
    c = _c(0.5, 0.5, key="c")
    t = ThesisTable(
        "3.7", "two modes", ["K2 [N/m]"], ["flight [Hz]", "ground [Hz]"],
        [(["570"], {"flight [Hz]": a, "ground [Hz]": b}), (["3080"], {"flight [Hz]": c})],
        extra={"other": {"a": "1.4"}},
    )  # fmt: skip
    tab = t.table()
    assert tab.header == ["$K_2$ [N/m]", "flight [Hz]: thesis", "this book", "other",
                          "ground [Hz]: thesis", "this book", "other", "note"]  # fmt: skip
    assert tab.rows == [
        ["570", "1.5", "1.5 ✓", "1.4", "2.5", "3.5 ✗", "", "flight: bin; ground: window"],
        ["3080", "0.5", "0.5 ✓", "", "", "", "", ""],
    ]
    assert anchor("Figure 3.5") == "figure-3-5" and anchor("3.7") == tab.name == "table-3-7"
    one = ThesisTable("3.8", "one mode", ["i"], ["f [Hz]"], [(["1"], {"f [Hz]": a})])
    assert one.table().rows == [["1", "1.5", "1.5 ✓", "bin"]]  # one column: no prefix


def _six():
    """Six made-up records: as printed, an OCR difference with a printed form, a label that
    differs, one not attempted, a derived one within the tolerance only, an alternative."""
    return [
        _c(1.5, 1.5, key="a", quantity="omega_1"),
        _c(2.5, 3.5, key="b", note="bin", cause="OCR", thesis_printed="2.50"),
        _c("chaotic", "regular", None, key="c", unit="", where="Figure 2.9",
           cause="chaos sensitivity"),
        _c(1.5, None, key="d", where="Figure 2.9"),
        _c(1.5, 1.6, 0.2, key="e", evidence="derived", derived_from="a", where="Figure 2.9"),
        _c(1.5, 2.5, key="f", evidence="alternative", derived_from="b",
           cause="this book's choice"),
    ]  # fmt: skip


def test_numbered_tables_per_group_with_tolerances_statuses_and_notes():
    """Grouped by place: one open table each; a shared tolerance goes into the caption,
    several make a column; a label's tolerance reads "labels compared exactly"; a
    difference names its cause (an alternative reading neither bold nor counted); a
    group without notes has no note column; the counts close the output."""
    from bouncing.book.comparisons.tables import ComparisonTable

    md = ComparisonTable(_six(), 2).numbered("tab-x", "Some values", lambda c: c.where)
    assert md._repr_markdown_() == (
        "(tab-x)=\n\n```{list-table} Some values: Table 9.9 (tolerance: ± 0.05 Hz)\n"
        ":header-rows: 1\n:class: results\n\n* - quantity\n  - thesis\n  - this book\n"
        "  - status\n  - note\n* - omega_1\n  - 1.5 Hz\n  - 1.5 Hz\n  - ✓ as printed\n  - —\n"
        "* - q\n  - 2.50 Hz (printed 2.50)\n  - 3.50 Hz\n  - **✗ differs**: OCR\n  - bin\n"
        "* - q\n  - 1.5 Hz\n  - 2.5 Hz\n  - ✗ differs (alternative reading)\n  - —\n```\n\n\n"
        "```{list-table} Some values: Figure 2.9\n:header-rows: 1\n:class: results\n\n"
        "* - quantity\n  - thesis\n  - this book\n  - tolerance\n  - status\n"
        "* - q\n  - chaotic\n  - regular\n  - labels compared exactly\n"
        "  - **✗ differs**: chaos sensitivity\n* - q\n  - 1.5 Hz\n  - —\n  - ± 0.05 Hz\n"
        "  - not-attempted\n* - q\n  - 1.5 Hz\n  - 1.6 Hz\n  - ± 0.2 Hz\n"
        "  - ≈ within tolerance (derived)\n```\n\n\n5 comparisons: 1 as printed, 1 within the "
        "tolerance only, 2 differ; 1 of them derived from another; 1 alternative reading "
        "beside them, not counted.\n"
    )


def test_comparison_table_text_and_html_rows():
    """The text form has one row per record with its status at the tolerance and as
    printed (a dash for a label) and its notes by key under the counts; the HTML rows
    carry the status as a class and the note as a title."""
    from bouncing.book.comparisons.tables import ComparisonTable

    t = ComparisonTable(_six(), 2)
    lines = str(t).splitlines()
    assert lines[0].split() == ["key", "where", "quantity", "thesis", "book", "unit",
                                "tolerance", "status", "as", "printed", "evidence"]  # fmt: skip
    assert lines[3].split() == ["b", "Table", "9.9", "q", "2.50", "3.50", "Hz", "0.05",
                                "differs", "differs", "independent"]  # fmt: skip
    assert lines[4].split() == ["c", "Figure", "2.9", "q", "chaotic", "regular", "equal",
                                "differs", "-", "independent"]  # fmt: skip
    assert lines[6].split()[-3:] == ["reproduced", "differs", "derived"]
    assert lines[-1] == "[b] bin" and lines[-2].startswith("5 comparisons: 1 as printed")
    page = t._repr_html_()
    assert page.startswith('<table class="comparison"><thead><tr><th>key</th>')
    assert '<tr class="status-differs" title="bin"><td>b</td>' in page
    assert '<tr class="status-not-attempted" title=""><td>d</td>' in page
    assert page.endswith("not counted</p><ul><li><code>b</code>: bin</li></ul>")


def test_comparison_table_text_and_html_whole():
    """The text and HTML forms of six records, whole: aligned columns, the counts, the
    notes by key; one HTML row per record with its status class and note title."""
    from bouncing.book.comparisons.tables import ComparisonTable

    t = ComparisonTable(_six(), 2)
    assert str(t) == (
        "key  where       quantity  thesis   book     unit  tolerance  status         as prin"
        "ted     evidence\n"
        "---  ----------  --------  -------  -------  ----  ---------  -------------  -------"
        "------  -----------\n"
        "a    Table 9.9   omega_1   1.50     1.50     Hz    0.05       reproduced     reprodu"
        "ced     independent\n"
        "b    Table 9.9   q         2.50     3.50     Hz    0.05       differs        differs"
        "        independent\n"
        "c    Figure 2.9  q         chaotic  regular        equal      differs        -      "
        "        independent\n"
        "d    Figure 2.9  q         1.50     —        Hz    0.05       not-attempted  not-att"
        "empted  independent\n"
        "e    Figure 2.9  q         1.50     1.60     Hz    0.2        reproduced     differs"
        "        derived\n"
        "f    Table 9.9   q         1.50     2.50     Hz    0.05       differs        differs"
        "        alternative\n"
        "5 comparisons: 1 as printed, 1 within the tolerance only, 2 differ; 1 of them derive"
        "d from another; 1 alternative reading beside them, not counted\n"
        "[b] bin"
    )
    assert t._repr_html_() == (
        '<table class="comparison"><thead><tr><th>key</th><th>where</th><th>quantity</th><th>'
        "thesis</th><th>book</th><th>unit</th><th>tolerance</th><th>status</th><th>as printed"
        "</th><th>evidence</th></tr>"
        '</thead><tbody><tr class="status-reproduced" title=""><td>a</td><td>Table 9.9</td><t'
        "d>omega_1</td><td>1.50</td><td>1.50</td><td>Hz</td><td>0.05</td><td>reproduced</td><"
        "td>reproduced</td><td>independent</td></tr>"
        '<tr class="status-differs" title="bin"><td>b</td><td>Table 9.9</td><td>q</td><td>2.5'
        "0</td><td>3.50</td><td>Hz</td><td>0.05</td><td>differs</td><td>differs</td><td>indep"
        "endent</td></tr>"
        '<tr class="status-differs" title=""><td>c</td><td>Figure 2.9</td><td>q</td><td>chaot'
        "ic</td><td>regular</td><td></td><td>equal</td><td>differs</td><td>-</td><td>independ"
        "ent</td></tr>"
        '<tr class="status-not-attempted" title=""><td>d</td><td>Figure 2.9</td><td>q</td><td'
        ">1.50</td><td>—</td><td>Hz</td><td>0.05</td><td>not-attempted</td><td>not-attempted<"
        "/td><td>independent</td></tr>"
        '<tr class="status-reproduced" title=""><td>e</td><td>Figure 2.9</td><td>q</td><td>1.'
        "50</td><td>1.60</td><td>Hz</td><td>0.2</td><td>reproduced</td><td>differs</td><td>de"
        "rived</td></tr>"
        '<tr class="status-differs" title=""><td>f</td><td>Table 9.9</td><td>q</td><td>1.50</'
        "td><td>2.50</td><td>Hz</td><td>0.05</td><td>differs</td><td>differs</td><td>alternat"
        "ive</td></tr>"
        "</tbody></table><p>5 comparisons: 1 as printed, 1 within the tolerance only, 2 diffe"
        "r; 1 of them derived from another; 1 alternative reading beside them, not counted</p"
        "><ul><li><code>b</code>: bin</li></ul>"
    )


def test_table_and_tabs_render_whole():
    """A Table's text (caption, aligned header, rule, rows) and MyST (a dropdown round a
    named list-table with its notes); without caption or name, neither; a TabSet's
    tab-set with one tab-item per body."""
    t = Table(
        ["a", "b"],
        [[1, "x"], [22, "y"]],
        caption="cap",
        name="tab-t",
        collapse="more",
        notes=("n1",),
    )
    assert str(t) == "cap\na   b\n--  -\n1   x\n22  y"
    assert t.markdown() == (
        "::::{dropdown} more\n"
        "```{list-table} cap\n"
        ":name: tab-t\n"
        ":header-rows: 1\n"
        ":class: results\n"
        "\n"
        "* - a\n"
        "  - b\n"
        "* - 1\n"
        "  - x\n"
        "* - 22\n"
        "  - y\n"
        "```\n"
        "\n"
        "1. n1\n"
        "::::\n"
    )
    bare = Table(["a", "b"], [[1, "x"]])
    assert str(bare) == "a  b\n-  -\n1  x"
    assert bare.markdown() == (
        "```{list-table}\n:header-rows: 1\n:class: results\n\n* - a\n  - b\n* - 1\n  - x\n```\n"
    )
    tabs = TabSet([("one", "body 1\n"), ("two", bare.markdown())])
    assert tabs._repr_markdown_() == (
        "::::::{tab-set}\n:::::{tab-item} one\nbody 1\n:::::\n:::::{tab-item} two\n"
        + bare.markdown()  # compared in full just above
        + ":::::\n::::::\n"
    )


def test_numbered_table_of_one_group_with_places_exact_and_unitless_tolerances():
    """Without groups: one table under the bare caption; records from two places get an
    "in the thesis" column; a tolerance of 0 reads "exact", one without a unit has none;
    a cause is named only where a record differs; two alternatives are "readings"."""
    from bouncing.book.comparisons.tables import ComparisonTable

    recs = [
        _c(1.5, 1.5, key="a", where="Table 1", unit="", cause="OCR"),
        _c(2.0, 2.0, 0.0, key="b", where="Table 2"),
        _c(1.5, 2.5, key="c", where="Table 1", evidence="alternative", derived_from="a"),
        _c(1.5, 3.5, key="d", where="Table 2", evidence="alternative", derived_from="a"),
    ]
    md = ComparisonTable(recs, 2).numbered("tab-y", "Cap")._repr_markdown_()
    assert md == (
        "(tab-y)=\n"
        "\n"
        "```{list-table} Cap\n"
        ":header-rows: 1\n"
        ":class: results\n"
        "\n"
        "* - in the thesis\n"
        "  - quantity\n"
        "  - thesis\n"
        "  - this book\n"
        "  - tolerance\n"
        "  - status\n"
        "* - Table 1\n"
        "  - q\n"
        "  - 1.5\n"
        "  - 1.5\n"
        "  - ± 0.05\n"
        "  - ✓ as printed\n"
        "* - Table 2\n"
        "  - q\n"
        "  - 2 Hz\n"
        "  - 2 Hz\n"
        "  - exact\n"
        "  - ✓ as printed\n"
        "* - Table 1\n"
        "  - q\n"
        "  - 1.5 Hz\n"
        "  - 2.5 Hz\n"
        "  - ± 0.05 Hz\n"
        "  - ✗ differs (alternative reading)\n"
        "* - Table 2\n"
        "  - q\n"
        "  - 1.5 Hz\n"
        "  - 3.5 Hz\n"
        "  - ± 0.05 Hz\n"
        "  - ✗ differs (alternative reading)\n"
        "```\n"
        "\n"
        "\n"
        "2 comparisons: 2 as printed; 2 alternative readings beside them, not counted.\n"
    )


def test_thesis_table_row_missing_its_first_value_keeps_the_second():
    """A row without its first column's value still shows the second (and its note, named
    by the column's words before the unit); one value reads "1 value"."""
    from bouncing.book.comparisons.thesis_tables import ThesisTable

    a = _c(2.5, 2.5, key="a", note="window")
    t = ThesisTable("3.8", "modes", ["K2 [N/m]"], ["flight mode [Hz]", "ground mode [Hz]"],
                    [(["570"], {"ground mode [Hz]": a})])  # fmt: skip
    assert t.table().rows == [["570", "", "", "2.5", "2.5 ✓", "ground mode: window"]]
    assert t.summary() == "1 value: 1 as printed"


def test_display_value_writes_labels_as_they_are_and_numbers_as_printed():
    """A label is written as it is, and so is any value of a comparison whose thesis value
    is a label; a number takes the thesis's printed decimals; None is an em dash."""
    from bouncing.book.comparisons.format import display_value

    label = _c("chaotic", "regular", None, unit="")
    assert display_value(label, "regular") == "regular" and display_value(label, 0.5) == "0.5"
    number = _c(1.50, 1.5, thesis_printed="1.50")
    assert display_value(number, 1.234) == "1.23" and display_value(number, "n/a") == "n/a"
    assert display_value(number, None) == "\u2014"


def test_stack_shows_its_parts_one_after_another_and_tables_their_text():
    """A Stack's text and MyST are its parts' joined by a blank line (MyST stripped and
    ending in one newline); a thesis table and a numbered table print as their tables."""
    from bouncing.book.comparisons.tables import ComparisonTable, Stack
    from bouncing.book.comparisons.thesis_tables import ThesisTable

    a, b = Table(["a"], [[1]]), Table(["b"], [[2]])
    s = Stack([a, b])
    assert str(s) == repr(s) == "a\n-\n1\n\nb\n-\n2"
    assert s._repr_markdown_() == a.markdown().strip() + "\n\n" + b.markdown().strip() + "\n"
    t = ThesisTable("3.8", "modes", ["K2 [N/m]"], ["f [Hz]"], [(["570"], {"f [Hz]": _c(1.5, 1.5)})])
    assert str(t) == repr(t) == str(t.table())
    n = ComparisonTable([_c(1.5, 1.5)]).numbered("tab-n", "Cap")
    assert str(n) == repr(n) == str(n.table)


def test_text_keeps_an_empty_first_cell_and_html_lists_notes_only_when_there_are_some():
    """A row starting with an empty cell keeps its indent; the HTML lists every note, one
    item each, and has no list when there is none."""
    from bouncing.book.comparisons.tables import ComparisonTable

    assert str(Table(["a", "b"], [["", "x"]])).splitlines()[-1] == "   x"
    two = ComparisonTable([_c(1.5, 2.5, key="p", note="n1", cause="OCR"),
                           _c(1.5, 2.5, key="q", note="n2", cause="OCR")])  # fmt: skip
    assert two._repr_html_().endswith(
        "<ul><li><code>p</code>: n1</li><li><code>q</code>: n2</li></ul>"
    )
    assert ComparisonTable([_c(1.5, 1.5)])._repr_html_().endswith("</p>")
