"""Per-chapter analyses behind the notebooks, and their comparison providers.

Importing this package registers every chapter's comparisons with
:mod:`bouncing.reproduce`; ``BOOK_ORDER`` lists the sections in book order.
"""

from . import appendix_a, appendix_b, chapter2, chapter3, damping_study, spring_selection  # noqa: F401

#: Registered sections in the order the book presents them.
BOOK_ORDER = (
    "chapter2",
    "spring_selection",
    "chapter3",
    "chapter3_spectra",
    "chapter3_relationships",
    "damping_study",
    "appendix_a",
    "appendix_b",
)

__all__ = [
    "chapter2",
    "spring_selection",
    "chapter3",
    "damping_study",
    "appendix_a",
    "appendix_b",
    "BOOK_ORDER",
]
