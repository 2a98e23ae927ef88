"""The summary page's picture: how strong each chapter's reproduction is."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .style import drawn

__all__ = ["LEVEL_COLORS", "evidence_figure"]

#: Colours of the three levels of a comparison, strongest first.
LEVEL_COLORS = {"as printed": "#2ca02c", "within tolerance": "#e6b422", "differs": "#d62728"}
#: Scaled gaps beyond this are drawn at the edge, as triangles.
CLIP = 4.0


def _name(chapter: str) -> str:
    return f"Ch. {chapter}" if chapter.isdigit() else f"App. {chapter}"


@drawn
def evidence_figure(chapters, counts, gaps, gap_levels, gap_chapters):
    """(a) Independent comparisons per thesis chapter by level, stacked; (b)
    ``(book - thesis) / tolerance`` of every numeric comparison.

    Parameters
    ----------
    chapters : sequence of str
        Chapter names, in order (e.g. ``["2", "3", "4", "A"]``).
    counts : dict
        Level (a key of :data:`LEVEL_COLORS`) to a sequence of counts, one per chapter.
    gaps : sequence of float
        Scaled gap of each numeric comparison.
    gap_levels : sequence of str
        Level of each.
    gap_chapters : sequence of str
        Chapter of each.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(6.8, 7.4), gridspec_kw={"height_ratios": [1, 1.1]})
    x = np.arange(len(chapters))
    totals = np.sum([np.asarray(counts[lev], dtype=float) for lev in LEVEL_COLORS], axis=0)
    bottom = np.zeros(len(chapters))
    for lev, color in LEVEL_COLORS.items():
        # shares, so a chapter of 12 comparisons reads as well as one of 200
        n = np.asarray(counts[lev], dtype=float)
        share = 100.0 * n / np.maximum(totals, 1)
        ax.bar(x, share, bottom=bottom, color=color, label=lev, edgecolor="k", lw=0.4)
        for xi, b, v, k in zip(x, bottom, share, n, strict=True):
            if v >= 7:
                ax.text(xi, b + v / 2, f"{k:.0f}", ha="center", va="center", fontsize=9)
        bottom += share
    ax.set_xticks(x, [f"{_name(c)}\n(n = {t:.0f})" for c, t in zip(chapters, totals,
                                                               strict=True)])  # fmt: skip
    ax.set_ylabel("share of independent comparisons [%]")
    ax.set_ylim(0, 100)
    ax.set_title("(a) independent evidence by thesis chapter")
    ax.grid(axis="x", visible=False)
    gaps = np.asarray(gaps, dtype=float)
    order = np.argsort([chapters.index(c) for c in gap_chapters], kind="stable")
    idx = np.arange(gaps.size)
    g = gaps[order]
    levs = np.asarray(gap_levels)[order]
    for lev, color in LEVEL_COLORS.items():
        sel = levs == lev
        inside = sel & (np.abs(g) <= CLIP)
        bx.plot(idx[inside], g[inside], "o", ms=3.5, color=color, mec="k", mew=0.3, ls="none")
        out = sel & (np.abs(g) > CLIP)
        bx.plot(idx[out], np.sign(g[out]) * CLIP, "^", ms=5, color=color, mec="k", mew=0.3,
                ls="none")  # fmt: skip
    bx.axhspan(-1, 1, color="0.9", zorder=0)
    bx.set_ylim(-CLIP - 0.5, CLIP + 0.5)
    bx.set_xlim(-1, gaps.size)
    chap_sorted = np.asarray(gap_chapters)[order]
    ticks, names = [], []
    for c in chapters:
        where = np.flatnonzero(chap_sorted == c)
        if where.size:
            bx.axvline(where[0] - 0.5, color="0.5", lw=0.6)
            ticks.append(where.mean())
            names.append(f"{_name(c)} ({where.size})")
    bx.set_xticks(ticks, names)
    bx.grid(axis="x", visible=False)
    bx.set_ylabel("(book − thesis) / tolerance")
    bx.set_title("(b) every numeric comparison (grey band: within tolerance; ▲ beyond ±4)")
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncols=3, frameon=False)
    fig.tight_layout(rect=(0.0, 0.05, 1.0, 1.0))
    return fig
