"""The explorer behind ``book/explorer.ipynb``: one drop of the two-DOF
system for any foot stiffness, height, foot damping and solver, drawn as the
body and foot phase planes and the spectrum of the body displacement, with
its largest Lyapunov exponent. :func:`update` is what the sliders call.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import matplotlib.pyplot as plt

from ..lyapunov import lyapunov_exponents
from ..models import TwoDOF
from ..plotting import modes_legend, phase_plane
from ..solvers import simulate
from ..spectrum import amplitude_spectrum, dominant, separate
from . import thesis

__all__ = ["ExplorerView", "example", "update", "controls", "DURATION", "LYAPUNOV_DURATION"]

#: Length of the drawn drop in s (the span of the thesis's figures).
DURATION = 14.0
#: Length of the Lyapunov estimate in s, shorter than the book's 1000 s, so a
#: slider move stays quick; the verdict rule is the book's.
LYAPUNOV_DURATION = 200.0


@dataclass(frozen=True, eq=False)
class ExplorerView:
    """What the explorer shows for one setting.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        Body and foot phase planes and the body's spectrum.
    exponent : float
        Largest Lyapunov exponent over LYAPUNOV_DURATION (1/s).
    label : str
        Its verdict (chaotic, regular or undecided).
    most_dominant : float
        Most dominant frequency of the body displacement in Hz.
    """

    figure: object
    exponent: float
    label: str
    most_dominant: float


def example() -> dict:
    """The drop the explorer opens with: the thesis's chaotic example of Figure 2.8.

    Returns
    -------
    dict
        ``K2`` (N/m) and ``h`` (m), from the thesis's values.
    """
    case = next(c for c in thesis.two_dof_cases() if c["figure"] == "2.8")
    return {"K2": float(case["K2"]), "h": float(case["h"])}


def update(K2=None, h=None, C2=0.0, method="exact", figure=None) -> ExplorerView:
    """Simulate one drop and draw it.

    Parameters
    ----------
    K2 : float, optional
        Foot stiffness in N/m (default: :func:`example`'s).
    h : float, optional
        Dropping height in m (default: :func:`example`'s).
    C2 : float, optional
        Foot damping in N s/m.
    method : {"exact", "rk4"}, optional
        The solver of the drop and of the Lyapunov estimate.
    figure : matplotlib.figure.Figure, optional
        A figure to redraw (the sliders reuse one); a new one by default.

    Returns
    -------
    ExplorerView
    """
    K2 = example()["K2"] if K2 is None else K2
    h = example()["h"] if h is None else h
    system = TwoDOF(K2=K2, C2=C2)
    traj = simulate(system, h, DURATION, method=method)
    lam = lyapunov_exponents(system, h, LYAPUNOV_DURATION, method)
    freqs, amp = amplitude_spectrum(separate(traj, "total", "x1", every=10), 0.01, 1024)
    _, most = dominant(freqs, amp, 3)
    fig = figure if figure is not None else plt.figure(figsize=(6.8, 5.2))
    fig.clear()
    grid = fig.add_gridspec(2, 2, height_ratios=(1.2, 1.0))
    body = phase_plane(fig.add_subplot(grid[0, 0]), traj, mass=0, title="(a) body", legend=False)
    phase_plane(fig.add_subplot(grid[0, 1]), traj, mass=1, title="(b) foot", legend=False)
    ax = fig.add_subplot(grid[1, :])
    keep = freqs <= 15.0
    ax.plot(freqs[keep], amp[keep], color="k", lw=0.9)
    ax.axvline(most, color="0.4", ls=":", lw=0.9)
    ax.set_xlabel("frequency of $x_1$ [Hz]")
    ax.set_ylabel("amplitude [m]")
    ax.set_title(
        f"(c) $K_2$ = {K2:g} N/m, h = {h:g} m, $C_2$ = {C2:g} N s/m, {method}: "
        f"λ = {lam.exponent:.3f} 1/s ({lam.label})",
        fontsize=10,
    )
    fig.tight_layout(rect=(0.0, 0.0, 1.0, modes_legend(fig, body)))
    return ExplorerView(fig, float(lam.exponent), lam.label, float(most))


def controls():
    """Sliders for :func:`update` (ipywidgets), for a live notebook.

    Returns
    -------
    ipywidgets.Widget
        The sliders and the figure they redraw.
    """
    import ipywidgets as widgets  # only a live notebook needs it
    from IPython.display import Image

    out = widgets.Output()
    fig = plt.figure(figsize=(6.8, 5.2))
    plt.close(fig)

    def redraw(K2, h, C2, method):
        view = update(K2, h, C2, method, figure=fig)
        png = io.BytesIO()
        view.figure.savefig(png, format="png")
        with out:
            out.clear_output(wait=True)
            # a PNG, not the figure: the figure's own display hangs in an Output
            # widget once the notebook's figures are set to retina
            display(Image(png.getvalue()))  # noqa: F821  (IPython's display in a notebook)

    start = example()
    sliders = widgets.interactive(
        redraw,
        K2=widgets.FloatSlider(
            value=start["K2"], min=100.0, max=4500.0, step=5.0, description="K2 [N/m]"
        ),
        h=widgets.FloatSlider(value=start["h"], min=0.05, max=1.5, step=0.01, description="h [m]"),
        C2=widgets.FloatSlider(value=0.0, min=0.0, max=300.0, step=1.0, description="C2 [N s/m]"),
        method=widgets.ToggleButtons(options=["exact", "rk4"], description="solver"),
    )
    return widgets.VBox([sliders, out])
