"""The rendered site as a reader sees it, in headless Chromium at 1280 x 1000.

Uses the site `make book` built (CI builds it before the tests). Every page
of the book must load without a console error; every image must be there
and decode to a picture that is not blank; equations must be typeset by
MathJax with no raw TeX left; no page may be taller than 20 screens with its
collapsible parts closed; no output may overflow its column; every figure's
caption leads with the thesis figure it rebuilds (or says it goes beyond the
thesis); every internal link must resolve; search must find pages.
"""

from __future__ import annotations

import functools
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


@pytest.mark.parametrize("page_path", PAGES)
def test_page_loads_cleanly(server, browser, page_path):
    """A page loads with no console error, its images decode, figures and tables are numbered."""
    from PIL import Image

    page, errors = _open(browser, server + page_path)
    try:
        assert errors == [], errors
        images = page.evaluate(
            "Array.from(document.images)"
            ".map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])"
        )
        for src, complete, width in images:
            assert complete and width > 0, f"image {src} did not load"
            path = SITE / Path(page_path).parent / unquote(src.split("?")[0])
            if path.suffix == ".png":
                pixels = np.asarray(Image.open(path).convert("L"), dtype=float)
                assert pixels.std() > 1.0, f"image {src} is blank"
        captions = page.evaluate(
            "Array.from(document.querySelectorAll('figure figcaption')).map(c => "
            "c.textContent.trim())"
        )
        assert all(CAPTION.match(c) for c in captions), [
            c for c in captions if not CAPTION.match(c)
        ]
        numbers = page.evaluate("document.querySelectorAll('.caption-number').length")
        assert numbers == 0, "the book numbers its own figures or tables again"
    finally:
        page.close()


@pytest.mark.parametrize("page_path", PAGES)
def test_math_is_typeset(server, browser, page_path):
    """Pages with math show typeset equations and no raw TeX delimiters."""
    page, _ = _open(browser, server + page_path)
    try:
        text = page.evaluate("(document.querySelector('article') || document.body).innerText")
        assert "\\(" not in text and "\\[" not in text and "$$" not in text, page_path
        if _source_has_math(page_path):
            assert page.evaluate("document.querySelectorAll('mjx-container').length") > 0
    finally:
        page.close()


@pytest.mark.parametrize("page_path", PAGES)
def test_page_fits_and_nothing_overflows(server, browser, page_path):
    """With collapsible parts closed, a page is at most 20 screens tall (the
    summary 15) and no output or table is wider than its column."""
    page, _ = _open(browser, server + page_path)
    try:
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
    finally:
        page.close()


def test_internal_links_resolve(server, browser):
    """Every link within the site points at an existing page and anchor."""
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
