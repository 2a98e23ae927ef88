"""One module per book page: the analyses its notebook calls and the
comparisons it registers with :mod:`bouncing.book.comparisons`.

Importing this package registers every section, in book order (the order of
the imports below). No chapter imports another: what two pages share lives
below them (:mod:`bouncing.book.dominant`, :mod:`bouncing.book.relationships`,
:mod:`bouncing.sweep`, :mod:`bouncing.lyapunov`).
"""

from . import (  # noqa: I001  (book order, not alphabetical: it is the registration order)
    chapter2,
    spring_selection,
    chapter3_frequencies,
    chapter3_spectra,
    chapter3_cases,
    chapter3_relationships,
    damping_study,
    beyond,
    beyond_tables,
    beyond_orbits,
    appendix_a,
    appendix_b,
    thesis_index,
)

__all__ = [
    "chapter2",
    "spring_selection",
    "chapter3_frequencies",
    "chapter3_spectra",
    "chapter3_cases",
    "chapter3_relationships",
    "damping_study",
    "beyond",
    "beyond_tables",
    "beyond_orbits",
    "appendix_a",
    "appendix_b",
    "thesis_index",
]
