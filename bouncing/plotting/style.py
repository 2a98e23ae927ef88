"""Settings and colours shared by every figure of the book."""

from __future__ import annotations

import matplotlib as mpl

__all__ = ["style", "FLIGHT_COLOR", "GROUND_COLOR", "LABEL_COLORS"]

FLIGHT_COLOR = "#1f77b4"
GROUND_COLOR = "#d62728"
#: Colours of the Lyapunov labels.
LABEL_COLORS = {"chaotic": "#d62728", "regular": "#1f77b4", "undecided": "#bbbbbb"}


def style():
    """Apply the matplotlib settings shared by every figure of the book.

    Returns
    -------
    None
    """
    mpl.rcParams.update(
        {
            "figure.dpi": 100,
            "savefig.dpi": 100,
            "axes.grid": True,
            "grid.alpha": 0.3,
            "font.size": 10,
            "lines.linewidth": 0.8,
        }
    )
