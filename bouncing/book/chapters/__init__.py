"""One module per book page: the analyses its notebook calls, the tables it
shows and the comparisons it registers with :mod:`bouncing.book.comparisons`.
A page too large for one module is a subpackage (:mod:`.chapter3`,
:mod:`.beyond`, :mod:`.orbits`) that the notebook imports as one.

Importing this package registers every section, in book order (the order of
the imports below). No chapter imports another: what two pages share lives
below them (:mod:`bouncing.book.dominant`, :mod:`bouncing.book.relationships`,
:mod:`bouncing.sweep`, :mod:`bouncing.lyapunov`).
"""

from . import (  # noqa: I001  (book order, not alphabetical: it is the registration order)
    chapter2,
    spring_selection,
    chapter3,
    damping_study,
    beyond,
    orbits,
    appendix_a,
    appendix_b,
    thesis_index,
)

__all__ = [
    "chapter2",
    "spring_selection",
    "chapter3",
    "damping_study",
    "beyond",
    "orbits",
    "appendix_a",
    "appendix_b",
    "thesis_index",
]
