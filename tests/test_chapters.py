"""Tests of bouncing.book.chapters: the pipelines behind the notebooks."""

import numpy as np
import pytest

from bouncing.book import dominant, relationships
from bouncing.spectrum import BIN_HZ


def test_scoreboard_covers_every_candidate_once():
    """The scoreboard scores all 96 candidate settings, best first."""
    board = dominant.scoreboard()
    assert len(board) == 96 == len({s for s, _ in board})
    stars = [r["star_near"] for _, r in board]
    assert stars == sorted(stars, reverse=True)
    assert board[0][0] == dominant.best_setting()


def test_chosen_setting_reproduces_most_starred_frequencies():
    """The chosen setting reproduces at least 28 of the 30 starred frequencies."""
    s = dominant.score(dominant.best_setting())
    assert s["n_star"] == 30 and s["star_near"] >= 28


def test_relationship_parser():
    """Stated relationships evaluate with the book's symbols, comments stripped."""
    lhs, rhs, op = relationships._sides("Omega_dg2 (second most dominant) ~= omega_c")
    assert (lhs, rhs, op) == ("Omega_dg2", "omega_c", "~=")
    lhs, rhs, op = relationships._sides("(Omega_df3 + Omega_dg2)/2 = 1.5625 Hz")
    assert relationships._evaluate(lhs, {"Omega_df3": 2.0, "Omega_dg2": 1.0}) == 1.5
    assert rhs == "1.5625" and op == "="
    with pytest.raises(ValueError, match="unsupported expression"):
        relationships._evaluate("__import__('os')", {})


def test_eq_3_6_reproduces_the_thesis_with_its_own_input():
    """Eq. 3.6 from the thesis's 1.6602 Hz gives its 2.4317 Hz to 0.0015 Hz."""
    assert relationships.omega_g(1.6602, 570.0, 0.2) == pytest.approx(2.4317, abs=0.0015)


def test_frequencies_lie_on_the_thesis_grid():
    """Every frequency the pipeline reports is a multiple of 100/1024 Hz."""
    table = dominant.dominant_tables()[0]
    for mode in dominant.book_frequencies(table).values():
        for f in mode["top"]:
            assert abs(f / BIN_HZ - round(f / BIN_HZ)) < 1e-9


def test_frequency_criteria_match_the_thesis_statements_on_its_cases():
    """Relationship 1 holds where the thesis states it, relationship 2 where it states that."""
    for row in relationships.common_relationships():
        assert row["relationship_1"] == row["stated_1"]
        assert row["relationship_2"] == row["stated_2"]


def test_elementwise_labels_use_the_one_verdict_rule():
    """lyapunov.labels equals lyapunov.classify on each pair."""
    from bouncing.lyapunov import classify, labels

    lam = [0.3, 0.01, 0.04, 0.06]
    half = [0.3, 0.02, 0.05, 0.04]
    expected = [classify(a, b) for a, b in zip(lam, half, strict=True)]
    assert labels(lam, half).tolist() == expected
    assert labels(lam, half).tolist() == ["chaotic", "regular", "undecided", "undecided"]


def test_every_spring_of_section_4_2_is_compared_once_by_its_orbit():
    """The orbits section has one record per spring Section 4.2 names and one for its
    range; a spring another page judges is an alternative beside that verdict."""
    from bouncing.book import comparisons, thesis
    from bouncing.book.chapters.orbits import selection

    recs = comparisons.collect("orbits")
    picks = selection._picks()
    assert len(recs) == len(picks) + 1 == 11
    judged = {(c["h"], c["K2"]) for c in thesis.verdict_cases()}
    keys = {c.key for c in comparisons.collect()}
    for c, (h, k2) in zip(recs, picks, strict=False):
        assert c.key == f"orbits.K2_{k2:g}.h_{h}.circles" and c.thesis == "repeated bouncing"
        assert (c.evidence == "alternative") == ((h, k2) in judged), c.key
        assert c.derived_from is None or c.derived_from in keys
    assert sum(c.evidence == "independent" for c in recs) == 6


def test_a_spring_reads_as_repeated_bouncing_exactly_when_its_drop_circles():
    """The book's value of each record follows from the drop's circling on the page."""
    from bouncing.book.chapters.orbits import selection

    for r in selection.selection_rows():
        assert (r["book"] == selection.REPEATED) == (r["period"] > 0)
        assert r["label"] in ("chaotic", "regular", "undecided")
    g = selection.selection_range()
    assert g["n"] == 201 and 0 <= g["circling"] <= g["n"] and 0 <= g["regular"] <= g["n"]


def test_the_circling_confusion_splits_every_drop_once_by_how_long_it_circles():
    """Each drop of the diagrams falls in one column of the circling table: circles none;
    circles over the diagrams' touchdowns only; for the exponent's whole run (a followed
    branch's orbit, an island's, or one found where its touchdowns return). Only drops that
    circle are tested over the run, over more touchdowns than the diagrams show; the long
    search runs only where the drop does not circle for the whole run."""
    from bouncing.book.chapters import orbits

    me = orbits.orbit_confusion_every()
    lab = np.concatenate([d["labels"] for d in orbits.diagrams()])
    assert me.shape == (3, 5) and me.sum() == lab.size == 3 * orbits.DIAGRAM_K2.size
    for row, name in zip(me, ("chaotic", "regular", "undecided"), strict=True):
        assert row.sum() == np.sum(lab == name)
    every, horizon, long = orbits.circling_every(), orbits.circling_horizon(), orbits.long_islands()
    for c, t, g in zip(every, horizon, long, strict=True):
        assert c["h"] == t["h"] == g["h"] and not np.any(t["throughout"] & ~c["circles"])
        assert np.all(t["touchdowns"][c["circles"]] > orbits.DIAGRAM_TOUCHDOWNS)
        assert np.all(t["touchdowns"][~c["circles"]] == 0)
        assert np.all(np.isnan(c["state"][~c["circles"]]))
        assert not np.any(np.isnan(c["state"][c["circles"]]))
        assert not np.any(t["throughout"] & (g["period"] > 0))
        assert np.array_equal(g["period"] > 0, g["stride"] > 0)
        assert np.all(g["stride"][g["period"] > 0] % g["period"][g["period"] > 0] == 0)
        assert np.all(g["stride"] <= orbits.LONGEST_STRIDE)
    long_flag = np.concatenate([g["period"] for g in long]) > 0
    assert me[:, 4].sum() == long_flag.sum()
    assert me[1, 1:4].sum() == sum(int(np.sum(c["circles"] & (d["labels"] == "regular")
                                              & (g["period"] == 0)))
                                   for c, d, g in zip(every, orbits.diagrams(), long,
                                                      strict=True))  # fmt: skip


def test_the_portraits_show_regular_drops_that_circle_no_orbit_found_at_any_stride():
    """Every drop drawn over the phase portrait is regular and circles no elliptic orbit
    of period 1-6 nor one found at a long stride, one per height, at that height."""
    from bouncing.book.chapters import orbits

    cases = orbits.portrait_cases()
    assert [h for h, _ in cases] == sorted({h for h, _ in cases})
    for p in orbits.uncircled_portraits():
        i_h = orbits.HEIGHTS.index(p["h"])
        i = int(np.flatnonzero(orbits.DIAGRAM_K2 == p["K2"])[0])
        assert orbits.diagrams()[i_h]["labels"][i] == p["label"] == "regular"
        assert not orbits.circling_every()[i_h]["circles"][i]
        assert orbits.long_islands()[i_h]["period"][i] == p["period"] == 0


def test_the_atlas_runs_the_search_at_every_height_and_marks_only_located_points():
    """The atlas covers ATLAS_H (the thesis's heights from the page's own search); its marks
    are the branches' grazing ends and bifurcations, each at its branch's height."""
    from bouncing.book.chapters import orbits

    atlas = orbits.atlas()
    assert [e["h"] for e in atlas] == [float(h) for h in orbits.ATLAS_H]
    own = {s["h"]: s for s in orbits.searched_branches()}
    for e in atlas:
        assert all(b.h == e["h"] for b in (*e["one"], *e["two"]))
        if e["h"] in own:
            mine = own[e["h"]]["one"]
            assert len(e["one"]) == len(mine)
            assert all(np.array_equal(a.K2, b.K2) for a, b in zip(e["one"], mine, strict=True))
    kinds = {"flip", "fold", "tangent", "grazing in flight", "grazing in stance"}
    marks = orbits.atlas_marks()
    assert marks and {m[2] for m in marks} <= kinds and {m[3] for m in marks} == {1, 2}
    curves = orbits.chart_curves()
    assert len(curves["seeds"]) == len(curves["curves"])
    assert {c.period for c in curves["curves"]} == {1, 2}


def test_a_page_packages_parts_export_no_name_twice():
    """The parts of a page package (star-imported into it) export disjoint names, so no
    part's constant hides another's (the grazing NEAR once hid the returns' one)."""
    import importlib
    import pkgutil

    import bouncing.book.chapters as chapters

    for pkg in pkgutil.iter_modules(chapters.__path__):
        if not pkg.ispkg:
            continue
        package = importlib.import_module(f"bouncing.book.chapters.{pkg.name}")
        names = []
        for part in pkgutil.iter_modules(package.__path__):
            names += getattr(importlib.import_module(f"{package.__name__}.{part.name}"),
                             "__all__", [])  # fmt: skip
        twice = sorted({n for n in names if names.count(n) > 1})
        assert not twice, (pkg.name, twice)


def test_target_verdict_meets_the_target_share_inclusive():
    """The circling target is met at exactly CIRCLING_TARGET % of the regular drops
    circling for the whole run (the last three columns), and missed one drop below;
    the first two columns (none, left within the run) do not count."""
    import importlib

    circ = importlib.import_module("bouncing.book.chapters.orbits.circling")
    assert circ.CIRCLING_TARGET == 95.0
    me = np.zeros((3, 5), dtype=int)
    me[0] = [100, 0, 0, 0, 0]  # the chaotic row is not read
    me[1] = [3, 2, 80, 10, 5]
    assert circ.target_verdict(me) == "meets"
    me[1] = [3, 3, 80, 10, 4]
    assert circ.target_verdict(me) == "falls short of"


def test_returns_only_counts_the_drops_circling_through_a_cut_island_alone():
    """returns_only counts, per label, the drops that circle for the whole run but at no
    stride alone: at most those that circle, and regular plus chaotic plus undecided
    add up to every such drop."""
    import importlib

    circ = importlib.import_module("bouncing.book.chapters.orbits.circling")
    hz = circ.circling_horizon()
    keeps = np.concatenate([e["throughout"] for e in hz])
    alone = np.concatenate([e["strided"] for e in hz])
    assert not np.any(alone & ~keeps)  # the strides alone circle only where the test does
    counts = [circ.returns_only(label) for label in ("regular", "chaotic", "undecided")]
    assert sum(counts) == int(np.sum(keeps & ~alone)) and counts[0] > 0


def test_cut_island_case_is_the_median_drop_circling_through_returns_alone():
    """The figure's drop circles its orbit for the whole run only through its returns to
    the island, at the first height with such regular drops and the median of their
    stiffnesses; its island is a part of its touchdowns, the returns to the orbit's
    point."""
    import importlib

    from bouncing.orbits.islands import island_returns

    circ = importlib.import_module("bouncing.book.chapters.orbits.circling")
    case = circ.cut_island_case()
    for d, hz in zip(circ.diagrams(), circ.circling_horizon(), strict=True):
        at = np.flatnonzero((d["labels"] == "regular") & hz["throughout"] & ~hz["strided"])
        if at.size:
            break
    assert case["h"] == d["h"] and case["K2"] == float(circ.DIAGRAM_K2[at[(at.size - 1) // 2]])
    isl = case["island"]
    assert 0 < isl.sum() < isl.size == len(case["drop"])
    np.testing.assert_array_equal(case["drop"][isl], island_returns(case["drop"], case["centre"]))


def test_longer_runs_follow_exactly_the_drops_that_circle_for_the_whole_run():
    """The longer runs take every chaotic drop that circles for the exponent's whole run
    (and only those), of the branches and islands or at a long stride: each circles over
    that run, a long-stride one at its stride, and has an exponent and a label per span;
    the regular count is that of the regular such drops of circling_horizon."""
    import importlib

    from bouncing.lyapunov import LABELS

    circ = importlib.import_module("bouncing.book.chapters.orbits.circling")
    longer = importlib.import_module("bouncing.book.chapters.orbits.longer")
    runs = longer.longer_runs()
    every = zip(circ.diagrams(), circ.circling_horizon(), circ.long_islands(), strict=True)
    want = [(d["h"], float(circ.DIAGRAM_K2[i]), int(g["stride"][i])) for d, t, g in every
            for i in np.flatnonzero((d["labels"] == "chaotic")
                                    & (t["throughout"] | (g["period"] > 0)))]  # fmt: skip
    assert [(c["h"], c["K2"], c["stride"]) for c in runs["chaotic"]] == want
    assert any(k > 0 for *_, k in want) == any(
        np.any((d["labels"] == "chaotic") & (g["period"] > 0))
        for d, g in zip(circ.diagrams(), circ.long_islands(), strict=True)
    )
    for c in runs["chaotic"]:
        assert len(c["exponent"]) == len(c["label"]) == len(c["circles"]) == 1 + len(longer.LONGER)
        assert c["circles"][0] and c["label"][0] == "chaotic" and set(c["label"]) <= set(LABELS)
    regular = runs["regular"]
    assert regular["n"] == sum(int(np.sum((d["labels"] == "regular") & t["throughout"]))
                               for d, t in zip(circ.diagrams(), circ.circling_horizon(),
                                               strict=True))  # fmt: skip
    assert 0 <= regular["regular"][1] <= regular["n"] and regular["regular"][0] == regular["n"]
    summary = longer.longer_summary()
    assert summary["n_sticky"] == len(want) and summary["long_1"] == "4000 s"
    for key, span in (("sticky_leave", 1), ("sticky_leave_2", 2)):
        assert summary[key] == sum(not c["circles"][span] for c in runs["chaotic"])
