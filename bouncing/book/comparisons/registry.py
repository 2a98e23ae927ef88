"""The registry of comparisons: sections registered by the chapters.

A chapter module registers a provider, a function returning its
:class:`~bouncing.book.comparisons.record.Comparison` records, with the section's
title and the page and table where the book shows it. The registry knows
nothing of the chapters: importing ``bouncing.book.chapters`` (which
``import bouncing`` does) fills it, in book order.
"""

from __future__ import annotations

import json
import pickle
from dataclasses import dataclass
from importlib import import_module
from pathlib import Path

from ...diskcache import cache_dir, store
from .record import Comparison, Inference

__all__ = [
    "Section",
    "register",
    "sections",
    "section",
    "collect",
    "records",
    "cache_path",
    "register_inference",
    "inference",
    "in_sample",
    "write_json",
]


@dataclass(frozen=True)
class Section:
    """A registered section of comparisons.

    Attributes
    ----------
    name : str
        The section's name (``--section`` of ``python -m bouncing reproduce``).
    title : str
        Its heading on the summary page.
    page : str
        The book page (document name) that computes and shows it.
    label : str
        The label of its table on that page.
    provider : callable
        ``provider() -> list[Comparison]``.
    """

    name: str
    title: str
    page: str
    label: str
    provider: object


_SECTIONS: dict = {}


def _pages() -> None:
    """Import the book's pages, which fill the registry as they load (once).

    The registry sits below the pages and knows them only by this name; asking it
    for sections, records or inference items loads them first, so it is never
    seen half empty (``import bouncing`` alone loads no page).
    """
    import_module("bouncing.book.chapters")


def register(name: str, title: str, page: str, label: str):
    """Decorator registering ``func() -> list[Comparison]`` as a section.

    Parameters
    ----------
    name : str
        Section name; must be new.
    title : str
        Heading on the summary page.
    page : str
        Book page that shows the section.
    label : str
        Label of the section's table on that page.

    Returns
    -------
    callable
        The decorator; it returns ``func`` unchanged.
    """

    def wrap(func):
        if name in _SECTIONS:
            raise ValueError(f"section {name!r} is already registered")
        _SECTIONS[name] = Section(name, title, page, label, func)
        return func

    return wrap


def sections() -> list[str]:
    """Names of the registered sections, in registration (book) order.

    Returns
    -------
    list of str
    """
    _pages()
    return list(_SECTIONS)


def section(name: str) -> Section:
    """The registered section ``name``.

    Parameters
    ----------
    name : str
        A name of :func:`sections`.

    Returns
    -------
    Section
    """
    _pages()
    if name not in _SECTIONS:
        raise ValueError(f"section must be one of {', '.join(_SECTIONS)}, got {name!r}")
    return _SECTIONS[name]


def cache_path() -> Path:
    """Where the whole registry is kept once computed, per version of the code.

    ``$BOUNCING_CACHE/<code fingerprint>/registry.pkl`` (default cache:
    ``bouncing-cache`` in the temporary directory). Every notebook of a build,
    and the tests after it, read the registry from there instead of computing
    it again; a change to the package's source starts a new file.

    Returns
    -------
    Path
    """
    return cache_dir() / "registry.pkl"


_MEMORY: dict = {}


def _cached() -> dict | None:
    """The whole registry from this process or the cache file (None if not there)."""
    if "all" in _MEMORY:
        return _MEMORY["all"]
    path = cache_path()
    if path.exists():
        with open(path, "rb") as fh:
            _MEMORY["all"] = pickle.load(fh)
        return _MEMORY["all"]
    return None


def _compute_all() -> dict:
    """Every section's records and inference items, computed and written to the cache."""
    data = {
        "records": {n: list(s.provider()) for n, s in _SECTIONS.items()},
        "inference": {n: [i for f in fs for i in f()] for n, fs in _INFERENCE.items()},
    }
    store(cache_path(), data)
    _MEMORY["all"] = data
    return data


def collect(name: str | None = None) -> list[Comparison]:
    """All comparisons, or those of one section.

    The whole registry is computed once per version of the code and kept
    (:func:`cache_path`); one section is taken from it when it is there, and
    computed on its own otherwise.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    list of Comparison
    """
    _pages()
    data = _cached()
    if name is None:
        data = data or _compute_all()
        return [c for n in _SECTIONS for c in data["records"][n]]
    sec = section(name)
    if data is not None:
        return list(data["records"][sec.name])
    return list(sec.provider())


def records(name: str | None = None) -> list[dict]:
    """JSON-ready records of :func:`collect`.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    list of dict
    """
    return [c.record() for c in collect(name)]


_INFERENCE: dict = {}


def register_inference(name: str):
    """Decorator registering ``func() -> Inference`` under a section's name.

    Parameters
    ----------
    name : str
        The section the fitted choice belongs to.

    Returns
    -------
    callable
        The decorator; it returns ``func`` unchanged.
    """

    def wrap(func):
        _INFERENCE.setdefault(name, []).append(func)
        return func

    return wrap


def inference(name: str | None = None) -> list[Inference]:
    """The held-out checks of every fitted choice, or of one section's.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    list of Inference
    """
    _pages()
    names = list(_INFERENCE) if name is None else [section(name).name]
    data = _cached()
    if data is None and name is None:
        data = _compute_all()
    if data is not None:
        return [item for n in names for item in data["inference"].get(n, [])]
    return [item for n in names for f in _INFERENCE.get(n, []) for item in f()]


def in_sample(name: str | None = None) -> frozenset:
    """Keys of the records some choice of the book was fitted on.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    frozenset of str
        The union of the inference items' ``fitted_on``.
    """
    _pages()
    return frozenset(k for item in inference(name) for k in item.fitted_on)


def write_json(path, name: str | None = None) -> tuple:
    """Write ``{"records": [...], "inference": [...]}`` to ``path``.

    Parameters
    ----------
    path : str or path-like
        The file to write.
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    tuple of int
        The numbers of records and of inference items written.
    """
    recs = records(name)
    items = [i.record() for i in inference(name)]
    with open(path, "w", encoding="utf-8") as fh:
        json.dump({"records": recs, "inference": items}, fh, indent=1)
        fh.write("\n")
    return len(recs), len(items)
