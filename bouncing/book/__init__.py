"""The book's layer: the thesis's published values, the comparisons with them
and the analyses of each page.

Built on the library (:mod:`bouncing.models`, :mod:`bouncing.solvers`, ...),
which imports nothing from here. The notebooks and ``python -m bouncing
reproduce`` import it; ``import bouncing`` does not.

* :mod:`.thesis`: the thesis's values (``data/published_values.json``);
* :mod:`.comparisons`: the registry of comparisons and its tables;
* :mod:`.chapters`: one module per page, which registers the page's comparisons;
* :mod:`.dominant`, :mod:`.relationships`, :mod:`.held_out`,
  :mod:`.peak_checks`, :mod:`.verdicts`, :mod:`.sweeps`, :mod:`.shared_maps`,
  :mod:`.explorer`: the
  analyses the pages share.
"""

from importlib import import_module as _import_module

#: The book's modules, reachable as attributes (``bouncing.book.thesis``) and
#: imported on first use.
_SUBMODULES = (
    "chapters", "comparisons", "dominant", "explorer", "held_out", "peak_checks",
    "relationships", "shared_maps", "sweeps", "thesis", "verdicts",
)  # fmt: skip

__all__ = list(_SUBMODULES)


def __getattr__(name: str):
    if name not in _SUBMODULES:
        raise AttributeError(f"module 'bouncing.book' has no attribute {name!r}")
    value = _import_module(f".{name}", __name__)
    globals()[name] = value
    return value


def __dir__():
    return sorted([*globals(), *__all__])
