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
            # figures are drawn at about the width they are shown (6.8 in at
            # 100 dpi in a 680 px column), so 10 pt text is ~14 px on screen
            "font.size": 10.5,
            "axes.titlesize": 11,
            "axes.labelsize": 10.5,
            "legend.fontsize": 10,
            "xtick.labelsize": 10,
            "ytick.labelsize": 10,
            "lines.linewidth": 0.8,
        }
    )
