"""The rendered site as a reader sees it, in headless Chromium at 1280 x 1000.

Uses the site `make book` built (CI builds it before the tests). Every page
of the book must load without a console error; every image must be there
and decode to a picture that is not blank; equations must be typeset by
MathJax with no raw TeX left; no page may be taller than 20 screens with its
collapsible parts closed; no output may overflow its column; every figure's
caption leads with the thesis figure it rebuilds (or says it goes beyond the
thesis); every internal link must resolve; search must find pages. The book's
verdicts on each case are compared across pages from the built pages' tables.
"""

from __future__ import annotations

import functools
import html.parser
import http.server
import re
import shutil
import threading
from pathlib import Path
from urllib.parse import unquote, urljoin, urlparse

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "_build" / "html"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

pytestmark = [
    pytest.mark.skipif(not (SITE / "index.html").exists(), reason="site not built: run make book"),
    pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (.ci/run installs it)"),
]

PAGES = sorted(p.relative_to(SITE).as_posix() for p in (SITE / "book").rglob("*.html"))
SCREEN = 1000  # px, the viewport height the page limits are counted in
#: Longest pages allowed, in screens of 1280 x 1000 with the collapsible parts closed.
MAX_SCREENS = {"book/summary.html": 15}
DEFAULT_MAX_SCREENS = 20
#: How a figure caption starts: the thesis figure it rebuilds, or a figure of its own.
CAPTION = re.compile(r"^(Thesis Figures? [0-9AB]+\.[0-9]+|Beyond the thesis|This book)")
MATH = re.compile(r"\$[^$\n]+\$|\\\(|\\\[|\{math\}|\$\$")


@pytest.fixture(scope="module")
def server():
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args, **kwargs):  # keep the test log to the results
            pass

    handler = functools.partial(Quiet, directory=str(SITE))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def _open(browser, url):
    page = browser.new_page(viewport={"width": 1280, "height": SCREEN})
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    page.goto(url, wait_until="networkidle")
    # MathJax typesets after the load event
    page.evaluate("window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
    return page, errors


# The tests of one page share its loads: page_path is a module-scoped fixture,
# so pytest runs every test of a page together, and each page is loaded twice
# (as it comes, and with everything opened) instead of once per test.
@pytest.fixture(scope="module")
def page_path(request):
    """One page of the site (the tests parametrize it indirectly)."""
    return request.param


@pytest.fixture(scope="module")
def loaded(server, browser, page_path):
    """The page as it loads, its collapsible parts closed, and the errors it logged."""
    page, errors = _open(browser, server + page_path)
    yield page, errors
    page.close()


@pytest.fixture(scope="module")
def opened(server, browser, page_path):
    """The page with every dropdown opened and every tab shown."""
    page, _ = _open(browser, server + page_path)
    page.evaluate(OPEN_ALL)
    yield page
    page.close()


def _source_has_math(page_path: str) -> bool:
    """Whether the page's source (notebook or Markdown) contains math."""
    stem = ROOT / Path(page_path).with_suffix("")
    for suffix in (".ipynb", ".md"):
        if stem.with_suffix(suffix).exists():
            return bool(MATH.search(stem.with_suffix(suffix).read_text("utf-8")))
    return False


def test_the_book_has_its_pages():
    """The site has every page of the table of contents."""
    names = {Path(p).stem for p in PAGES}
    expected = {"intro", "chapter2", "spring_selection", "chapter3", "damping_study"}
    assert expected | {"appendix_a", "appendix_b", "rerun", "references"} <= names


@pytest.mark.parametrize("page_path", PAGES, indirect=True)
def test_page_loads_cleanly(loaded, page_path):
    """A page loads with no console error, its images decode, figures and tables are numbered."""
    from PIL import Image

    page, errors = loaded
    assert errors == [], errors
    images = page.evaluate(
        "Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])"
    )
    for src, complete, width in images:
        assert complete and width > 0, f"image {src} did not load"
        path = SITE / Path(page_path).parent / unquote(src.split("?")[0])
        if path.suffix == ".png":
            pixels = np.asarray(Image.open(path).convert("L"), dtype=float)
            assert pixels.std() > 1.0, f"image {src} is blank"
    captions = page.evaluate(
        "Array.from(document.querySelectorAll('figure figcaption')).map(c => c.textContent.trim())"
    )
    assert all(CAPTION.match(c) for c in captions), [c for c in captions if not CAPTION.match(c)]
    numbers = page.evaluate("document.querySelectorAll('.caption-number').length")
    assert numbers == 0, "the book numbers its own figures or tables again"


@pytest.mark.parametrize("page_path", PAGES, indirect=True)
def test_math_is_typeset(loaded, page_path):
    """Pages with math show typeset equations and no raw TeX delimiters."""
    page, _ = loaded
    text = page.evaluate("(document.querySelector('article') || document.body).innerText")
    assert "\\(" not in text and "\\[" not in text and "$$" not in text, page_path
    if _source_has_math(page_path):
        assert page.evaluate("document.querySelectorAll('mjx-container').length") > 0


@pytest.mark.parametrize("page_path", PAGES, indirect=True)
def test_page_fits_and_nothing_overflows(loaded, page_path):
    """With collapsible parts closed, a page is at most 20 screens tall (the
    summary 15) and no output or table is wider than its column."""
    page, _ = loaded
    height = page.evaluate("document.documentElement.scrollHeight")
    limit = MAX_SCREENS.get(page_path, DEFAULT_MAX_SCREENS)
    assert height <= limit * SCREEN, f"{page_path}: {height / SCREEN:.1f} screens"
    wide = page.evaluate(
        "Array.from(document.querySelectorAll("
        "'article .cell_output pre, article .cell_output table, article table'))"
        ".filter(e => e.offsetParent !== null && e.scrollWidth > e.clientWidth + 1)"
        ".map(e => e.textContent.slice(0, 60))"
    )
    assert wide == [], wide


def test_internal_links_resolve(server, browser):
    """Every link within the site points at an existing page and anchor (the PDF once
    make pdf has written it)."""
    broken = []
    for page_path in PAGES:
        html = (SITE / page_path).read_text("utf-8")
        for href in re.findall(r'href="([^"]+)"', html):
            if re.match(r"[a-z]+:", href) or href.startswith("//"):
                continue
            target = urlparse(urljoin("http://site/" + page_path, href))
            path = SITE / unquote(target.path.lstrip("/"))
            if path.is_dir():
                path = path / "index.html"
            if not path.exists():
                if path == SITE / "bouncing-book.pdf":
                    continue  # "Download PDF": written by make pdf, then checked by test_pdf.py
                broken.append(f"{page_path}: {href}")
                continue
            if target.fragment and path.suffix == ".html":
                text = path.read_text("utf-8")
                if f'id="{target.fragment}"' not in text:
                    broken.append(f"{page_path}: {href} (no anchor)")
    assert broken == [], broken[:20]


def test_search_finds_pages(server, browser):
    """The search page returns results for a word of the book."""
    page, errors = _open(browser, server + "search.html?q=Lyapunov")
    try:
        page.wait_for_selector("#search-results ul li", timeout=15000)
        hits = page.evaluate("document.querySelectorAll('#search-results ul li').length")
        assert hits >= 1
        assert errors == [], errors
    finally:
        page.close()


def test_screenshot_of_a_chapter(server, browser):
    """A screenshot of Chapter 2 is saved with the site (screenshots/chapter2.png)."""
    page, _ = _open(browser, server + "book/chapter2.html")
    try:
        out = SITE / "screenshots" / "chapter2.png"
        out.parent.mkdir(exist_ok=True)
        page.screenshot(path=str(out), full_page=False)
        assert out.stat().st_size > 10_000
    finally:
        page.close()


#: Opens every dropdown and shows every tab's content, as a reader who clicks them all.
OPEN_ALL = (
    "document.querySelectorAll('details').forEach(d => d.open = true);"
    "document.querySelectorAll('.sd-tab-content').forEach(e => e.style.display = 'block');"
)
#: The reader's text of the article: code, inputs, outputs of code and typeset math removed.
READER_TEXT = (
    "(() => { const a = (document.querySelector('article') || document.body).cloneNode(true);"
    "a.querySelectorAll('pre, code, .highlight, .cell_input, .cell_output .output.stream,"
    " mjx-container, script, style, .headerlink').forEach(e => e.remove());"
    "return a.innerText; })()"
)
#: What must not reach a reader outside code: Python reprs, internal keys, raw TeX.
LEAKS = {
    "a Python list or tuple": re.compile(r"\[\(['\"]|\[\d+, \d+\]"),
    "a numpy scalar's repr": re.compile(r"\bnp\.(float|int|bool|str)\w*\("),
    "True/False": re.compile(r"\b(True|False)\b"),
    "nan/inf": re.compile(r"(?<![\w-])(nan|inf|-inf)(?![\w-])"),
    "a negative zero": re.compile(r"(?<![\w.])-0\.0+(?![\d])"),
    "a float ordinal": re.compile(r"\d\.0 ?th\b"),
    "a wrong plural": re.compile(r"\b1 (comparisons|values|drops|cases)\b"),
    "an internal key": re.compile(
        r"\b(table|figure|section|beyond|orbits|appendix)_\d[\w]*\.[\w.]*[a-z]\b"
    ),
    "an nbval marker": re.compile(r"NBVAL"),
    "raw TeX": re.compile(r"\\[a-zA-Z]{2,}|\$|\b[Oo]mega_[a-z]"),
    "a micro-second as 'us'": re.compile(r"\d us\b"),
}


def _sentences(text):
    parts = re.split(r"(?<=[.;!?])\s+|\n+", text)
    return [p.strip() for p in parts if len(p.split()) >= 8]


@pytest.mark.parametrize("page_path", PAGES, indirect=True)
def test_reader_text_is_clean_with_everything_open(opened, page_path):
    """With every dropdown and tab opened: no Python repr, internal key, raw TeX or other
    leak in the text outside code, no sentence of eight or more words more than three
    times, and nothing wider than its column."""
    page = opened
    text = page.evaluate(READER_TEXT)
    if not page_path.startswith("book/api/"):  # the API reference shows Python names
        for what, pattern in LEAKS.items():
            hits = [text[max(0, m.start() - 30) : m.end() + 30] for m in pattern.finditer(text)]
            assert hits == [], f"{page_path}: {what}: {hits[:3]}"
    counts = {}
    for s in _sentences(text):
        counts[s] = counts.get(s, 0) + 1
    repeated = {s: n for s, n in counts.items() if n > 3}
    if not page_path.startswith("book/api/"):  # a reference repeats its parameters
        assert repeated == {}, f"{page_path}: {list(repeated.items())[:2]}"
    # outputs, tables and the code blocks of the text (not the notebooks' own inputs)
    wide = page.evaluate(
        "Array.from(document.querySelectorAll('article .cell_output pre, article table,"
        " article .highlight pre, article .pst-scrollable-table-container'))"
        ".filter(e => !e.closest('.cell_input') && e.offsetParent !== null"
        " && e.scrollWidth > e.clientWidth + 1)"
        ".map(e => e.textContent.slice(0, 60))"
    )
    assert wide == [], f"{page_path}: {wide}"


#: A case named in a table cell: "575 N/m, 0.2 m" or "K2 = 575 N/m, h = 0.2 m".
CASE = re.compile(r"(\d+) N/m, (?:h = )?(\d(?:\.\d+)?) m")
VERDICT = re.compile(r"(repeated bouncing|chaotic|undecided)")


def _verdict_cell(header, row):
    """The heading of the column holding the book's verdict on a two-DOF case, if any."""
    if len(row) != len(header):
        return None
    if "book's verdict" in header:
        return "book's verdict"
    if "this book" in header and "quantity" in header:
        quantity = row[header.index("quantity")]
        if "behaviour" in quantity and "one-DOF" not in quantity:
            return "this book"
    return None


class _Tables(html.parser.HTMLParser):
    """The tables of a page's article as (header cells, body rows), text as a reader reads it."""

    def __init__(self):
        super().__init__()
        self.tables, self._cell, self._part, self._depth = [], None, None, 0

    def handle_starttag(self, tag, attrs):
        if tag == "article":
            self._depth += 1
        elif self._depth and tag == "table":
            self.tables.append(([], []))
        elif self._depth and self.tables and tag in ("thead", "tbody"):
            self._part = tag
        elif self._depth and self.tables and tag == "tr" and self._part == "tbody":
            self.tables[-1][1].append([])
        elif self._depth and self.tables and tag in ("th", "td"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "article":
            self._depth -= 1
        elif tag in ("th", "td") and self._cell is not None:
            text = " ".join("".join(self._cell).split()).replace("\u2019", "'")
            header, rows = self.tables[-1]
            if tag == "th" and self._part == "thead":
                header.append(text)
            elif tag == "td" and rows:
                rows[-1].append(text)
            self._cell = None
        elif tag in ("thead", "tbody"):
            self._part = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def test_every_page_gives_a_case_the_same_verdict():
    """Every verdict of the book on a two-DOF case, on every page that shows one (the
    tables with a "book's verdict" column and the comparison rows of a behaviour), is the
    same for that case. Read from the built pages' tables, every dropdown and tab
    included (they are hidden by the theme's CSS, not left out of the page)."""
    found = {}
    for page_path in PAGES:
        if page_path.startswith("book/api/"):
            continue
        parser = _Tables()
        parser.feed((SITE / page_path).read_text("utf-8"))
        for header, rows in parser.tables:
            for row in rows:
                verdict_cell = _verdict_cell(header, row)
                if verdict_cell is None:
                    continue
                case = CASE.search(" ".join(row[: header.index(verdict_cell)]))
                verdict = VERDICT.search(row[header.index(verdict_cell)])
                if case and verdict:
                    key = (float(case[1]), float(case[2]))
                    found.setdefault(key, set()).add((verdict[1], page_path))
    assert len(found) >= 10, sorted(found)
    split = {k: v for k, v in found.items() if len({verdict for verdict, _ in v}) > 1}
    assert split == {}, split


@pytest.mark.parametrize("query, page_name", [("Table 3.12", "chapter3"),
                                              ("Figure 3.12", "chapter3"),
                                              ("Table 4.1", "damping_study")])  # fmt: skip
def test_search_finds_a_thesis_number_first(server, browser, query, page_name):
    """Searching a thesis figure or table number lists the page that rebuilds it first."""
    page, _ = _open(browser, server + f"search.html?q={query.replace(' ', '+')}")
    try:
        page.wait_for_selector("#search-results ul li", timeout=15000)
        first = page.evaluate("document.querySelector('#search-results ul li a').href")
        assert f"/{page_name}.html" in first, first
    finally:
        page.close()


def test_a_link_into_a_tab_selects_the_tab(server, browser):
    """Following the Thesis index's link to Table 3.12 shows that table on screen."""
    page, _ = _open(browser, server + "book/chapter3.html#table-3-12")
    try:
        visible = page.evaluate(
            "(() => { const t = document.getElementById('table-3-12');"
            "const r = t.getBoundingClientRect(); return t.offsetParent !== null &&"
            " r.top < window.innerHeight && r.bottom > 0; })()"
        )
        assert visible
    finally:
        page.close()


@pytest.mark.parametrize(
    "page_path", [p for p in PAGES if not p.startswith("book/api/")], indirect=True
)
def test_figures_are_crisp_and_shown_at_their_size(opened, page_path):
    """Every figure is a 2x PNG (or SVG) shown at no more than its drawn width, so its
    text keeps the point size it was drawn with and stays sharp on a 2x screen."""
    page = opened
    images = page.evaluate(
        "Array.from(document.querySelectorAll('article img'))"
        ".filter(i => i.offsetParent !== null && i.naturalWidth > 300)"
        ".map(i => [i.getAttribute('src'), i.naturalWidth, i.clientWidth])"
    )
    for src, natural, shown in images:
        if src.endswith(".svg"):
            continue
        assert natural >= 1.9 * shown, f"{page_path}: {src} is {natural} px shown at {shown}"
        assert shown >= 0.95 * natural / 2, f"{page_path}: {src} is shown shrunk ({shown} px)"
