"""What is measured about a listed thesis frequency this book does not find
among its strongest peaks: where the nearest local maximum ranks, how strong
it is, and whether the verdict moves with the arithmetic (a halved step, a
1e-9 m nudge of the height, the exact solver)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..spectrum import peaks
from .dominant import BIN_TOLERANCE, RUN_DT, best_setting, table_spectra, within

__all__ = ["VARIANTS", "PeakCheck", "peak_check"]

#: The variations of the run a missing peak is checked under.
VARIANTS = {
    "dt/2": {"dt": RUN_DT / 2},
    "h + 1e-9 m": {"dh": 1e-9},
    "exact solver": {"method": "exact"},
}


class PeakCheck(NamedTuple):
    """Where one listed thesis frequency stands in this book's spectrum.

    Attributes
    ----------
    frequency : float
        The book's local maximum nearest the thesis's value, in Hz.
    rank : int
        Its rank among all local maxima of the spectrum (1: the strongest).
    n_listed : int
        How many peaks the thesis lists for the mode (a listed value is
        matched when it is within a bin of one of the ``n_listed`` strongest).
    relative : float
        Its amplitude over the strongest non-DC peak's.
    found : dict
        Variant name (:data:`VARIANTS`) to whether the value is matched then.
    """

    frequency: float
    rank: int
    n_listed: int
    relative: float
    found: dict

    def text(self) -> str:
        """The check in words, for a comparison's note.

        Returns
        -------
        str
        """
        moved = [name for name, ok in self.found.items() if ok]
        # short and specific: the re-checks are named once in the page's prose
        return (
            f"nearest local maximum {self.frequency:.4f} Hz, rank {self.rank} "
            f"({self.relative:.0%} of the dominant peak); found by: {', '.join(moved) or 'none'}"
        )


def _matched(spectra, mode, f_thesis):
    return bool(np.any([within(f, f_thesis, BIN_TOLERANCE) for f in spectra[mode].top]))


def peak_check(table: dict, mode: str, f_thesis: float, setting=None) -> PeakCheck:
    """Measure one listed frequency against this book's spectrum.

    Parameters
    ----------
    table : dict
        One of :func:`bouncing.book.dominant.dominant_tables`.
    mode : {"flight", "ground", "total"}
        The table's mode.
    f_thesis : float
        The thesis's listed frequency in Hz.
    setting : SpectrumSetting, optional
        Default :func:`bouncing.book.dominant.best_setting`.

    Returns
    -------
    PeakCheck
    """
    setting = setting or best_setting()
    spec = table_spectra(table, setting)[mode]
    idx = peaks(spec.amplitude)
    nearest = int(np.argmin(np.abs(spec.freqs[idx] - f_thesis)))
    non_dc = idx[idx > 0]
    found = {
        name: _matched(table_spectra(table, setting, **kw), mode, f_thesis)
        for name, kw in VARIANTS.items()
    }
    return PeakCheck(
        frequency=float(spec.freqs[idx[nearest]]),
        rank=nearest + 1,
        n_listed=len(table["modes"][mode]["listed"]),
        relative=float(spec.amplitude[idx[nearest]] / spec.amplitude[non_dc[0]]),
        found=found,
    )
