"""Per-chapter analyses behind the notebooks, and their comparison providers.

Importing this package registers every chapter's comparisons with
:mod:`bouncing.reproduce`; ``BOOK_ORDER`` lists the sections in book order.
"""

from . import (  # noqa: F401
    appendix_a,
    appendix_b,
    beyond,
    chapter2,
    chapter3,
    damping_study,
    spring_selection,
)

#: Registered sections in the order the book presents them.
BOOK_ORDER = (
    "chapter2",
    "spring_selection",
    "chapter3",
    "chapter3_spectra",
    "chapter3_relationships",
    "damping_study",
    "beyond",
    "appendix_a",
    "appendix_b",
)

#: Headings of the sections on the summary page.
TITLES = {
    "chapter2": "Chapter 2: phase planes",
    "spring_selection": "Sections 3.2 and 4.2: spring selection",
    "chapter3": "Chapter 3: natural frequencies",
    "chapter3_spectra": "Chapter 3: dominant frequencies",
    "chapter3_relationships": "Section 3.6: corrections and relationships",
    "damping_study": "Section 4.3: foot damping",
    "beyond": "Beyond the thesis: exact-flow verdicts",
    "appendix_a": "Appendix A: time step",
    "appendix_b": "Appendix B: periods",
}

#: Where each section's comparisons are computed and shown: (page, table label).
PAGES = {
    "chapter2": ("chapter2", "tab-ch2-verdicts"),
    "spring_selection": ("spring_selection", "tab-spring-selection"),
    "chapter3": ("chapter3", "tab-natural"),
    "chapter3_spectra": ("chapter3", "tab-ch3-spectra"),
    "chapter3_relationships": ("chapter3", "tab-ch3-relationships"),
    "damping_study": ("damping_study", "tab-damping"),
    "beyond": ("beyond", "tab-beyond"),
    "appendix_a": ("appendix_a", "tab-a"),
    "appendix_b": ("appendix_b", "tab-b-periods"),
}

__all__ = [
    "chapter2",
    "spring_selection",
    "chapter3",
    "damping_study",
    "beyond",
    "appendix_a",
    "appendix_b",
    "BOOK_ORDER",
    "PAGES",
    "TITLES",
]
