"""Tests of the argument checks every public function shares."""

import math

import numpy as np
import pytest

from bouncing._validation import check_array, check_interval


def test_check_array_returns_a_contiguous_float_copy():
    """Lists of ints come back as contiguous float arrays; strided views are copied."""
    a = check_array("K2", [100, 200])
    assert a.dtype == float and a.tolist() == [100.0, 200.0]
    view = np.arange(10.0)[::2]
    assert check_array("K2", view).flags.c_contiguous


@pytest.mark.parametrize(
    "value, match",
    [
        (True, "must be a number or an array of numbers"),
        (["1.0", "2.0"], "must be a number or an array of numbers"),
        ([[1.0, 2.0], [3.0]], "must be a number or an array of numbers"),
        ([None, 1.0], "must be a number or an array of numbers"),
        ([[1.0, 2.0]], "must be 1-dimensional, got shape"),
        ([], "must be a non-empty 1-D array"),
        ([1.0, math.nan], "must be finite, got nan"),
        ([1.0, math.inf], "must be finite, got inf"),
    ],
)
def test_check_array_refuses_by_name(value, match):
    """Bools, text, ragged lists, wrong dimensions, empty and non-finite arrays are refused."""
    with pytest.raises(ValueError, match=f"^x {match}"):
        check_array("x", value)


def test_bounds_are_exact_at_zero():
    """0 passes "nonnegative" and fails "positive"; the message gives the range and the unit."""
    assert check_array("C2", [0.0, 1.0], bound="nonnegative").tolist() == [0.0, 1.0]
    with pytest.raises(
        ValueError, match=r"^K2 must be finite and > 0 N/m \(allowed range \(0, inf\)\), got 0$"
    ):
        check_array("K2", [5.0, 0.0], bound="positive", unit="N/m")
    with pytest.raises(
        ValueError, match=r"^C2 must be finite and >= 0 \(allowed range \[0, inf\)\), got -1e-12$"
    ):
        check_array("C2", [-1e-12], bound="nonnegative")
    with pytest.raises(ValueError, match="got nan"):
        check_array("K2", [math.nan], bound="positive")


def test_sizes_scalars_labels_and_repeats():
    """min_size, allow_empty, scalar, ndim=None, label and distinct do what they say."""
    with pytest.raises(ValueError, match="^d must hold at least 2 values, got 1$"):
        check_array("d", [0.0], min_size=2)
    assert check_array("d", [], allow_empty=True).size == 0
    assert check_array("h", 0.5, scalar=True).tolist() == [0.5]
    with pytest.raises(ValueError, match="1-dimensional, got shape"):
        check_array("h", 0.5)
    assert check_array("h", [[0.5, 1.0]], ndim=None).shape == (1, 2)
    with pytest.raises(ValueError, match=r"^K2 \(foot stiffness\) must be finite"):
        check_array("K2", [math.nan], label="K2 (foot stiffness)")
    with pytest.raises(ValueError, match="^K2 values must be distinct, got 1 repeats$"):
        check_array("K2", [1.0, 2.0, 1.0], distinct=True)


def test_check_interval_takes_pairs_and_arrays():
    """A pair is a tuple, list or two-entry array with low < high."""
    assert check_interval("K2", np.array([1.0, 2.0]), "N/m") == (1.0, 2.0)
    with pytest.raises(ValueError, match="low < high"):
        check_interval("K2", (2.0, 2.0), "N/m")
    with pytest.raises(ValueError, match="must be a pair"):
        check_interval("K2", (1.0, 2.0, 3.0), "N/m")
