"""The PDF edition of the book, printed from the built site by the system's Chromium.

Run by ``make pdf`` after ``make book``::

    python book/_pdf/build.py [--site _build/html] [--out _build/pdf/bouncing-book.pdf]

Every page of ``_toc.yml``, in its order, is opened in headless Chromium
(through Playwright, with the browser the system has: nothing is downloaded),
its dropdowns opened and its tabs laid out one after another under their
labels, MathJax left to finish, and printed with ``print.css`` (A4, only the
article, no table or figure split where it fits on a page). Hidden code-cell
inputs stay hidden, as on the site. The pages are then joined behind a title
page and a table of contents (pypdf), numbered, and given an outline: one
entry per page under its part, and one per thesis figure and table number,
pointing at the page its caption is printed on. The PDF is also copied into
the site, where every page links to it ("Download PDF").
"""

from __future__ import annotations

import argparse
import asyncio
import html
import io
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml
from pypdf import PdfReader, PdfWriter

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
NAME = "bouncing-book.pdf"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
]
PDF_OPTIONS = {"format": "A4", "print_background": True, "prefer_css_page_size": True, "scale": 0.8}

sys.path.insert(0, str(ROOT))
from bouncing.book.chapters.thesis_index import caption_numbers  # noqa: E402

#: Before printing: dropdowns open, each tab's label above its content, and the
#: captions of the page's figures and tables returned (for the outline).
PREPARE = """() => {
  document.querySelectorAll('details').forEach(d => {
    if (!d.classList.contains('above-input')) d.open = true; });
  document.querySelectorAll('.sd-tab-set > label').forEach(l => {
    const content = l.nextElementSibling;
    if (!content) return;
    const t = document.createElement('div');
    t.className = 'pdf-tab-title'; t.textContent = l.textContent.trim();
    content.insertBefore(t, content.firstChild); });
  const out = [];
  document.querySelectorAll('article figcaption, article table > caption').forEach(c => {
    const k = c.cloneNode(true);  // typeset math prints as glyphs, not text: leave it out
    k.querySelectorAll('mjx-container, .MathJax, script').forEach(m => m.remove());
    out.push(k.textContent.replace(/\\s+/g, ' ').trim()); });
  return out;
}"""
#: The page is ready when MathJax has typeset and every image has decoded.
READY = """async () => {
  if (window.MathJax && MathJax.startup) await MathJax.startup.promise;
  await Promise.all(Array.from(document.images).map(i => i.decode().catch(() => null)));
  return document.querySelector('article h1')?.innerText.replace(/#$/, '').trim()
      || document.title;
}"""


def toc_pages(toc_path: Path) -> list[dict]:
    """The book's pages in ``_toc.yml`` order.

    Returns
    -------
    list of dict
        ``{"doc", "title", "part", "level"}`` per page: the document name, its
        title in the table of contents (None where the page's own heading is
        its title), its part's caption (None for the root) and its depth (0 for
        a chapter).
    """
    toc = yaml.safe_load(toc_path.read_text())
    pages = [{"doc": toc["root"], "title": None, "part": None, "level": 0}]

    def walk(entries, part, level):
        for e in entries:
            pages.append({"doc": e["file"], "title": e.get("title"), "part": part, "level": level})
            walk(e.get("sections", []), part, level + 1)

    for part in toc.get("parts", []):
        walk(part["chapters"], part.get("caption"), 0)
    return pages


def _normal(text: str) -> str:
    """Letters and digits only, so a caption is found whatever the line breaks."""
    return re.sub(r"[^0-9A-Za-z]", "", text)


async def _print_html(browser, markup: str) -> bytes:
    page = await browser.new_page()
    try:
        await page.set_content(markup, wait_until="load")
        return await page.pdf(format="A4", print_background=True, prefer_css_page_size=True)
    finally:
        await page.close()


async def _print_page(browser, server: str, css: str, entry: dict) -> dict:
    t = time.perf_counter()
    page = await browser.new_page(viewport={"width": 1000, "height": 1400})
    try:
        await page.goto(f"{server}{entry['doc']}.html", wait_until="load")
        title = await page.evaluate(READY)
        captions = await page.evaluate(PREPARE)
        await page.add_style_tag(content=css)
        await page.emulate_media(media="print")
        await page.evaluate(READY)  # images shown only now (opened dropdowns) decode first
        pdf = await page.pdf(**PDF_OPTIONS)
    finally:
        await page.close()
    n = len(PdfReader(io.BytesIO(pdf)).pages)
    print(f"  {entry['doc']}: {n} pages ({time.perf_counter() - t:.1f} s)", flush=True)
    return {**entry, "title": entry["title"] or title, "pdf": pdf, "captions": captions}


#: Pages printed at once: the waits (loading, MathJax, decoding) overlap.
AT_ONCE = 3


async def print_site(pages: list[dict], browser, server: str) -> list[dict]:
    """Each page printed on its own, a few at a time; its title, PDF and captions.

    Returns
    -------
    list of dict
        Per page, in the order given: the input dict with ``title``, ``pdf``
        (bytes) and ``captions`` added.
    """
    css = (HERE / "print.css").read_text()
    gate = asyncio.Semaphore(AT_ONCE)

    async def one(entry):
        async with gate:
            return await _print_page(browser, server, css, entry)

    return list(await asyncio.gather(*(one(e) for e in pages)))


def title_page(config: dict, commit: str) -> str:
    """The title page's HTML."""
    return f"""<html><head><style>
@page {{ size: A4; margin: 0; }}
body {{ font-family: sans-serif; margin: 0; }}
.t {{ height: 297mm; display: flex; flex-direction: column; justify-content: center;
      padding: 0 28mm; box-sizing: border-box; }}
h1 {{ font-size: 34pt; margin: 0 0 10mm; }} p {{ font-size: 13pt; line-height: 1.5; }}
.s {{ color: #555; font-size: 10pt; margin-top: 30mm; }}
</style></head><body><div class="t">
<h1>{html.escape(config["title"])}</h1>
<p>{html.escape(config["author"])}</p>
<p>A reproducible, executable edition: every figure and table rebuilt from code,
each published number beside the book's.</p>
<p class="s">Printed from the built site by <code>make pdf</code>.
Source version {html.escape(commit)}.</p>
</div></body></html>"""


def contents_page(printed: list[dict], first: dict) -> str:
    """The table of contents' HTML; ``first`` maps a page's document to its first page."""
    rows, part = [], object()
    for p in printed:
        if p["part"] != part and p["part"]:
            rows.append(f'<div class="part">{html.escape(p["part"])}</div>')
        part = p["part"]
        rows.append(
            f'<div class="row l{p["level"]}"><span>{html.escape(p["title"])}</span>'
            f'<span class="dots"></span><span>{first[p["doc"]]}</span></div>'
        )
    return f"""<html><head><style>
@page {{ size: A4; margin: 22mm 24mm; }}
body {{ font-family: sans-serif; font-size: 11pt; }}
h1 {{ font-size: 20pt; }} .part {{ font-weight: bold; margin: 5mm 0 1.5mm; }}
.row {{ display: flex; margin: 1mm 0; }} .row.l1 {{ margin-left: 7mm; font-size: 10pt; }}
.dots {{ flex: 1; border-bottom: 1px dotted #888; margin: 0 2mm 1.2mm; }}
</style></head><body><h1>Contents</h1>{"".join(rows)}</body></html>"""


def numbers_overlay(n: int, skip: int) -> str:
    """One A4 page per page of the book with its number at the foot (none on the title)."""
    pages = "".join(
        f'<div class="p"><span>{k if k > skip else ""}</span></div>' for k in range(1, n + 1)
    )
    return f"""<html><head><style>
@page {{ size: A4; margin: 0; }} body {{ margin: 0; font-family: sans-serif; font-size: 9pt; }}
.p {{ height: 297mm; position: relative; break-after: page; }}
.p span {{ position: absolute; bottom: 8mm; width: 100%; text-align: center; color: #444; }}
</style></head><body>{pages}</body></html>"""


def caption_pages(pdf: bytes, captions: list[str]) -> dict:
    """For each thesis number in a page's captions, the page of its PDF the caption is on."""
    reader = PdfReader(io.BytesIO(pdf))
    texts = [_normal(page.extract_text()) for page in reader.pages]
    found = {}
    for caption in captions:
        kind, numbers = caption_numbers(caption)
        if not numbers:
            continue
        key = _normal(caption)[:60]
        at = next((i for i, t in enumerate(texts) if key in t), None)
        if at is None:  # a caption split over two pages: its start is enough
            at = next((i for i, t in enumerate(texts) if key[:30] in t), None)
        if at is None:
            raise RuntimeError(f"caption not found in the printed page: {caption[:80]!r}")
        for n in numbers:
            found.setdefault(f"{kind} {n}", at)
    return found


def _sort_key(label: str):
    kind, number = label.split(" ")
    chapter, item = number.split(".")
    return (kind, chapter.isalpha(), chapter, int(item))


def _first_pages(printed: list[dict], counts: list[int], n_contents: int) -> dict:
    """Each page's first page number, behind the title page and the contents."""
    first, at = {}, 2 + n_contents
    for p, c in zip(printed, counts, strict=True):
        first[p["doc"]] = at
        at += c
    return first


async def _print_all(chromium: str, server: str, pages: list[dict], config: dict, commit: str):
    """The title page, the contents, the book's pages and the page numbers, printed."""
    from playwright.async_api import async_playwright

    async with async_playwright() as p:
        browser = await p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        print(f"printing {len(pages)} pages", flush=True)
        printed = await print_site(pages, browser, server)
        title = await _print_html(browser, title_page(config, commit))
        counts = [len(PdfReader(io.BytesIO(p["pdf"])).pages) for p in printed]
        # the contents' own length moves every page after it: print until it settles
        n_contents = 1
        for _ in range(3):
            contents = await _print_html(
                browser, contents_page(printed, _first_pages(printed, counts, n_contents))
            )
            n = len(PdfReader(io.BytesIO(contents)).pages)
            if n == n_contents:
                break
            n_contents = n
        total = 1 + n_contents + sum(counts)
        overlay = await _print_html(browser, numbers_overlay(total, 1))
        await browser.close()
    return title, contents, printed, overlay


def build(site: Path, out: Path) -> dict:
    """Print the site and write the PDF; the numbers of what was written.

    Returns
    -------
    dict
        ``pages`` (PDF pages), ``documents``, ``bookmarks`` and ``seconds``.
    """
    import functools
    import http.server
    import threading

    start = time.perf_counter()
    if not (site / "index.html").exists():
        raise SystemExit(f"error: no built site at {site}: run make book first")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        raise SystemExit("error: chromium not found (apt-get install chromium)")
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    pages = toc_pages(ROOT / "_toc.yml")
    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args, **kwargs):  # the log is the pages printed
            pass

    handler = functools.partial(Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    server = f"http://127.0.0.1:{httpd.server_address[1]}/"
    try:
        title, contents, printed, overlay = asyncio.run(_print_all(chromium, server, pages,
                                                                   config, commit))  # fmt: skip
    finally:
        httpd.shutdown()
    n_contents = len(PdfReader(io.BytesIO(contents)).pages)
    counts = [len(PdfReader(io.BytesIO(p["pdf"])).pages) for p in printed]
    first = _first_pages(printed, counts, n_contents)
    total = 1 + n_contents + sum(counts)
    overlay = PdfReader(io.BytesIO(overlay))

    print(
        f"printed in {time.perf_counter() - start:.0f} s; joining, numbering, outline", flush=True
    )
    writer = PdfWriter()
    for blob in [title, contents, *(p["pdf"] for p in printed)]:
        for page in PdfReader(io.BytesIO(blob)).pages:
            writer.add_page(page)
    for page, number in zip(writer.pages, overlay.pages, strict=True):
        page.merge_page(number)

    # the outline: the pages by part, then every thesis figure and table number
    writer.add_outline_item(title="Contents", page_number=1)
    parents, part_item = {}, {}
    for p in printed:
        index = first[p["doc"]] - 1
        parent = None
        if p["part"]:
            if p["part"] not in part_item:
                part_item[p["part"]] = writer.add_outline_item(title=p["part"], page_number=index)
            parent = part_item[p["part"]]
        if p["level"] > 0:
            parent = parents.get(p["level"] - 1, parent)
        parents[p["level"]] = writer.add_outline_item(
            title=p["title"], page_number=index, parent=parent
        )
    where = {}
    for p in printed:
        for label, index in caption_pages(p["pdf"], p["captions"]).items():
            where.setdefault(label, first[p["doc"]] - 1 + index)
    for kind in ("Figure", "Table"):
        labels = sorted((k for k in where if k.startswith(kind)), key=_sort_key)
        if labels:
            top = writer.add_outline_item(
                title=f"Thesis {kind.lower()}s", page_number=where[labels[0]]
            )
            for label in labels:
                writer.add_outline_item(title=label, page_number=where[label], parent=top)
    writer.add_metadata(
        {
            "/Title": config["title"],
            "/Author": config["author"],
            "/Subject": "A reproducible edition of a thesis on chaotic bouncing",
        }
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "wb") as fh:
        writer.write(fh)
    shutil.copyfile(out, site / NAME)  # the site's "Download PDF" link
    return {
        "pages": total,
        "documents": len(printed),
        "bookmarks": len(where),
        "seconds": time.perf_counter() - start,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--site", type=Path, default=ROOT / "_build" / "html")
    parser.add_argument("--out", type=Path, default=ROOT / "_build" / "pdf" / NAME)
    args = parser.parse_args(argv)
    info = build(args.site, args.out)
    size = args.out.stat().st_size / 1e6
    print(
        f"pdf: {args.out} ({info['pages']} pages, {size:.1f} MB, {info['documents']} book "
        f"pages, {info['bookmarks']} figure and table bookmarks, {info['seconds']:.0f} s)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
