"""One published quantity of the thesis beside this book's value."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

from .format import printed_decimals, printed_unit, round_to

__all__ = ["Comparison", "Inference", "STATUSES", "EVIDENCE", "CAUSES", "status_counts"]

STATUSES = ("reproduced", "differs", "not-attempted")


def status_counts(comparisons) -> dict:
    """Number of comparisons per status (every status, zeros included).

    Parameters
    ----------
    comparisons : iterable of Comparison

    Returns
    -------
    dict
        Status to count, in the order of STATUSES.
    """
    out = {s: 0 for s in STATUSES}
    for c in comparisons:
        out[c.status] += 1
    return out


#: The kinds of evidence a record gives. A check of its own ("independent"), one that follows
#: from another record ("derived", see ``derived_from``), the 0 Hz term
#: that matches almost by itself ("trivial"), or the reading under a choice
#: the book did not make, shown for contrast and counted nowhere ("alternative").
EVIDENCE = ("independent", "derived", "trivial", "alternative")
#: Why a value differs (every "differs" record names one).
CAUSES = (
    "OCR",
    "thesis unclear",
    "thesis inconsistent",
    "chaos sensitivity",
    "discretisation",
    "this book's shortfall",
    "this book's choice",
    "indicators disagree",
)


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
    evidence : {"independent", "derived", "trivial", "alternative"}
        What the record adds to the count (:data:`EVIDENCE`).
    derived_from : str or None
        For ``evidence="derived"`` or ``"alternative"``, the key of the record
        it follows from or stands beside.
    cause : str or None
        For a difference, one of :data:`CAUSES`; the note gives the measurement.
    depends_on : tuple of str
        The choices of the book (names of :class:`Inference` items) and the
        corrections of the thesis's values (ids such as ``FFT-02``) that this
        book's value or the thesis's value rests on.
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
    evidence: str = "independent"
    derived_from: str | None = None
    cause: str | None = None
    depends_on: tuple = ()

    def __post_init__(self):
        if self.evidence not in EVIDENCE:
            raise ValueError(f"evidence must be one of {EVIDENCE}, got {self.evidence!r}")
        if (self.evidence in ("derived", "alternative")) != (self.derived_from is not None):
            raise ValueError(
                f"{self.key}: derived_from is required with evidence='derived' or "
                "'alternative' and only then"
            )
        object.__setattr__(self, "depends_on", tuple(self.depends_on))
        if self.cause is not None and self.cause not in CAUSES:
            raise ValueError(f"cause must be one of {CAUSES}, got {self.cause!r}")

    @property
    def numeric(self) -> bool:
        """Whether the thesis value is a number compared within a tolerance."""
        return self.tolerance is not None

    @property
    def unit_printed(self) -> float | None:
        """One unit of the thesis's last printed digit (None for labels).

        A count (tolerance 0) is exact: its unit is 0.
        """
        if not self.numeric:
            return None
        if self.tolerance == 0:
            return 0.0
        d = self.decimals
        if d is None:
            d = printed_decimals(self.thesis, self.thesis_printed)
        return printed_unit(self.thesis, d)

    @property
    def status_printed(self) -> str | None:
        """The status at the thesis's printed precision.

        ``reproduced`` when this book's value, rounded half up to the thesis's
        last printed digit, is the thesis's value; None for labels.
        """
        if not self.numeric:
            return None
        if self.book is None:
            return "not-attempted"
        if isinstance(self.book, str) or not math.isfinite(self.book):
            return "differs"
        unit = self.unit_printed
        if unit == 0:
            return "reproduced" if self.book == self.thesis else "differs"
        same = round_to(self.book, unit) == round_to(self.thesis, unit)
        return "reproduced" if same else "differs"

    @property
    def scaled_gap(self) -> float | None:
        """``(book - thesis) / tolerance`` for a numeric record with a value
        (None otherwise); 0 when both are equal and the tolerance is 0."""
        if not self.numeric or self.book is None or isinstance(self.book, str):
            return None
        gap = float(self.book) - float(self.thesis)
        if self.tolerance == 0:
            return 0.0 if gap == 0 else math.copysign(math.inf, gap)
        return gap / self.tolerance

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

    def explained(self, cause: str) -> Comparison:
        """This comparison with ``cause`` attached if it differs (unchanged if not).

        Parameters
        ----------
        cause : str
            One of :data:`CAUSES`.

        Returns
        -------
        Comparison
        """
        return replace(self, cause=cause) if self.status == "differs" else self

    def record(self) -> dict:
        """The comparison as a JSON-ready dict.

        Returns
        -------
        dict
            Every field, ``status`` and ``status_printed``.
        """
        out = asdict(self)
        out["depends_on"] = list(self.depends_on)
        out["status"] = self.status
        out["status_printed"] = self.status_printed
        return out


@dataclass(frozen=True)
class Inference:
    """A choice fitted to the thesis's own answers, scored on answers it did not see.

    Attributes
    ----------
    name : str
        Short name, e.g. ``fft_setting``.
    question : str
        What was chosen, in words.
    chosen : object
        The book's choice (a setting label, a cut-off).
    in_sample : float
        Agreement with the thesis on the answers the choice was fitted to (0-1).
    held_out : float or None
        Agreement on answers left out of the fit (0-1); None where no answer
        can be left out.
    chance : float
        What a choice with no information would score (0-1), e.g. the
        agreement of the book's answers with the thesis's answers for other
        cases.
    n : int
        Number of answers scored.
    consistent_range : tuple or None
        ``(low, high)`` of the cut-offs that give every thesis verdict, where
        the choice is a cut-off.
    detail : str
        How it was computed, and what else it showed.
    fitted_on : tuple of str
        Keys of the records whose thesis values the choice was fitted to (or
        may have been: a choice whose history is not known counts as fitted on
        every record it decides). Those records are in sample; the headline
        counts the others first.
    """

    name: str
    question: str
    chosen: object
    in_sample: float
    held_out: float | None
    chance: float
    n: int
    consistent_range: tuple | None = None
    detail: str = ""
    fitted_on: tuple = ()

    def __post_init__(self):
        object.__setattr__(self, "fitted_on", tuple(self.fitted_on))

    def record(self) -> dict:
        """The item as a JSON-ready dict (an infinite bound written as None).

        Returns
        -------
        dict
        """
        out = asdict(self)
        out["fitted_on"] = list(self.fitted_on)
        if self.consistent_range is not None:
            out["consistent_range"] = [
                x if math.isfinite(x) else None for x in self.consistent_range
            ]
        return out
