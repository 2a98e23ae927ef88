"""Tests of bouncing.book.peak_checks: where a listed thesis frequency is in the book's spectrum."""

from bouncing.book.dominant import dominant_tables
from bouncing.book.peak_checks import VARIANTS, peak_check


def _table(number):
    return next(t for t in dominant_tables() if t["table"] == number)


def test_matched_peak_ranks_within_the_list():
    """The most dominant frequency of a table ranks within the listed peaks and is found
    under every variant."""
    table = _table("3.2")
    star = table["modes"]["ground"]["star"]
    check = peak_check(table, "ground", star)
    assert check.rank <= check.n_listed and 0 < check.relative <= 1.0
    assert set(check.found) == set(VARIANTS)


def test_missing_peak_is_measured():
    """A value the book does not list (Table 3.2, Omega_df13) is a weaker local maximum, ranked
    below the listed count."""
    table = _table("3.2")
    check = peak_check(table, "flight", 10.0586)
    assert check.rank > check.n_listed
    assert abs(check.frequency - 10.0586) < 0.1
    assert "rank" in check.text()
