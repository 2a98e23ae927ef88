"""The orbits page (``book/orbits.ipynb``): periodic orbits of the touchdown map,
orbit diagrams over K2, every branch found and the 0-1 test.

One import for the page; its parts are :mod:`.diagrams` (the drops and the
page's branch), :mod:`.branches` (every branch), :mod:`.circling` (the drops
against the orbits they circle), :mod:`.uncircled` (where those that circle
none are), :mod:`.longer` (those that circle, run longer), :mod:`.chart` (the
(K2, h) chart), :mod:`.grazing` (its grazing curves), :mod:`.selection`
(Section 4.2's springs, the page's comparisons) and :mod:`.tables`.
"""

from .branches import *  # noqa: F403
from .branches import __all__ as _branches
from .chart import *  # noqa: F403
from .chart import __all__ as _chart
from .circling import *  # noqa: F403
from .circling import __all__ as _circling
from .diagrams import *  # noqa: F403
from .diagrams import __all__ as _diagrams
from .grazing import *  # noqa: F403
from .grazing import __all__ as _grazing
from .longer import *  # noqa: F403
from .longer import __all__ as _longer
from .selection import *  # noqa: F403
from .selection import __all__ as _selection
from .tables import *  # noqa: F403
from .tables import __all__ as _tables
from .uncircled import *  # noqa: F403
from .uncircled import __all__ as _uncircled

__all__ = [*_diagrams, *_branches, *_circling, *_longer, *_chart, *_grazing, *_selection,
           *_tables, *_uncircled]  # fmt: skip
