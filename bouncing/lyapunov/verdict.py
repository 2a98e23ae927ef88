"""The book's one verdict rule on a largest Lyapunov exponent, and its words.

The same thresholds apply to every case and every estimator: chaotic when
the exponent over T and over T/2 both exceed :data:`CHAOTIC_ABOVE` (a
converged positive exponent), regular when the exponent over T is below
:data:`REGULAR_BELOW`, undecided otherwise.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "CHAOTIC_ABOVE",
    "REGULAR_BELOW",
    "LABELS",
    "THESIS_WORDS",
    "classify",
    "labels",
]

#: Exponent (1/s) above which a run counts as chaotic (over T and T/2 alike).
CHAOTIC_ABOVE = 0.05
#: Exponent (1/s) below which a run counts as regular. Between the two lies
#: an "undecided" band: within ~1000 s, linear (shear) separation growth on a
#: torus and weak chaos give exponents of the same size there.
REGULAR_BELOW = 0.025
#: The labels, in the order tables and confusion matrices use.
LABELS = ("chaotic", "regular", "undecided")
#: The thesis's words for the labels (it calls a regular orbit "repeated bouncing").
THESIS_WORDS = {"chaotic": "chaotic", "regular": "repeated bouncing", "undecided": "undecided"}


def classify(exponent, exponent_half, chaotic_above=CHAOTIC_ABOVE, regular_below=REGULAR_BELOW):
    """Label one largest exponent.

    Parameters
    ----------
    exponent : float
        Largest Lyapunov exponent over the run (1/s).
    exponent_half : float
        The same over the first half of the run (1/s).
    chaotic_above, regular_below : float, optional
        The thresholds in 1/s (module docstring).

    Returns
    -------
    str
        ``"chaotic"``, ``"regular"`` or ``"undecided"``.
    """
    if exponent > chaotic_above and exponent_half > chaotic_above:
        return "chaotic"
    if exponent < regular_below:
        return "regular"
    return "undecided"


def labels(exponent, exponent_half) -> np.ndarray:
    """:func:`classify` applied elementwise.

    Parameters
    ----------
    exponent, exponent_half : array_like
        Exponents over T and over T/2 (1/s), of one shape.

    Returns
    -------
    ndarray of str
        The labels, in the shape of ``exponent``.
    """
    a = np.asarray(exponent, dtype=float)
    b = np.asarray(exponent_half, dtype=float)
    flat = [classify(x, y) for x, y in zip(a.ravel(), b.ravel(), strict=True)]
    return np.array(flat, dtype=str).reshape(a.shape)
