"""Write each page's JavaScript only once.

In Jupyter Book 1.x builds, sphinx-thebe and sphinx-togglebutton register
their inline scripts twice, so every page carried two copies and browsers
reported "Identifier 'THEBE_JS_URL' has already been declared". This
extension drops exact repeats from each page's script list, as late as
possible before the page is rendered.
"""


def _key(script):
    attrs = getattr(script, "attributes", None) or {}
    # the same inline script may come once with filename None and once with ""
    return (str(getattr(script, "filename", script) or ""), tuple(sorted(attrs.items())))


def _dedupe(app, pagename, templatename, context, doctree):
    seen = set()
    unique = []
    for script in context.get("script_files", []):
        key = _key(script)
        if key not in seen:
            seen.add(key)
            unique.append(script)
    # in place: Sphinx's MathJax handler runs after this one and appends its
    # script to this very list; a new list would leave MathJax off every page
    context.setdefault("script_files", [])[:] = unique


def setup(app):
    # html-page-context is emitted with emit_firstresult, so a handler late in
    # the queue may never run: stay before the theme's handlers return
    app.connect("html-page-context", _dedupe, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
