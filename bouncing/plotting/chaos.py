"""Figures of the Lyapunov exponents: maps, convergence, sweeps."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from .style import LABEL_COLORS

__all__ = ["exponent_map_figure", "convergence_figure", "sweep_exponent_figure"]


def _case_marks(ax, cases):
    """Mark thesis cases: triangles chaotic, circles repeated bouncing."""
    for word, marker in (("chaotic", "v"), ("repeated bouncing", "o")):
        pts = [(c["K2"], c["h"]) for c in cases if c["thesis"] == word]
        if pts:
            k, h = zip(*pts, strict=True)
            ax.plot(k, h, marker, color="w", mec="k", ms=6, ls="none", label=f"thesis: {word}")


def exponent_map_figure(heights, K2, exponent, labels, cases=()):
    """(a) Largest Lyapunov exponent over foot stiffness and dropping height;
    (b) its label (chaotic / regular / undecided); thesis cases marked."""
    fig, axes = plt.subplots(2, 1, figsize=(9.0, 8.0), sharex=True)
    mesh = axes[0].pcolormesh(
        K2, heights, exponent, cmap="viridis", vmin=0.0, vmax=float(np.max(exponent)),
        shading="nearest",
    )  # fmt: skip
    fig.colorbar(mesh, ax=axes[0], label="largest Lyapunov exponent [1/s]")
    names = list(LABEL_COLORS)
    codes = np.vectorize(names.index)(labels)
    cmap = ListedColormap([LABEL_COLORS[n] for n in names])
    mesh = axes[1].pcolormesh(K2, heights, codes, cmap=cmap, vmin=-0.5, vmax=2.5, shading="nearest")
    bar = fig.colorbar(mesh, ax=axes[1], ticks=[0, 1, 2])
    bar.ax.set_yticklabels(names)
    for ax, title in zip(axes, ("(a) exponent over T", "(b) label"), strict=True):
        _case_marks(ax, cases)
        ax.set_ylabel("dropping height h [m]")
        ax.set_title(title, fontsize=10, loc="left")
    axes[0].legend(fontsize=8, loc="lower right")
    axes[1].set_xlabel("foot stiffness $K_2$ [N/m]")
    fig.tight_layout()
    return fig


def convergence_figure(exponent, exponent_half, duration, chaotic_above, regular_below):
    """Exponent over T/2 against exponent over T for every map point, with
    the label thresholds and the ln(t)/t size of a zero exponent."""
    fig, ax = plt.subplots(figsize=(6.0, 5.0))
    ax.loglog(exponent.ravel(), exponent_half.ravel(), ".", ms=2, color="k", alpha=0.4)
    lo = max(float(np.min(exponent[exponent > 0])), 1e-4)
    hi = float(np.max(exponent_half)) * 1.2
    ax.plot([lo, hi], [lo, hi], color="#d62728", lw=0.8, label="equal (converged)")
    ax.axvline(chaotic_above, color="#d62728", ls="--", lw=0.8, label="chaotic above")
    ax.axvline(regular_below, color="#1f77b4", ls="--", lw=0.8, label="regular below")
    ax.axvline(np.log(duration) / duration, color="#2ca02c", ls=":", lw=1.0,
               label="ln(T)/T")  # fmt: skip
    ax.axhline(np.log(duration / 2) / (duration / 2), color="#2ca02c", ls=":", lw=1.0)
    ax.set_xlabel(f"exponent over T = {duration:g} s [1/s]")
    ax.set_ylabel(f"exponent over T/2 = {duration / 2:g} s [1/s]")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    return fig


def sweep_exponent_figure(sweeps, chaotic_above, regular_below):
    """Per sweep of Figures 3.2-3.4: the exact-flow and RK4 exponents against
    foot stiffness, and the sum of standard deviations coloured by the
    exact-flow label."""
    fig, axes = plt.subplots(len(sweeps), 2, figsize=(11.0, 3.0 * len(sweeps)), squeeze=False)
    for row, sw in zip(axes, sweeps, strict=True):
        ax = row[0]
        ax.semilogy(sw["K2"], sw["rk4"], color="#ff7f0e", lw=0.6, label="RK4 1 ms")
        ax.semilogy(sw["K2"], sw["exact"], color="k", lw=0.6, label="exact flow")
        ax.axhline(chaotic_above, color="#d62728", ls="--", lw=0.8)
        ax.axhline(regular_below, color="#1f77b4", ls="--", lw=0.8)
        ax.set_ylabel("exponent [1/s]")
        ax.set_title(f"Figure {sw['figure']} sweep, h = {sw['h']} m", fontsize=10, loc="left")
        ax.legend(fontsize=8, loc="lower right")
        ax = row[1]
        values = sw["criteria"]["sum of standard deviations"]
        for name, color in LABEL_COLORS.items():
            keep = sw["exact_label"] == name
            ax.plot(sw["K2"][keep], values[keep], ".", ms=2.5, color=color, label=name)
        ax.set_ylabel("sum of std. dev. [m]")
        ax.legend(fontsize=8, loc="upper left", markerscale=3)
    for ax in axes[-1]:
        ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    fig.tight_layout()
    return fig
