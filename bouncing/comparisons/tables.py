"""Comparisons shown as tables: plain text for terminals and nbval, HTML
and numbered MyST tables for the book."""

from __future__ import annotations

import html

from .record import STATUSES

__all__ = ["ComparisonTable", "NumberedTable", "md_cell"]


def _fmt(value, digits):
    """A cell: an em dash for None, floats to ``digits`` decimals."""
    if value is None:
        return "\u2014"  # an em dash: a bare "-" would start a Markdown list
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


class ComparisonTable:
    """A list of comparisons that shows itself as a table.

    Plain text in a terminal (and in nbval's comparisons), HTML in the book.

    Parameters
    ----------
    comparisons : iterable of Comparison
        The rows.
    digits : int, optional
        Decimals shown for floats.
    """

    columns = ("key", "where", "quantity", "thesis", "book", "unit", "tolerance", "status")

    def __init__(self, comparisons, digits=4):
        self.comparisons = list(comparisons)
        self.digits = digits

    def rows(self):
        """The table's cells as strings, one tuple per comparison.

        Returns
        -------
        list of tuple of str
            In the order of ``columns``.
        """
        d = self.digits
        return [
            (
                c.key,
                c.where,
                c.quantity,
                _fmt(c.thesis, d),
                _fmt(c.book, d),
                c.unit,
                f"{c.tolerance:.3g}" if c.tolerance is not None else "equal",
                c.status,
            )
            for c in self.comparisons
        ]

    def counts(self) -> dict:
        """Number of comparisons per status.

        Returns
        -------
        dict
            Status to count.
        """
        out = {s: 0 for s in STATUSES}
        for c in self.comparisons:
            out[c.status] += 1
        return out

    def summary(self) -> str:
        """One line of counts per status.

        Returns
        -------
        str
        """
        n = self.counts()
        return (
            f"{len(self.comparisons)} comparisons: {n['reproduced']} reproduced, "
            f"{n['differs']} differ, {n['not-attempted']} not attempted"
        )

    def __str__(self):
        rows = [self.columns] + self.rows()
        widths = [max(len(r[i]) for r in rows) for i in range(len(self.columns))]
        lines = [
            "  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip()
            for r in rows
        ]
        lines.insert(1, "  ".join("-" * w for w in widths))
        notes = [f"[{c.key}] {c.note}" for c in self.comparisons if c.note]
        return "\n".join(lines + [self.summary()] + notes)

    __repr__ = __str__

    def _repr_html_(self):
        head = "".join(f"<th>{html.escape(c)}</th>" for c in self.columns)
        body = []
        for c, row in zip(self.comparisons, self.rows(), strict=True):
            cells = "".join(f"<td>{html.escape(v)}</td>" for v in row)
            body.append(f'<tr class="status-{c.status}" title="{html.escape(c.note)}">{cells}</tr>')
        notes = "".join(
            f"<li><code>{html.escape(c.key)}</code>: {html.escape(c.note)}</li>"
            for c in self.comparisons
            if c.note
        )
        return (
            f'<table class="comparison"><thead><tr>{head}</tr></thead>'
            f"<tbody>{''.join(body)}</tbody></table>"
            f"<p>{html.escape(self.summary())}</p>" + (f"<ul>{notes}</ul>" if notes else "")
        )

    def numbered(self, name: str, caption: str) -> NumberedTable:
        """The table as a numbered MyST table for the book.

        Parameters
        ----------
        name : str
            The table's label.
        caption : str
            Its caption.

        Returns
        -------
        NumberedTable
        """
        return NumberedTable(self, name, caption)


def md_cell(text: str) -> str:
    """A text made safe for one cell of a MyST list-table.

    Parameters
    ----------
    text : str
        The cell's text.

    Returns
    -------
    str
        The text with pipes escaped and newlines replaced by spaces.
    """
    return text.replace("|", "\\|").replace("\n", " ")


class NumberedTable:
    """A :class:`ComparisonTable` rendered as a MyST ``{list-table}`` with a
    name and caption, so the book numbers it and can reference it.

    A notebook cell that ends with this object gives a ``text/markdown``
    output, which myst-nb parses as MyST (``nb_render_markdown_format: myst``).

    Parameters
    ----------
    table : ComparisonTable
        The rows.
    name : str
        The table's label.
    caption : str
        Its caption.
    """

    def __init__(self, table: ComparisonTable, name: str, caption: str):
        self.table = table
        self.name = name
        self.caption = caption

    def __str__(self):
        return str(self.table)

    __repr__ = __str__

    def _repr_markdown_(self):
        cols = ("quantity", "where", "thesis", "this book", "tolerance", "status")
        lines = [
            f"```{{list-table}} {self.caption}",
            f":name: {self.name}",
            ":header-rows: 1",
            ":class: comparison",
            ":widths: 34 16 14 14 10 12",
            "",
            "* - " + "\n  - ".join(cols),
        ]
        for c, row in zip(self.table.comparisons, self.table.rows(), strict=True):
            _, where, quantity, thesis, book, unit, tol, status = row
            unit = f" {unit}" if unit else ""
            thesis = f"{thesis}{unit}"
            if c.thesis_printed:
                thesis = f"{thesis} (printed {c.thesis_printed})"
            book = f"{book}{unit}" if c.book is not None else book
            tol = f"± {tol}{unit}" if c.tolerance is not None else "same label"
            cells = [quantity, where, thesis, book, tol, f"**{status}**"]
            lines.append("* - " + "\n  - ".join(md_cell(x) for x in cells))
        lines.append("```")
        lines.append("")
        lines.append(self.table.summary() + ".")
        notes = [c for c in self.table.comparisons if c.note]
        if notes:
            lines.append("")
            for c in notes:
                lines.append(f"- `{c.key}`: {md_cell(c.note)}")
        return "\n".join(lines) + "\n"
