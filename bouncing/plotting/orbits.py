"""Figures of the periodic orbits: orbit diagrams over foot stiffness with the
continued period-1 branch, every branch found with its bifurcations, and the
(K2, h) chart of the elliptic period-1 orbits over the Lyapunov map."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from .style import LABEL_COLORS, drawn

__all__ = ["orbit_diagram_figure", "bifurcation_figure", "section_portrait_figure",
           "cut_island_figure", "stability_chart_figure"]  # fmt: skip


@drawn
def orbit_diagram_figure(diagram, labels, branch, chaotic=(), repeated=()):
    """Body displacement at every touchdown against foot stiffness, coloured by
    the Lyapunov label, with the period-1 branch over it.

    Parameters
    ----------
    diagram : OrbitDiagram
        :func:`bouncing.orbits.diagram.orbit_diagram`.
    labels : sequence of str
        The Lyapunov label of each K2 ("chaotic", "regular", "undecided").
    branch : Branch
        :func:`bouncing.orbits.diagram.continue_branch`.
    chaotic, repeated : sequence of float, optional
        The thesis's chaotic and repeated-bouncing choices at this height (N/m),
        marked above the plot.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 5.4))
    labels = np.asarray(labels)
    n = diagram.x1.shape[1]
    for lab, color in LABEL_COLORS.items():
        sel = labels == lab
        if sel.any():
            k = np.repeat(diagram.K2[sel], n)
            ax.plot(k, diagram.x1[sel].ravel(), ",", color=color, alpha=0.5, rasterized=True)
            ax.plot([], [], "s", color=color, label=f"drop: {lab}")
    stab = np.asarray(branch.stability)
    for kind, style in (("elliptic", "-"), ("hyperbolic", "--"), ("flip", ":")):
        y = np.where(stab == kind, branch.x1, np.nan)
        ax.plot(branch.K2, y, style, color="k", lw=1.6, label=f"period-1 orbit: {kind}")
    for at, _, _ in branch.changes:
        ax.axvline(at, color="k", lw=0.6, ls="-.")
    if branch.grazes:
        g = np.asarray(branch.grazes)
        y = np.interp(g, branch.K2, branch.x1)
        ax.plot(g, y, "x", color="m", ms=6, mew=1.5, label="orbit grazes", ls="none")
    top = ax.get_ylim()[1]
    for ks, marker, color, text in ((chaotic, "v", "#d62728", "thesis: chaotic"),
                                    (repeated, "o", "#2ca02c", "thesis: repeated")):  # fmt: skip
        if len(ks):
            ax.plot(ks, [top] * len(ks), marker, color=color, mec="k", ms=7, clip_on=False,
                    ls="none", label=text)  # fmt: skip
    ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    ax.set_ylabel("$x_1$ at touchdown [m]")
    ax.set_xlim(diagram.K2[0], diagram.K2[-1])
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", ncols=3, frameon=False,
               fontsize=9, markerscale=1.0)  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.8))
    return fig


#: How each stability is drawn on the bifurcation diagram.
_STABILITY_STYLE = {"elliptic": ("-", "#1f4e99"), "hyperbolic": ("--", "#c44e52"),
                    "flip": (":", "#c44e52")}  # fmt: skip
#: Colours of the longer periods' branches: (stable, unstable).
_PERIOD_COLOURS = {2: ("#2ca02c", "#8c564b"), 3: ("#17becf", "#bcbd22"),
                   4: ("#6a3d9a", "#b15928")}  # fmt: skip
#: Markers of the branches' bifurcations and ends.
_MARKS = {"flip": ("v", "#ff7f0e", "flip (trace -2)"), "fold": ("s", "#9467bd", "fold"),
          "tangent": ("D", "#9467bd", "trace +2"),
          "grazing in flight": ("x", "#e377c2", "ends: grazes in flight"),
          "grazing in stance": ("+", "#e377c2", "ends: grazes in stance")}  # fmt: skip


@drawn
def bifurcation_figure(diagram, branches, title=None):
    """Every periodic branch found at one height, over the orbit diagram of the drops.

    Parameters
    ----------
    diagram : OrbitDiagram
        :func:`bouncing.orbits.diagram.orbit_diagram` at the height.
    branches : sequence of OrbitBranch
        :func:`bouncing.orbits.branches.branches` at the same height (any period).
    title : str, optional
        The axes' title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 5.4))
    n = diagram.x1.shape[1]
    ax.plot(np.repeat(diagram.K2, n), diagram.x1.ravel(), ",", color="0.6", alpha=0.5,
            rasterized=True)  # fmt: skip
    ax.plot([], [], "s", color="0.6", label="drops: touchdowns")
    shown = set()
    for b in branches:
        stab = np.asarray(b.stability)
        width = 1.8 if b.period == 1 else 1.0
        for kind, (ls, color) in _STABILITY_STYLE.items():
            y = np.where(stab == kind, b.states[:, 0], np.nan)
            label = f"period {b.period}: {'stable' if kind == 'elliptic' else 'unstable'}"
            if b.period > 1:
                stable, unstable = _PERIOD_COLOURS.get(b.period, ("0.2", "0.45"))
                color = stable if kind == "elliptic" else unstable
            ax.plot(b.K2, y, ls, color=color, lw=width,
                    label=None if label in shown else label)  # fmt: skip
            shown.add(label)
        marks = [(x.K2, x.kind) for x in b.bifurcations]
        marks += [(e.K2, e.kind) for e in b.ends if e.kind.startswith("grazing")]
        for k2, kind in marks:
            marker, color, text = _MARKS[kind]
            i = int(np.argmin(np.abs(b.K2 - k2)))
            ax.plot(k2, b.states[i, 0], marker, color=color, ms=7, mew=1.6, ls="none",
                    label=None if text in shown else text)  # fmt: skip
            shown.add(text)
    ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    ax.set_ylabel("$x_1$ at touchdown [m]")
    ax.set_xlim(diagram.K2[0], diagram.K2[-1])
    if title:
        ax.set_title(title)
    # the legend in reading order: the drops, each period's lines, then the marks
    pairs = sorted(zip(*ax.get_legend_handles_labels(), strict=True), key=_legend_rank)
    fig.legend(*zip(*pairs, strict=True), loc="upper center", ncols=4, frameon=False,
               fontsize=9)  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.8))
    return fig


def _legend_rank(pair) -> tuple:
    """Sort key of a (handle, label) of :func:`bifurcation_figure`'s legend."""
    label = pair[1]
    if label.startswith("period "):
        period, stability = label.removeprefix("period ").split(": ")
        return (1, int(period), stability != "stable")
    return (0,) if label.startswith("drops") else (2, label)


@drawn
def section_portrait_figure(cases):
    """Drops over the touchdown map's phase portrait at their spring, one panel each.

    Parameters
    ----------
    cases : sequence of dict
        Each with ``h`` (m), ``K2`` (N/m), ``label`` (the drop's exponent's),
        ``period`` (of the elliptic orbit it circles, 0 for none), ``drop`` (its
        touchdowns' (x1, v1), shape (n, 2)) and ``portrait`` (the map's orbits,
        :func:`bouncing.orbits.search.section_portrait`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    rows = (len(cases) + 2) // 2  # two panels a row, and a place for the legend
    fig, axes = plt.subplots(rows, 2, figsize=(6.8, 3.2 * rows), squeeze=False)
    for ax, case in zip(axes.flat, cases, strict=False):
        grey = np.concatenate(case["portrait"])
        ax.plot(grey[:, 0], grey[:, 1], ",", color="0.45", rasterized=True)
        ax.plot(case["drop"][:, 0], case["drop"][:, 1], ".", color="#1f4e99", ms=2.5)
        circled = f"circles period {case['period']}" if case["period"] else "circles none found"
        ax.set_title(f"h = {case['h']:g} m, $K_2$ = {case['K2']:g} N/m\n{case['label']} "
                     f"exponent, {circled}", fontsize=9)  # fmt: skip
        ax.set_xlabel("$x_1$ at touchdown [m]")
        ax.set_ylabel("$\\dot x_1$ at touchdown [m/s]")
    for ax in axes.flat[len(cases) :]:
        ax.axis("off")
    handles = [plt.Line2D([], [], ls="none", marker="s", color="0.45", ms=5),
               plt.Line2D([], [], ls="none", marker="o", color="#1f4e99", ms=4)]  # fmt: skip
    axes.flat[-1].legend(handles, ["the touchdown map from a\n12 x 12 grid of touchdowns",
                                   "the drop from rest"], loc="center", frameon=False,
                         fontsize=9)  # fmt: skip
    fig.tight_layout()
    return fig


@drawn
def cut_island_figure(case):
    """A drop round a cut island over the touchdown map's phase portrait: its returns
    to the island round the orbit's point, and its touchdowns elsewhere between them.

    Parameters
    ----------
    case : dict
        With ``h`` (m), ``K2`` (N/m), ``period`` (of the orbit), ``centre`` (the
        orbit's (x1, v1)), ``drop`` (the drop's touchdowns' (x1, v1), shape (n, 2)),
        ``island`` (bool per touchdown: in the island) and ``portrait``
        (:func:`bouncing.orbits.search.section_portrait`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 3.6))
    grey = np.concatenate(case["portrait"])
    ax.plot(grey[:, 0], grey[:, 1], ",", color="0.45", rasterized=True)
    drop, isl = np.asarray(case["drop"]), np.asarray(case["island"], dtype=bool)
    ax.plot(drop[isl, 0], drop[isl, 1], ".", color="#1f4e99", ms=3,
            label=f"its returns to the island ({int(isl.sum())})")  # fmt: skip
    ax.plot(drop[~isl, 0], drop[~isl, 1], ".", color="#d95f02", ms=3,
            label=f"its touchdowns between them ({int((~isl).sum())})")  # fmt: skip
    ax.plot(*case["centre"], "x", color="black", ms=8, mew=2,
            label=f"the elliptic period-{case['period']} orbit")  # fmt: skip
    ax.plot([], [], "s", color="0.45", ms=5, label="the touchdown map from a\n12 x 12 grid")
    ax.set_title(f"h = {case['h']:g} m, $K_2$ = {case['K2']:g} N/m: the drop from rest",
                 fontsize=9)  # fmt: skip
    ax.set_xlabel("$x_1$ at touchdown [m]")
    ax.set_ylabel("$\\dot x_1$ at touchdown [m/s]")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), frameon=False, fontsize=9)
    fig.tight_layout()
    return fig


@drawn
def stability_chart_figure(chart, lyapunov, marks=(), curves=(), sampled=(), grazes=()):
    """Where the drop circles an elliptic period-1 orbit over (K2, h), and where
    one exists, drawn over the drops' Lyapunov labels with the branches' located
    bifurcations and ends and the flip and fold curves through them.

    Parameters
    ----------
    chart : xarray.Dataset
        An "elliptic" map over h and K2 (:mod:`bouncing.maps`).
    lyapunov : xarray.Dataset
        A "lyapunov" map over h and K2 (its labels are the background).
    marks : sequence of (float, float, str), optional
        (K2, h, kind) of located points (the kinds of :func:`bifurcation_figure`).
    curves : sequence of BifurcationCurve, optional
        Flip and fold curves (:func:`bouncing.orbits.curves.bifurcation_curve`);
        those of period 2 are drawn thinner.
    sampled : sequence of (float, float, str), optional
        (K2, h, kind) of points located at many heights (small markers): the
        grazing ends, traced along h.
    grazes : sequence of GrazingCurve, optional
        Grazing ends followed over h (:func:`bouncing.orbits.grazes.grazing_curve`),
        drawn in the colour of the grazes' markers.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 5.6))
    names = list(LABEL_COLORS)
    stored = lyapunov.label.attrs["flag_meanings"].split()
    codes = np.array([names.index(stored[c]) for c in range(len(stored))])[lyapunov.label.values]
    ax.pcolormesh(lyapunov.K2.values, lyapunov.h.values, codes, shading="nearest",
                  cmap=ListedColormap([LABEL_COLORS[n] for n in names]), vmin=-0.5,
                  vmax=2.5, alpha=0.45, rasterized=True)  # fmt: skip
    for n in names:
        ax.plot([], [], "s", color=LABEL_COLORS[n], alpha=0.45, label=f"drop's exponent: {n}")
    k2, h = chart.K2.values, chart.h.values
    circled = (chart.circled.values == 1).astype(float)
    exists = (chart.elliptic.values > 0).astype(float)
    if circled.any():
        ax.contourf(k2, h, circled, levels=[0.5, 1.5], colors="none", hatches=["////"])
        ax.contour(k2, h, circled, levels=[0.5], colors="k", linewidths=1.4)
    ax.plot([], [], "-", color="k", label="the drop circles an elliptic orbit (hatched)")
    if (exists < 1).any():
        ax.contourf(k2, h, exists, levels=[-0.5, 0.5], colors="0.3", alpha=0.5)
        ax.plot([], [], "s", color="0.3", alpha=0.5, label="no elliptic period-1 orbit found")
    shown = set()
    for c in curves:
        color = _MARKS[c.kind][1]
        text = f"{c.kind} curve (period {c.period})"
        ax.plot(c.K2, c.h, "-" if c.kind == "flip" else "--", color=color,
                lw=1.6 if c.period == 1 else 0.8,
                label=None if text in shown else text)  # fmt: skip
        shown.add(text)
    for c in grazes:
        text = f"grazing curve, {c.kind.removeprefix('grazing ')}"
        ax.plot(c.K2, c.h, "-." if c.kind == "grazing in flight" else ":",
                color=_MARKS[c.kind][1], lw=1.3 if c.period == 1 else 0.8,
                label=None if text in shown else text)  # fmt: skip
        shown.add(text)
    for k, hh, kind in sampled:
        marker, color, text = _MARKS[kind]
        ax.plot(k, hh, marker, color=color, ms=3.5, mew=0.9, ls="none")
    for k, hh, kind in marks:
        marker, color, text = _MARKS[kind]
        ax.plot(k, hh, marker, color=color, mec="k" if marker in "vsD" else color, ms=7,
                mew=1.4, ls="none", label=None if text in shown else text)  # fmt: skip
        shown.add(text)
    ax.set_xlim(float(k2.min()), float(k2.max()))
    ax.set_ylim(min(float(h.min()), float(lyapunov.h.min())), float(h.max()))
    ax.set_xlabel("foot stiffness $K_2$ [N/m]")
    ax.set_ylabel("dropping height h [m]")
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", ncols=2, frameon=False,
               fontsize=9)  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.76))
    return fig
