"""A thesis table in the thesis's own layout, with this book's values beside.

Each value cell of the thesis becomes two columns: the thesis's number (as
printed, corrected where the transcription says so), and this book's at the
same digits with its status mark. Notes sit in the last column of the row they
explain. The table's label is its anchor, e.g. ``table-3-12`` for Table 3.12.
"""

from __future__ import annotations

from .evidence import level
from .format import display_value, math_text, md_cell
from .tables import Table

__all__ = ["MARKS", "LEGEND", "anchor", "ThesisTable"]

#: The status mark of a value, by level (as printed, within the tolerance only, differs).
MARKS = {"as printed": "✓", "within tolerance": "≈", "differs": "✗", None: "—"}
#: The marks in words, for a caption or the text under a table
LEGEND = "✓ as printed, ≈ within the tolerance only, ✗ differs"


def anchor(number: str) -> str:
    """The label of a thesis table or figure on the book's pages.

    Parameters
    ----------
    number : str
        E.g. "3.12" or "Table 3.12".

    Returns
    -------
    str
        E.g. "table-3-12".
    """
    kind = "figure" if number.startswith("Figure") else "table"
    return f"{kind}-" + number.split()[-1].replace(".", "-")


def _value(c, value, star=False) -> str:
    out = display_value(c, value)
    return out + ("*" if star else "")


class ThesisTable:
    """One thesis table: its rows and columns, each value beside this book's.

    Parameters
    ----------
    number : str
        The thesis's table number, e.g. "3.12".
    caption : str
        What the table shows, naming the case (K2, h, mode); the rendered
        caption leads with "Thesis Table N:".
    row_header : sequence of str
        Headings of the columns that name a row (e.g. ``["i"]``).
    columns : sequence of str
        Headings of the value columns, with units (e.g. ``["flight [Hz]"]``).
    rows : sequence of (sequence of str, dict)
        Per row: its naming cells and ``{column: Comparison or None}``.
    starred : set of str, optional
        Keys of the comparisons the thesis marks as the most dominant.
    extra : dict, optional
        Column heading to ``{key: text}``: a column beside the book's (e.g. the
        reading under an alternative choice), filled per comparison key.
    """

    def __init__(self, number, caption, row_header, columns, rows, starred=(), extra=None):
        self.number = number
        self.caption = caption
        self.row_header = list(row_header)
        self.columns = list(columns)
        self.rows = list(rows)
        self.starred = set(starred)
        self.extra = dict(extra or {})

    @property
    def comparisons(self) -> list:
        """The comparisons in the table, row by row.

        Returns
        -------
        list of Comparison
        """
        return [c for _, cells in self.rows for c in cells.values() if c is not None]

    def table(self) -> Table:
        """The rendered :class:`~bouncing.book.comparisons.tables.Table`.

        Returns
        -------
        Table
        """
        header = [math_text(h) for h in self.row_header]
        for col in self.columns:
            header += [math_text(f"{col}: thesis"), "this book"]
            header += [f"{name}" for name in self.extra]
        header.append("note")
        body = []
        for names, cells in self.rows:
            row, notes = list(names), []
            for col in self.columns:
                c = cells.get(col)
                if c is None:
                    row += ["", ""] + [""] * len(self.extra)
                    continue
                row += [_value(c, c.thesis, c.key in self.starred),
                        f"{_value(c, c.book)} {MARKS[level(c)]}"]  # fmt: skip
                row += [vals.get(c.key, "") for vals in self.extra.values()]
                if c.note:
                    prefix = f"{col.split(' [')[0]}: " if len(self.columns) > 1 else ""
                    notes.append(prefix + c.note)
            row.append(math_text("; ".join(notes)))
            body.append(row)
        if not any(r[-1] for r in body):  # no notes: no empty column
            header.pop()
            body = [r[:-1] for r in body]
        caption = f"Thesis Table {self.number}: {self.caption}"
        return Table(header, body, md_cell(caption), anchor(self.number))

    def summary(self) -> str:
        """Counts by level in words, e.g. "12 values: 11 as printed, 1 within the tolerance".

        Returns
        -------
        str
        """
        comps = self.comparisons
        counts = {lev: sum(level(c) == lev for c in comps) for lev in MARKS if lev}
        parts = [f"{n} {lev}" for lev, n in counts.items() if n]
        noun = "value" if len(comps) == 1 else "values"
        return f"{len(comps)} {noun}: " + ", ".join(parts)

    def __str__(self):
        return str(self.table())

    __repr__ = __str__

    def markdown(self) -> str:
        """The table as MyST.

        Returns
        -------
        str
        """
        return self.table().markdown()

    def _repr_markdown_(self):
        return self.markdown()
