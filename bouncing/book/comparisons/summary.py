"""The reproduction summary: every section's comparisons on one page, led by
how strong the evidence is (:mod:`bouncing.book.comparisons.evidence`)."""

from __future__ import annotations

from .evidence import headline, level, picture
from .format import math_text
from .record import CAUSES, status_counts
from .registry import collect, in_sample, inference, section, sections
from .tables import ComparisonTable, Table, display_value, md_cell

__all__ = ["SummaryPage", "summary", "table", "inference_table"]


def inference_table(items=None) -> Table:
    """The held-out checks of the choices fitted to the thesis's answers.

    Parameters
    ----------
    items : list of Inference, optional
        Default: every registered item.

    Returns
    -------
    Table
    """
    items = inference() if items is None else items
    rows = []
    for i in items:
        rng = "—"
        if i.consistent_range is not None:
            lo, hi = i.consistent_range
            rng = f"{_bound(lo)} to {_bound(hi)}" if lo <= hi else "none"
        held = "—" if i.held_out is None else f"{i.held_out:.0%}"
        rows.append([
            math_text(i.question), _chosen(i.chosen), f"{i.in_sample:.0%} of {i.n}", held,
            f"{i.chance:.0%}", rng, math_text(i.detail),
        ])  # fmt: skip
    return Table(
        ["choice", "chosen", "in sample", "held out", "chance", "thesis allows",
         "how it was scored"],
        rows,
        "Choices fitted to the thesis's own answers or made for it, scored on answers left out "
        "of the fit where there are any",
        "summary-inference",
    )  # fmt: skip


def _bound(x) -> str:
    if x == float("inf"):
        return "∞"
    if x == float("-inf"):
        return "−∞"
    return f"{x:.3g}"


def _chosen(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


class SummaryPage:
    """Every comparison grouped by section, with counts by evidence and level
    and a link from each row to the table that computes it; renders as MyST.

    Parameters
    ----------
    digits : int, optional
        Decimals shown for floats in the text form.
    """

    def __init__(self, digits: int = 4):
        collect()  # the whole registry once (kept), then each section from it
        self.groups = [(name, ComparisonTable(collect(name), digits)) for name in sections()]

    @property
    def comparisons(self) -> list:
        """Every comparison, in book order.

        Returns
        -------
        list of Comparison
        """
        return [c for _, t in self.groups for c in t.comparisons]

    def counts(self) -> dict:
        """Number of comparisons per status, over all sections.

        Returns
        -------
        dict
            Status to count.
        """
        return status_counts(self.comparisons)

    def headline(self):
        """Counts by evidence, level and cause.

        Returns
        -------
        Headline
        """
        return headline(self.comparisons, in_sample())

    def picture(self) -> dict:
        """Arguments of :func:`bouncing.plotting.evidence.evidence_figure`.

        Returns
        -------
        dict
        """
        return picture(self.comparisons)

    def __str__(self):
        lines = [f"{name}: {t.summary()}" for name, t in self.groups]
        n = self.counts()
        lines.append(
            f"all: {sum(n.values())} comparisons: {n['reproduced']} reproduced, "
            f"{n['differs']} differ, {n['not-attempted']} not attempted"
        )
        return "\n".join(lines + self.headline().lines())

    __repr__ = __str__

    def differences(self) -> str:
        """Every difference, grouped by cause, with its evidence kind and measured note.

        Returns
        -------
        str
            MyST: per cause a bold heading with the count, then one item per
            difference (alternative readings are left out: they are no claim).
        """
        by_key = {c.key: c for c in self.comparisons}
        out = []
        for cause in CAUSES:
            items = [c for c in self.comparisons if c.status == "differs" and c.cause == cause
                     and c.evidence != "alternative"]  # fmt: skip
            if not items:
                continue
            out.append(f"**{cause[0].upper()}{cause[1:]}** ({len(items)})\n")  # "OCR" stays OCR
            for c in items:
                unit = f" {c.unit}" if c.unit and not isinstance(c.thesis, str) else ""
                kind = ""
                if c.evidence == "derived":
                    src = by_key.get(c.derived_from)
                    kind = f"; follows from {src.where}" if src else ""
                elif c.evidence == "trivial":
                    kind = "; the 0 Hz term"
                out.append(
                    f"- {md_cell(math_text(c.quantity))}, {c.where}: thesis "
                    f"{display_value(c, c.thesis)}{unit}, this book "
                    f"{display_value(c, c.book)}{unit}{kind}. {md_cell(math_text(c.note))}"
                )
            out.append("")
        return "\n".join(out)

    def _repr_markdown_(self):
        head = ["section (linked to its table)", "rows", "independent, as printed",
                "within tolerance only", "differ", "derived or 0 Hz"]  # fmt: skip
        rows = []
        for name, t in self.groups:
            sec = section(name)
            main = [c for c in t.comparisons if c.evidence != "alternative"]
            ind = [c for c in main if c.evidence == "independent"]
            rows.append([
                f"{{ref}}`{sec.title} <{sec.label}>`", len(main),
                *(sum(level(c) == lev for c in ind) for lev in
                  ("as printed", "within tolerance", "differs")),
                sum(c.evidence in ("derived", "trivial") for c in main),
            ])  # fmt: skip
        out = [
            "## Every difference, with its cause",
            self.differences(),
            "## Every comparison, by section",
            "Each section's rows are shown once, on the page that computes them; the first "
            "column links there.",
            Table(head, rows, "Comparisons per section", "summary-counts").markdown(),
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
