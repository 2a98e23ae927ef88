"""The PDF edition as a reader gets it: `make pdf`'s book/_pdf/build.py output, read with pypdf.

Uses the PDF `make pdf` wrote (CI builds it before the tests). Every page of the
table of contents is in it, in order, behind a title page and the contents;
every thesis figure and table the Thesis index lists is named in its text and
has a bookmark on the page its caption is printed on; every figure of the site
is embedded; no page is blank; pages are numbered.
"""

from __future__ import annotations

import importlib.util
import re
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PDF = ROOT / "_build" / "pdf" / "bouncing-book.pdf"
SITE = ROOT / "_build" / "html"

pytestmark = pytest.mark.skipif(not PDF.exists(), reason="PDF not built: run make book, make pdf")


def _builder():
    spec = importlib.util.spec_from_file_location("pdf_build", ROOT / "book" / "_pdf" / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@cache
def _reader():
    from pypdf import PdfReader

    return PdfReader(PDF)


@cache
def _texts() -> tuple:
    return tuple(page.extract_text() or "" for page in _reader().pages)


@cache
def _tree() -> tuple:
    """The outline as (title, page index, depth, its top-level entry's title), depth first."""
    reader, out = _reader(), []

    def walk(items, depth, top):
        last = top
        for item in items:
            if isinstance(item, list):
                walk(item, depth + 1, last)
            else:
                last = item.title if depth == 0 else top
                out.append((item.title, reader.get_destination_page_number(item), depth, last))

    walk(reader.outline, 0, None)
    return tuple(out)


def _outline() -> list:
    """The book's pages in the outline: (title, page index, depth)."""
    thesis = ("Thesis figures", "Thesis tables")
    return [(t, p, d) for t, p, d, top in _tree() if top not in thesis]


def _numbers_outline() -> dict:
    """The thesis figure and table bookmarks: title to page index."""
    return {t: p for t, p, d, top in _tree() if top in ("Thesis figures", "Thesis tables") and d}


def test_every_page_of_the_book_in_toc_order():
    """Each _toc.yml page has an outline entry, in _toc.yml order, on non-decreasing pages."""
    pages = _builder().toc_pages(ROOT / "_toc.yml")
    outline = _outline()
    titles = [t for t, _, _ in outline]
    assert len(_reader().pages) > 3 * len(pages)
    assert titles[0] == "Contents"
    entries = [o for o in outline[1:] if o[0] not in {p["part"] for p in pages}]
    assert len(entries) == len(pages)
    starts = [p for _, p, _ in entries]
    assert starts == sorted(starts) and starts[0] >= 2  # after the title and the contents
    for page, (title, _, _) in zip(pages, entries, strict=True):
        assert page["title"] in (None, title), (page["doc"], title)  # the sidebar's title


def test_title_page_and_contents():
    """Page 1 is the title page (the book's title, no number); the contents list the pages with
    their first page numbers."""
    texts = _texts()
    assert "Chaotic bouncing, reproduced" in " ".join(texts[0].split())
    assert not re.search(r"^\s*1\s*$", texts[0], re.M)
    assert texts[1].lstrip().startswith("Contents")
    outline = {t: p for t, p, _ in _outline()}
    # the contents' number for the Beyond page is where its outline entry points
    beyond = next(t for t in outline if t.startswith("Exact simulation"))
    line = next(ln for ln in texts[1].splitlines() if ln.startswith("Exact simulation"))
    assert line.rstrip().endswith(str(outline[beyond] + 1)), line


def test_pages_are_numbered():
    """Every page after the title carries its own number at its foot."""
    texts = _texts()
    for i, text in enumerate(texts[1:], start=2):
        lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
        assert str(i) in lines[-3:] or str(i) in lines[:3], (i, lines[-3:])


def test_no_page_is_blank():
    """Every page has text besides its number, or an image."""
    reader = _reader()
    for i, (page, text) in enumerate(zip(reader.pages, _texts(), strict=True), start=1):
        words = re.sub(rf"\b{i}\b", "", text).split()
        assert words or list(page.images), f"page {i} is blank"


def test_every_thesis_number_is_in_the_text_and_the_outline():
    """Each figure and table number the Thesis index lists appears in the PDF's text, and its
    bookmark points at a page whose text holds its caption's number."""
    from bouncing.book.chapters.thesis_index import rebuilt

    listed = rebuilt(ROOT / "book")
    text = re.sub(r"\s+", " ", " ".join(_texts()))
    outline = _numbers_outline()
    texts = _texts()
    for kind, key in (("Figure", "figures"), ("Table", "tables")):
        for number in listed[key]:
            assert re.search(rf"\b{kind}s? [^.]*?{re.escape(number)}\b", text), f"{kind} {number}"
            label = f"{kind} {number}"
            assert label in outline, f"no bookmark for {label}"
            assert number in texts[outline[label]], f"{label}'s bookmark: page {outline[label] + 1}"


def _site_figures(doc: str) -> int:
    """Images a site page shows in its article (the notebooks' figures and the book's drawings)."""
    html = (SITE / f"{doc}.html").read_text(encoding="utf-8")
    article = html[html.find("<article") : html.rfind("</article>")]
    return len(re.findall(r"<img [^>]*src=\"[^\"]*_images/", article))


def test_every_figure_is_embedded():
    """The PDF embeds at least as many images as the site's pages show figures, page by page."""
    reader = _reader()
    pages = _builder().toc_pages(ROOT / "_toc.yml")
    starts = [p for t, p, depth in _outline() if t not in {x["part"] for x in pages}][1:]
    starts = starts[: len(pages)] + [len(reader.pages)]
    for k, entry in enumerate(pages):
        want = _site_figures(entry["doc"])
        got = sum(len(reader.pages[i].images) for i in range(starts[k], starts[k + 1]))
        assert got >= want, f"{entry['doc']}: {got} images embedded, the site shows {want}"


def test_the_site_links_the_pdf():
    """Every page of the site offers "Download PDF", and the site holds the PDF it links."""
    assert (SITE / "bouncing-book.pdf").stat().st_size == PDF.stat().st_size
    for path in (SITE / "book").rglob("*.html"):
        html = path.read_text(encoding="utf-8")
        assert "Download PDF" in html and "bouncing-book.pdf" in html, path.name
