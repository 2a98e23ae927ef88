"""One published quantity of the thesis beside this book's value."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

__all__ = ["Comparison", "STATUSES"]

STATUSES = ("reproduced", "differs", "not-attempted")


@dataclass(frozen=True)
class Comparison:
    """One published quantity of the thesis beside this book's value.

    Attributes
    ----------
    key : str
        Thesis location and quantity, e.g. ``table_3_1.K2_570.omega_a1``.
    where : str
        Where it appears in the thesis, e.g. ``Table 3.1`` or ``Section 3.3.1``.
    quantity : str
        What it is, in words.
    unit : str
        Unit of ``thesis`` and ``book`` ("" for labels).
    thesis : float or str
        The thesis's value (OCR-corrected where the transcription says so).
    book : float, str or None
        This book's value; None when not attempted.
    tolerance : float or None
        Largest ``|book - thesis|`` that counts as reproduced; None for labels,
        which must match exactly.
    tolerance_reason : str
        Why that tolerance.
    note : str
        Explanation of a difference, or a correction applied to the thesis value.
    thesis_printed : str or None
        The value as printed, where it differs from ``thesis``.
    decimals : int or None
        Decimals the thesis prints this quantity with, where its transcribed
        value does not show them (a printed 2.8320 is stored as 2.832).
    """

    key: str
    where: str
    quantity: str
    unit: str
    thesis: object
    book: object
    tolerance: float | None
    tolerance_reason: str
    note: str = ""
    thesis_printed: str | None = None
    decimals: int | None = None

    @property
    def status(self) -> str:
        """``reproduced``, ``differs`` or ``not-attempted``."""
        if self.book is None:
            return "not-attempted"
        if self.tolerance is None:
            return "reproduced" if self.book == self.thesis else "differs"
        if isinstance(self.book, str):  # a finding in words where a number was published
            return "differs"
        if isinstance(self.book, float) and not math.isfinite(self.book):
            return "differs"
        return "reproduced" if abs(self.book - self.thesis) <= self.tolerance else "differs"

    def record(self) -> dict:
        """The comparison as a JSON-ready dict.

        Returns
        -------
        dict
            Every field, and ``status``.
        """
        out = asdict(self)
        out["status"] = self.status
        return out
