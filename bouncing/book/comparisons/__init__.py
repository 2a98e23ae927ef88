"""Every published number of the thesis beside this book's.

:class:`~bouncing.book.comparisons.record.Comparison` is one record; chapters register their
sections with :func:`~bouncing.book.comparisons.registry.register`;
:func:`~bouncing.book.comparisons.registry.collect`,
:func:`~bouncing.book.comparisons.registry.records` and
:func:`~bouncing.book.comparisons.registry.write_json` read the registry;
:func:`~bouncing.book.comparisons.summary.table` and :func:`summary` render it for the book
and the command line. ``python -m bouncing reproduce`` prints or writes it."""

from .record import CAUSES, EVIDENCE, STATUSES, Comparison, Inference
from .registry import (
    Section,
    collect,
    in_sample,
    inference,
    records,
    register,
    register_inference,
    section,
    sections,
    write_json,
)
from .summary import SummaryPage, inference_table, summary, table
from .tables import ComparisonTable, NumberedTable, Stack, Table, TabSet

__all__ = [
    "Comparison",
    "Inference",
    "STATUSES",
    "EVIDENCE",
    "CAUSES",
    "register_inference",
    "inference",
    "in_sample",
    "Section",
    "register",
    "sections",
    "section",
    "collect",
    "records",
    "write_json",
    "ComparisonTable",
    "NumberedTable",
    "Table",
    "TabSet",
    "Stack",
    "SummaryPage",
    "inference_table",
    "summary",
    "table",
]
