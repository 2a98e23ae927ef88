"""Show the target of a link even when it sits in a closed tab or dropdown.

The thesis's tables and figures of Chapter 3 sit in one tab per case, and
some long results in dropdowns. A link to ``#table-3-12`` (from the Thesis
index, say) would land on a hidden element; this script selects the tab and
opens every dropdown around the target, then scrolls to it, on page load and
on every change of the address's fragment.
"""

_SCRIPT = """
(function () {
  function reveal() {
    var id = decodeURIComponent(window.location.hash.slice(1));
    if (!id) return;
    var el = document.getElementById(id);
    if (!el) return;
    for (var node = el; node; node = node.parentElement) {
      if (node.tagName === "DETAILS") node.open = true;
      if (node.classList && node.classList.contains("sd-tab-content")) {
        var label = node.previousElementSibling;
        var input = label && label.previousElementSibling;
        if (input && input.tagName === "INPUT") input.checked = true;
      }
    }
    el.scrollIntoView();
  }
  window.addEventListener("hashchange", reveal);
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", reveal);
  } else {
    reveal();
  }
})();
"""


def setup(app):
    app.add_js_file(None, body=_SCRIPT)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
