"""Lyapunov exponents of the bouncing systems: one entry, one result type,
one verdict rule.

:func:`~bouncing.lyapunov.estimate.lyapunov_exponents` estimates the largest exponent
(or the spectrum) of one drop or of a batch over K2 and h, on the exact flow (tangent
vectors, ``method="exact"``) or with the thesis's RK4 (two trajectories,
``method="rk4"``), and returns a :class:`~bouncing.lyapunov.result.LyapunovResult`.
:func:`~bouncing.lyapunov.verdict.classify` turns an exponent into the book's label,
:data:`~bouncing.lyapunov.verdict.THESIS_WORDS` into the thesis's words;
:func:`~bouncing.lyapunov.ensemble.lyapunov_ensemble` gives the median and range over
nearby drops, from which the book takes its verdicts."""

from .ensemble import NUDGES, Ensemble, case_ensembles, lyapunov_ensemble
from .estimate import DURATION, lyapunov_exponents
from .result import LyapunovResult
from .verdict import CHAOTIC_ABOVE, LABELS, REGULAR_BELOW, THESIS_WORDS, classify, labels

__all__ = [
    "lyapunov_exponents",
    "lyapunov_ensemble",
    "case_ensembles",
    "Ensemble",
    "NUDGES",
    "LyapunovResult",
    "DURATION",
    "classify",
    "labels",
    "LABELS",
    "THESIS_WORDS",
    "CHAOTIC_ABOVE",
    "REGULAR_BELOW",
]
