"""Figures of the phase-plane measures over foot stiffness and height, and of
the damping trade-off."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

__all__ = ["measure_figure", "height_map_figure", "tradeoff_figure"]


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
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 5.4), sharex=True)
    for ax, values, label in (
        (axes[0], result.sum_std, "(a) sum of standard deviations [m]"),
        (axes[1], result.area, "(b) area [m$^2$/s]"),
    ):
        ax.plot(result.K2, values, color="k", lw=0.6)
        for ks, marker, color, text in (
            (high, "v", "#d62728", "thesis: chaotic selection"),
            (low, "o", "#2ca02c", "thesis: repeated bouncing"),
        ):
            idx = [int(np.argmin(np.abs(result.K2 - k))) for k in ks]
            if idx:
                ax.plot(
                    result.K2[idx], values[idx], marker, color=color, ms=6, ls="none", label=text
                )
        ax.set_ylabel(label)
        ax.legend(fontsize=10, loc="upper left")
    axes[1].set_xlabel("foot stiffness $K_2$ [N/m]")
    axes[0].set_title(
        f"h = {result.h} m, $v_1$ band {result.band[0]:g} to {result.band[1]:g} m/s, "
        f"{result.duration:g} s per drop"
    )
    fig.tight_layout()
    return fig


def height_map_figure(heights, K2, grid, high=(), low=(), thesis_heights=(0.2, 0.5, 1.0)):
    """Map of the sum of standard deviations over dropping height and foot
    stiffness (log colour scale), with the thesis's heights and choices.

    Parameters
    ----------
    heights, K2 : ndarray
        The grid's dropping heights (m, rows) and foot stiffnesses (N/m).
    grid : ndarray
        The measure, shape (heights, K2).
    high, low : sequence of (float, float), optional
        (K2, h) of the thesis's chaotic and repeated-bouncing choices.
    thesis_heights : sequence of float, optional
        Heights drawn as dashed lines.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 4.4))
    floor = max(float(np.min(grid[grid > 0])), 1e-4)
    mesh = ax.pcolormesh(
        K2,
        heights,
        np.maximum(grid, floor),
        norm=LogNorm(vmin=floor, vmax=grid.max()),
        cmap="magma",
        shading="nearest",
    )
    fig.colorbar(mesh, ax=ax, label="sum of standard deviations per grid point [m]")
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


def tradeoff_figure(results):
    """Bounce count and settling time against foot damping, one line per law.

    Parameters
    ----------
    results : mapping of str to mapping
        Contact law to arrays ``C2`` (N s/m), ``bounces``, ``visible`` (bounce
        counts) and ``settling`` (s) of one length.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 5.0), sharex=True)
    for law, r in results.items():
        axes[0].step(r["C2"], r["bounces"], where="mid", label=f"{law}: every lift-off")
        axes[0].step(r["C2"], r["visible"], where="mid", ls=":", label=f"{law}: foot clears 1 mm")
        axes[1].plot(r["C2"], r["settling"], label=law)
    axes[0].set_ylabel("bounces")
    axes[0].set_yscale("symlog", linthresh=10)
    axes[0].legend(fontsize=10)
    axes[1].set_ylabel("time to rest [s]")
    axes[1].set_xlabel("foot damping $C_2$ [N s/m]")
    axes[1].legend(fontsize=10)
    fig.tight_layout()
    return fig
