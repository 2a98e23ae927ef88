"""Tests of bouncing.book.comparisons: records, statuses, the registry and the CLI."""

import importlib
import json
import math
import re
import subprocess
import sys

import pytest

from bouncing.book import comparisons
from bouncing.book.comparisons import Comparison

#: The module of the summary page (the package's `summary` is a function), to patch.
SUMMARY = importlib.import_module("bouncing.book.comparisons.summary")

FIELDS = {"key", "where", "quantity", "unit", "thesis", "book", "tolerance", "status", "note",
          "status_printed", "evidence", "derived_from", "cause", "depends_on"}  # fmt: skip
INFERENCE_FIELDS = {"name", "chosen", "in_sample", "held_out", "chance", "consistent_range",
                    "fitted_on"}  # fmt: skip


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
    assert md.startswith("(tab-x)=\n\n```{list-table} Caption")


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
    data = json.loads(out.read_text())
    assert set(data) == {"records", "inference"}
    assert len(data["records"]) == 24 and all(FIELDS <= set(r) for r in data["records"])


def test_cli_prints_every_section_with_its_inference_items():
    """python -m bouncing reproduce prints the table, every inference item (one fitted on
    every answer has none held out) and the headline."""
    proc = subprocess.run(
        [sys.executable, "-m", "bouncing", "reproduce"], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("inference ")]
    assert len(lines) == len(comparisons.inference())
    assert any("held out none" in ln for ln in lines)
    assert "orbits.K2_195.h_0.5.circles" in proc.stdout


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
    from bouncing.book.comparisons.evidence import headline

    head = headline(comparisons.collect(), comparisons.in_sample())
    ind, oos = head.independent(), head.out_of_sample
    m = re.search(
        r"(\d+)\s+of\s+the\s+\d+\s+comparisons\s+are\s+independent\s+evidence,\s+and\s+(\d+)"
        r"\s+of\s+those\s+are\s+out\s+of\s+sample[^:]*:\s+(\d+)\s+are\s+reproduced\s+at\s+the"
        r"\s+thesis's\s+printed\s+precision\s+\(labels\s+exactly\),\s+(\d+)\s+within\s+the"
        r"\s+analysis\s+tolerance,\s+and\s+(\d+)\s+differ",
        readme,
    )
    assert m, "README must give the out-of-sample headline at both levels"
    assert [int(g) for g in m.groups()] == [
        sum(ind.values()),
        sum(oos.values()),
        oos["as printed"],
        oos["as printed"] + oos["within tolerance"],
        oos["differs"],
    ]
    m = re.search(
        r"all\s+(\d+)\s+independent\s+comparisons,\s+(\d+)\s+are\s+reproduced\s+as\s+printed,"
        r"\s+(\d+)\s+within\s+the\s+tolerance\s+and\s+(\d+)\s+differ",
        readme,
    )
    assert m, "README must give the independent headline at both levels"
    assert [int(g) for g in m.groups()] == [
        sum(ind.values()),
        ind["as printed"],
        ind["as printed"] + ind["within tolerance"],
        ind["differs"],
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
        "orbits",
        "appendix_a",
        "appendix_b",
    ]


def test_every_chapter_3_table_frequency_is_registered():
    """Each listed frequency of the 18 dominant-frequency tables has a record."""
    from bouncing.book import thesis
    from bouncing.book.dominant import DOMINANT_TABLES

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


def test_status_printed_rounds_half_up_at_the_printed_digit():
    """Printed level: book rounded half up to the thesis's last printed digit must equal it."""
    c = Comparison("k", "Table 0", "q", "Hz", 0.7813, 0.78125, 0.1, "bin", decimals=4)
    assert c.status_printed == "reproduced"  # round-half-even would give 0.7812
    assert _c(2.4317, 2.43178, 0.0015).status_printed == "differs"
    assert _c(2.4317, 2.43178, 0.0015).status == "reproduced"
    assert _c("chaotic", "chaotic", None).status_printed is None


def test_collect_takes_the_cached_registry_and_computes_only_what_is_not_there(monkeypatch):
    """With the registry cached, collect() reads it (all or one section) and computes
    nothing; without it, all sections are computed together and one section on its own."""
    from types import SimpleNamespace

    R = importlib.import_module("bouncing.book.comparisons.registry")
    names = comparisons.sections()
    cached = {"records": {n: [f"cached {n}"] for n in names}}

    def nothing():
        raise AssertionError("computed although cached")

    monkeypatch.setattr(R, "_cached", lambda: cached)
    monkeypatch.setattr(R, "_compute_all", nothing)
    monkeypatch.setattr(R, "section", lambda n: SimpleNamespace(name=n, provider=nothing))
    assert R.collect() == [f"cached {n}" for n in names]
    assert R.collect(names[1]) == [f"cached {names[1]}"]
    computed = {"records": {n: [f"computed {n}"] for n in names}}
    monkeypatch.setattr(R, "_cached", lambda: None)
    monkeypatch.setattr(R, "_compute_all", lambda: computed)
    monkeypatch.setattr(
        R, "section", lambda n: SimpleNamespace(name=n, provider=lambda: iter([f"own {n}"]))
    )
    assert R.collect() == [f"computed {n}" for n in names]
    assert R.collect(names[1]) == [f"own {names[1]}"]


def test_printed_decimals_and_units_of_values_as_printed():
    """A printed integer has 0 decimals, a closing bracket is not a digit; the unit is
    10^-decimals whenever there are decimals or the value is not whole, trailing zeros of
    a whole number count only without decimals."""
    from bouncing.book.comparisons.format import printed_decimals, printed_unit

    assert printed_decimals(420.0, "420") == 0
    assert printed_decimals(2.43, "2.43)") == 2
    assert printed_decimals(0.5, " 0.50 Hz") == 2
    assert printed_unit(2.43, 2) == 0.01
    assert printed_unit(420.0, 1) == 0.1
    assert printed_unit(250.5, 0) == 1.0
    assert printed_unit(420.0, 0) == 10.0


def test_a_comparison_keeps_its_dependencies_and_takes_a_cause_only_if_it_differs():
    """depends_on is kept as a tuple (a list in the record, with status and status_printed);
    derived_from is refused without 'derived' or 'alternative' in one message; a cause is
    attached to a differing comparison only, and the rest come back as they are."""
    c = Comparison("k", "T", "q", "Hz", 1.0, 1.5, 0.1, "r", depends_on=["a", "b"], decimals=1)
    assert c.depends_on == ("a", "b")
    rec = c.record()
    assert (rec["depends_on"], rec["status"], rec["status_printed"]) == (
        ["a", "b"], "differs", "differs")  # fmt: skip
    explained = c.explained("OCR")
    assert explained.cause == "OCR" and explained.book == 1.5 and c.cause is None
    same = _c(1.0, 1.0, 0.1)
    assert same.explained("OCR") is same
    with pytest.raises(ValueError) as refused:
        Comparison("k", "T", "q", "", 1.0, 1.0, 0.1, "r", derived_from="x")
    assert str(refused.value) == (
        "k: derived_from is required with evidence='derived' or 'alternative' and only then"
    )


def test_a_value_not_finite_is_printed_as_a_dash():
    """as_printed writes NaN and infinities as an em dash, not as digits."""
    from bouncing.book.comparisons.format import as_printed

    assert [as_printed(v, 2) for v in (float("nan"), float("inf"), 0.125)] == ["—", "—", "0.13"]


def test_printed_unit_of_integers():
    """420 has two significant figures (unit 10); 20 keeps two (unit 1); counts are exact."""
    assert _c(420.0, 411.9, 21.0).unit_printed == 10.0
    assert _c(420.0, 416.0, 21.0).status_printed == "reproduced"
    assert _c(20.0, 21.29, 1.0).unit_printed == 1.0
    assert _c(20.0, 21.29, 1.0).status_printed == "differs"
    assert _c(14.0, 15.0, 0.0).status_printed == "differs"
    assert _c(14.0, 14.0, 0.0).status_printed == "reproduced"


def test_derived_needs_its_source():
    """evidence='derived' requires derived_from, and an unknown cause is rejected."""
    with pytest.raises(ValueError, match="derived_from"):
        Comparison("k", "T", "q", "", 1.0, 1.0, 0.1, "r", evidence="derived")
    with pytest.raises(ValueError, match="evidence must be one of"):
        Comparison("k", "T", "q", "", 1.0, 1.0, 0.1, "r", evidence="maybe")
    with pytest.raises(ValueError, match="cause must be one of"):
        Comparison("k", "T", "q", "", 1.0, 2.0, 0.1, "r", cause="bad luck")


def test_every_record_is_classified():
    """Every difference names a cause; every derived record points at a registered key."""
    recs = comparisons.records()
    keys = {r["key"] for r in recs}
    for r in recs:
        assert r["evidence"] in comparisons.EVIDENCE
        if r["status"] == "differs":
            assert r["cause"] in comparisons.CAUSES, r["key"]
        else:
            assert r["cause"] is None, r["key"]
        if r["evidence"] in ("derived", "alternative"):
            assert r["derived_from"] in keys, (r["key"], r["derived_from"])
        if r["tolerance"] is None:
            assert r["status_printed"] is None
    trivial = [r for r in recs if r["evidence"] == "trivial"]
    assert len(trivial) == 30 and all(r["thesis"] == 0.0 for r in trivial)


def test_no_note_blames_the_thesis_without_a_printed_check():
    """A note that says 'inconsistent' or 'error' of the thesis prints the number that shows it."""
    import re

    for r in comparisons.records():
        if re.search(r"inconsisten|error of the thesis|thesis's error", r["note"]):
            assert re.search(r"\d+\.\d+", r["note"]), r["key"]
            assert r["cause"] == "thesis inconsistent", r["key"]


def test_inference_items():
    """Each fitted choice reports in-sample, held-out and chance agreement within [0, 1]."""
    items = [i.record() for i in comparisons.inference()]
    names = {i["name"] for i in items}
    assert {
        "fft_setting",
        "section_3_6_band_approx",
        "spring_selection_high_percentile",
        "spring_selection_low_percentile",
    } <= names
    for i in items:
        assert INFERENCE_FIELDS <= set(i)
        for k in ("in_sample", "held_out", "chance"):
            assert i[k] is None and k == "held_out" or 0.0 <= i[k] <= 1.0, (i["name"], k)
    fft = next(i for i in items if i["name"] == "fft_setting")
    # the held-out score cannot beat the in-sample one, and chance lies far below both
    assert fft["chance"] < 0.5 * fft["held_out"] <= 0.5 * fft["in_sample"]
    band = next(i for i in items if i["name"] == "section_3_6_band_approx")
    lo, hi = band["consistent_range"]
    assert lo < hi  # a band exists that gives every one of the thesis's verdicts


def test_headline_counts_independent_evidence():
    """The headline splits the records into independent, derived and trivial at three levels."""
    from bouncing.book.comparisons.evidence import headline

    h = headline(comparisons.collect())
    assert sum(sum(v.values()) for v in h.by_evidence.values()) == h.total
    ind = h.independent()
    assert ind["as printed"] > ind["within tolerance"] > 0
    counted = [c for c in comparisons.collect() if c.evidence != "alternative"]
    assert sum(h.causes.values()) == sum(c.status == "differs" for c in counted)


def test_each_result_is_counted_once():
    """A number another record implies is derived from it: the starred rows, system b's
    K2-independent frequency, and flight periods (Eq. B.3 depends on h only)."""
    recs = {c.key: c for c in comparisons.collect()}
    starred = [c for c in recs.values() if c.key.endswith(".most_dominant")]
    assert len(starred) == 30
    for c in starred:
        src = recs[c.derived_from]
        assert c.evidence == "derived" and src.thesis == c.thesis and src.where == c.where
    omega_b = [c for c in recs.values() if c.key.endswith(".omega_b")]
    assert sum(c.evidence == "independent" for c in omega_b) == 1
    flights = [c for c in recs.values() if c.key.endswith(".flight.period")]
    heights = {c.quantity.rsplit("h = ", 1)[1] for c in flights}
    assert sum(c.evidence == "independent" for c in flights) == len(heights) == 3
    # no two independent records of one thesis table carry the same thesis and book values
    seen = {}
    for c in recs.values():
        if c.evidence == "independent" and c.numeric:
            what = re.sub(r"\s*\([^)]*\)", "", c.quantity).rstrip("0123456789")
            key = (c.where, c.thesis, c.book, what)
            assert key not in seen, (c.key, seen.get(key))
            seen[key] = c.key


def test_every_value_off_at_the_printed_digit_has_a_note():
    """A record reproduced only within the tolerance, or not at all, explains itself."""
    for c in comparisons.collect():
        if c.numeric and c.status_printed == "differs":
            assert c.note, c.key


def test_in_sample_records_exist_and_out_of_sample_lead_the_headline():
    """Every record a choice was fitted on exists; the headline counts the others first."""
    from bouncing.book.comparisons.evidence import headline

    keys = {c.key for c in comparisons.collect()}
    fitted = comparisons.in_sample()
    assert fitted and fitted <= keys, sorted(fitted - keys)[:5]
    h = headline(comparisons.collect(), fitted)
    assert 0 < sum(h.out_of_sample.values()) < sum(h.independent().values())
    assert h.lines()[0].startswith("independent and out of sample")


def test_every_choice_is_an_inference_item():
    """g, the contact law, the exponent cut-offs, the range rule, the corrections and the
    fitted settings each report their scores."""
    names = {i.name for i in comparisons.inference()}
    assert {"g", "contact_law", "exponent_chaotic_above", "exponent_regular_below",
            "spring_selection_range_rule", "correction_FFT-02", "repeated_spread",
            "visible_hop"} <= names  # fmt: skip


def test_records_that_rest_on_a_correction_say_so():
    """A thesis value corrected from its printed form names the correction it rests on."""
    for c in comparisons.collect():
        if c.thesis_printed:
            assert any(d.startswith(("FFT-", "OCR-")) for d in c.depends_on), c.key


def _summary_page(monkeypatch, regs):
    """The summary page over made-up sections ``regs`` (name: records); no page computed."""
    from bouncing.book.comparisons.registry import Section

    monkeypatch.setattr(SUMMARY, "collect", lambda name=None: regs[name] if name else
                        [c for v in regs.values() for c in v])  # fmt: skip
    monkeypatch.setattr(SUMMARY, "sections", lambda: list(regs))
    monkeypatch.setattr(SUMMARY, "section", lambda name: Section(
        name, f"Section {name.upper()}", f"page_{name}", f"tab-{name}", None))  # fmt: skip
    monkeypatch.setattr(SUMMARY, "in_sample", lambda name=None: frozenset())
    return SUMMARY.SummaryPage()


@pytest.fixture
def small_registry(monkeypatch):
    """The summary page over two made-up sections (no page computed): a as printed,
    an OCR difference and an alternative reading; a derived difference and a 0 Hz term."""
    regs = {
        "a": [Comparison("t1.a", "Table 1", "omega", "Hz", 1.5, 1.5, 0.01, "bin"),
              Comparison("t2.b", "Table 2", "area", "m^2/s", 2.0, 2.6, 0.01, "bin",
                         note="the band differs", cause="OCR"),
              Comparison("t2.c", "Table 2", "area, other band", "m^2/s", 2.0, 3.0, 0.01, "bin",
                         evidence="alternative", derived_from="t2.b",
                         cause="this book's choice")],
        "b": [Comparison("t3.d", "Figure 3", "period", "s", 0.4, 0.5, 0.01, "step",
                         evidence="derived", derived_from="t1.a", cause="discretisation",
                         note="a step"),
              Comparison("t3.e", "Figure 3", "dc", "Hz", 0.0, 0.0, 0.01, "bin",
                         evidence="trivial")],
    }  # fmt: skip
    return _summary_page(monkeypatch, regs)


def test_summary_differences_word_labels_lost_sources_and_the_0_hz_term(monkeypatch):
    """A label's difference carries no unit; a derived record whose source is not in the
    registry names none; a 0 Hz term that differs says so; each group's table shows four
    decimals."""
    regs = {"c": [
        Comparison("v.a", "Figure 2.9", "verdict", "s", "chaotic", "regular", None, "label",
                   note="the exponent", cause="OCR"),
        Comparison("v.b", "Table 4", "period", "s", 0.4, 0.5, 0.01, "step", evidence="derived",
                   derived_from="missing", cause="OCR", note="n"),
        Comparison("v.c", "Table 5", "dc", "Hz", 0.0, 0.1234567, 0.01, "bin",
                   evidence="trivial", cause="OCR", note="m"),
    ]}  # fmt: skip
    page = _summary_page(monkeypatch, regs)
    assert page.differences() == (
        "**OCR** (3)\n\n- verdict, Figure 2.9: thesis chaotic, this book regular. the exponent\n"
        "- period, Table 4: thesis 0.4 s, this book 0.5 s. n\n"
        "- dc, Table 5: thesis 0 Hz, this book 0 Hz; the 0 Hz term. m\n"  # as printed: 0 digits
    )
    assert page.groups[0][1].rows()[2][4] == "0.1235"


def test_summary_page_counts_groups_and_lists_differences_by_cause(small_registry):
    """Five records in two sections: 2 reproduced and 3 differ in all; each section's
    line; the differences by cause (OCR kept upper case, the alternative left out, the
    derived one naming its source); one count row per section linking its table."""
    page = small_registry
    assert [c.key for c in page.comparisons] == ["t1.a", "t2.b", "t2.c", "t3.d", "t3.e"]
    assert page.counts() == {"reproduced": 2, "differs": 3, "not-attempted": 0}
    lines = str(page).splitlines()
    assert lines[:3] == [
        "a: 2 comparisons: 1 as printed, 1 differs; 1 alternative reading beside them, not counted",
        "b: 2 comparisons: 1 as printed, 1 differs; 1 of them derived from another",
        "all: 5 comparisons: 2 reproduced, 3 differ, 0 not attempted",
    ]
    assert page.differences() == (
        "**OCR** (1)\n\n- area, Table 2: thesis 2 m^2/s, this book 3 m^2/s. the band differs\n\n"
        "**Discretisation** (1)\n\n- period, Figure 3: thesis 0.4 s, this book 0.5 s; follows "
        "from Table 1. a step\n"
    )
    md = page._repr_markdown_()
    assert md.startswith("## Every difference, with its cause\n\n**OCR** (1)")
    rows = re.findall(r"\* - \{ref\}`(Section [AB]) <(tab-[ab])>`\n((?:  - \d+\n){5})", md)
    assert [(t, lab, [int(x) for x in re.findall(r"\d+", n)]) for t, lab, n in rows] == [
        ("Section A", "tab-a", [2, 1, 0, 1, 0]),
        ("Section B", "tab-b", [2, 0, 0, 0, 2]),
    ]
    assert page.headline().lines() == str(page).splitlines()[3:]


def test_summary_page_markdown_is_the_differences_then_the_count_table(small_registry):
    """The page's markdown, whole: the differences by cause, then the list-table of
    counts with its name, header row and class, one row per section."""
    rows = ["{ref}`Section A <tab-a>`", 2, 1, 0, 1, 0, "{ref}`Section B <tab-b>`", 2, 0, 0, 0, 2]
    table = "".join(f"* - {v}\n" if isinstance(v, str) else f"  - {v}\n" for v in rows)
    assert small_registry._repr_markdown_() == (
        "## Every difference, with its cause\n\n**OCR** (1)\n\n- area, Table 2: thesis 2 m^2/s, "
        "this book 3 m^2/s. the band differs\n\n**Discretisation** (1)\n\n- period, Figure 3: "
        "thesis 0.4 s, this book 0.5 s; follows from Table 1. a step\n\n\n"
        "## Every comparison, by section\n\nEach section's rows are shown once, on the page "
        "that computes them; the first column links there.\n\n"
        "```{list-table} Comparisons per section\n:name: summary-counts\n:header-rows: 1\n"
        ":class: results\n\n* - section (linked to its table)\n  - rows\n"
        "  - independent, as printed\n  - within tolerance only\n  - differ\n"
        "  - derived or 0 Hz\n" + table + "```\n\n"
    )


def test_inference_table_writes_ranges_shares_and_choices():
    """An item's range prints its bounds (infinities as signs, 3 significant digits) or
    "none" when empty, shares as percentages, a held-out share as a dash when there is
    none, a float choice with :g and any other as text."""
    from bouncing.book.comparisons import Inference, inference_table

    items = [
        Inference("a", "band", 0.25, 0.8, 0.75, 0.5, 8, (float("-inf"), 1.23456), "by eye"),
        Inference("b", "window", "hann", 1.0, None, 0.125, 4, (2.0, 1.0)),
        Inference("c", "step", 1e-3, 0.5, 0.5, 0.5, 2, (0.5, float("inf"))),
        Inference("d", "none", 3, 1.0, None, 1.0, 1),
        Inference("e", "gain", 2.0, 1.0, None, 1.0, 1, (1.0, 1.0)),  # one point: a range
    ]
    t = inference_table(items)
    assert t.rows[4][1:6] == ["2", "100% of 1", "—", "100%", "1 to 1"]
    t = inference_table(items[:4])
    assert [r[1:6] for r in t.rows] == [
        ["0.25", "80% of 8", "75%", "50%", "−∞ to 1.23"],
        ["hann", "100% of 4", "—", "12%", "none"],
        ["0.001", "50% of 2", "50%", "50%", "0.5 to ∞"],
        ["3", "100% of 1", "—", "100%", "—"],
    ]
    assert t.rows[0][6] == "by eye" and t.name == "summary-inference"
    assert [r[0] for r in t.rows] == ["band", "window", "step", "none"] and t.rows[1][6] == ""
    assert t.header == ["choice", "chosen", "in sample", "held out", "chance",
                        "thesis allows", "how it was scored"]  # fmt: skip
    assert t.caption == (
        "Choices fitted to the thesis's own answers or made for it, scored "
        "on answers left out of the fit where there are any"
    )


def _records():
    """Seven made-up records over the thesis's chapters, one of each kind and level."""
    return [
        Comparison("r1", "Table 3.1", "f", "Hz", 1.5, 1.5, 0.05, "bin"),
        Comparison("r2", "Figure 2.5", "x", "m", 1.5, 1.56, 0.1, "read off"),
        Comparison("r3", "Appendix A", "T", "s", 0.2, 0.3, 0.05, "step", cause="discretisation"),
        Comparison("r4", "Section 4.2", "K2", "N/m", 10.0, 12.0, 1.0, "grid", evidence="derived",
                   derived_from="r1", cause="OCR"),
        Comparison("r5", "Table 3.1", "f'", "Hz", 1.5, 2.5, 0.05, "bin", evidence="alternative",
                   derived_from="r1", cause="this book's choice"),
        Comparison("r6", "Table 3.2", "dc", "Hz", 0.0, None, 0.05, "bin", evidence="trivial"),
        Comparison("r7", "Figure 2.9", "verdict", "", "chaotic", "chaotic", None, "label"),
    ]  # fmt: skip


def test_headline_counts_levels_by_evidence_out_of_sample_and_cause():
    """Independent: 2 as printed, 1 within the tolerance only, 1 differs; out of sample
    drops the in-sample one; derived and alternative counted apart; causes count the
    differences that are no alternative reading; a difference without a cause is refused."""
    from bouncing.book.comparisons.evidence import headline, level

    recs = _records()
    assert [level(c) for c in recs] == ["as printed", "within tolerance", "differs", "differs",
                                        "differs", None, "as printed"]  # fmt: skip
    h = headline(recs, in_sample={"r3"})
    assert h.total == 7 and h.independent() == {"as printed": 2, "within tolerance": 1,
                                                 "differs": 1}  # fmt: skip
    assert h.out_of_sample == {"as printed": 2, "within tolerance": 1, "differs": 0}
    assert h.by_evidence["derived"]["differs"] == h.by_evidence["alternative"]["differs"] == 1
    assert sum(h.by_evidence["trivial"].values()) == 0
    assert {k: v for k, v in h.causes.items() if v} == {"OCR": 1, "discretisation": 1}
    assert h.lines() == [
        "independent and out of sample (no choice fitted on them): 3; 2 reproduced as printed "
        "(labels exactly), 3 within the analysis tolerance, 0 differ",
        "independent in all: 4 of 7 comparisons; 2 reproduced as printed (labels exactly), 3 "
        "within the analysis tolerance, 1 differ",
        "derived: 1 more follow from another record; 0 reproduced as printed (labels exactly), "
        "0 within the analysis tolerance, 1 differ",
        "alternative: 1 more are readings under a choice the book did not make; 0 reproduced "
        "as printed (labels exactly), 0 within the analysis tolerance, 1 differ",
        "differences by cause: OCR 1, discretisation 1",
    ]
    bad = Comparison("r8", "Table 3.1", "f", "Hz", 1.5, 2.5, 0.05, "bin")
    with pytest.raises(ValueError, match="^r8 differs but names no cause$"):
        headline([bad])


def test_picture_counts_independent_records_per_chapter_and_scales_gaps():
    """Chapters in the thesis's order with records; independent counts per chapter and
    level; a scaled gap for every attempted numeric record, with its level and chapter;
    a place the chapter cannot be read from is refused by name."""
    from bouncing.book.comparisons.evidence import picture, thesis_chapter

    recs = _records()
    p = picture(recs)
    assert p["chapters"] == ["2", "3", "4", "A"]
    assert p["counts"] == {"as printed": [1, 1, 0, 0], "within tolerance": [1, 0, 0, 0],
                           "differs": [0, 0, 0, 1]}  # fmt: skip
    assert p["gap_levels"] == ["as printed", "within tolerance", "differs", "differs", "differs"]
    assert p["gap_chapters"] == ["3", "2", "A", "4", "3"]
    assert p["gaps"] == pytest.approx([0.0, 0.6, 2.0, 2.0, 20.0])
    twice = picture([*recs, recs[0]])  # a second as-printed record in chapter 3 adds one
    assert twice["counts"]["as printed"] == [1, 2, 0, 0]
    assert thesis_chapter(Comparison("s", "Sections 3.4", "q", "", 1.0, 1.0, 0.1, "r")) == "3"
    assert thesis_chapter(Comparison("s", "Appendix B", "q", "", 1.0, 1.0, 0.1, "r")) == "B"
    with pytest.raises(ValueError, match=r"^s: cannot tell the thesis chapter from 'Page 9'$"):
        thesis_chapter(Comparison("s", "Page 9", "q", "", 1.0, 1.0, 0.1, "r"))


def test_write_json_writes_the_records_and_inference_items_of_a_section(tmp_path, monkeypatch):
    """write_json writes {"records", "inference"} as indented JSON ending in a newline for
    the section asked for, and returns how many of each it wrote."""
    import json

    from bouncing.book.comparisons import Inference, registry

    recs = [Comparison("a.b", "Table 1", "f", "Hz", 1.5, 1.5, 0.01, "bin")]
    items = [Inference("g", "gravity", 9.81, 1.0, None, 0.5, 2, (9.0, float("inf")))]
    asked = []
    monkeypatch.setattr(registry, "records", lambda name=None: asked.append(name) or
                        [c.record() for c in recs])  # fmt: skip
    monkeypatch.setattr(registry, "inference", lambda name=None: asked.append(name) or items)
    path = tmp_path / "out.json"
    assert registry.write_json(path, "sec") == (1, 1) and asked == ["sec", "sec"]
    text = path.read_text(encoding="utf-8")
    assert text.endswith("}\n") and text.startswith('{\n "records": [\n  {\n')
    data = json.loads(text)
    assert list(data) == ["records", "inference"]
    assert data["records"] == [recs[0].record()]
    assert data["inference"] == [items[0].record()]
    assert data["inference"][0]["consistent_range"] == [9.0, None]


def test_section_refuses_an_unknown_name_listing_the_known_ones():
    """An unknown section is a ValueError naming every registered section, comma-separated."""
    from bouncing.book.comparisons import registry

    names = registry.sections()
    with pytest.raises(ValueError) as err:
        registry.section("nope")
    assert str(err.value) == f"section must be one of {', '.join(names)}, got 'nope'"


def test_summary_page_picture_is_the_evidence_picture_of_its_records(monkeypatch):
    """The page's picture is evidence.picture of all its records."""
    from bouncing.book.comparisons.evidence import picture

    page = _summary_page(monkeypatch, {"a": _records()})
    assert page.picture() == picture(_records()) and page.picture()["chapters"]


def test_summary_page_counts_levels_and_heads_with_its_records(monkeypatch):
    """Over the seven made-up records: the count row has 2 as printed, 1 within the
    tolerance only, 1 differing and 2 derived or 0 Hz of 6 (the alternative left out); the
    headline is the one of these records; digits set the group tables' decimals."""
    page = _summary_page(monkeypatch, {"a": _records()})
    assert page._repr_markdown_().endswith(
        "* - {ref}`Section A <tab-a>`\n  - 6\n  - 2\n  - 1\n  - 1\n  - 2\n```\n\n"
    )
    lines = page.headline().lines()
    assert lines[1].startswith("independent in all: 4 of 7 comparisons; 2 reproduced")
    assert lines[-1] == "differences by cause: OCR 1, discretisation 1"
    assert page.groups[0][1].rows()[0][3] == "1.5000"
    assert SUMMARY.SummaryPage(2).groups[0][1].rows()[0][3] == "1.50"


def test_inference_record_is_json_ready_with_an_infinite_bound_as_none():
    """An item's record holds every field, fitted_on and the range as lists, an infinite
    bound as None (JSON has no infinity), and no range as None."""
    from bouncing.book.comparisons import Inference

    item = Inference("cut", "the cut-off", 0.1, 1.0, 0.75, 0.5, 8, (0.05, math.inf), "scan",
                     ["a", "b"])  # fmt: skip
    assert item.fitted_on == ("a", "b")
    assert item.record() == {
        "name": "cut", "question": "the cut-off", "chosen": 0.1, "in_sample": 1.0,
        "held_out": 0.75, "chance": 0.5, "n": 8, "consistent_range": [0.05, None],
        "detail": "scan", "fitted_on": ["a", "b"],
    }  # fmt: skip
    assert type(item.record()["fitted_on"]) is list
    assert type(item.record()["consistent_range"]) is list
    assert json.loads(json.dumps(item.record(), allow_nan=False)) == item.record()
    assert Inference("c", "q", "x", 1.0, None, 0.5, 2).record()["consistent_range"] is None


def test_inference_table_defaults_to_the_registrys_items(monkeypatch):
    """Without items, the table is the one of every registered inference item."""
    from bouncing.book.comparisons import Inference

    items = [Inference("a", "band", 0.25, 0.8, 0.75, 0.5, 8, (0.0, 1.0), "by eye")]
    monkeypatch.setattr(SUMMARY, "inference", lambda: items)
    assert SUMMARY.inference_table().rows == SUMMARY.inference_table(items).rows


def test_summary_headline_leaves_out_the_records_a_choice_was_fitted_on(monkeypatch):
    """A record some choice was fitted on is not counted as out of sample in the headline."""
    page = _summary_page(monkeypatch, {"a": _records()})
    assert page.headline().lines()[0].startswith("independent and out of sample (no choice "
                                                 "fitted on them): 4;")  # fmt: skip
    monkeypatch.setattr(SUMMARY, "in_sample", lambda name=None: frozenset({"r1"}))
    assert page.headline().lines()[0].startswith("independent and out of sample (no choice "
                                                 "fitted on them): 3;")  # fmt: skip


def test_headline_says_what_the_trivial_records_are():
    """A trivial record with a value (the 0 Hz term) gets its own line in the headline."""
    from bouncing.book.comparisons.evidence import headline

    dc = Comparison("t1", "Table 3.2", "dc", "Hz", 0.0, 0.0, 0.05, "bin", evidence="trivial")
    assert headline([dc]).lines()[2] == (
        "trivial: 1 more are the 0 Hz term; 1 reproduced as printed (labels exactly), "
        "1 within the analysis tolerance, 0 differ"
    )


def test_a_table_shows_floats_to_four_decimals_unless_told():
    """A comparison table shows floats to 4 decimals by default, the summary's table of a
    section to the decimals asked for."""
    from bouncing.book.comparisons.tables import ComparisonTable

    c = Comparison("k", "Table 0", "q", "Hz", 1.23456, 1.23456, 1e-9, "why")
    assert ComparisonTable([c]).rows()[0][3:5] == ("1.2346", "1.2346")
    name = comparisons.sections()[0]
    assert SUMMARY.table(name, digits=2).digits == 2
    assert SUMMARY.table(name).digits == 4


@pytest.fixture
def made_registry(monkeypatch, tmp_path):
    """The registry with two sections made by hand (a with records only, b with records
    and an inference item), no cache: ``calls`` lists which providers ran."""
    from bouncing.book.comparisons import registry as R
    from bouncing.book.comparisons.record import Inference

    calls = []

    def provider(name):
        def records():
            calls.append(f"records {name}")
            return [Comparison(f"{name}1", "Table 0", "q", "Hz", 1.0, 1.0, 0.1, "why")]

        return records

    def items():
        calls.append("inference b")
        return [Inference("choice b", "which?", 1.0, 0.1, 0.2, 0.3, 10, fitted_on=("b1",))]

    monkeypatch.setattr(R, "_pages", lambda: None)
    monkeypatch.setattr(R, "_MEMORY", {})
    monkeypatch.setattr(R, "cache_path", lambda: tmp_path / "registry.pkl")
    sections = {n: R.Section(n, n, "page", "label", provider(n)) for n in ("a", "b")}
    monkeypatch.setattr(R, "_SECTIONS", sections)
    monkeypatch.setattr(R, "_INFERENCE", {"b": [items]})
    return R, calls


def test_the_cached_registry_is_read_from_its_file_once_then_kept_in_memory(made_registry):
    """No file and nothing in memory: None; a file is read once and its registry kept, so
    the file's removal afterwards changes nothing."""
    import pickle

    R, _ = made_registry
    assert R._cached() is None
    R.cache_path().write_bytes(pickle.dumps({"records": {"a": ["kept"]}}))
    first = R._cached()
    assert first == {"records": {"a": ["kept"]}} and R._MEMORY["all"] is first
    R.cache_path().unlink()
    assert R._cached() is first


def test_the_whole_registry_is_computed_into_its_file_and_sections_registered_once(
    made_registry, monkeypatch
):
    """_compute_all writes what it returns to registry.pkl in the cache directory; records
    of one section are that section's only; a section is registered with what it was given
    (twice is refused, naming it) and inference functions under their section's name."""
    import pickle

    R, _ = made_registry
    data = R._compute_all()
    assert set(data) == {"records", "inference"}
    assert pickle.loads(R.cache_path().read_bytes())["records"].keys() == {"a", "b"}
    assert [r["key"] for r in R.records("a")] == ["a1"]
    monkeypatch.undo()
    assert R.cache_path() == R.cache_dir() / "registry.pkl"
    monkeypatch.setattr(R, "_SECTIONS", {})
    monkeypatch.setattr(R, "_INFERENCE", {})

    def provider():
        return []

    assert R.register("s", "Title", "page", "label")(provider) is provider
    assert R._SECTIONS == {"s": R.Section("s", "Title", "page", "label", provider)}
    with pytest.raises(ValueError) as refused:
        R.register("s", "Other", "page", "label")(provider)
    assert str(refused.value) == "section 's' is already registered"
    assert R.register_inference("s")(provider) is provider
    assert R._INFERENCE == {"s": [provider]}


def test_one_sections_inference_is_computed_alone_and_all_of_it_with_the_registry(
    made_registry,
):
    """Without a cache, one section's inference items come from its own functions only
    (a section without any has none; no records computed); all of them compute the
    whole registry once and keep it, and a section's are then taken from it."""
    R, calls = made_registry
    assert [i.name for i in R.inference("b")] == ["choice b"] and calls == ["inference b"]
    assert R.inference("a") == [] and calls == ["inference b"]
    assert R.in_sample("a") == frozenset() and R.in_sample("b") == {"b1"}
    calls.clear()
    assert [i.name for i in R.inference()] == ["choice b"]
    assert calls == ["records a", "records b", "inference b"]
    assert R.cache_path().exists() and "all" in R._MEMORY
    calls.clear()
    assert [i.name for i in R.inference("b")] == ["choice b"] and R.inference("a") == []
    assert R.in_sample("a") == frozenset() and calls == []
    with pytest.raises(ValueError, match="^section must be one of a, b, got 'c'$"):
        R.inference("c")
