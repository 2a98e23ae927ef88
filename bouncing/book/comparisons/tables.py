"""Comparisons shown as tables: plain text for terminals and nbval, HTML
and numbered MyST tables for the book."""

from __future__ import annotations

import html

from .evidence import level
from .format import as_printed, display_value, math_text, md_cell
from .record import status_counts

__all__ = [
    "ComparisonTable",
    "NumberedTable",
    "Table",
    "TabSet",
    "Stack",
    "counts_line",
    "md_cell",
    "display_value",
]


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
        return status_counts(self.comparisons)

    def summary(self) -> str:
        """One line of counts by level (:func:`counts_line`).

        Returns
        -------
        str
        """
        return counts_line(self.comparisons)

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

    def numbered(self, name: str, caption: str, group=None) -> NumberedTable:
        """The table as labelled MyST tables for the book.

        Parameters
        ----------
        name : str
            The tables' label.
        caption : str
            Their caption.
        group : callable, optional
            ``group(comparison) -> str``: one table per group (default: one table).

        Returns
        -------
        NumberedTable
        """
        return NumberedTable(self, name, caption, group=group)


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


class Stack:
    """Several tables (or other parts) shown one after another.

    Parameters
    ----------
    parts : sequence
        Objects with ``_repr_markdown_`` (and ``__str__`` for the text form).
    """

    def __init__(self, parts):
        self.parts = list(parts)

    def __str__(self):
        return "\n\n".join(str(p) for p in self.parts)

    __repr__ = __str__

    def _repr_markdown_(self):
        return "\n\n".join(p._repr_markdown_().strip() for p in self.parts) + "\n"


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
_EVIDENCE_MARK = {"derived": " (derived)", "trivial": " (0 Hz term)", "independent": "",
                  "alternative": " (alternative reading)"}  # fmt: skip


def _status(c) -> str:
    lev = level(c)
    mark = _LEVEL_MARK[lev] if lev else c.status
    if c.evidence == "alternative":
        mark = mark.replace("**", "")
    elif c.status == "differs" and c.cause:
        mark += f": {c.cause}"
    return mark + _EVIDENCE_MARK[c.evidence]


def _tolerance(c) -> str:
    if c.tolerance is None:
        return "labels compared exactly"
    unit = f" {c.unit}" if c.unit else ""
    if c.tolerance == 0:
        return "exact"
    return f"± {c.tolerance:.2g}{unit}"


def counts_line(comparisons) -> str:
    """The counts of a set of comparisons by level, in words.

    Parameters
    ----------
    comparisons : iterable of Comparison
        The records.

    Returns
    -------
    str
        E.g. "12 comparisons: 10 as printed, 1 within the tolerance only, 1 differs;
        2 of them derived".
    """
    comps = list(comparisons)
    main = [c for c in comps if c.evidence != "alternative"]
    n = {lev: sum(level(c) == lev for c in main) for lev in _LEVEL_MARK}
    words = {"as printed": "as printed", "within tolerance": "within the tolerance only",
             "differs": "differ" if n["differs"] != 1 else "differs"}  # fmt: skip
    parts = [f"{k} {words[lev]}" for lev, k in n.items() if k]
    noun = "comparison" if len(main) == 1 else "comparisons"
    out = f"{len(main)} {noun}: " + ", ".join(parts)
    derived = sum(c.evidence == "derived" for c in main)
    if derived:
        out += f"; {derived} of them derived from another"
    alt = len(comps) - len(main)
    if alt:
        out += f"; {alt} alternative reading{'s' if alt != 1 else ''} beside them, not counted"
    return out


class NumberedTable:
    """A :class:`ComparisonTable` rendered for the book.

    One open table per group (by default one for all), one row per comparison:
    the thesis location (when it varies), the quantity, the thesis's value,
    this book's at the thesis's printed digits, the status and its note in the
    same row. A
    tolerance shared by every row of a group is given in its caption instead
    of a column. The label ``name`` stands before the first table. A
    notebook cell that ends with this object gives a ``text/markdown``
    output, which myst-nb parses as MyST.

    Parameters
    ----------
    table : ComparisonTable
        The rows.
    name : str
        The label of the tables.
    caption : str
        Their caption (a single group) or the heading the groups follow.
    group : callable, optional
        ``group(comparison) -> str`` (default: one table for all).
    """

    def __init__(self, table: ComparisonTable, name: str, caption: str, group=None):
        self.table = table
        self.name = name
        self.caption = caption
        self.group = group or (lambda c: "")

    def __str__(self):
        return str(self.table)

    __repr__ = __str__

    def _rows(self, comparisons, tolerance: bool, where: bool):
        rows = []
        for c in comparisons:
            unit = f" {c.unit}" if c.unit and not isinstance(c.thesis, str) else ""
            thesis = display_value(c, c.thesis) + unit
            if c.thesis_printed:
                thesis += f" (printed {c.thesis_printed})"
            book = display_value(c, c.book) + (unit if c.book is not None else "")
            row = ([c.where] if where else []) + [math_text(c.quantity), thesis, book]
            row += [_tolerance(c)] if tolerance else []
            rows.append(row + [_status(c), math_text(c.note)])
        return rows

    def _repr_markdown_(self):
        groups = {}
        for c in self.table.comparisons:
            groups.setdefault(self.group(c), []).append(c)
        out = [f"({self.name})="]
        for g, cs in groups.items():
            tolerances = {_tolerance(c) for c in cs}
            several = len(tolerances) > 1
            where = len({c.where for c in cs}) > 1
            header = (["in the thesis"] if where else []) + ["quantity", "thesis", "this book"]
            header += (["tolerance"] if several else []) + ["status", "note"]
            rows = self._rows(cs, several, where)
            if not any(r[-1] for r in rows):
                header, rows = header[:-1], [r[:-1] for r in rows]
            caption = self.caption if len(groups) == 1 else f"{self.caption}: {g}"
            if not several:
                caption += f" (tolerance: {tolerances.pop()})"
            out.append(Table(header, rows, md_cell(caption)).markdown())
        out.append(counts_line(self.table.comparisons) + ".")
        return "\n\n".join(out) + "\n"
