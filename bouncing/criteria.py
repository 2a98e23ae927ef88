"""Scoring a chaos criterion against reference labels.

A criterion either gives a number (the thesis's sum of standard deviations
or phase-plane area: high means chaotic) or a yes/no (its frequency
relationships: holding means chaotic). The reference labels are
``"chaotic"``, ``"regular"`` or ``"undecided"`` (from the Lyapunov
exponent, :func:`~bouncing.lyapunov.verdict.classify`); undecided orbits are shown
in the confusion matrix but left out of the scores.

Thresholds are chosen on one half of the values (:func:`halves`: every
other K2, starting with the first) and scored on the other, so a criterion
is not credited with a threshold fitted to the very points it is scored on.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import check_array
from .lyapunov.verdict import LABELS

__all__ = [
    "HIGH_PERCENTILE",
    "LOW_PERCENTILE",
    "rank_label",
    "LABELS",
    "PREDICTIONS",
    "halves",
    "confusion",
    "balanced_accuracy",
    "fit_threshold",
    "CriterionScore",
    "score_criterion",
]

#: Predictions, in the column order of a confusion matrix.
PREDICTIONS = ("chaotic", "regular")


#: A K2 counts as "high" when its measure is at or above this percentile of
#: its height's sweep, and as "low" at or below LOW_PERCENTILE.
HIGH_PERCENTILE = 90.0
LOW_PERCENTILE = 25.0


def rank_label(values: np.ndarray, value: float) -> tuple:
    """Percentile of ``value`` among ``values`` and its label.

    Parameters
    ----------
    values : ndarray
        A sweep's measure.
    value : float
        One value of it.

    Returns
    -------
    tuple
        ``(percentile, label)`` with label "high", "low" or "middle".
    """
    pct = 100.0 * float(np.mean(values < value))
    if pct >= HIGH_PERCENTILE:
        return pct, "high"
    if pct <= LOW_PERCENTILE:
        return pct, "low"
    return pct, "middle"


def halves(n: int):
    """Index arrays for a held-out split of ``n`` values.

    Parameters
    ----------
    n : int
        Number of values (>= 2).

    Returns
    -------
    tuple of ndarray
        ``(fit, score)``: the even and the odd positions.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    idx = np.arange(n)
    return idx[0::2], idx[1::2]


def _labels(labels) -> np.ndarray:
    labels = np.asarray(labels, dtype=object)
    bad = [x for x in labels if x not in LABELS]
    if bad:
        raise ValueError(f"labels must be among {LABELS}, got {bad[0]!r}")
    return labels


def confusion(predicted_chaotic, labels) -> np.ndarray:
    """Confusion matrix of a chaos criterion against reference labels.

    Parameters
    ----------
    predicted_chaotic : array_like of bool
        The criterion's verdict per value.
    labels : array_like of str
        The reference labels (:data:`~bouncing.lyapunov.verdict.LABELS`), of the same length.

    Returns
    -------
    ndarray
        Counts, rows :data:`~bouncing.lyapunov.verdict.LABELS`, columns :data:`PREDICTIONS`.
    """
    pred = np.asarray(predicted_chaotic, dtype=bool)
    labels = _labels(labels)
    if pred.shape != labels.shape:
        raise ValueError(
            f"predictions and labels must have the same length, got {pred.size} and {labels.size}"
        )
    out = np.zeros((len(LABELS), len(PREDICTIONS)), dtype=int)
    for i, lab in enumerate(LABELS):
        rows = labels == lab
        out[i, 0] = int(np.count_nonzero(pred & rows))
        out[i, 1] = int(np.count_nonzero(~pred & rows))
    return out


def balanced_accuracy(matrix) -> float:
    """Mean of the hit rates on chaotic and on regular orbits.

    Parameters
    ----------
    matrix : ndarray
        A :func:`confusion` matrix (its undecided row is ignored).

    Returns
    -------
    float
        0.5 is chance, 1 is perfect; NaN when a class is absent.
    """
    m = np.asarray(matrix)
    chaotic, regular = m[0].sum(), m[1].sum()
    if chaotic == 0 or regular == 0:
        return float("nan")
    return float(0.5 * (m[0, 0] / chaotic + m[1, 1] / regular))


def fit_threshold(values, labels) -> float:
    """The threshold with the highest balanced accuracy on the decided labels.

    Candidates are midpoints between consecutive distinct values; ties go to
    the lowest threshold.

    Parameters
    ----------
    values : array_like of float
        The criterion's values (high means chaotic).
    labels : array_like of str
        The reference labels.

    Returns
    -------
    float
        The threshold t: predict chaotic when value >= t.
    """
    v = np.asarray(values, dtype=float)
    labels = _labels(labels)
    keep = labels != "undecided"
    # an undecided case may have no value (NaN): only the decided ones must be finite
    v, labels = check_array("values", v[keep], allow_empty=True), labels[keep]
    u = np.unique(v)
    if u.size < 2:
        return float(u[0]) if u.size else float("nan")
    candidates = np.concatenate([[u[0]], 0.5 * (u[1:] + u[:-1]), [np.nextafter(u[-1], np.inf)]])
    best, best_t = -1.0, float(candidates[0])
    for t in candidates:
        score = balanced_accuracy(confusion(v >= t, labels))
        if score > best:
            best, best_t = score, float(t)
    return best_t


@dataclass(frozen=True)
class CriterionScore:
    """One criterion scored against reference labels on the held-out half.

    Attributes
    ----------
    name : str
        The criterion.
    threshold : float or None
        Fitted threshold (None for a yes/no criterion).
    matrix : ndarray
        Confusion matrix on the scoring half (rows LABELS, columns PREDICTIONS).
    balanced_accuracy : float
        Of ``matrix`` (0.5 = chance).
    """

    name: str
    threshold: float | None
    matrix: np.ndarray
    balanced_accuracy: float


def score_criterion(name, values, labels, swap=False) -> CriterionScore:
    """Fit a criterion on the even positions and score it on the odd ones.

    ``values`` of dtype bool are a yes/no criterion (nothing is fitted);
    otherwise a threshold is fitted with :func:`fit_threshold`.

    Parameters
    ----------
    name : str
        The criterion's name.
    values : array_like
        Its values, float or bool.
    labels : array_like of str
        The reference labels.
    swap : bool, optional
        Fit on the odd positions and score on the even ones.

    Returns
    -------
    CriterionScore
    """
    values = np.asarray(values)
    labels = _labels(labels)
    if values.shape != labels.shape:
        raise ValueError(
            f"values and labels must have the same length, got {values.size} and {labels.size}"
        )
    fit, test = halves(values.size)
    if swap:
        fit, test = test, fit
    if values.dtype == bool:
        threshold, pred = None, values[test]
    else:
        threshold = fit_threshold(values[fit], labels[fit])
        pred = values[test] >= threshold
    matrix = confusion(pred, labels[test])
    return CriterionScore(name, threshold, matrix, balanced_accuracy(matrix))
