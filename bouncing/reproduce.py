"""The registry of comparisons: every published number beside this book's.

Each chapter module in :mod:`bouncing.chapters` registers a provider, a
function returning a list of :class:`Comparison` records computed by the
package. The notebooks show a chapter's records as a "thesis vs. this book"
table, and ``python -m bouncing reproduce`` prints or writes all of them, so
the book and the command line can never disagree.
"""

from __future__ import annotations

import html
import json
import math
from dataclasses import asdict, dataclass

__all__ = [
    "Comparison",
    "register",
    "sections",
    "collect",
    "records",
    "ComparisonTable",
    "NumberedTable",
    "SummaryPage",
    "summary",
    "table",
    "STATUSES",
]

STATUSES = ("reproduced", "differs", "not-attempted")


@dataclass(frozen=True)
class Comparison:
    """One published quantity of the thesis beside this book's value.

    Attributes
    ----------
    key : str
        Thesis location and quantity, e.g. ``table_3_1.K2_570.omega_a1``.
    where : str
        Where it appears in the thesis, e.g. ``Table 3.1`` or ``Section 3.3.1``.
    quantity : str
        What it is, in words.
    unit : str
        Unit of ``thesis`` and ``book`` ("" for labels).
    thesis : float or str
        The thesis's value (OCR-corrected where the transcription says so).
    book : float, str or None
        This book's value; None when not attempted.
    tolerance : float or None
        Largest ``|book - thesis|`` that counts as reproduced; None for labels,
        which must match exactly.
    tolerance_reason : str
        Why that tolerance.
    note : str
        Explanation of a difference, or a correction applied to the thesis value.
    thesis_printed : str or None
        The value as printed, where it differs from ``thesis``.
    """

    key: str
    where: str
    quantity: str
    unit: str
    thesis: object
    book: object
    tolerance: float | None
    tolerance_reason: str
    note: str = ""
    thesis_printed: str | None = None

    @property
    def status(self) -> str:
        """``reproduced``, ``differs`` or ``not-attempted``."""
        if self.book is None:
            return "not-attempted"
        if self.tolerance is None:
            return "reproduced" if self.book == self.thesis else "differs"
        if isinstance(self.book, str):  # a finding in words where a number was published
            return "differs"
        if isinstance(self.book, float) and not math.isfinite(self.book):
            return "differs"
        return "reproduced" if abs(self.book - self.thesis) <= self.tolerance else "differs"

    def record(self) -> dict:
        """The comparison as a JSON-ready dict, status included."""
        out = asdict(self)
        out["status"] = self.status
        return out


_PROVIDERS: dict = {}


def register(section: str):
    """Decorator registering ``func() -> list[Comparison]`` under ``section``."""

    def wrap(func):
        _PROVIDERS[section] = func
        return func

    return wrap


def _load_chapters() -> list[str]:
    """Import the chapter modules (registering them); return section names in book order."""
    from . import chapters

    missing = set(_PROVIDERS) - set(chapters.BOOK_ORDER)
    if missing:
        raise RuntimeError(f"sections missing from chapters.BOOK_ORDER: {sorted(missing)}")
    return [name for name in chapters.BOOK_ORDER if name in _PROVIDERS]


def sections() -> list[str]:
    """Names of the registered sections, in book order."""
    return _load_chapters()


def collect(section: str | None = None) -> list[Comparison]:
    """All comparisons, or those of one section."""
    names = _load_chapters()
    if section is None:
        return [c for name in names for c in _PROVIDERS[name]()]
    if section not in _PROVIDERS:
        raise ValueError(f"section must be one of {', '.join(names)}, got {section!r}")
    return list(_PROVIDERS[section]())


def records(section: str | None = None) -> list[dict]:
    """JSON-ready records of :func:`collect`."""
    return [c.record() for c in collect(section)]


def _fmt(value, digits):
    if value is None:
        return "\u2014"  # an em dash: a bare "-" would start a Markdown list
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


class ComparisonTable:
    """A list of comparisons that shows itself as a table.

    Plain text in a terminal (and in nbval's comparisons), HTML in the book.
    """

    columns = ("key", "where", "quantity", "thesis", "book", "unit", "tolerance", "status")

    def __init__(self, comparisons, digits=4):
        self.comparisons = list(comparisons)
        self.digits = digits

    def rows(self):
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
        """Number of comparisons per status."""
        out = {s: 0 for s in STATUSES}
        for c in self.comparisons:
            out[c.status] += 1
        return out

    def summary(self) -> str:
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
        """The table as a numbered MyST table for the book (see :class:`NumberedTable`)."""
        return NumberedTable(self, name, caption)


def _md_cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


class NumberedTable:
    """A :class:`ComparisonTable` rendered as a MyST ``{list-table}`` with a
    name and caption, so the book numbers it and can reference it.

    A notebook cell that ends with this object gives a ``text/markdown``
    output, which myst-nb parses as MyST (``nb_render_markdown_format: myst``).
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
            lines.append("* - " + "\n  - ".join(_md_cell(x) for x in cells))
        lines.append("```")
        lines.append("")
        lines.append(self.table.summary() + ".")
        notes = [c for c in self.table.comparisons if c.note]
        if notes:
            lines.append("")
            for c in notes:
                lines.append(f"- `{c.key}`: {_md_cell(c.note)}")
        return "\n".join(lines) + "\n"


class SummaryPage:
    """Every comparison grouped by section, with counts and a link from each
    row to the table that computes it; renders as MyST for the book."""

    def __init__(self, digits: int = 4):
        from .chapters import PAGES, TITLES

        self.groups = [(name, ComparisonTable(collect(name), digits)) for name in sections()]
        self.pages = PAGES
        self.titles = TITLES

    def counts(self) -> dict:
        """Number of comparisons per status, over all sections."""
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
            doc, label = self.pages[name]
            out += [
                f"## {self.titles.get(name, name)}",
                "",
                f"{t.summary()}. Computed in {{doc}}`{doc}`, table {{numref}}`{label}`.",
                "",
                f"```{{list-table}} {self.titles.get(name, name)}: every comparison",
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
                link = f"{{ref}}`{_md_cell(where)} <{label}>`"
                cells = [
                    _md_cell(quantity), link, f"{thesis_v}{unit}",
                    f"{book_v}{unit}" if c.book is not None else book_v,
                    f"**{status}**", _md_cell(c.note) or "\u2014",
                ]  # fmt: skip
                out.append("* - " + "\n  - ".join(cells))
            out += ["```", ""]
        return "\n".join(out) + "\n"


def summary() -> SummaryPage:
    """All comparisons grouped by section (the book's reproduction summary)."""
    return SummaryPage()


def table(section: str | None = None, digits: int = 4) -> ComparisonTable:
    """The comparisons of ``section`` (or all) as a :class:`ComparisonTable`."""
    return ComparisonTable(collect(section), digits=digits)


def write_json(path, section: str | None = None) -> int:
    """Write :func:`records` to ``path``; return the number of records."""
    recs = records(section)
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(recs, fh, indent=1)
        fh.write("\n")
    return len(recs)
