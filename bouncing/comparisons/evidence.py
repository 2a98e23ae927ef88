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
        Cause to the number of differing records (independent and derived).
    """

    total: int
    by_evidence: dict
    causes: dict

    def independent(self) -> dict:
        """Level to count, independent records only.

        Returns
        -------
        dict
        """
        return self.by_evidence["independent"]

    def lines(self) -> list[str]:
        """The headline in words, independent evidence first.

        Returns
        -------
        list of str
        """
        ind = self.independent()
        n_ind = sum(ind.values())
        printed = ind["as printed"]
        within = printed + ind["within tolerance"]
        out = [
            f"independent evidence: {n_ind} of {self.total} comparisons; "
            f"{printed} reproduced at the thesis's printed precision (labels exactly), "
            f"{within} within the analysis tolerance, {ind['differs']} differ"
        ]
        for kind in ("derived", "trivial"):
            n = self.by_evidence[kind]
            what = "follow from another record" if kind == "derived" else "are the 0 Hz term"
            out.append(
                f"{kind}: {sum(n.values())} more {what}; {n['as printed']} reproduced as "
                f"printed, {n['as printed'] + n['within tolerance']} within tolerance, "
                f"{n['differs']} differ"
            )
        causes = ", ".join(f"{k} {v}" for k, v in self.causes.items() if v)
        out.append(f"differences by cause: {causes}")
        return out


def headline(comparisons) -> Headline:
    """Count comparisons by evidence, level and cause.

    Parameters
    ----------
    comparisons : iterable of Comparison
        The records.

    Returns
    -------
    Headline
    """
    comparisons = list(comparisons)
    by = {kind: dict.fromkeys(LEVELS, 0) for kind in EVIDENCE}
    causes = Counter()
    for c in comparisons:
        lev = level(c)
        if lev is not None:
            by[c.evidence][lev] += 1
        if c.status == "differs":
            if c.cause is None:
                raise ValueError(f"{c.key} differs but names no cause")
            causes[c.cause] += 1
    return Headline(len(comparisons), by, {k: causes[k] for k in CAUSES})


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
