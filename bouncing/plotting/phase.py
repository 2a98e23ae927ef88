"""Phase planes in the thesis's layout: velocity on the horizontal axis,
displacement on the vertical."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .style import FLIGHT_COLOR, GROUND_COLOR

__all__ = [
    "phase_plane",
    "one_dof_figure",
    "two_dof_figure",
    "equilibrium_circle_figure",
    "body_phase_planes",
    "sections_figure",
]


def _split(values, mask):
    """Copy of ``values`` with NaN where ``mask`` is False, keeping each run's
    neighbouring sample so the coloured segments join up."""
    keep = mask.copy()
    keep[1:] |= mask[:-1]
    return np.where(keep, values, np.nan)


def phase_plane(ax, traj, mass=0, velocity_scale=None, label_modes=True, title=None):
    """Draw the phase plane of one mass of ``traj`` on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    traj : Trajectory
        The run.
    mass : int, optional
        0 for the body (x1 or x), 1 for the foot (x2).
    velocity_scale : float or None, optional
        Divide the velocity by this (e.g. the ground-mode natural frequency in
        rad/s, which turns the ground-mode ellipse into a circle).
    label_modes : bool, optional
        Colour flight and ground mode differently and add a legend.
    title : str, optional
        The panel's title.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    if mass not in range(traj.system.dof):
        raise ValueError(f"mass must be in 0..{traj.system.dof - 1}, got {mass!r}")
    x = traj.x[:, mass]
    v = traj.v[:, mass]
    sub = "" if traj.system.dof == 1 else str(mass + 1)
    if velocity_scale is not None:
        v = v / velocity_scale
        vlabel = f"$v{'_' + sub if sub else ''}/\\omega_n$ [m]"
    else:
        vlabel = f"$v{'_' + sub if sub else ''}$ [m/s]"
    if label_modes:
        ground = traj.contact
        ax.plot(_split(v, ~ground), _split(x, ~ground), color=FLIGHT_COLOR, label="flight mode")
        ax.plot(_split(v, ground), _split(x, ground), color=GROUND_COLOR, label="ground mode")
        ax.legend(loc="lower right", fontsize=10)
    else:
        ax.plot(v, x, color="k")
    ax.set_xlabel(vlabel)
    ax.set_ylabel(f"$x{'_' + sub if sub else ''}$ [m]")
    if title:
        ax.set_title(title)
    return ax


def one_dof_figure(trajectories):
    """Thesis-style figure of two one-DOF runs.

    Panels (a) and (b) in the thesis's axes (top) and with v / omega_n, where
    ground mode is a circle about the static equilibrium (bottom).

    Parameters
    ----------
    trajectories : sequence of Trajectory
        One-DOF runs, one column each.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = len(trajectories)
    fig, axes = plt.subplots(2, n, figsize=(3.4 * n, 6.4), squeeze=False)
    for col, traj in enumerate(trajectories):
        letter = "abcdefgh"[col]
        s = traj.system
        phase_plane(axes[0, col], traj, title=f"({letter}) K = {s.K:g} N/m")
        phase_plane(axes[1, col], traj, velocity_scale=s.omega_n, label_modes=True)
        axes[1, col].set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


def two_dof_figure(traj):
    """Thesis-style figure of a two-DOF run: (a) body and (b) foot phase planes.

    Parameters
    ----------
    traj : Trajectory
        A two-DOF run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, 2, figsize=(6.8, 3.2))
    phase_plane(axes[0], traj, mass=0, title="(a) body phase plane ($M_1$)")
    phase_plane(axes[1], traj, mass=1, title="(b) foot phase plane ($M_2$)")
    fig.tight_layout()
    return fig


def equilibrium_circle_figure(traj):
    """The one-DOF phase plane in Appendix B's axes (x against v / omega_n).

    The ground mode is an arc of a circle about the static equilibrium
    ``-M g / K``; the angle it sweeps below the contact line x = 0 is
    ``pi + 2 arctan(sqrt(M g / (2 K h)))`` (thesis Eq. B.1).

    Parameters
    ----------
    traj : Trajectory
        A one-DOF run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    s = traj.system
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    phase_plane(ax, traj, velocity_scale=s.omega_n)
    delta = s.M * s.g / s.K
    ax.axhline(0.0, color="0.4", lw=0.8, ls="--")
    ax.plot([0.0], [-delta], "k+", ms=10)
    ax.annotate(
        "static equilibrium $-Mg/K$",
        (0.0, -delta),
        xytext=(8, -14),
        textcoords="offset points",
        fontsize=10,
    )
    ax.annotate(
        "ground contact $x = 0$", (0.0, 0.0), xytext=(8, 4), textcoords="offset points", fontsize=10
    )
    ax.set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


def body_phase_planes(runs, titles):
    """Body phase planes of several runs side by side (Appendix A).

    Parameters
    ----------
    runs : sequence of Trajectory
        The runs.
    titles : sequence of str
        One title per run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, len(runs), figsize=(2.3 * len(runs), 2.9), squeeze=False)
    for ax, traj, title in zip(axes[0], runs, titles, strict=True):
        phase_plane(ax, traj, mass=0, title=title)
    fig.tight_layout()
    return fig


def sections_figure(sections, titles):
    """Touchdown Poincare sections (body x1 against v1), one panel per case.

    Parameters
    ----------
    sections : mapping
        Case to the states at its touchdowns (rows x1, x2, v1, v2).
    titles : sequence of str
        One title per case.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = len(sections)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.3 * cols, 2.3 * rows), squeeze=False)
    for ax, pts, title in zip(axes.flat, sections.values(), titles, strict=False):
        ax.plot(pts[:, 2], pts[:, 0], ".", ms=2.5, color="k")
        ax.set_title(title, fontsize=10)
        ax.locator_params(axis="x", nbins=4)
        ax.ticklabel_format(axis="both", style="sci", scilimits=(-3, 4), useOffset=True)
        ax.set_xlabel("$v_1$ at touchdown [m/s]")
        ax.set_ylabel("$x_1$ at touchdown [m]")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig
