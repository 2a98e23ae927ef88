"""Tests of tests/conftest.py: glued numbers compared by nbval as the pages show them."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from conftest import GLUED, glued_as_compared  # noqa: E402


@pytest.mark.parametrize(
    "a, b",
    [
        ("2.147477888583481", "2.14747788858348"),  # the last bits, seen between processors
        ("0.008219150092538078", "0.008219150092553062"),
        ("3.9926312256355345e-11", "3.992013664078087e-11"),  # rounding-level checks
        ("5.281886039654182e-13", "5.079825449172404e-13"),
        ("9.6e-14", "1.04e-13"),  # seen: 9e-14 and 1e-13 printed
    ],
)
def test_floats_that_differ_in_their_last_bits_compare_equal(a, b):
    """Two processors' values of one glued float compare equal."""
    assert glued_as_compared(a) == glued_as_compared(b)


@pytest.mark.parametrize(
    "a, b",
    [("2.14748", "2.14749"), ("3e-11", "3e-8"), ("12", "13"), ("0.5", "0.0"),
     ("'chaotic'", "'regular'"), ("1e-9", "2e-9")],
)  # fmt: skip
def test_a_change_the_page_can_show_is_still_seen(a, b):
    """A sixth significant digit, a rounding-level value against one above 1e-9, an
    integer or a word still differ."""
    assert glued_as_compared(a) != glued_as_compared(b)


def test_text_and_integers_pass_unchanged():
    """Integers, words, reprs, nan and lists of lines are compared as they are."""
    for text in ("12", "-3", "'none'", "np.int64(2)", "nan", "0.0", ["1.5"]):
        assert glued_as_compared(text) == text


def test_nbval_sees_the_rounded_glue():
    """nbval's cell comparison finds two outputs equal that differ past 6 digits, and
    unequal past the 5th."""
    nbval = pytest.importorskip("nbval.plugin")
    from nbformat import from_dict

    class Cell:
        colors = nbval.bcolors
        parent = type("P", (), {"skip_compare": ("metadata",)})()
        sanitize = staticmethod(lambda s: s)

        def format_output_compare(self, *args):
            """nbval's report of a difference: not needed here."""

    def out(v):
        return [from_dict({"output_type": "display_data", "data": {GLUED: v}, "metadata": {}})]

    cell = Cell()
    assert nbval.IPyNbCell.compare_outputs(cell, out("2.147477888583481"), out("2.14747788858348"))
    assert not nbval.IPyNbCell.compare_outputs(cell, out("2.1474"), out("2.1475"))
