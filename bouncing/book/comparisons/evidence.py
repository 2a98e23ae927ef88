"""How strong the reproduction is: the headline counts, by evidence and level.

Only independent records count towards the headline (a derived record
follows from another, the 0 Hz term matches by itself). Each is placed in
one of three levels: it matches as the thesis prints it (a label: exactly),
only within the analysis tolerance, or it differs.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass

from .record import CAUSES, EVIDENCE

__all__ = ["LEVELS", "CHAPTERS", "level", "thesis_chapter", "Headline", "headline", "picture"]

#: The levels of a record, strongest first.
LEVELS = ("as printed", "within tolerance", "differs")
#: The thesis's chapters and appendices, in order.
CHAPTERS = ("2", "3", "4", "A", "B")


def level(c) -> str | None:
    """The level of one comparison (None when not attempted).

    Parameters
    ----------
    c : Comparison
        The record.

    Returns
    -------
    str or None
        One of :data:`LEVELS`.
    """
    if c.status == "not-attempted":
        return None
    if c.status == "differs":
        return "differs"
    if c.status_printed in (None, "reproduced"):  # a label matches exactly or not at all
        return "as printed"
    return "within tolerance"


def thesis_chapter(c) -> str:
    """The thesis chapter (or appendix) a comparison's value comes from.

    Parameters
    ----------
    c : Comparison
        The record; its ``where`` names the thesis's figure, table or section.

    Returns
    -------
    str
        One of :data:`CHAPTERS`.
    """
    m = re.search(r"Appendix ([AB])|(?:Figure|Table|Section)s? (\d)\.", c.where)
    if not m:
        raise ValueError(f"{c.key}: cannot tell the thesis chapter from {c.where!r}")
    return m[1] or m[2]


@dataclass(frozen=True)
class Headline:
    """Counts of a set of comparisons by evidence, level and cause.

    Attributes
    ----------
    total : int
        Every record.
    by_evidence : dict
        Evidence kind to a dict of level to count.
    causes : dict
        Cause to the number of differing records (independent and derived;
        alternative readings are not counted).
    out_of_sample : dict
        Level to count, over the independent records that no choice of the
        book was fitted on.
    """

    total: int
    by_evidence: dict
    causes: dict
    out_of_sample: dict

    def independent(self) -> dict:
        """Level to count, independent records only.

        Returns
        -------
        dict
        """
        return self.by_evidence["independent"]

    def lines(self) -> list[str]:
        """The headline in words, independent out-of-sample evidence first.

        Returns
        -------
        list of str
        """
        ind, oos = self.independent(), self.out_of_sample

        def levels(n):
            return (
                f"{n['as printed']} reproduced as printed (labels exactly), "
                f"{n['as printed'] + n['within tolerance']} within the analysis tolerance, "
                f"{n['differs']} differ"
            )

        out = [
            f"independent and out of sample (no choice fitted on them): "
            f"{sum(oos.values())}; {levels(oos)}",
            f"independent in all: {sum(ind.values())} of {self.total} comparisons; {levels(ind)}",
        ]
        what = {"derived": "follow from another record", "trivial": "are the 0 Hz term",
                "alternative": "are readings under a choice the book did not make"}  # fmt: skip
        for kind, text in what.items():
            n = self.by_evidence[kind]
            if sum(n.values()):
                out.append(f"{kind}: {sum(n.values())} more {text}; {levels(n)}")
        causes = ", ".join(f"{k} {v}" for k, v in self.causes.items() if v)
        out.append(f"differences by cause: {causes}")
        return out


def headline(comparisons, in_sample=()) -> Headline:
    """Count comparisons by evidence, level and cause.

    Parameters
    ----------
    comparisons : iterable of Comparison
        The records.
    in_sample : iterable of str, optional
        Keys of the records a choice was fitted on (the ``fitted_on`` of the
        inference items).

    Returns
    -------
    Headline
    """
    comparisons = list(comparisons)
    in_sample = set(in_sample)
    by = {kind: dict.fromkeys(LEVELS, 0) for kind in EVIDENCE}
    oos = dict.fromkeys(LEVELS, 0)
    causes = Counter()
    for c in comparisons:
        lev = level(c)
        if lev is not None:
            by[c.evidence][lev] += 1
            if c.evidence == "independent" and c.key not in in_sample:
                oos[lev] += 1
        if c.status == "differs" and c.evidence != "alternative":
            if c.cause is None:
                raise ValueError(f"{c.key} differs but names no cause")
            causes[c.cause] += 1
    return Headline(len(comparisons), by, {k: causes[k] for k in CAUSES}, oos)


def picture(comparisons) -> dict:
    """The data of the summary page's picture (:func:`bouncing.plotting.evidence.evidence_figure`).

    Parameters
    ----------
    comparisons : iterable of Comparison
        The records.

    Returns
    -------
    dict
        ``chapters`` (those with records), ``counts`` (level to the number of
        independent records per chapter), and per numeric record with a
        number: ``gaps`` ((book - thesis) / tolerance), ``gap_levels`` and
        ``gap_chapters``.
    """
    comparisons = list(comparisons)
    present = {thesis_chapter(c) for c in comparisons}
    chapters = [c for c in CHAPTERS if c in present]
    counts = {lev: [0] * len(chapters) for lev in LEVELS}
    gaps, levels, where = [], [], []
    for c in comparisons:
        lev = level(c)
        if lev is None:
            continue
        ch = thesis_chapter(c)
        if c.evidence == "independent":
            counts[lev][chapters.index(ch)] += 1
        gap = c.scaled_gap
        if gap is not None:
            gaps.append(gap)
            levels.append(lev)
            where.append(ch)
    return {
        "chapters": chapters,
        "counts": counts,
        "gaps": gaps,
        "gap_levels": levels,
        "gap_chapters": where,
    }
