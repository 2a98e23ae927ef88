"""Let the site's search find a thesis figure or table by its number.

Every figure and table whose caption leads with the thesis number it rebuilds
("Thesis Figure 3.12: ...", "Thesis Tables 3.1, 3.10 and 3.19: ...") gets a
search index entry per number ("Figure 3.12"), pointing at the figure or
table itself. Sphinx's search scores an index entry that matches the query
above any text match, so searching "Table 3.12" lists that table first.
"""

from docutils import nodes
from sphinx import addnodes

from bouncing.book.chapters.thesis_index import caption_numbers


def _add_entries(app, doctree):
    for node in list(doctree.findall(lambda n: isinstance(n, nodes.figure | nodes.table))):
        caption = next(iter(node.findall(nodes.caption if isinstance(node, nodes.figure)
                                         else nodes.title)), None)  # fmt: skip
        if caption is None or not node["ids"]:
            continue
        kind, numbers = caption_numbers(caption.astext())
        if not numbers:
            continue
        target = node["ids"][0]
        entries = [("single", f"{kind} {n}", target, "main", None) for n in numbers]
        node.parent.insert(node.parent.index(node), addnodes.index(entries=entries))


def setup(app):
    app.connect("doctree-read", _add_entries)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
