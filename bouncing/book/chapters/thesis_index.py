"""The thesis index: every figure and table of the thesis, where this book
rebuilds it, and the status of its comparisons.

The book's pages name each figure and table they rebuild in its caption
("Thesis Figure 3.2: ...", "Thesis Tables 3.1, 3.10 and 3.19: ..."); this
module reads those captions from the pages' notebooks (cell metadata and
the committed table outputs), so the index cannot drift from the pages.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from .. import thesis
from ..comparisons import Table, collect
from ..comparisons.format import math_text
from ..comparisons.tables import counts_line
from ..dominant import cases

__all__ = ["caption_numbers", "rebuilt", "index_table"]

_NUMBER = r"[0-9AB]+\.[0-9]+"
_CAPTION = re.compile(rf"^Thesis (Figure|Table)s? ((?:{_NUMBER}(?:, | and |-)?)+)")
_TABLE = re.compile(r"```\{list-table\} (Thesis Tables? [^\n]*)\n:name: (\S+)")


def caption_numbers(text: str) -> tuple:
    """The thesis figure or table numbers a caption leads with.

    Parameters
    ----------
    text : str
        A caption ("Thesis Tables 3.2-3.4 and 3.6: ...").

    Returns
    -------
    tuple
        ``(kind, numbers)``: "Figure" or "Table" and the numbers, a range
        expanded ("3.2-3.4" gives 3.2, 3.3, 3.4); ``(None, [])`` for a caption
        that names none.
    """
    m = _CAPTION.match(text)
    if not m:
        return None, []
    out = []
    for part in re.split(r", | and ", re.sub(r"(, | and |-)+$", "", m.group(2))):
        if "-" in part:
            a, b = part.split("-")
            head, lo = a.rsplit(".", 1)
            out += [f"{head}.{k}" for k in range(int(lo), int(b.rsplit(".", 1)[1]) + 1)]
        elif part:
            out.append(part)
    return m.group(1), out


def _numbers(text: str) -> list[str]:
    return caption_numbers(text)[1]


#: A ``{glue:figure}`` directive: its label and caption.
_GLUED = re.compile(r"```\{glue:figure\} \S+\n:name: (\S+)\n\n(.*?)\n```", re.S)


def rebuilt(book_dir) -> dict:
    """Where the book rebuilds each thesis figure and table.

    Parameters
    ----------
    book_dir : str or path-like
        The folder of the book's notebooks.

    Returns
    -------
    dict
        ``{"figures": {number: (page, label)}, "tables": {number: (page, label)}}``.
    """
    figures, tables = {}, {}
    short = _toc_titles(Path(book_dir))
    for path in sorted(Path(book_dir).glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        first = "".join(cells[0]["source"]).splitlines()[0] if cells else path.stem
        page = short.get(path.stem) or first.lstrip("# ").strip() or path.stem
        for cell in cells:
            fig = cell.get("metadata", {}).get("mystnb", {}).get("figure")
            if fig:
                for n in _numbers(fig.get("caption", "")):
                    figures.setdefault(n, (page, fig["name"]))
            if cell["cell_type"] == "markdown":  # figures glued from a loop
                for label, caption in _GLUED.findall("".join(cell["source"])):
                    for n in _numbers(caption):
                        figures.setdefault(n, (page, label))
            for out in cell.get("outputs", []):
                text = "".join(out.get("data", {}).get("text/markdown", ""))
                for caption, label in _TABLE.findall(text):
                    for n in _numbers(caption):
                        tables.setdefault(n, (page, label))
    for case in cases():  # Chapter 3's figures sit in tabs, glued from one loop
        for number in case["figures"].values():
            page = short.get("chapter3", "Spectra of the separated modes")
            figures.setdefault(number, (page, "fig-" + number.replace(".", "-")))
    return {"figures": figures, "tables": tables}


def _toc_titles(book_dir: Path) -> dict:
    """The sidebar's short page titles, with the thesis's section numbers, by notebook name."""
    toc = book_dir.resolve().parent / "_toc.yml"
    if not toc.exists():
        return {}
    pairs = re.findall(r"- file: book/(\w+)\s*\n\s*title: \"?([^\"\n]+)\"?", toc.read_text())
    return dict(pairs)


def _status(kind: str, number: str, records) -> str:
    where = f"{kind} {number}"
    mine = [c for c in records if re.search(rf"\b{re.escape(where)}\b", c.where)]
    if not mine:
        return "rebuilt"
    return counts_line(mine).replace(" comparisons", " values").replace(" comparison", " value")


def _case(kind: str, item: dict) -> str:
    """The case a thesis figure or table shows, in words (K2, h, system, mode)."""
    if kind == "Table":
        case = item.get("case") or {}
        if not case:
            return f"h = {item['h_m']} m" if "h_m" in item else "every case"
        system = "two-DOF" if case.get("system") == "2dof" else "one-DOF (M = 11 kg)"
        modes = [m for m in ("flight", "ground", "total") if m in item]
        what = "total data" if modes == ["total"] else " and ".join(modes)
        return f"K2 = {case['K2_N_per_m']:g} N/m, h = {case['h_m']:g} m, {system}, {what}"
    p = item.get("parameters") or {}
    parts = []
    for key, name, unit in (("K2_N_per_m", "K2", "N/m"), ("K_N_per_m", "K", "N/m"),
                            ("C2_N_s_per_m", "C2", "N s/m"), ("h_m", "h", "m")):  # fmt: skip
        v = p.get(key)
        if isinstance(v, dict):
            parts.append(f"{name} = " + ", ".join(f"{x:g}" for x in v.values()) + f" {unit}")
        elif isinstance(v, int | float):
            parts.append(f"{name} = {v:g} {unit}")
    return ", ".join(parts)


def index_table(book_dir, kind: str) -> Table:
    """Every thesis figure or table with a link to its rebuild and its status.

    Parameters
    ----------
    book_dir : str or path-like
        The folder of the book's notebooks.
    kind : {"Figure", "Table"}
        Which of the thesis's lists.

    Returns
    -------
    Table
        Per item: its number, the thesis's title with the case it shows, a link
        to the figure or table itself (its text names the case), the page and
        the counts of its comparisons by level.
    """
    where = rebuilt(book_dir)["figures" if kind == "Figure" else "tables"]
    records = collect()
    data = thesis.values()
    if kind == "Figure":
        items = [(f["figure"], f["title"], f) for f in data["figures"]]
    else:
        items = [(v["table"], v["caption"], v) for k, v in data.items() if k.startswith("table_")]
    rows = []
    for number, title, item in items:
        case = _case(kind, item)
        shown = math_text(f"{title} ({case})" if case and case not in title else title)
        if number in where:
            page, label = where[number]
            text = f"{kind} {number}" + (f", {case}" if case else "")
            link, status = f"{{ref}}`{text} <{label}>`", _status(kind, number, records)
        else:
            page, link, status = "\u2014", "\u2014", "not rebuilt"
        rows.append([f"{kind} {number}", shown, link, page, status])
    return Table(
        [kind.lower(), "in the thesis", "rebuilt here", "page", "status"],
        rows,
        caption=f"Every {kind.lower()} of the thesis",
        name=f"tab-index-{kind.lower()}s",
    )
