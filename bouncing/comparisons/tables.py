"""Comparisons shown as tables: plain text for terminals and nbval, HTML
and numbered MyST tables for the book."""

from __future__ import annotations

import html

from .evidence import level
from .format import as_printed, display_value, math_text, md_cell
from .record import STATUSES

__all__ = [
    "ComparisonTable",
    "NumberedTable",
    "Table",
    "TabSet",
    "md_cell",
    "display_value",
]

#: Comparisons beyond this many rows are shown per group, each group collapsed.
LONG_TABLE = 24


def _fmt(value, digits):
    """A cell: an em dash for None, floats to ``digits`` decimals, rounded half up."""
    if value is None:
        return "\u2014"  # an em dash: a bare "-" would start a Markdown list
    if isinstance(value, float):
        return as_printed(value, digits)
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

    columns = ("key", "where", "quantity", "thesis", "book", "unit", "tolerance", "status",
               "as printed", "evidence")  # fmt: skip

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
                c.status_printed or "-",
                c.evidence,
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

    def numbered(self, name: str, caption: str, group=None, pivot=None) -> NumberedTable:
        """The table as a labelled MyST table for the book.

        Parameters
        ----------
        name : str
            The table's label.
        caption : str
            Its caption; it leads with the thesis tables it rebuilds.
        group : callable, optional
            ``group(comparison) -> str``: long tables are shown one group per
            collapsed block (default: by ``where``).
        pivot : tuple of callable, optional
            ``(row, column)`` functions of a comparison: show the comparisons as
            a grid, one cell per (row, column), instead of one row each.

        Returns
        -------
        NumberedTable
        """
        return NumberedTable(self, name, caption, group=group, pivot=pivot)


class Table:
    """Rows of results shown as a MyST table in the book and as aligned text
    elsewhere (a terminal, nbval).

    Parameters
    ----------
    header : sequence of str
        Column headings (MyST markup allowed).
    rows : sequence of sequence
        The cells; numbers are written with ``str`` (format them first).
    caption : str, optional
        The caption; with ``name`` the table can be referenced.
    name : str, optional
        The table's label.
    collapse : str, optional
        Put the table in a closed dropdown with this title.
    notes : sequence of str, optional
        Numbered notes below the table (rows refer to them as [1], [2], ...).
    """

    def __init__(self, header, rows, caption=None, name=None, collapse=None, notes=()):
        self.header = [str(h) for h in header]
        self.rows = [[str(c) for c in r] for r in rows]
        self.caption = caption
        self.name = name
        self.collapse = collapse
        self.notes = [str(n) for n in notes]

    def __str__(self):
        rows = [self.header] + self.rows
        widths = [max(len(r[i]) for r in rows) for i in range(len(self.header))]
        lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
                 for r in rows]  # fmt: skip
        lines.insert(1, "  ".join("-" * w for w in widths))
        return "\n".join(([self.caption] if self.caption else []) + lines)

    __repr__ = __str__

    def markdown(self) -> str:
        """The table as MyST.

        Returns
        -------
        str
        """
        lines = [f"```{{list-table}} {self.caption or ''}".rstrip()]
        if self.name:
            lines.append(f":name: {self.name}")
        lines += [":header-rows: 1", ":class: results", ""]
        lines.append("* - " + "\n  - ".join(md_cell(h) for h in self.header))
        for r in self.rows:
            lines.append("* - " + "\n  - ".join(md_cell(c) or "\u2014" for c in r))
        lines.append("```")
        if self.notes:
            lines += [""] + [f"{i}. {md_cell(n)}" for i, n in enumerate(self.notes, start=1)]
        text = "\n".join(lines)
        if self.collapse:
            text = f"::::{{dropdown}} {self.collapse}\n{text}\n::::"
        return text + "\n"

    def _repr_markdown_(self):
        return self.markdown()


class TabSet:
    """Parts of a page shown one at a time, as tabs (sphinx-design).

    Parameters
    ----------
    tabs : sequence of (str, str)
        ``(title, body)`` pairs; the body is MyST (text, tables, and
        ``{glue:figure}`` directives for figures glued in the notebook).
    """

    def __init__(self, tabs):
        self.tabs = list(tabs)

    def __str__(self):
        return "\n".join(f"[tab] {title}" for title, _ in self.tabs)

    __repr__ = __str__

    def _repr_markdown_(self):
        parts = ["::::::{tab-set}"]
        for title, body in self.tabs:
            parts += [f":::::{{tab-item}} {title}", body.strip(), ":::::"]
        parts.append("::::::")
        return "\n".join(parts) + "\n"


_LEVEL_MARK = {"as printed": "✓ as printed", "within tolerance": "≈ within tolerance",
               "differs": "**✗ differs**"}  # fmt: skip
_EVIDENCE_MARK = {"derived": " (derived)", "trivial": " (0 Hz term)", "independent": ""}


def _status(c) -> str:
    lev = level(c)
    mark = _LEVEL_MARK[lev] if lev else c.status
    if c.status == "differs" and c.cause:
        mark += f": {c.cause}"
    return mark + _EVIDENCE_MARK[c.evidence]


def _tolerance(c) -> str:
    if c.tolerance is None:
        return "same label"
    unit = f" {c.unit}" if c.unit else ""
    if c.tolerance == 0:
        return "exact"
    return f"± {c.tolerance:.2g}{unit}"


class NumberedTable:
    """A :class:`ComparisonTable` rendered compactly for the book.

    One row per comparison (thesis, this book, tolerance, status) with values
    at the thesis's printed digits and symbols as math; a long table is shown
    as a labelled count per group followed by each group's rows in a closed
    dropdown; ``pivot`` shows a grid instead. Notes are numbered below the
    table. A notebook cell that ends with this object gives a
    ``text/markdown`` output, which myst-nb parses as MyST.

    Parameters
    ----------
    table : ComparisonTable
        The rows.
    name : str
        The table's label.
    caption : str
        Its caption.
    group : callable, optional
        ``group(comparison) -> str`` for long tables (default: ``where``).
    pivot : tuple of callable, optional
        ``(row, column)`` functions for a grid.
    """

    def __init__(self, table: ComparisonTable, name: str, caption: str, group=None, pivot=None):
        self.table = table
        self.name = name
        self.caption = caption
        self.group = group or (lambda c: c.where)
        self.pivot = pivot

    def __str__(self):
        return str(self.table)

    __repr__ = __str__

    def _notes(self):
        notes = [c for c in self.table.comparisons if c.note]
        return {id(c): i for i, c in enumerate(notes, start=1)}, notes

    def _rows(self, comparisons, marks):
        rows = []
        for c in comparisons:
            unit = f" {c.unit}" if c.unit and not isinstance(c.thesis, str) else ""
            thesis = display_value(c, c.thesis) + unit
            if c.thesis_printed:
                thesis += f" (printed {c.thesis_printed})"
            mark = f" [{marks[id(c)]}]" if id(c) in marks else ""
            rows.append([math_text(c.quantity) + mark, thesis,
                         display_value(c, c.book) + (unit if c.book is not None else ""),
                         _tolerance(c), _status(c)])  # fmt: skip
        return rows

    def _grid(self, marks):
        row_of, col_of = self.pivot
        rows, cols, cells = [], [], {}
        for c in self.table.comparisons:
            r, k = row_of(c), col_of(c)
            rows += [r] if r not in rows else []
            cols += [k] if k not in cols else []
            ok = _LEVEL_MARK[level(c)].strip("*")[0] if level(c) else "—"
            mark = f" [{marks[id(c)]}]" if id(c) in marks else ""
            cells[(r, k)] = f"{display_value(c, c.thesis)} / {display_value(c, c.book)} {ok}{mark}"
        header = [""] + [math_text(k) for k in cols]
        body = [[math_text(r)] + [cells.get((r, k), "") for k in cols] for r in rows]
        return Table(header, body, self.caption, self.name).markdown()

    def _repr_markdown_(self):
        marks, notes = self._notes()
        comps = self.table.comparisons
        header = ["quantity", "thesis", "this book", "tolerance", "status"]
        if self.pivot:
            out = [self._grid(marks), "Each cell: thesis / this book; ✓ as printed, ≈ within "
                   "the tolerance only, ✗ differs."]  # fmt: skip
        elif len(comps) <= LONG_TABLE:
            out = [Table(header, self._rows(comps, marks), self.caption, self.name).markdown()]
        else:
            groups = {}
            for c in comps:
                groups.setdefault(self.group(c), []).append(c)
            counts = [
                [g, len(cs), sum(c.status == "reproduced" for c in cs),
                 sum(c.status == "differs" for c in cs)]
                for g, cs in groups.items()
            ]  # fmt: skip
            out = [Table(["group", "comparisons", "reproduced", "differ"], counts,
                         self.caption, self.name).markdown()]  # fmt: skip
            for g, cs in groups.items():
                n_bad = sum(c.status == "differs" for c in cs)
                title = f"{g}: {len(cs)} comparisons" + (f", {n_bad} differ" if n_bad else "")
                out.append(Table(header, self._rows(cs, marks), collapse=title).markdown())
        out.append(self.table.summary() + ".")
        if notes:
            out.append("\n".join(f"{i}. {md_cell(math_text(c.note))}"
                                  for i, c in enumerate(notes, start=1)))  # fmt: skip
        return "\n\n".join(out) + "\n"
