"""Phase planes in the thesis's layout: velocity on the horizontal axis,
displacement on the vertical."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .style import FLIGHT_COLOR, GROUND_COLOR, MAX_WIDTH, drawn

__all__ = [
    "phase_plane",
    "one_dof_figure",
    "two_dof_figure",
    "equilibrium_circle_figure",
    "body_phase_planes",
    "modes_legend",
    "sections_figure",
    "separation_figure",
    "energy_error_figure",
]


def _split(values, mask):
    """Copy of ``values`` with NaN where ``mask`` is False, keeping each run's
    neighbouring sample so the coloured segments join up."""
    keep = mask.copy()
    keep[1:] |= mask[:-1]
    return np.where(keep, values, np.nan)


def phase_plane(ax, traj, mass=0, velocity_scale=None, label_modes=True, title=None, legend=True):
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
    legend : bool, optional
        Add the modes' legend to this panel (figures with several panels
        put one legend above them instead, see :func:`modes_legend`).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    if mass not in range(traj.system.dof):
        raise ValueError(f"mass must be in 0..{traj.system.dof - 1}, got {mass!r}")
    x = traj.x[:, mass]
    v = traj.v[:, mass]
    sub = traj.system.coordinates[mass][1:]  # "" for the one-DOF x, "1"/"2" for x1/x2
    if velocity_scale is not None:
        v = v / velocity_scale
        vlabel = f"$v{'_' + sub if sub else ''}/\\omega_n$ [m]"
    else:
        vlabel = f"$v{'_' + sub if sub else ''}$ [m/s]"
    if label_modes:
        ground = traj.contact
        ax.plot(_split(v, ~ground), _split(x, ~ground), color=FLIGHT_COLOR, label="flight mode")
        ax.plot(_split(v, ground), _split(x, ground), color=GROUND_COLOR, label="ground mode")
        if legend:
            ax.legend(loc="best", fontsize=9.5, framealpha=0.85)
    else:
        ax.plot(v, x, color="k")
    ax.set_xlabel(vlabel)
    ax.set_ylabel(f"$x{'_' + sub if sub else ''}$ [m]")
    if title:
        ax.set_title(title)
    return ax


def modes_legend(fig, ax):
    """One legend of the flight and ground modes above all panels of a figure.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    ax : matplotlib.axes.Axes
        A panel drawn by :func:`phase_plane` with ``label_modes=True``.

    Returns
    -------
    float
        The top of the area left for the panels (for ``tight_layout``'s ``rect``).
    """
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", ncols=2, frameon=False,
               bbox_to_anchor=(0.5, 1.0))  # fmt: skip
    return 1.0 - 0.3 / fig.get_figheight()


@drawn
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
    fig, axes = plt.subplots(2, n, figsize=(MAX_WIDTH, 6.4), squeeze=False)
    for col, traj in enumerate(trajectories):
        letter = "abcdefgh"[col]
        s = traj.system
        phase_plane(axes[0, col], traj, title=f"({letter}) K = {s.K:g} N/m", legend=False)
        phase_plane(axes[1, col], traj, velocity_scale=s.omega_n, legend=False)
        axes[1, col].set_aspect("equal", adjustable="datalim")
    fig.tight_layout(rect=(0.0, 0.0, 1.0, modes_legend(fig, axes[0, 0])))
    return fig


@drawn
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
    fig, axes = plt.subplots(1, 2, figsize=(6.8, 3.4))
    phase_plane(axes[0], traj, mass=0, title="(a) body phase plane ($M_1$)", legend=False)
    phase_plane(axes[1], traj, mass=1, title="(b) foot phase plane ($M_2$)", legend=False)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, modes_legend(fig, axes[0])))
    return fig


@drawn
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
    phase_plane(ax, traj, velocity_scale=s.omega_n, legend=False)
    ax.legend(loc="upper left", fontsize=9.5, framealpha=0.85)  # a corner the orbit leaves free
    delta = s.M * s.g / s.K
    ax.axhline(0.0, color="0.4", lw=0.8, ls="--")
    ax.plot([0.0], [-delta], "k+", ms=10)
    # inside the arc, on two short lines: a one-line label beside the point crosses it
    ax.annotate(
        "static equilibrium\n$x = -Mg/K$",
        (0.0, -delta),
        xytext=(8, -6),
        textcoords="offset points",
        va="top",
        fontsize=10,
    )
    ax.annotate(
        "ground contact $x = 0$", (0.0, 0.0), xytext=(8, 4), textcoords="offset points", fontsize=10
    )
    ax.set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


@drawn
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
    # the column's width shared out: wider would be shown shrunk, text and all
    fig, axes = plt.subplots(1, len(runs), figsize=(MAX_WIDTH, 3.1), squeeze=False)
    for ax, traj, title in zip(axes[0], runs, titles, strict=True):
        phase_plane(ax, traj, mass=0, title=title, legend=False)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, modes_legend(fig, axes[0, 0])))
    return fig


@drawn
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
    cols = 2
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.8, 2.6 * rows), squeeze=False)
    for ax, pts, title in zip(axes.flat, sections.values(), titles, strict=False):
        # deviations from the section's mean, in mm and mm/s: the spread of a
        # quasi-periodic section is small, and absolute values would need an
        # offset text that collides with the axis label
        v0, x0 = float(np.mean(pts[:, 2])), float(np.mean(pts[:, 0]))
        ax.plot(1e3 * (pts[:, 2] - v0), 1e3 * (pts[:, 0] - x0), ".", ms=2.5, color="k")
        ax.set_title(f"{title}\nmean $x_1$ = {1e3 * x0:.2f} mm, $v_1$ = {v0:.3f} m/s", fontsize=9.5)
        ax.locator_params(axis="both", nbins=4)
        ax.ticklabel_format(axis="both", useOffset=False, style="plain")
        ax.set_xlabel("$v_1$ − mean [mm/s]")
        ax.set_ylabel("$x_1$ − mean [mm]")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig


@drawn
def separation_figure(pairs, thresholds=(1e-6, 1e-3)):
    """Largest displacement difference between pairs of runs against time.

    Parameters
    ----------
    pairs : sequence of dict
        Per pair: ``pair`` (its name), ``t`` (s) and ``separation`` (m), as
        :func:`bouncing.book.chapters.appendix_a.separation_times` returns them.
    thresholds : sequence of float, optional
        Differences (m) drawn as dotted lines.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 3.8))
    # wide light lines under narrow dark ones: pairs that coincide stay visible
    widths, styles = (3.2, 1.4, 1.0), ("-", "--", "-")
    for i, row in enumerate(pairs):
        ax.semilogy(row["t"], np.maximum(row["separation"], 1e-18), lw=widths[i % 3],
                    ls=styles[i % 3], alpha=0.55 if i == 0 else 1.0, label=row["pair"])  # fmt: skip
    for thr in thresholds:
        ax.axhline(thr, color="0.5", ls=":", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("largest displacement\ndifference [m]")
    ax.legend(fontsize=10)
    fig.tight_layout()
    return fig


@drawn
def energy_error_figure(runs):
    """Relative energy error of undamped runs against time, one line per time step.

    Parameters
    ----------
    runs : mapping of float to Trajectory
        Time step (s) to an undamped run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(6.8, 3.8))
    for dt, traj in runs.items():
        e = traj.energy()
        ax.semilogy(traj.t, np.maximum(np.abs(e - e[0]) / e[0], 1e-17), label=f"dt = {dt:g} s")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|E - E(0)| / E(0)")
    ax.legend(fontsize=9.5, ncols=2)
    fig.tight_layout()
    return fig
