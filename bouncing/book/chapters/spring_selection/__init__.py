"""The spring-selection page (``book/spring_selection.ipynb``): the thesis's sweeps of
Figures 3.2-3.4, its readings of the measures and the height map.

One import for the page; its parts are :mod:`.analyses` (which registers the
page's comparisons) and :mod:`.tables`.
"""

from .analyses import *  # noqa: F403, I001  (registration order, not alphabetical)
from .analyses import __all__ as _analyses
from .tables import *  # noqa: F403
from .tables import __all__ as _tables

__all__ = [*_analyses, *_tables]
