"""Tests of bouncing.criteria: confusion matrices, balanced accuracy and held-out thresholds."""

import math

import numpy as np
import pytest

from bouncing.criteria import (
    balanced_accuracy,
    confusion,
    fit_threshold,
    halves,
    score_criterion,
)


def test_halves_interleave_and_cover_everything():
    """The fitting and scoring halves alternate and together cover every index once."""
    fit, test = halves(7)
    assert fit.tolist() == [0, 2, 4, 6] and test.tolist() == [1, 3, 5]


def test_confusion_counts_each_label_and_prediction():
    """Rows are chaotic/regular/undecided labels, columns chaotic/regular predictions."""
    m = confusion([True, False, True, True, False], ["chaotic", "chaotic", "regular",
                                                      "undecided", "regular"])  # fmt: skip
    assert m.tolist() == [[1, 1], [1, 1], [1, 0]]


def test_balanced_accuracy_is_chance_for_a_constant_guess_and_one_when_perfect():
    """Always guessing chaotic scores 0.5 however unbalanced the classes; a perfect guess 1."""
    assert balanced_accuracy([[9, 0], [1, 0], [5, 5]]) == 0.5
    assert balanced_accuracy([[9, 0], [0, 1], [0, 0]]) == 1.0
    assert math.isnan(balanced_accuracy([[3, 1], [0, 0], [0, 0]]))


def test_fitted_threshold_separates_separable_values():
    """On separable data the threshold lies between the classes, undecided values ignored."""
    values = [0.1, 0.2, 5.0, 0.3, 4.0, 100.0]
    labels = ["regular", "regular", "chaotic", "regular", "chaotic", "undecided"]
    t = fit_threshold(values, labels)
    assert 0.3 < t < 4.0


def test_score_criterion_fits_on_one_half_and_scores_the_other():
    """A measure that separates the classes scores 1 on the held-out half; a yes/no needs no fit."""
    rng = np.random.default_rng(0)
    labels = np.array(["chaotic", "chaotic", "regular", "regular"] * 10, dtype=object)
    values = np.where(labels == "chaotic", 10.0, 1.0) + rng.random(40)
    s = score_criterion("measure", values, labels)
    assert s.balanced_accuracy == 1.0 and 2.0 < s.threshold < 10.0
    assert s.matrix.sum() == 20
    flags = score_criterion("flag", np.zeros(40, dtype=bool), labels)
    assert flags.threshold is None and flags.balanced_accuracy == 0.5


def test_criteria_reject_bad_input():
    """Unknown labels, mismatched lengths and too few values raise ValueError."""
    with pytest.raises(ValueError, match="labels must be among"):
        confusion([True], ["chaos"])
    with pytest.raises(ValueError, match="same length"):
        score_criterion("x", [1.0, 2.0, 3.0], ["regular", "chaotic"])
    with pytest.raises(ValueError, match="n must be an integer >= 2"):
        halves(1)


def test_swapped_halves_score_the_other_half():
    """swap=True fits on the odd positions and scores the even ones."""
    labels = np.array(["chaotic", "regular", "regular", "chaotic"] * 5, dtype=object)
    flags = labels == "chaotic"
    flags[1] = True  # a false alarm at an odd position: seen only when odd positions are scored
    plain = score_criterion("flag", flags, labels)
    swapped = score_criterion("flag", flags, labels, swap=True)
    assert plain.matrix[1, 0] == 1 and swapped.matrix[1, 0] == 0
