"""Per-chapter analyses behind the notebooks, and their comparison providers.

Importing this package registers every chapter's comparisons with
:mod:`bouncing.reproduce`, in book order.
"""

from . import appendix_b, chapter2, chapter3  # noqa: F401  (order = book order)

__all__ = ["chapter2", "chapter3", "appendix_b"]
