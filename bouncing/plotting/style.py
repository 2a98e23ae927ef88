"""Settings and colours shared by every figure of the book."""

from __future__ import annotations

import functools

import matplotlib as mpl
from matplotlib.text import Text

__all__ = [
    "style",
    "check_figure",
    "drawn",
    "MAX_WIDTH",
    "MIN_TEXT",
    "FLIGHT_COLOR",
    "GROUND_COLOR",
    "LABEL_COLORS",
]

#: Widest figure in inches, the book's text column (680 px) at 100 dpi, so a
#: figure is shown at the size it is drawn and its text keeps its point size.
MAX_WIDTH = 6.8
#: Smallest text on a figure, in points.
MIN_TEXT = 9.0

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
    try:  # in a notebook: PNGs at twice the resolution, shown at their drawn size
        from matplotlib_inline.backend_inline import set_matplotlib_formats

        set_matplotlib_formats("retina")
    except ImportError:  # outside IPython there is nothing to set
        pass


def check_figure(fig):
    """Check that a figure fits the book's column and that its text is legible.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig``, unchanged.

    Raises
    ------
    ValueError
        When it is wider than :data:`MAX_WIDTH` or a visible text is smaller than
        :data:`MIN_TEXT` points; the message names the figure and the text.
    """
    width = fig.get_figwidth()
    if width > MAX_WIDTH + 1e-9:
        raise ValueError(f"figure width must be at most {MAX_WIDTH} in, got {width:.2f} in")
    small = [
        f"{t.get_text()[:30]!r} ({t.get_fontsize():.1f} pt)"
        for t in fig.findobj(Text)
        if t.get_visible() and t.get_text().strip() and t.get_fontsize() < MIN_TEXT - 1e-9
    ]
    if small:
        raise ValueError(f"figure text must be at least {MIN_TEXT} pt, got " + ", ".join(small))
    return fig


def drawn(func):
    """Decorate a function that returns a figure (or a tuple led by one) so the
    figure is checked by :func:`check_figure` before it is returned.

    Parameters
    ----------
    func : callable
        The figure function.

    Returns
    -------
    callable
        The same function, checking its result.
    """

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        out = func(*args, **kwargs)
        check_figure(out[0] if isinstance(out, tuple) else out)
        return out

    wrapper.checks_figure = True
    return wrapper
