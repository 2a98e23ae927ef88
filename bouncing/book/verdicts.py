"""One verdict per thesis case: what each indicator says, and the book's verdict.

Every page that names a case (Chapter 2, spring selection, Beyond, the
orbits page, the summary) takes its verdict from :func:`case_verdicts`, so a
case reads the same everywhere. The indicators, each a label "chaotic",
"regular" or "undecided":

- ``measure``: the thesis's own measure, the sum of standard deviations, by
  its rank in the sweep at the case's height (high: chaotic, low: regular,
  between: undecided; :func:`bouncing.criteria.rank_label`);
- ``exact``: the largest Lyapunov exponent on the exact flow, median of the
  drop and 8 nudged drops (``bouncing.lyapunov.classify``);
- ``rk4``: the same exponent from two RK4 trajectories at the thesis's 1 ms;
- ``orbit``: regular when the drop's touchdowns circle an elliptic periodic
  orbit of period 1 to 6 (every k-th touchdown, or its returns to the orbit's
  island: :func:`bouncing.orbits.islands.circles_any`), chaotic when they circle
  none;
- ``zero_one``: the 0-1 test on the touchdown sequence.

:data:`RULE` states how they combine.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from ..criteria import rank_label
from ..diskcache import persistent
from ..lyapunov import DURATION as LYAPUNOV_DURATION
from ..lyapunov import THESIS_WORDS, case_ensembles
from ..models import TwoDOF
from ..orbits.diagram import touchdown_sequence
from ..orbits.islands import circles_any
from ..orbits.search import find_orbits
from ..orbits.zero_one import zero_one_k, zero_one_label
from . import thesis
from .comparisons import Table
from .sweeps import thesis_sweep, thesis_sweep_settings

__all__ = [
    "INDICATORS",
    "RULE",
    "SECTION_TOUCHDOWNS",
    "ZERO_ONE_TOUCHDOWNS",
    "CaseVerdict",
    "combine",
    "case_verdicts",
    "verdict_for",
    "verdict_rows",
    "VERDICT_HEADER",
    "verdict_table",
]

#: The indicators, in the order the pages show them, with their column names.
INDICATORS = {
    "measure": "sum of std (thesis's measure)",
    "exact": "exponent, exact flow",
    "rk4": "exponent, RK4 1 ms",
    "orbit": "periodic orbit",
    "zero_one": "0-1 test",
}
#: The one indicator computed on the thesis's discretisation (RK4 at 1 ms): when it
#: alone agrees with the thesis, the difference is the discretisation's.
DISCRETISED = "rk4"
#: How the book's one verdict follows from the indicators.
RULE = (
    "The book's verdict is the exact-flow exponent's (the median over the drop and 8 nudged "
    "drops: chaotic above 0.05 1/s over T and T/2, regular below 0.025 1/s); where it is "
    "undecided and the drop circles an elliptic periodic orbit, regular. The other indicators "
    "are shown beside it, and a case where they split is marked 'indicators disagree'."
)
#: Touchdowns of the drop tested for circling an orbit, and for the 0-1 test.
SECTION_TOUCHDOWNS = 300
ZERO_ONE_TOUCHDOWNS = 1000


@dataclass(frozen=True)
class CaseVerdict:
    """One thesis case: the thesis's verdict, each indicator's and the book's.

    Attributes
    ----------
    K2 : float
        Foot stiffness (N/m).
    h : float
        Dropping height (m).
    source : str
        Where the thesis gives its verdict (a figure or section).
    thesis : str
        The thesis's words: "chaotic" or "repeated bouncing".
    labels : dict
        Indicator (a key of :data:`INDICATORS`) to "chaotic", "regular" or "undecided".
    readings : dict
        Indicator to the number behind its label, in words with units.
    verdict : str
        The book's label (:func:`combine`).
    orbits : tuple
        The periodic orbits found (PeriodicOrbit), period 1 to 6.
    exact : Ensemble
        The exponent ensemble on the exact flow.
    rk4 : Ensemble
        The exponent ensemble with RK4 at 1 ms.
    zero_one : float
        The 0-1 test's K.
    percentile : float
        Rank of the sum of standard deviations in its height's sweep (0-100).
    """

    K2: float
    h: float
    source: str
    thesis: str
    labels: dict
    readings: dict
    verdict: str
    orbits: tuple
    exact: object
    rk4: object
    zero_one: float
    percentile: float

    @property
    def words(self) -> str:
        """The book's verdict in the thesis's words ("repeated bouncing" for regular).

        Returns
        -------
        str
        """
        return THESIS_WORDS[self.verdict]

    @property
    def agrees(self) -> bool:
        """Whether the book's verdict is the thesis's.

        Returns
        -------
        bool
        """
        return self.words == self.thesis

    @property
    def disagree(self) -> bool:
        """Whether the decided indicators give more than one label.

        Returns
        -------
        bool
        """
        return len({v for v in self.labels.values() if v != "undecided"}) > 1

    def cause(self) -> str | None:
        """Why the book's verdict differs from the thesis's (None when it does not).

        Returns
        -------
        str or None
            "discretisation" when only the RK4 exponent gives the thesis's verdict,
            "indicators disagree" when some other indicator gives it, "thesis
            unclear" when none does (the thesis judged its phase planes by eye).
        """
        if self.agrees:
            return None
        with_thesis = {k for k, v in self.labels.items() if THESIS_WORDS[v] == self.thesis}
        if with_thesis == {DISCRETISED}:
            return "discretisation"
        return "indicators disagree" if with_thesis else "thesis unclear"

    def case(self) -> str:
        """The case in words.

        Returns
        -------
        str
            E.g. "K2 = 575 N/m, h = 0.2 m".
        """
        return f"K2 = {self.K2:g} N/m, h = {self.h:g} m"

    def summary(self) -> str:
        """Every indicator's label and number in one sentence.

        Returns
        -------
        str
        """
        parts = [f"{INDICATORS[k]}: {self.labels[k]}, {self.readings[k]}" for k in INDICATORS]
        return "; ".join(parts)


def combine(labels: dict) -> str:
    """The book's verdict from the indicators' labels (:data:`RULE`).

    Parameters
    ----------
    labels : dict
        Indicator to label; needs "exact" and "orbit".

    Returns
    -------
    str
        "chaotic", "regular" or "undecided".
    """
    if labels["exact"] == "undecided" and labels["orbit"] == "regular":
        return "regular"
    return labels["exact"]


def _measure(K2: float, h: float) -> tuple:
    """(percentile, label) of the case's sum of standard deviations in its height's sweep."""
    figure = next(s["figure"] for s in thesis_sweep_settings() if s["h"] == h)
    result = thesis_sweep(figure)
    i = np.flatnonzero(np.isclose(result.K2, K2))
    if i.size == 0:
        raise ValueError(f"K2 must lie on the sweep grid at h = {h} m, got {K2}")
    pct, rank = rank_label(result.sum_std, result.sum_std[int(i[0])])
    return pct, {"high": "chaotic", "low": "regular", "middle": "undecided"}[rank]


def _orbit(system, h, section) -> tuple:
    """The orbits found, and the first elliptic one the drop circles (None if none)."""
    orbits = tuple(find_orbits(system, h))
    for o in orbits:
        if o.stability != "elliptic":
            continue
        # a period-k orbit is a fixed point of the k-th iterate: every k-th touchdown
        # goes round it, or (its island cut by the grazing line) the returns to it
        if circles_any(section, [(o.x[0], o.v[0])], [o.touchdowns]):
            return orbits, o
    return orbits, None


@persistent
def case_verdicts(cases: tuple | None = None) -> tuple:
    """The thesis's cases with all indicators, computed once per process.

    Parameters
    ----------
    cases : tuple of (float, float), optional
        ``(K2, h)`` pairs, each a case the thesis judges; default every one.

    Returns
    -------
    tuple of CaseVerdict
        In the order of ``cases`` (default: of :func:`bouncing.book.thesis.verdict_cases`).
    """
    known = {(c["K2"], c["h"]): c for c in thesis.verdict_cases()}
    key = tuple(known) if cases is None else tuple((float(k), float(h)) for k, h in cases)
    for k in key:
        if k not in known:
            raise ValueError(f"(K2, h) must be a case the thesis judges, got {k}")
    exact = case_ensembles(key, "exact", LYAPUNOV_DURATION)
    rk4 = case_ensembles(key, "rk4", LYAPUNOV_DURATION)
    return tuple(_verdict(known[k], e, r) for k, e, r in zip(key, exact, rk4, strict=True))


def _verdict(case: dict, e, r) -> CaseVerdict:
    system = TwoDOF(K2=case["K2"])
    seq = touchdown_sequence(system, case["h"], ZERO_ONE_TOUCHDOWNS)
    orbits, around = _orbit(system, case["h"], seq[:SECTION_TOUCHDOWNS][:, [0, 2]])
    k01 = zero_one_k(seq[:, 0])
    pct, measure = _measure(case["K2"], case["h"])
    labels = {"measure": measure, "exact": e.label, "rk4": r.label,
              "orbit": "regular" if around else "chaotic",
              "zero_one": zero_one_label(k01)}  # fmt: skip
    readings = {
        "measure": f"percentile {pct:.0f} of its sweep",
        "exact": e.text(),
        "rk4": r.text(),
        "orbit": (
            f"circles the elliptic period-{around.touchdowns} orbit"
            if around
            else f"circles none of {len(orbits)} orbit{'s' if len(orbits) != 1 else ''} found"
        ),  # fmt: skip
        "zero_one": f"K = {_two(k01)}",
    }
    return CaseVerdict(
        K2=float(case["K2"]), h=float(case["h"]), source=case["source"], thesis=case["thesis"],
        labels=labels, readings=readings, verdict=combine(labels), orbits=orbits, exact=e,
        rk4=r, zero_one=k01, percentile=pct,
    )  # fmt: skip


def verdict_for(K2: float, h: float) -> CaseVerdict:
    """The verdict of one thesis case.

    Parameters
    ----------
    K2 : float
        Foot stiffness in N/m.
    h : float
        Dropping height in m.

    Returns
    -------
    CaseVerdict

    Raises
    ------
    ValueError
        When the thesis gives no verdict on ``(K2, h)``.
    """
    return case_verdicts(((float(K2), float(h)),))[0]


_MARK = {True: "✓", False: "✗"}


def _two(x: float) -> str:
    """Two decimals, with no "-0.00" (a value that rounds to zero is zero)."""
    out = f"{x:.2f}"
    return "0.00" if out == "-0.00" else out


def _exponent_cell(e) -> str:
    return f"{e.median:.3f}: {e.label}"


def verdict_rows(verdicts) -> list[list[str]]:
    """Table rows: the case, the thesis, each indicator and the book's verdict.

    Parameters
    ----------
    verdicts : iterable of CaseVerdict
        The cases.

    Returns
    -------
    list of list of str
        One row per case, in the columns of :data:`VERDICT_HEADER`; each
        indicator's cell is its number and label, short enough for the column
        (the RK4 exponent, which the verdict does not use, is in
        :meth:`CaseVerdict.summary`).
    """
    rows = []
    for v in verdicts:
        circled = re.search(r"period-(\d+)", v.readings["orbit"])
        orbit = f"period {circled[1]}" if circled else f"none of {len(v.orbits)}"
        status = _MARK[v.agrees] + ("" if v.agrees else f" {v.cause()}")
        if v.agrees and v.disagree:
            status += " (indicators disagree)"
        rows.append([
            f"{v.K2:g} N/m, {v.h:g} m ({v.source.replace('Figure', 'Fig.')})", v.thesis,
            f"{v.percentile:.0f}: {v.labels['measure']}", _exponent_cell(v.exact),
            f"{orbit}: {v.labels['orbit']}",
            f"{_two(v.zero_one)}: {v.labels['zero_one']}", f"**{v.words}** {status}",
        ])  # fmt: skip
    return rows


#: The columns of :func:`verdict_rows`.
VERDICT_HEADER = (
    "case (K2, h)",
    "thesis",
    "thesis's measure (percentile)",
    "exponent [1/s]",
    "orbit circled",
    "0-1 test K",
    "book's verdict",
)


def verdict_table(verdicts, caption: str, name: str):
    """The cases as a table: the thesis, every indicator and the book's verdict.

    Parameters
    ----------
    verdicts : iterable of CaseVerdict
        The cases.
    caption : str
        The table's caption.
    name : str
        Its label.

    Returns
    -------
    Table
    """
    return Table(VERDICT_HEADER, verdict_rows(verdicts), caption=caption, name=name)
