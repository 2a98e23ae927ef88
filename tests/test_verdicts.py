"""Tests of bouncing.book.verdicts: one verdict per case, the same everywhere."""

import re

import pytest

from bouncing.book import comparisons
from bouncing.book.verdicts import INDICATORS, CaseVerdict, combine, verdict_for


def _labels(**kw):
    out = dict.fromkeys(INDICATORS, "regular")
    out.update(kw)
    return out


def _verdict(thesis, **labels):
    labels = _labels(**labels)
    return CaseVerdict(K2=1.0, h=0.2, source="Figure 2.6", thesis=thesis, labels=labels,
                       readings=dict.fromkeys(INDICATORS, "x"), verdict=combine(labels),
                       orbits=(), exact=None, rk4=None, zero_one=0.0, percentile=50.0)  # fmt: skip


def test_the_exact_exponent_decides_and_an_orbit_settles_undecided():
    """The rule: the exact-flow exponent's label; undecided and circling an orbit: regular."""
    assert combine(_labels(exact="chaotic", orbit="regular")) == "chaotic"
    assert combine(_labels(exact="undecided", orbit="regular")) == "regular"
    assert combine(_labels(exact="undecided", orbit="chaotic")) == "undecided"


def test_causes_follow_from_the_indicators():
    """No indicator with the thesis: thesis unclear; only RK4: discretisation; some
    other: indicators disagree; agreement: no cause."""
    assert _verdict("chaotic", exact="chaotic").cause() is None
    assert _verdict("chaotic").cause() == "thesis unclear"
    assert _verdict("chaotic", rk4="chaotic").cause() == "discretisation"
    assert _verdict("chaotic", measure="chaotic").cause() == "indicators disagree"
    assert _verdict("chaotic", measure="chaotic").disagree
    assert not _verdict("repeated bouncing").disagree


def test_an_unknown_case_is_refused():
    """verdict_for names the pair it does not know."""
    with pytest.raises(ValueError, match=r"\(K2, h\) must be a case the thesis judges"):
        verdict_for(123.0, 0.2)


def test_no_case_has_two_book_verdicts():
    """Every record that gives a book verdict on a two-DOF case gives the same one, and it
    is the verdict of bouncing.book.verdicts; cases where the indicators split say so."""
    pattern = re.compile(r"K2 = ([\d.]+) N/m, h = ([\d.]+) m")
    seen = {}
    for c in comparisons.collect():
        if c.evidence == "alternative" or "behaviour" not in c.quantity:
            continue
        m = pattern.search(c.quantity)
        if not m or "one-DOF" in c.quantity:
            continue
        case = (float(m[1]), float(m[2]))
        seen.setdefault(case, set()).add(c.book)
        v = verdict_for(*case)
        assert c.book == v.words, (c.key, c.book, v.words)
        if not v.agrees:
            assert c.cause == v.cause(), c.key
    assert seen and all(len(books) == 1 for books in seen.values()), seen


def test_575_and_3670_are_marked_as_split():
    """The two named cases where the indicators disagree are flagged, with their numbers."""
    for k2 in (575.0, 3670.0):
        v = verdict_for(k2, 0.2)
        assert v.disagree and re.search(r"\d\.\d{3} 1/s", v.summary())
