"""The registry of comparisons: sections registered by the chapters.

A chapter module registers a provider, a function returning its
:class:`~bouncing.comparisons.record.Comparison` records, with the section's
title and the page and table where the book shows it. The registry knows
nothing of the chapters: importing ``bouncing.chapters`` (which
``import bouncing`` does) fills it, in book order.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from .record import Comparison, Inference

__all__ = [
    "Section",
    "register",
    "sections",
    "section",
    "collect",
    "records",
    "register_inference",
    "inference",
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
    if name not in _SECTIONS:
        raise ValueError(f"section must be one of {', '.join(_SECTIONS)}, got {name!r}")
    return _SECTIONS[name]


def collect(name: str | None = None) -> list[Comparison]:
    """All comparisons, or those of one section.

    Parameters
    ----------
    name : str, optional
        A section name; all sections when None.

    Returns
    -------
    list of Comparison
    """
    if name is None:
        return [c for s in _SECTIONS.values() for c in s.provider()]
    return list(section(name).provider())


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
    names = list(_INFERENCE) if name is None else [section(name).name]
    return [item for n in names for f in _INFERENCE.get(n, []) for item in f()]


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
