"""Matplotlib helpers for the book's figures (phase planes in the thesis's
layout: velocity on the horizontal axis, displacement on the vertical)."""

from __future__ import annotations

import numpy as np

__all__ = [
    "phase_plane",
    "one_dof_figure",
    "two_dof_figure",
    "equilibrium_circle_figure",
    "loglog_convergence",
    "FLIGHT_COLOR",
    "GROUND_COLOR",
    "style",
]

FLIGHT_COLOR = "#1f77b4"
GROUND_COLOR = "#d62728"


def style():
    """Matplotlib settings shared by every figure of the book."""
    import matplotlib as mpl

    mpl.rcParams.update(
        {
            "figure.dpi": 100,
            "savefig.dpi": 100,
            "axes.grid": True,
            "grid.alpha": 0.3,
            "font.size": 10,
            "lines.linewidth": 0.8,
        }
    )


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
    ax : matplotlib Axes
    traj : Trajectory
    mass : int, optional
        0 for the body (x1 or x), 1 for the foot (x2).
    velocity_scale : float or None, optional
        Divide the velocity by this (e.g. the ground-mode natural frequency in
        rad/s, which turns the ground-mode ellipse into a circle).
    label_modes : bool, optional
        Colour flight and ground mode differently and add a legend.
    title : str, optional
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
        ax.legend(loc="lower right", fontsize=8)
    else:
        ax.plot(v, x, color="k")
    ax.set_xlabel(vlabel)
    ax.set_ylabel(f"$x{'_' + sub if sub else ''}$ [m]")
    if title:
        ax.set_title(title)
    return ax


def one_dof_figure(runs):
    """Thesis-style figure of two one-DOF runs: panels (a) and (b) in the
    thesis's axes (top) and with v / omega_n, where ground mode is a circle
    about the static equilibrium (bottom)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, len(runs), figsize=(4.2 * len(runs), 7.0), squeeze=False)
    for col, (_case, traj) in enumerate(runs):
        letter = "abcdefgh"[col]
        s = traj.system
        phase_plane(axes[0, col], traj, title=f"({letter}) K = {s.K:g} N/m")
        phase_plane(axes[1, col], traj, velocity_scale=s.omega_n, label_modes=True)
        axes[1, col].set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


def two_dof_figure(traj):
    """Thesis-style figure of a two-DOF run: (a) body and (b) foot phase planes."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8))
    phase_plane(axes[0], traj, mass=0, title="(a) body phase plane ($M_1$)")
    phase_plane(axes[1], traj, mass=1, title="(b) foot phase plane ($M_2$)")
    fig.tight_layout()
    return fig


def equilibrium_circle_figure(traj):
    """The one-DOF phase plane in Appendix B's axes (x against v / omega_n):
    the ground mode is an arc of a circle about the static equilibrium
    ``-M g / K``; the angle it sweeps below the contact line x = 0 is
    ``pi + 2 arctan(sqrt(M g / (2 K h)))`` (thesis Eq. B.1)."""
    import matplotlib.pyplot as plt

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
        fontsize=8,
    )
    ax.annotate(
        "ground contact $x = 0$", (0.0, 0.0), xytext=(8, 4), textcoords="offset points", fontsize=8
    )
    ax.set_aspect("equal", adjustable="datalim")
    fig.tight_layout()
    return fig


def loglog_convergence(ax, dts, errors, label, order_ref=None):
    """Plot error against time step on log-log axes, with the fitted slope
    in the legend and an optional reference slope."""
    dts = np.asarray(dts, dtype=float)
    errors = np.asarray(errors, dtype=float)
    slope = float(np.polyfit(np.log(dts), np.log(errors), 1)[0])
    ax.loglog(dts, errors, "o-", ms=3, label=f"{label} (fitted slope {slope:.2f})")
    if order_ref is not None:
        ref = errors[-1] * (dts / dts[-1]) ** order_ref
        ax.loglog(dts, ref, "k:", lw=0.8, label=f"slope {order_ref}")
    ax.set_xlabel("time step dt [s]")
    ax.set_ylabel("error [s]")
    ax.legend(fontsize=8)
    return slope


def measure_figure(result, marks=()):
    """Thesis Figures 3.2-3.4: (a) sum of standard deviations and (b) area
    against foot stiffness, with the thesis's chosen K2 marked.

    ``marks`` holds dicts with ``K2`` and ``expected`` ("high" for the chaotic
    selections, "low" for the repeated-bouncing springs).
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(9.0, 6.0), sharex=True)
    for ax, values, label in (
        (axes[0], result.sum_std, "(a) sum of standard deviations [m]"),
        (axes[1], result.area, "(b) area [m$^2$/s]"),
    ):
        ax.plot(result.K2, values, color="k", lw=0.6)
        for kind, marker, color, text in (
            ("high", "v", "#d62728", "thesis: chaotic selection"),
            ("low", "o", "#2ca02c", "thesis: repeated bouncing"),
        ):
            ks = [m["K2"] for m in marks if m["expected"] == kind and "K2" in m]
            idx = [int(np.argmin(np.abs(result.K2 - k))) for k in ks]
            if idx:
                ax.plot(
                    result.K2[idx], values[idx], marker, color=color, ms=6, ls="none", label=text
                )
        ax.set_ylabel(label)
        ax.legend(fontsize=8, loc="upper left")
    axes[1].set_xlabel("foot stiffness $K_2$ [N/m]")
    axes[0].set_title(
        f"h = {result.h} m, $v_1$ band {result.band[0]:g} to {result.band[1]:g} m/s, "
        f"{result.duration:g} s per drop"
    )
    fig.tight_layout()
    return fig


def height_map_figure(heights, K2, grid, marks=(), thesis_heights=(0.2, 0.5, 1.0)):
    """Map of the sum of standard deviations over dropping height and foot
    stiffness (log colour scale), with the thesis's heights and choices."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    fig, ax = plt.subplots(figsize=(9.0, 5.0))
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
    for kind, marker, color in (("high", "v", "#00e5ff"), ("low", "o", "#7CFC00")):
        pts = [(m["K2"], m["h"]) for m in marks if m["expected"] == kind and "K2" in m]
        if pts:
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
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


def body_phase_planes(runs, titles):
    """Body phase planes of several runs side by side (Appendix A)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(runs), figsize=(4.0 * len(runs), 3.8), squeeze=False)
    for ax, traj, title in zip(axes[0], runs, titles, strict=True):
        phase_plane(ax, traj, mass=0, title=title)
    fig.tight_layout()
    return fig


def tradeoff_figure(results):
    """Bounce count and settling time against foot damping, one line per
    contact law (``results`` maps a law to :func:`damping_study.tradeoff`)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(8.0, 5.5), sharex=True)
    for law, r in results.items():
        axes[0].step(r["C2"], r["bounces"], where="mid", label=f"{law}: every lift-off")
        axes[0].step(r["C2"], r["visible"], where="mid", ls=":", label=f"{law}: foot clears 1 mm")
        axes[1].plot(r["C2"], r["settling"], label=law)
    axes[0].set_ylabel("bounces")
    axes[0].set_yscale("symlog", linthresh=10)
    axes[0].legend(fontsize=8)
    axes[1].set_ylabel("time to rest [s]")
    axes[1].set_xlabel("foot damping $C_2$ [N s/m]")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    return fig


def waveform_figure(traj, setting, seconds=10.24):
    """The separated flight-mode and ground-mode records, each joined end to
    end (thesis Figures 3.5, 3.11, ...), against record time."""
    import matplotlib.pyplot as plt

    from .spectrum import separate

    every = int(round(setting.sample_dt / traj.dt))
    sig = setting.signal_for(traj.system.dof)
    fig, axes = plt.subplots(2, 1, figsize=(9.0, 4.5), sharex=True)
    for ax, mode, color in ((axes[0], "flight", FLIGHT_COLOR), (axes[1], "ground", GROUND_COLOR)):
        rec = separate(traj, mode, sig, every=every)
        n = min(rec.size, int(round(seconds / setting.sample_dt)))
        ax.plot(np.arange(n) * setting.sample_dt, rec[:n], color=color)
        ax.set_ylabel(f"{mode} {sig} [m]")
    axes[1].set_xlabel("time in the joined record [s]")
    fig.tight_layout()
    return fig


def spectra_figure(spectra, fmax=15.0, title=None):
    """Amplitude spectra of the modes in ``spectra`` (from
    :func:`bouncing.chapters.chapter3.table_spectra`), to ``fmax`` Hz, with the
    most dominant frequency marked."""
    import matplotlib.pyplot as plt

    colors = {"flight": FLIGHT_COLOR, "ground": GROUND_COLOR, "total": "k"}
    fig, axes = plt.subplots(len(spectra), 1, figsize=(9.0, 2.3 * len(spectra)), squeeze=False)
    for ax, (mode, s) in zip(axes[:, 0], spectra.items(), strict=True):
        keep = s["freqs"] <= fmax
        ax.plot(s["freqs"][keep], s["amp"][keep], color=colors[mode], lw=0.8)
        ax.axvline(s["most"], color="0.4", ls=":", lw=0.8)
        ax.annotate(
            f"{s['most']:.4f} Hz",
            (s["most"], ax.get_ylim()[1]),
            xytext=(4, -12),
            textcoords="offset points",
            fontsize=8,
        )
        ax.set_ylabel(f"{mode} amplitude [m]")
    axes[-1, 0].set_xlabel("frequency [Hz]")
    if title:
        axes[0, 0].set_title(title)
    fig.tight_layout()
    return fig


def period_diagram_figure(traj, seconds=14.0):
    """The period diagram: flight (1) or ground (0) mode against time."""
    import matplotlib.pyplot as plt

    from .spectrum import period_diagram

    t, mode = period_diagram(traj)
    fig, ax = plt.subplots(figsize=(9.0, 1.8))
    ax.step(t, mode, where="post", color="k", lw=0.8)
    ax.set_xlim(0.0, seconds)
    ax.set_yticks([0, 1], ["ground", "flight"])
    ax.set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def sections_figure(sections, titles):
    """Touchdown Poincare sections (body x1 against v1), one panel per case."""
    import matplotlib.pyplot as plt

    n = len(sections)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.4 * rows), squeeze=False)
    for ax, pts, title in zip(axes.flat, sections.values(), titles, strict=False):
        ax.plot(pts[:, 2], pts[:, 0], ".", ms=2.5, color="k")
        ax.set_title(title, fontsize=9)
        ax.locator_params(axis="x", nbins=4)
        ax.ticklabel_format(axis="both", style="sci", scilimits=(-3, 4), useOffset=True)
        ax.set_xlabel("$v_1$ at touchdown [m/s]")
        ax.set_ylabel("$x_1$ at touchdown [m]")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig


#: Colours of the Lyapunov labels.
LABEL_COLORS = {"chaotic": "#d62728", "regular": "#1f77b4", "undecided": "#bbbbbb"}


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
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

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
    import matplotlib.pyplot as plt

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
    import matplotlib.pyplot as plt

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
