"""Schematics of the thesis's systems, drawn in code (thesis Figures 2.1, 2.5
and 3.1): masses, springs, the foot damper and the ground."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, Rectangle

from .style import drawn

__all__ = ["one_dof_schematic", "two_dof_schematic", "systems_figure"]

_MASS = "#dce6f2"
_EDGE = "#1f3b5c"


def _spring(ax, x, y0, y1, label=None, coils=6, width=0.16):
    """A zigzag spring from (x, y0) up to (x, y1)."""
    n = 2 * coils
    lead = 0.12 * (y1 - y0)
    ys = np.linspace(y0 + lead, y1 - lead, n + 1)
    xs = x + width / 2 * np.array([0] + [(-1) ** k for k in range(1, n)] + [0])
    ax.plot([x, x], [y0, y0 + lead], color="k", lw=1.4)
    ax.plot(xs, ys, color="k", lw=1.4)
    ax.plot([x, x], [y1 - lead, y1], color="k", lw=1.4)
    if label:
        ax.text(x + width / 2 + 0.06, 0.5 * (y0 + y1), label, va="center", fontsize=13)


def _damper(ax, x, y0, y1, label=None, width=0.14):
    """A dashpot from (x, y0) up to (x, y1)."""
    mid = 0.5 * (y0 + y1)
    ax.plot([x, x], [y0, mid - 0.05], color="k", lw=1.4)
    ax.plot([x - width / 2, x - width / 2, x + width / 2, x + width / 2],
            [mid + 0.09, mid - 0.09, mid - 0.09, mid + 0.09], color="k", lw=1.4)  # fmt: skip
    ax.plot([x - width / 3, x + width / 3], [mid - 0.05, mid - 0.05], color="k", lw=2.2)
    ax.plot([x, x], [mid - 0.05, y1], color="k", lw=1.4)
    if label:
        ax.text(x + width / 2 + 0.06, mid, label, va="center", fontsize=13)


def _mass(ax, x, y, w, h, label):
    ax.add_patch(Rectangle((x - w / 2, y), w, h, facecolor=_MASS, edgecolor=_EDGE, lw=1.6))
    ax.text(x, y + h / 2, label, ha="center", va="center", fontsize=14)


def _ground(ax, x0, x1, y):
    ax.plot([x0, x1], [y, y], color="k", lw=1.6)
    for xi in np.arange(x0, x1, 0.08):
        ax.plot([xi, xi - 0.06], [y, y - 0.07], color="k", lw=0.8)


def _arrow(ax, x, y, text):
    """A displacement coordinate: arrow up from its reference line."""
    ax.add_patch(FancyArrowPatch((x, y), (x, y + 0.28), arrowstyle="-|>", mutation_scale=12))
    ax.text(x + 0.04, y + 0.3, text, fontsize=12, va="bottom")


def _frame(ax, xlim, ylim, title):
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.set_title(title, fontsize=12)


def one_dof_schematic(ax, title="one-DOF system (thesis Fig. 2.1)"):
    """The one-DOF bouncing system: a mass M on a contact spring K over the ground.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    title : str, optional
        The panel's title.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    _ground(ax, -0.5, 0.5, 0.0)
    ax.text(0.0, -0.2, "ground (touching while $x \\leq 0$)", ha="center", fontsize=10)
    _spring(ax, 0.0, 0.12, 0.75, "$K$")
    _mass(ax, 0.0, 0.75, 0.5, 0.35, "$M$")
    _arrow(ax, -0.4, 0.92, "$x$")
    _frame(ax, (-0.7, 0.8), (-0.3, 1.5), title)
    return ax


def two_dof_schematic(ax, damper=True, title="two-DOF system (thesis Fig. 2.5)"):
    """The two-DOF system: body M1 on the leg spring K1, foot M2 on the foot spring K2.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    damper : bool, optional
        Draw the foot damper C2 beside K2 (thesis Section 4.3).
    title : str, optional
        The panel's title.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    _ground(ax, -0.55, 0.55, 0.0)
    ax.text(0.0, -0.2, "ground (touching while $x_2 \\leq 0$)", ha="center", fontsize=10)
    if damper:
        _spring(ax, -0.12, 0.12, 0.62, "")
        ax.text(-0.42, 0.37, "$K_2$", va="center", fontsize=13)
        _damper(ax, 0.14, 0.12, 0.62, "$C_2$")
    else:
        _spring(ax, 0.0, 0.12, 0.62, "$K_2$")
    _mass(ax, 0.0, 0.62, 0.45, 0.22, "$M_2$")
    _spring(ax, 0.0, 0.84, 1.44, "$K_1$")
    _mass(ax, 0.0, 1.44, 0.6, 0.38, "$M_1$")
    _arrow(ax, -0.5, 0.7, "$x_2$")
    _arrow(ax, -0.5, 1.58, "$x_1$")
    _frame(ax, (-0.8, 0.8), (-0.3, 2.1), title)
    return ax


@drawn
def systems_figure():
    """The thesis's three linear subsystems (thesis Figure 3.1).

    System a: the two-DOF system in ground mode; system b: the free two-DOF
    system in flight; system c: the rigid body M1 + M2 on the foot spring.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, 3, figsize=(6.8, 3.4))
    ax = axes[0]
    _ground(ax, -0.55, 0.55, 0.0)
    _spring(ax, 0.0, 0.0, 0.62, "$K_2$")
    _mass(ax, 0.0, 0.62, 0.45, 0.22, "$M_2$")
    _spring(ax, 0.0, 0.84, 1.44, "$K_1$")
    _mass(ax, 0.0, 1.44, 0.6, 0.38, "$M_1$")
    _frame(ax, (-0.8, 0.8), (-0.3, 2.1), "(a) system a:\nground mode")
    ax = axes[1]
    _mass(ax, 0.0, 0.62, 0.45, 0.22, "$M_2$")
    _spring(ax, 0.0, 0.84, 1.44, "$K_1$")
    _mass(ax, 0.0, 1.44, 0.6, 0.38, "$M_1$")
    ax.text(0.0, 0.2, "no ground contact", ha="center", fontsize=10)
    _frame(ax, (-0.8, 0.8), (-0.3, 2.1), "(b) system b:\nflight mode")
    ax = axes[2]
    _ground(ax, -0.55, 0.55, 0.0)
    _spring(ax, 0.0, 0.0, 0.9, "$K_2$")
    _mass(ax, 0.0, 0.9, 0.65, 0.5, "$M_1 + M_2$")
    _frame(ax, (-0.8, 0.8), (-0.3, 2.1), "(c) system c:\nrigid body on $K_2$")
    fig.tight_layout()
    return fig
