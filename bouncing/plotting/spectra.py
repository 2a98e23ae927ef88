"""Figures of the separated modes: records, spectra, period diagrams, and
convergence plots."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullFormatter

from ..spectrum import period_diagram, separate
from .style import FLIGHT_COLOR, GROUND_COLOR, drawn

__all__ = [
    "waveform_figure",
    "spectra_figure",
    "period_diagram_figure",
    "loglog_convergence",
    "convergence_lines_figure",
]


@drawn
def waveform_figure(traj, setting, seconds=10.24):
    """The separated flight-mode and ground-mode records against record time.

    Each mode's samples are joined end to end (thesis Figures 3.5, 3.11, ...).

    Parameters
    ----------
    traj : Trajectory
        The run.
    setting : SpectrumSetting
        Gives the signal and the sampling interval.
    seconds : float, optional
        Length of record shown.

    Returns
    -------
    matplotlib.figure.Figure
    """
    every = int(round(setting.sample_dt / traj.dt))
    sig = setting.signal_for(traj.system)
    fig, axes = plt.subplots(2, 1, figsize=(6.8, 3.8), sharex=True)
    for ax, mode, color in ((axes[0], "flight", FLIGHT_COLOR), (axes[1], "ground", GROUND_COLOR)):
        rec = separate(traj, mode, sig, every=every)
        n = min(rec.size, int(round(seconds / setting.sample_dt)))
        ax.plot(np.arange(n) * setting.sample_dt, rec[:n], color=color)
        ax.set_ylabel(f"{mode} {sig} [m]")
    axes[1].set_xlabel("time in the joined record [s]")
    fig.tight_layout()
    return fig


@drawn
def spectra_figure(spectra, thesis=None, fmax=15.0, title=None):
    """Amplitude spectra of several modes, with the thesis's peaks beside this book's.

    Parameters
    ----------
    spectra : mapping of str to ModeSpectrum
        Mode name ("flight", "ground" or "total") to its spectrum, e.g. from
        :func:`bouncing.book.dominant.table_spectra`.
    thesis : mapping of str to sequence of float, optional
        Mode name to the frequencies (Hz) the thesis lists: drawn as open
        triangles above the spectrum, this book's nearest peaks as dots.
    fmax : float, optional
        Highest frequency shown in Hz.
    title : str, optional
        Title of the top panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    colors = {"flight": FLIGHT_COLOR, "ground": GROUND_COLOR, "total": "k"}
    n = len(spectra)
    fig, axes = plt.subplots(n, 1, figsize=(6.8, 1.9 * n + 0.5), squeeze=False, sharex=True)
    for ax, (mode, s) in zip(axes[:, 0], spectra.items(), strict=True):
        keep = s.freqs <= fmax
        ax.plot(s.freqs[keep], s.amplitude[keep], color=colors[mode], lw=0.9)
        top = float(np.max(s.amplitude[keep]))
        ax.set_ylim(0.0, 1.25 * top)
        ax.axvline(s.most, color="0.4", ls=":", lw=0.9)
        ax.annotate(f"{s.most:.4f} Hz", (s.most, 0.8 * top), xytext=(5, 0),
                    textcoords="offset points", fontsize=9.5)  # fmt: skip
        if thesis and mode in thesis:
            listed = np.asarray(thesis[mode], dtype=float)
            ax.plot(listed, np.full(listed.size, 1.13 * top), "v", mfc="none", mec="#ff7f0e",
                    ms=6, ls="none", label="frequencies the thesis lists")  # fmt: skip
            idx = [int(np.argmin(np.abs(s.freqs - f))) for f in s.top]
            ax.plot(s.freqs[idx], s.amplitude[idx], "o", color="k", ms=3.5, ls="none",
                    label="this book's peaks")  # fmt: skip
        ax.set_ylabel(f"{mode} [m]")
    if thesis:
        fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="upper center", ncols=2,
                   frameon=False, bbox_to_anchor=(0.5, 1.0))  # fmt: skip
    axes[-1, 0].set_xlabel("frequency [Hz]; dotted: most dominant frequency")
    axes[-1, 0].set_xlim(0.0, fmax)
    if title:
        axes[0, 0].set_title(title)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.93 if thesis else 1.0))
    return fig


@drawn
def period_diagram_figure(traj, seconds=14.0):
    """The period diagram: flight (1) or ground (0) mode against time.

    Parameters
    ----------
    traj : Trajectory
        The run.
    seconds : float, optional
        Time span shown.

    Returns
    -------
    matplotlib.figure.Figure
    """
    t, mode = period_diagram(traj)
    fig, ax = plt.subplots(figsize=(6.8, 1.7))
    ax.step(t, mode, where="post", color="k", lw=0.8)
    ax.set_xlim(0.0, seconds)
    ax.set_yticks([0, 1], ["ground", "flight"])
    ax.set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def loglog_convergence(ax, dts, errors, label, order_ref=None):
    """Error against time step on log-log axes, with the fitted slope in the legend.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    dts, errors : array_like
        Time steps (s) and errors.
    label : str
        Legend label (the fitted slope is appended).
    order_ref : float, optional
        Draw a reference line of this slope.

    Returns
    -------
    float
        The fitted slope.
    """
    dts = np.asarray(dts, dtype=float)
    errors = np.asarray(errors, dtype=float)
    slope = float(np.polyfit(np.log(dts), np.log(errors), 1)[0])
    ax.loglog(dts, errors, "o-", ms=3, label=f"{label} (fitted slope {slope:.2f})")
    if order_ref is not None:
        ref = errors[-1] * (dts / dts[-1]) ** order_ref
        ax.loglog(dts, ref, "k:", lw=0.8, label=f"slope {order_ref}")
    # the steps themselves label the axis; minor-tick labels of a short log
    # axis would overprint each other
    ax.set_xticks(dts, labels=[f"{d * 1e3:g}" for d in dts])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("time step dt [ms]")
    ax.set_ylabel("error [s]")
    ax.legend(fontsize=10)
    return slope


@drawn
def convergence_lines_figure(dts, errors, ylabel, order_ref=None):
    """Errors against the time step on log-log axes, one line per case.

    Parameters
    ----------
    dts : array_like
        Time steps in s.
    errors : mapping of str to array_like
        Legend label to the errors at ``dts``.
    ylabel : str
        Label of the error axis.
    order_ref : float, optional
        Draw a reference line of this slope through the first case.

    Returns
    -------
    tuple
        ``(figure, slopes)``: the figure and the fitted slope per label.
    """
    fig, ax = plt.subplots(figsize=(6.8, 4.2))
    slopes = {}
    for i, (label, err) in enumerate(errors.items()):
        ref = order_ref if i == 0 else None
        slopes[label] = loglog_convergence(ax, dts, err, label, order_ref=ref)
    ax.set_ylabel(ylabel)
    fig.tight_layout()
    return fig, slopes
