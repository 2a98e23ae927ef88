"""Results kept on disk per version of the code, so one build computes each once.

A function decorated with :func:`persistent` is computed once per process (as
with :func:`functools.cache`) and its result is also written to
``$BOUNCING_CACHE/<code fingerprint>/<module>.<name>-<arguments' hash>.pkl``.
Another process running the same code with the same arguments (the next
notebook of a build, the tests after it) reads the file instead of computing
again. The fingerprint covers the package's sources and data and the versions
of the libraries that do the arithmetic, so a change to any of them starts an
empty directory: a fresh checkout computes everything once.

Processes that run at the same time (the notebooks of a build executed in
parallel) compute each result once too: the first to need it holds a lock on
the result's file while it computes, and the others wait for it and read it.

Only pure functions of their arguments are decorated; the arguments must
pickle the same way each time (numbers, strings, tuples, frozen dataclasses,
arrays).
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import inspect
import os
import pickle
import tempfile
from functools import cache
from importlib import metadata
from pathlib import Path

try:
    import fcntl
except ImportError:  # not POSIX: no lock, so parallel processes may compute a result twice
    fcntl = None

__all__ = ["cache_dir", "code_fingerprint", "locked", "persistent", "store"]

_PACKAGE = Path(__file__).resolve().parent
# the libraries whose arithmetic the results' bits depend on
_NUMERIC = ("numpy", "scipy", "numba")


@cache
def code_fingerprint() -> str:
    """SHA-256 (16 hex digits) of the package's source and data and the numeric
    libraries' versions: what a stored result depends on.

    Returns
    -------
    str
    """
    h = hashlib.sha256()
    for path in sorted([*_PACKAGE.rglob("*.py"), *(_PACKAGE / "book" / "data").glob("*.json")]):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(path.read_bytes())
    for name in _NUMERIC:
        try:
            h.update(f"{name}=={metadata.version(name)}".encode())
        except metadata.PackageNotFoundError:
            h.update(f"{name} absent".encode())
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    """The directory of this version of the code's stored results.

    ``$BOUNCING_CACHE/<code fingerprint>``; without the variable,
    ``bouncing-cache`` in the temporary directory.

    Returns
    -------
    Path
    """
    root = os.environ.get("BOUNCING_CACHE") or Path(tempfile.gettempdir()) / "bouncing-cache"
    return Path(root) / code_fingerprint()


def store(path: Path, value) -> None:
    """Pickle ``value`` to ``path`` whole or not at all: a reader never sees half a file.

    Parameters
    ----------
    path : Path
        The file (its directory is created).
    value : object
        Anything picklable.

    Returns
    -------
    None
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    with open(tmp, "wb") as fh:
        pickle.dump(value, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)


@contextlib.contextmanager
def locked(path: Path):
    """Hold an exclusive lock on ``path.lock`` for the ``with`` block, across processes.

    Parameters
    ----------
    path : Path
        The result the lock guards (the lock file stands beside it).

    Returns
    -------
    contextlib.AbstractContextManager
        Entered, it waits for the lock; left, it releases it.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path.with_name(path.name + ".lock"), "a") as fh:
        if fcntl is not None:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            if fcntl is not None:
                fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


def _load(path: Path):
    with open(path, "rb") as fh:
        return pickle.load(fh)


def _key(func, arguments: dict) -> str:
    blob = pickle.dumps(sorted(arguments.items()), protocol=4)
    return f"{func.__module__}.{func.__qualname__}-{hashlib.sha256(blob).hexdigest()[:16]}"


def persistent(func):
    """Decorate a pure function so its results are kept per process and on disk.

    Parameters
    ----------
    func : callable
        A function of picklable arguments with a picklable result.

    Returns
    -------
    callable
        The function, with ``cache_clear()`` for the in-process layer (the
        files stay: they are keyed by the code they came from).
    """

    signature = inspect.signature(func)
    memory: dict = {}

    def wrapper(*args, **kwargs):
        # one key however the arguments are spelled: f(), f(None) and f(x=None) alike
        bound = signature.bind(*args, **kwargs)
        bound.apply_defaults()
        key = _key(func, bound.arguments)
        if key in memory:
            return memory[key]
        path = cache_dir() / f"{key}.pkl"
        if not path.exists():
            with locked(path):
                # another process may have stored it while this one waited
                if not path.exists():
                    memory[key] = func(*args, **kwargs)
                    store(path, memory[key])
                    return memory[key]
        memory[key] = _load(path)
        return memory[key]

    wrapper.cache_clear = memory.clear
    functools.update_wrapper(wrapper, func)
    return wrapper
