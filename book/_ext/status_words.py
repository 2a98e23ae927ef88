"""Write the execution table's status in words.

myst-nb's ``nb-exec-table`` marks a notebook's status with emoji (a check mark or
a cross), which the book's fonts do not have: a reader saw an empty box. This
replaces them with "ran" and "failed" once the table is built.
"""

from docutils import nodes

_WORDS = {"\u2705": "ran", "\u274c": "failed"}


def _words(app, doctree, docname):
    for text in list(doctree.findall(nodes.Text)):
        stripped = text.astext().strip()
        if stripped in _WORDS:
            text.parent.replace(text, nodes.Text(_WORDS[stripped]))


def setup(app):
    app.connect("doctree-resolved", _words)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
