"""Tests of bouncing.comparisons: records, statuses, the registry and the CLI."""

import json
import subprocess
import sys

import pytest

from bouncing import comparisons
from bouncing.comparisons import Comparison

FIELDS = {"key", "where", "quantity", "unit", "thesis", "book", "tolerance", "status", "note"}


def _c(thesis, book, tol):
    return Comparison("k", "Table 0", "q", "Hz", thesis, book, tol, "why")


def test_status_rules():
    """Within tolerance: reproduced; outside: differs; no value: not-attempted."""
    assert _c(1.0, 1.00004, 5e-5).status == "reproduced"
    assert _c(1.0, 1.0001, 5e-5).status == "differs"
    assert _c(1.0, None, 5e-5).status == "not-attempted"
    assert _c("chaotic", "chaotic", None).status == "reproduced"
    assert _c("chaotic", "regular", None).status == "differs"
    assert _c(1.0, float("nan"), 1.0).status == "differs"


def test_registry_covers_the_foundation_comparisons():
    """Natural frequencies (24), periods (24) and Chapter 2 verdicts (12) are registered."""
    recs = comparisons.records()
    keys = [r["key"] for r in recs]
    assert len(keys) == len(set(keys)), "keys must be unique"
    natural = ("omega_a1", "omega_a2", "omega_b", "omega_c")
    assert sum(k.startswith("table_3_") and k.endswith(natural) for k in keys) == 24
    assert sum(".period" in k or ".frequency" in k for k in keys) == 24
    assert sum(k.startswith("figure_2_") for k in keys) == 12
    assert all(r["status"] in comparisons.STATUSES for r in recs)
    assert all(FIELDS <= set(r) for r in recs)


def test_natural_frequencies_all_reproduced():
    """Every natural frequency of Tables 3.1, 3.10, 3.19 is reproduced."""
    assert {c.status for c in comparisons.collect("chapter3")} == {"reproduced"}


def test_unknown_section():
    """collect() rejects an unknown section by name."""
    with pytest.raises(ValueError, match="section must be one of"):
        comparisons.collect("chapter9")


def test_tables_render_as_text_html_and_myst():
    """A comparison table prints as text, HTML and a numbered MyST list-table."""
    t = comparisons.table("chapter3")
    assert "table_3_1.K2_570.omega_a1" in str(t) and "24 comparisons" in str(t)
    assert t._repr_html_().startswith('<table class="comparison">')
    md = t.numbered("tab-x", "Caption")._repr_markdown_()
    assert md.startswith("```{list-table} Caption\n:name: tab-x")


def test_cli_writes_json(tmp_path):
    """python -m bouncing reproduce --json FILE writes every record with its fields."""
    out = tmp_path / "r.json"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "bouncing",
            "reproduce",
            "--section",
            "chapter3",
            "--json",
            str(out),
        ],
        check=True,
        capture_output=True,
    )
    recs = json.loads(out.read_text())
    assert len(recs) == 24 and all(FIELDS <= set(r) for r in recs)


def test_cli_rejects_unknown_section():
    """The CLI exits with status 2 and a clear message for an unknown section."""
    proc = subprocess.run(
        [sys.executable, "-m", "bouncing", "reproduce", "--section", "nope"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and "section must be one of" in proc.stderr


def test_readme_counts_are_current():
    """The counts quoted in the README's status section match the registry."""
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text("utf-8")
    m = re.search(
        r"lists\s+(\d+)\s+comparisons:\s+(\d+)\s+reproduced\s+and\s+(\d+)\s+that\s+differ", readme
    )
    assert m, "README must quote the reproduction counts"
    counts = comparisons.table().counts()
    assert [int(g) for g in m.groups()] == [
        sum(counts.values()),
        counts["reproduced"],
        counts["differs"],
    ]


def test_sections_in_book_order():
    """Sections come in the book's order: the order chapters/__init__ imports them."""
    assert comparisons.sections() == [
        "chapter2",
        "spring_selection",
        "chapter3",
        "chapter3_spectra",
        "chapter3_relationships",
        "damping_study",
        "beyond",
        "appendix_a",
        "appendix_b",
    ]


def test_every_chapter_3_table_frequency_is_registered():
    """Each listed frequency of the 18 dominant-frequency tables has a record."""
    from bouncing import thesis
    from bouncing.dominant import DOMINANT_TABLES

    keys = {c.key for c in comparisons.collect("chapter3_spectra")}
    expected = 0
    for number in DOMINANT_TABLES:
        tab = thesis.table(number)
        for mode in ("flight", "ground", "total"):
            for row in tab.get(mode, []):
                expected += 1
                assert any(
                    k.startswith(f"table_{number.replace('.', '_')}.{mode}.")
                    and k.endswith(f"{row['i']}")
                    for k in keys
                ), (number, mode, row["i"])
    assert expected == 142
