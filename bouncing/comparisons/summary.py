"""The reproduction summary: every section's comparisons on one page."""

from __future__ import annotations

from .format import math_text
from .record import STATUSES
from .registry import collect, section, sections
from .tables import ComparisonTable, NumberedTable, Table, display_value

__all__ = ["SummaryPage", "summary", "table"]


class SummaryPage:
    """Every comparison grouped by section, with counts and a link from each
    row to the table that computes it; renders as MyST for the book.

    Parameters
    ----------
    digits : int, optional
        Decimals shown for floats.
    """

    def __init__(self, digits: int = 4):
        self.groups = [(name, ComparisonTable(collect(name), digits)) for name in sections()]

    def counts(self) -> dict:
        """Number of comparisons per status, over all sections.

        Returns
        -------
        dict
            Status to count.
        """
        out = {s: 0 for s in STATUSES}
        for _, t in self.groups:
            for k, v in t.counts().items():
                out[k] += v
        return out

    def __str__(self):
        lines = [f"{name}: {t.summary()}" for name, t in self.groups]
        n = self.counts()
        lines.append(
            f"all: {sum(n.values())} comparisons: {n['reproduced']} reproduced, "
            f"{n['differs']} differ, {n['not-attempted']} not attempted"
        )
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_markdown_(self):
        head = ["section (linked to its table)", "comparisons", "reproduced", "differ"]
        rows, differ, details = [], [], []
        for name, t in self.groups:
            sec = section(name)
            n = t.counts()
            link = f"{{ref}}`{sec.title} <{sec.label}>`"
            rows.append([link, len(t.comparisons), n["reproduced"], n["differs"]])
            for c in t.comparisons:
                if c.status == "differs":
                    differ.append([
                        math_text(c.quantity), c.where,
                        f"{display_value(c, c.thesis)} / {display_value(c, c.book)}",
                        math_text(c.note) or "\u2014",
                    ])  # fmt: skip
            detail = NumberedTable(t, f"summary-{name.replace('_', '-')}", f"{sec.title}")
            details.append(
                f":::::{{dropdown}} {sec.title}: every comparison\n{detail._repr_markdown_()}:::::"
            )
        out = [
            Table(head, rows, "Comparisons per section", "summary-counts").markdown(),
            "## Every difference, with its reason",
            Table(
                ["quantity", "where", "thesis / this book", "reason"],
                differ,
                "The comparisons that differ",
                "summary-differences",
            ).markdown(),  # fmt: skip
            "## Every comparison, by section",
            *details,
        ]
        return "\n\n".join(out) + "\n"


def summary() -> SummaryPage:
    """All comparisons grouped by section (the book's reproduction summary).

    Returns
    -------
    SummaryPage
    """
    return SummaryPage()


def table(name: str | None = None, digits: int = 4) -> ComparisonTable:
    """The comparisons of one section (or all) as a table.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.
    digits : int, optional
        Decimals shown for floats.

    Returns
    -------
    ComparisonTable
    """
    return ComparisonTable(collect(name), digits=digits)
