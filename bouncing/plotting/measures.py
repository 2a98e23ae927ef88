"""Figures of the phase-plane measures over foot stiffness and height, and of
the damping trade-off."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

from .style import drawn

__all__ = ["measure_figure", "height_map_figure", "tradeoff_figure"]


@drawn
def measure_figure(result, high=(), low=()):
    """Thesis Figures 3.2-3.4: (a) sum of standard deviations and (b) area
    against foot stiffness, with the thesis's chosen K2 marked.

    Parameters
    ----------
    result : SweepResult
        The sweep (:func:`bouncing.sweep`).
    high, low : sequence of float, optional
        Foot stiffnesses (N/m) the thesis chose as chaotic (marked with
        triangles) and as repeated bouncing (circles).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 5.6), sharex=True)
    for ax, values, label in (
        (axes[0], result.sum_std, "(a) sum of std. dev. [m]"),
        (axes[1], result.area, "(b) area [m$^2$/s]"),
    ):
        ax.plot(result.K2, values, color="k", lw=0.6)
        for ks, marker, color, text in (
            (high, "v", "#d62728", "thesis: chaotic selection"),
            (low, "o", "#2ca02c", "thesis: repeated bouncing"),
        ):
            idx = [int(np.argmin(np.abs(result.K2 - k))) for k in ks]
            if idx:
                ax.plot(result.K2[idx], values[idx], marker, color=color, mec="k", ms=7,
                        ls="none", label=text)  # fmt: skip
        ax.set_ylabel(label)
        ax.set_ylim(0.0, 1.08 * float(np.max(values)))
    axes[1].set_xlabel("foot stiffness $K_2$ [N/m]")
    # the legend sits above the plots: inside, it would hide the peaks it marks
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncols=2,
               frameon=False, bbox_to_anchor=(0.5, 1.0))  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.94))
    return fig


@drawn
def height_map_figure(grid, high=(), low=(), thesis_heights=(0.2, 0.5, 1.0)):
    """Map of the sum of standard deviations over dropping height and foot
    stiffness (log colour scale), with the thesis's heights and choices.

    Parameters
    ----------
    grid : xarray.DataArray
        The measure over h and K2 (from a "sum_std" map of :mod:`bouncing.maps`).
    high, low : sequence of (float, float), optional
        (K2, h) of the thesis's chaotic and repeated-bouncing choices.
    thesis_heights : sequence of float, optional
        Heights drawn as dashed lines.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 4.4))
    floor = max(float(grid.where(grid > 0).min()), 1e-4)
    grid.clip(min=floor).plot.pcolormesh(
        ax=ax, x="K2", y="h", norm=LogNorm(vmin=floor, vmax=float(grid.max())), cmap="magma",
        cbar_kwargs={"label": "sum of standard deviations per grid point [m]"},
    )  # fmt: skip
    ax.set_title("")
    for h in thesis_heights:
        ax.axhline(h, color="w", lw=0.6, ls="--")
    for kind, pts, marker, color in (("high", high, "v", "#00e5ff"), ("low", low, "o", "#7CFC00")):
        if len(pts):
            k, h = zip(*pts, strict=True)
            ax.plot(
                k,
                h,
                marker,
                color=color,
                mec="k",
                ms=6,
                ls="none",
                label="thesis: chaotic" if kind == "high" else "thesis: repeated",
            )
    ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    ax.set_ylabel("dropping height h [m]")
    ax.legend(fontsize=10, loc="lower right")
    fig.tight_layout()
    return fig


@drawn
def tradeoff_figure(results):
    """Bounce count and time to rest against foot damping, for each contact law.

    Parameters
    ----------
    results : mapping of str to mapping
        Contact law to arrays ``C2`` (N s/m), ``bounces``, ``visible`` (bounce
        counts) and ``settling`` (s, NaN when the run ends first) of one length.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 5.4), sharex=True)
    styles = {"linear": {"color": "k"}, "no-tension": {"color": "#ff7f0e"}}
    for i, (law, r) in enumerate(results.items()):
        st = styles.get(law, {"color": f"C{i}"})
        # where the laws give the same counts the markers sit on the first law's lines
        if i == 0:
            axes[0].step(
                r["C2"], r["bounces"], where="mid", lw=1.4, label=f"{law}: every lift-off", **st
            )
            axes[0].step(r["C2"], r["visible"], where="mid", lw=1.4, ls="--",
                         label=f"{law}: foot clears 1 mm", **st)  # fmt: skip
        else:
            axes[0].plot(
                r["C2"], r["bounces"], "o", mfc="none", ms=5, label=f"{law}: every lift-off", **st
            )
            axes[0].plot(r["C2"], r["visible"], "x", ms=5, label=f"{law}: foot clears 1 mm", **st)
        axes[1].plot(r["C2"], r["settling"], lw=1.4, ls="-" if i == 0 else "--", label=law, **st)
    axes[0].set_ylabel("bounces")
    axes[0].set_yscale("symlog", linthresh=1.0, linscale=0.5)  # keeps zero bounces on the axis
    axes[0].yaxis.set_major_locator(FixedLocator([0, 1, 2, 5, 10, 20, 50, 100]))
    axes[0].yaxis.set_major_formatter(ScalarFormatter())
    axes[0].yaxis.set_minor_formatter(NullFormatter())
    axes[0].legend(fontsize=9.5, ncols=2)
    axes[1].set_ylabel("time to rest [s]")
    axes[1].set_xlabel("foot damping $C_2$ [N s/m]")
    axes[1].legend(fontsize=10)
    fig.tight_layout()
    return fig
