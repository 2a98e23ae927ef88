"""Held-out checks of the choices fitted to the thesis's own answers.

A setting chosen because it reproduces the thesis's numbers cannot then count
those numbers as independent evidence. Here each choice is made again without
one case (or one verdict) and scored on what it did not see; a chance level
scores the book's answers against the thesis's answers for *other* cases.

- :func:`fft_setting_folds`: the spectrum setting of :mod:`bouncing.book.dominant`,
  chosen leave-one-case-out over the six chaotic cases;
- :func:`interval_fit`: any cut-off on a scalar (a band in FFT bins, a
  percentile): the cut-offs consistent with every verdict, and the
  leave-one-verdict-out agreement.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..diskcache import persistent
from ..spectrum import dominant
from .dominant import (
    BIN_TOLERANCE,
    CASES,
    best_setting,
    candidate_settings,
    dominant_tables,
    table_spectra,
    within,
)

__all__ = ["FoldResult", "fft_setting_folds", "IntervalFit", "interval_fit", "chance_agreement"]


def _values(table):
    """(mode, thesis value, is the star) for every independent value of a table
    (the 0 Hz terms left out: they match whenever the mean is kept)."""
    for mode, data in table["modes"].items():
        yield mode, data["star"], True
        for f in data["listed"]:
            if f != 0.0:
                yield mode, f, False


def _hits(table, thesis_table, spectra) -> tuple:
    """(starred matched, listed matched, listed in the same bin): ``thesis_table``'s
    values against ``spectra`` (of ``table``'s case, or another's)."""
    star = listed = exact = 0
    for mode, f, is_star in _values(thesis_table):
        spec = spectra[mode]
        if is_star:
            star += within(spec.most, f, BIN_TOLERANCE)
            continue
        top, _ = dominant(spec.freqs, spec.amplitude, len(thesis_table["modes"][mode]["listed"]))
        gap = float(np.min(np.abs(top - f)))
        listed += within(gap, 0.0, BIN_TOLERANCE)
        exact += within(gap, 0.0, 0)
    return star, listed, exact


def _kind(table) -> str:
    if table["system"] == "2dof":
        return "two_dof"
    return "total" if "total" in table["modes"] else "separated"


class FoldResult(NamedTuple):
    """The spectrum setting chosen leave-one-case-out.

    Attributes
    ----------
    chosen : list of str
        Per held-out case (thesis order), the label of the setting chosen on
        the other five.
    held_out : int
        Values of each held-out case matched by its fold's setting, summed.
    in_sample : int
        Values matched by the setting chosen on all six cases.
    chance : float
        Values matched, on average, when each case's thesis values are scored
        against another case's spectrum (same table kind and mode) under the
        chosen setting.
    total : int
        Independent values scored (starred and listed, 0 Hz terms left out).
    same_every_fold : bool
        Whether every fold chose the setting chosen on all six.
    """

    chosen: list
    held_out: int
    in_sample: int
    chance: float
    total: int
    same_every_fold: bool


def _case_of(table):
    return CASES.index((table["K2"], table["h"]))


@persistent
def fft_setting_folds() -> FoldResult:
    """Choose the spectrum setting six times, each time without one case
    (computed once per process).

    The rule is the scoreboard's (:func:`bouncing.book.dominant.scoreboard`):
    starred values within a bin, then listed ones, then exact matches, then
    the label; here on the independent values only.

    Returns
    -------
    FoldResult
    """
    tables = dominant_tables()
    settings = candidate_settings()
    # score[s, c] = (star, listed, exact) of setting s on case c
    score = np.zeros((len(settings), len(CASES), 3), dtype=int)
    spectra = {}
    for i, s in enumerate(settings):
        for t in tables:
            spec = table_spectra(t, s)
            spectra[(i, t["table"])] = spec
            score[i, _case_of(t)] += _hits(t, t, spec)
    labels = [s.label() for s in settings]

    def choose(cases):
        tot = score[:, cases].sum(axis=1)
        return min(range(len(settings)), key=lambda i: (-tot[i, 0], -tot[i, 1], -tot[i, 2],
                                                        labels[i]))  # fmt: skip

    every = list(range(len(CASES)))
    best = choose(every)
    chosen, held = [], 0
    for c in every:
        pick = choose([k for k in every if k != c])
        chosen.append(labels[pick])
        held += int(score[pick, c, 0] + score[pick, c, 1])
    total = sum(1 for t in tables for _ in _values(t))
    # chance: case i's thesis values against case j's spectrum, j != i
    by_kind = {}
    for t in tables:
        by_kind.setdefault(_kind(t), []).append(t)
    wrong = []
    for group in by_kind.values():
        for ti in group:
            per_j = [
                sum(_hits(tj, ti, spectra[(best, tj["table"])])[:2]) for tj in group if tj is not ti
            ]
            wrong.append(float(np.mean(per_j)))
    assert labels[best] == best_setting().label(), "the fold rule must be the scoreboard's"
    return FoldResult(
        chosen=chosen,
        held_out=held,
        in_sample=int(score[best, :, 0].sum() + score[best, :, 1].sum()),
        chance=float(np.sum(wrong)),
        total=total,
        same_every_fold=all(c == labels[best] for c in chosen),
    )


class IntervalFit(NamedTuple):
    """A cut-off on a scalar fitted to verdicts, checked as far as they allow.

    Attributes
    ----------
    consistent_range : tuple of float
        ``(low, high)``: every cut-off ``c`` with ``low <= c < high`` gives
        every verdict (``high`` is inf when no verdict bounds it; ``low > high``
        when none does).
    in_sample : float
        Agreement of the chosen cut-off with the verdicts.
    held_out : float
        Leave-one-verdict-out agreement: the cut-off refitted on the others
        (the tightest one that accepts all their accepted values), then
        applied to the one left out.
    chance : float
        Agreement of the chosen cut-off's answers with other verdicts
        (each answer against every other verdict).
    n : int
        Number of verdicts.
    """

    consistent_range: tuple
    in_sample: float
    held_out: float
    chance: float
    n: int


def chance_agreement(predicted, truth) -> float:
    """Mean agreement of each answer with every *other* verdict.

    Parameters
    ----------
    predicted, truth : sequence of bool
        The book's answers and the thesis's verdicts, case by case.

    Returns
    -------
    float
    """
    p = np.asarray(predicted, dtype=bool)
    t = np.asarray(truth, dtype=bool)
    n = p.size
    if n < 2:
        return float("nan")
    same = (p[:, None] == t[None, :]).astype(float)
    return float((same.sum() - np.trace(same)) / (n * (n - 1)))


def interval_fit(values, accepted, chosen: float) -> IntervalFit:
    """Fit ``value <= cut`` ("accepted") to verdicts.

    Parameters
    ----------
    values : sequence of float
        The scalar per verdict (e.g. a gap in FFT bins).
    accepted : sequence of bool
        The verdict: True where the value should fall at or below the cut.
    chosen : float
        The cut-off the book uses.

    Returns
    -------
    IntervalFit
    """
    v = np.asarray(values, dtype=float)
    a = np.asarray(accepted, dtype=bool)
    low = float(v[a].max()) if a.any() else -np.inf
    high = float(v[~a].min()) if (~a).any() else np.inf
    hits = []
    for i in range(v.size):
        rest = np.arange(v.size) != i
        cut = v[rest & a].max() if (rest & a).any() else -np.inf
        hits.append((v[i] <= cut) == a[i])
    predicted = v <= chosen
    return IntervalFit(
        consistent_range=(low, high),
        in_sample=float(np.mean(predicted == a)),
        held_out=float(np.mean(hits)),
        chance=chance_agreement(predicted, a),
        n=int(v.size),
    )
