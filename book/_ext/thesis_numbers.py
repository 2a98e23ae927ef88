"""Keep the book from numbering figures and tables.

A figure's identity here is the thesis figure it rebuilds ("Thesis Figure
3.2: ..."), which its caption leads with; a second, book-wide "Fig. 12"
would compete with it. ``numfig: false`` in ``_config.yml`` says so, but
sphinx-jupyterbook-latex sets ``numfig = True`` for every builder when the
configuration is read; this runs after it and restores the setting.
"""


def _keep_numfig_off(app, config):
    config.numfig = False


def setup(app):
    app.connect("config-inited", _keep_numfig_off, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
