"""The Beyond page (``book/beyond.ipynb``): the exact solver's checks, Lyapunov
exponents of every case, the exponent map, the thesis's sweeps on the exact flow
and the criteria scored against the exponent.

One import for the page; its parts are :mod:`.analyses` (which registers the
page's comparisons) and :mod:`.tables` (its tables and inferences).
"""

from .analyses import *  # noqa: F403, I001  (registration order, not alphabetical)
from .analyses import __all__ as _analyses
from .tables import *  # noqa: F403
from .tables import __all__ as _tables

__all__ = [*_analyses, *_tables]
