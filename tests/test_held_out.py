"""Tests of bouncing.book.held_out: cut-offs fitted to verdicts, the leave-one-case-out setting."""

import numpy as np
import pytest

from bouncing.book.held_out import chance_agreement, fft_setting_folds, interval_fit


def test_interval_fit_separable():
    """Separable verdicts: the consistent range lies between the largest accepted and the
    smallest rejected value, and the chosen cut inside it agrees with every verdict."""
    fit = interval_fit([0.5, 1.0, 1.5, 3.0], [True, True, True, False], chosen=2.0)
    assert fit.consistent_range == (1.5, 3.0)
    assert fit.in_sample == 1.0 and fit.n == 4


def test_interval_fit_held_out_misses_the_extreme():
    """Left out, the largest accepted value is rejected by the cut refitted on the others."""
    fit = interval_fit([0.5, 1.0, 1.5, 3.0], [True, True, True, False], chosen=2.0)
    assert fit.held_out == pytest.approx(3 / 4)


def test_interval_fit_inconsistent():
    """Overlapping verdicts leave no consistent cut-off (low above high)."""
    fit = interval_fit([1.0, 2.0], [False, True], chosen=1.5)
    lo, hi = fit.consistent_range
    assert lo > hi and fit.in_sample == 0.0


def test_chance_agreement_of_one_label():
    """When every verdict is the same, chance equals the share of answers that match it."""
    assert chance_agreement([True, True, False, True], [True] * 4) == pytest.approx(0.75)
    assert np.isnan(chance_agreement([True], [True]))


def test_fft_folds_bound_the_in_sample_score():
    """Held out scores no more than in sample, and another case's spectrum far less."""
    folds = fft_setting_folds()
    assert len(folds.chosen) == 6
    assert folds.held_out <= folds.in_sample <= folds.total
    assert folds.chance < 0.5 * folds.held_out
