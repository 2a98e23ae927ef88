"""The damping page (``book/damping_study.ipynb``): Table 4.1's critical damping, the
damping sweep of Figures 4.4-4.8 and the step-error study.

One import for the page; its parts are :mod:`.analyses` (which registers the
page's comparisons), :mod:`.tables` and :mod:`.inference`.
"""

from .analyses import *  # noqa: F403, I001  (registration order, not alphabetical)
from .analyses import __all__ as _analyses
from .tables import *  # noqa: F403
from .tables import __all__ as _tables
from .inference import *  # noqa: F403
from .inference import __all__ as _inference

__all__ = [*_analyses, *_tables, *_inference]
