"""Chapter 3's page (``book/chapter3.ipynb``): natural frequencies, the FFT
spectra of the separated flight and ground data, the cases' figures and tables,
and the relationships of Section 3.6.

One import for the page; its parts register their comparisons in the page's
order: :mod:`.frequencies`, :mod:`.spectra`, :mod:`.cases`, :mod:`.relationships`;
:mod:`.tables` holds its other tables.
"""

from .frequencies import *  # noqa: F403, I001  (registration order, not alphabetical)
from .frequencies import __all__ as _frequencies
from .spectra import *  # noqa: F403
from .spectra import __all__ as _spectra
from .cases import *  # noqa: F403
from .cases import __all__ as _cases
from .relationships import *  # noqa: F403
from .relationships import __all__ as _relationships
from .tables import *  # noqa: F403
from .tables import __all__ as _tables

__all__ = [*_frequencies, *_spectra, *_cases, *_relationships, *_tables]
