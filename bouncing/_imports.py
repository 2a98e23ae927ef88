"""Keeping modules out of a process while it runs code that never needs them."""

from __future__ import annotations

import contextlib
import sys

__all__ = ["NUMBA_EXTRAS", "without"]

#: What numba's first compile in a process imports for support that compiled code
#: without cffi calls or BLAS never uses: its typing of cffi (cffi's C parser,
#: about 0.1 s) and SciPy's BLAS wrappers, loaded only to see whether np.dot can be
#: compiled (scipy.linalg, about 0.15 s).
NUMBA_EXTRAS = ("cffi", "scipy.linalg.cython_blas")


@contextlib.contextmanager
def without(names):
    """Run with the modules ``names`` unimportable, unless they are imported already.

    Parameters
    ----------
    names : iterable of str
        Module names; meanwhile an import of one of them raises ImportError (numba
        then leaves that support out). Afterwards each can be imported again.

    Yields
    ------
    None
    """
    blocked = [n for n in names if n not in sys.modules]
    for name in blocked:
        sys.modules[name] = None
    try:
        yield
    finally:
        for name in blocked:
            if name in sys.modules and sys.modules[name] is None:
                del sys.modules[name]
