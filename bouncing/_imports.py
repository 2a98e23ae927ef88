"""Keeping modules out of a process while it runs code that never needs them."""

from __future__ import annotations

import contextlib
import os
import sys

__all__ = [
    "NUMBA_EXTRAS",
    "numba_import_extras",
    "without",
    "cached_kernels",
    "quick_kernels",
]

#: What numba's first compile in a process imports for support that compiled code
#: without cffi calls or BLAS never uses: its typing of cffi (cffi's C parser,
#: about 0.1 s) and SciPy's BLAS wrappers, loaded only to see whether np.dot can be
#: compiled (scipy.linalg, about 0.15 s).
NUMBA_EXTRAS = ("cffi", "scipy.linalg.cython_blas")


def numba_import_extras() -> tuple:
    """What importing numba loads that a process running cached kernels never uses.

    numba imports coverage's API, to report compiled lines to a coverage run (a run
    in progress has imported coverage already, and :func:`without` leaves it), and
    PyYAML, to read a ``.numba_config.yaml`` in the working directory (kept only
    when there is one). With both installed, as in the book's environment (nbval
    needs coverage, jupyter-book PyYAML), they cost 0.09 s of a 1.14 s sweep
    command on the 2-core reference machine (ten interleaved runs).

    Returns
    -------
    tuple of str
        Module names for :func:`without`.
    """
    return ("coverage",) if os.path.isfile(".numba_config.yaml") else ("coverage", "yaml")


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


@contextlib.contextmanager
def cached_kernels():
    """Run with numba loading a cached kernel without first loading every
    implementation it can compile.

    Before it reads a kernel from its disk cache, numba loads the registries of
    every function it knows how to compile (numpy's linear algebra, random
    generators, typed containers, ...: about 0.2 s of imports, once per process).
    Loading finished machine code needs none of them, only numba's runtime for
    the kernels' arrays. A kernel not in the cache compiles as before: numba's
    compiler loads the registries itself. With a numba whose cache lacks the
    methods used here, nothing changes.

    Yields
    ------
    None
    """
    try:
        from numba.core.caching import Cache  # noqa: PLC0415
        from numba.core.runtime import rtsys  # noqa: PLC0415

        real = Cache.load_overload
        guard, read = Cache._guard_against_spurious_io_errors, Cache._load_overload
    except (ImportError, AttributeError):  # another numba: load as it does
        yield
        return

    def load_overload(self, sig, target_context):
        rtsys.initialize(target_context)  # compiled code allocates through numba's runtime
        with guard(self):
            return read(self, sig, target_context)
        # None if the guard swallowed a read error: the kernel compiles

    Cache.load_overload = load_overload
    try:
        yield
    finally:
        Cache.load_overload = real


@contextlib.contextmanager
def quick_kernels():
    """Run cached numba kernels once with the least start-up: numba imported (if it
    is not loaded yet) without :func:`numba_import_extras`, its first dispatch
    without :data:`NUMBA_EXTRAS` (:func:`without`, for both), the kernels read by
    :func:`cached_kernels`, and OpenMP's idle threads set to sleep unless
    ``OMP_WAIT_POLICY`` says otherwise.

    By default OpenMP's threads spin for a while after a parallel loop; on the
    reference machine's 2 cores that slowed the single-threaded rest of a sweep
    command by about 0.15 s (measured with ``OMP_WAIT_POLICY=passive``: 0.60 s to the
    end of its work, against 0.79 s).

    Yields
    ------
    None
    """
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")  # read when OpenMP loads
    with without(NUMBA_EXTRAS + numba_import_extras()), cached_kernels():
        yield
