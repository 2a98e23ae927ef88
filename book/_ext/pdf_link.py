"""Link every page to the PDF edition ("Download PDF", in the download menu).

The theme's own ".pdf" entry prints the one page in the browser; this
replaces it with the whole book as ``make pdf`` writes it into the site
(``bouncing-book.pdf`` at the site's root, see book/_pdf/build.py).
"""

PDF = "bouncing-book.pdf"


def _link(app, pagename, templatename, context, doctree):
    pathto = context.get("pathto")
    for group in context.get("header_buttons", []):
        if group.get("label") != "download-buttons":
            continue
        group["buttons"] = [b for b in group["buttons"] if b.get("label") != "download-pdf-button"]
        group["buttons"].append(
            {
                "type": "link",
                "url": pathto(PDF, 1),
                "text": "Download PDF",
                "tooltip": "The whole book as one PDF",
                "icon": "fas fa-file-pdf",
                "label": "download-book-pdf-button",
            }
        )


def setup(app):
    # after sphinx-book-theme fills the header buttons (priority 501)
    app.connect("html-page-context", _link, priority=502)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
