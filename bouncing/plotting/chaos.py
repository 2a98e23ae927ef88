"""Figures of the Lyapunov exponents: maps, convergence, sweeps. The map and its
convergence are drawn from a map's xarray Dataset (:mod:`bouncing.maps`, quantity
"lyapunov"); the sweeps from :class:`~bouncing.lyapunov.result.LyapunovResult`
objects and a :class:`~bouncing.sweep.SweepResult`."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from ..lyapunov import CHAOTIC_ABOVE, REGULAR_BELOW
from .style import LABEL_COLORS, drawn

__all__ = ["exponent_map_figure", "convergence_figure", "sweep_exponent_figure"]


def _case_marks(ax, chaotic, repeated):
    """Mark thesis cases: triangles chaotic, circles repeated bouncing."""
    for word, pts, marker in (("chaotic", chaotic, "v"), ("repeated bouncing", repeated, "o")):
        if len(pts):
            k, h = zip(*pts, strict=True)
            ax.plot(k, h, marker, color="w", mec="k", ms=6, ls="none", label=f"thesis: {word}")


@drawn
def exponent_map_figure(ds, chaotic=(), repeated=()):
    """(a) Largest Lyapunov exponent over foot stiffness and dropping height;
    (b) its label (chaotic / regular / undecided); thesis cases marked.

    Parameters
    ----------
    ds : xarray.Dataset
        A "lyapunov" map over h and K2 (:func:`bouncing.maps.engine.compute_map`).
    chaotic, repeated : sequence of (float, float), optional
        (K2, h) of the cases the thesis calls chaotic and repeated bouncing.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 7.2), sharex=True)
    ds.exponent.plot.pcolormesh(
        ax=axes[0], x="K2", y="h", cmap="viridis", vmin=0.0, vmax=float(ds.exponent.max()),
        cbar_kwargs={"label": "largest Lyapunov exponent [1/s]"},
    )  # fmt: skip
    # the stored codes follow the label meanings; recolour them in LABEL_COLORS order
    names = list(LABEL_COLORS)
    stored = ds.label.attrs["flag_meanings"].split()
    codes = ds.label.copy(data=np.array([names.index(stored[c]) for c in range(len(stored))])[
        ds.label.values])  # fmt: skip
    cmap = ListedColormap([LABEL_COLORS[n] for n in names])
    mesh = codes.plot.pcolormesh(ax=axes[1], x="K2", y="h", cmap=cmap, vmin=-0.5, vmax=2.5,
                                 add_colorbar=False)  # fmt: skip
    bar = fig.colorbar(mesh, ax=axes[1], ticks=[0, 1, 2])
    bar.ax.set_yticklabels(names)
    for ax, title in zip(axes, ("(a) exponent over T", "(b) label"), strict=True):
        _case_marks(ax, chaotic, repeated)
        ax.set_ylabel("dropping height h [m]")
        ax.set_title("")  # xarray's title names the fixed parameters; the caption does
        ax.set_title(title, fontsize=10, loc="left")
    axes[0].set_xlabel("")
    axes[1].set_xlabel("foot stiffness $K_2$ [N/m]")
    if len(chaotic) or len(repeated):
        # above the maps: inside, the legend would hide part of them
        fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncols=2,
                   frameon=False, bbox_to_anchor=(0.5, 1.0))  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.96 if (len(chaotic) or len(repeated)) else 1.0))
    return fig


@drawn
def convergence_figure(ds):
    """Exponent over T/2 against exponent over T for every drop of a map,
    with the label thresholds and the ln(t)/t size of a zero exponent.

    Parameters
    ----------
    ds : xarray.Dataset
        A "lyapunov" map (:func:`bouncing.maps.engine.compute_map`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    exponent, exponent_half = ds.exponent.values.ravel(), ds.exponent_half.values.ravel()
    duration = float(ds.attrs["duration_s"])
    fig, ax = plt.subplots(figsize=(6.8, 5.2))
    ax.loglog(exponent, exponent_half, ".", ms=2, color="k", alpha=0.4)
    lo = max(float(np.min(exponent[exponent > 0])), 1e-4)
    hi = float(np.max(exponent_half)) * 1.2
    ax.plot([lo, hi], [lo, hi], color="#d62728", lw=0.8, label="equal (converged)")
    ax.axvline(CHAOTIC_ABOVE, color="#d62728", ls="--", lw=0.8, label="chaotic above")
    ax.axvline(REGULAR_BELOW, color="#1f77b4", ls="--", lw=0.8, label="regular below")
    ax.axvline(np.log(duration) / duration, color="#2ca02c", ls=":", lw=1.0,
               label="ln(T)/T")  # fmt: skip
    ax.axhline(np.log(duration / 2) / (duration / 2), color="#2ca02c", ls=":", lw=1.0)
    ax.set_xlabel(f"exponent over T = {duration:g} s [1/s]")
    ax.set_ylabel(f"exponent over T/2 = {duration / 2:g} s [1/s]")
    # below the axes: inside, the legend would sit on the points
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncols=4, frameon=False,
               fontsize=9.5)  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.07, 1.0, 1.0))
    return fig


@drawn
def sweep_exponent_figure(exact, rk4, measures, titles):
    """Per sweep: the exact-flow and RK4 exponents against foot stiffness, and
    the sum of standard deviations coloured by the exact-flow label.

    Parameters
    ----------
    exact, rk4 : sequence of LyapunovResult
        Per sweep, the exponents over its K2 values on the exact flow and
        with RK4.
    measures : sequence of SweepResult
        Per sweep, the phase-plane measures over the same K2 values.
    titles : sequence of str
        Per sweep, the title of its row.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = len(exact)
    fig, axes = plt.subplots(n, 2, figsize=(6.8, 2.6 * n), squeeze=False)
    for row, ex, rk, ms, title in zip(axes, exact, rk4, measures, titles, strict=True):
        ax = row[0]
        ax.semilogy(rk.K2, rk.exponent, color="#ff7f0e", lw=0.6, label="RK4 1 ms")
        ax.semilogy(ex.K2, ex.exponent, color="k", lw=0.6, label="exact flow")
        ax.axhline(CHAOTIC_ABOVE, color="#d62728", ls="--", lw=0.8)
        ax.axhline(REGULAR_BELOW, color="#1f77b4", ls="--", lw=0.8)
        ax.set_ylabel("exponent [1/s]")
        ax.set_title(title, fontsize=10, loc="left")
        ax = row[1]
        labels = ex.label
        for name, color in LABEL_COLORS.items():
            keep = labels == name
            ax.plot(ms.K2[keep], ms.sum_std[keep], ".", ms=2.5, color=color, label=name)
        ax.set_ylabel("sum of std. dev. [m]")
    for ax in axes[-1]:
        ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    # one legend above both columns: inside the panels it would sit on the curves
    handles = [h for ax in axes[0] for h in ax.get_legend_handles_labels()[0]]
    names = [n for ax in axes[0] for n in ax.get_legend_handles_labels()[1]]
    fig.legend(handles, names, loc="upper center", ncols=5, frameon=False, fontsize=9.5,
               markerscale=3)  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 1.0 - 0.35 / fig.get_figheight()))
    return fig
