"""The reproduction summary: every section's comparisons on one page."""

from __future__ import annotations

from .record import STATUSES
from .registry import collect, section, sections
from .tables import ComparisonTable, md_cell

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
        out = []
        for name, t in self.groups:
            sec = section(name)
            doc, label, title = sec.page, sec.label, sec.title
            out += [
                f"## {title}",
                "",
                f"{t.summary()}. Computed in {{doc}}`{doc}`, table {{numref}}`{label}`.",
                "",
                f"```{{list-table}} {title}: every comparison",
                f":name: summary-{name.replace('_', '-')}",
                ":header-rows: 1",
                ":class: comparison",
                ":widths: 28 22 12 12 10 16",
                "",
                "* - quantity\n  - where\n  - thesis\n  - this book\n  - status\n  - explanation",
            ]
            for c, row in zip(t.comparisons, t.rows(), strict=True):
                _, where, quantity, thesis_v, book_v, unit, _, status = row
                unit = f" {unit}" if unit else ""
                link = f"{{ref}}`{md_cell(where)} <{label}>`"
                cells = [
                    md_cell(quantity), link, f"{thesis_v}{unit}",
                    f"{book_v}{unit}" if c.book is not None else book_v,
                    f"**{status}**", md_cell(c.note) or "\u2014",
                ]  # fmt: skip
                out.append("* - " + "\n  - ".join(cells))
            out += ["```", ""]
        return "\n".join(out) + "\n"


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
