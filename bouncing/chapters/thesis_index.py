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
from ..dominant import cases

__all__ = ["rebuilt", "index_table"]

_NUMBER = r"[0-9AB]+\.[0-9]+"
_CAPTION = re.compile(rf"^Thesis (?:Figures?|Tables?) ((?:{_NUMBER}(?:, | and |-)?)+)")
_TABLE = re.compile(r"```\{list-table\} (Thesis Tables? [^\n]*)\n:name: (\S+)")


def _numbers(text: str) -> list[str]:
    """Thesis numbers a caption leads with ("3.2-3.4" expands to 3.2, 3.3, 3.4)."""
    m = _CAPTION.match(text)
    if not m:
        return []
    out = []
    for part in re.split(r", | and ", re.sub(r"(, | and |-)+$", "", m.group(1))):
        if "-" in part:
            a, b = part.split("-")
            head, lo = a.rsplit(".", 1)
            out += [f"{head}.{k}" for k in range(int(lo), int(b.rsplit(".", 1)[1]) + 1)]
        elif part:
            out.append(part)
    return out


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
    for path in sorted(Path(book_dir).glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        first = "".join(cells[0]["source"]).splitlines()[0] if cells else path.stem
        page = first.lstrip("# ").strip() or path.stem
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
            page = "Spectra of the separated modes"
            figures.setdefault(number, (page, "fig-" + number.replace(".", "-")))
    return {"figures": figures, "tables": tables}


def _status(kind: str, number: str, records) -> str:
    where = f"{kind} {number}"
    mine = [c for c in records if re.search(rf"\b{re.escape(where)}\b", c.where)]
    if not mine:
        return "rebuilt (no published number to compare)" if kind == "Figure" else "rebuilt"
    ok = sum(c.status == "reproduced" for c in mine)
    return f"{ok} of {len(mine)} comparisons reproduced"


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
    """
    where = rebuilt(book_dir)["figures" if kind == "Figure" else "tables"]
    records = collect()
    data = thesis.values()
    if kind == "Figure":
        items = [(f["figure"], f["title"]) for f in data["figures"]]
    else:
        items = [(v["table"], v["caption"]) for k, v in data.items() if k.startswith("table_")]
    rows = []
    for number, title in items:
        if number in where:
            page, label = where[number]
            link, status = f"{{ref}}`{page} <{label}>`", _status(kind, number, records)
        else:
            link, status = "\u2014", "not rebuilt"
        rows.append([f"{kind} {number}", title, link, status])
    return Table(
        [kind.lower(), "thesis title", "rebuilt in", "status"],
        rows,
        caption=f"Every {kind.lower()} of the thesis",
        name=f"tab-index-{kind.lower()}s",
    )
