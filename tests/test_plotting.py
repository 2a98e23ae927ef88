"""Tests of bouncing.plotting: figures draw the right data."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from bouncing import TwoDOF, plotting, simulate


def test_phase_plane_draws_flight_and_ground():
    """The phase plane has one line per mode whose points are the trajectory's."""
    tr = simulate(TwoDOF(K2=1900.0), 0.2, 2.0)
    fig, ax = plt.subplots()
    plotting.phase_plane(ax, tr, mass=1)
    flight, ground = ax.get_lines()
    assert np.nanmax(flight.get_ydata()) == pytest.approx(tr.x[:, 1].max())
    assert np.nanmin(ground.get_ydata()) == pytest.approx(tr.x[:, 1].min())
    plt.close(fig)


def test_phase_plane_rejects_missing_mass():
    """Asking for a third mass raises ValueError."""
    tr = simulate(TwoDOF(K2=1900.0), 0.2, 0.1)
    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="mass must be in 0..1"):
        plotting.phase_plane(ax, tr, mass=2)
    plt.close(fig)


def test_evidence_figure_draws_every_numeric_record():
    """The summary picture has a bar per chapter and a point per numeric comparison."""
    from bouncing.book import comparisons
    from bouncing.book.comparisons.evidence import picture
    from bouncing.plotting import evidence_figure

    data = picture(comparisons.collect())
    fig = evidence_figure(**data)
    bars, points = fig.axes[0], fig.axes[1]
    assert len(bars.patches) == 3 * len(data["chapters"])
    drawn = sum(len(ln.get_xdata()) for ln in points.get_lines() if ln.get_linestyle() == "None")
    assert drawn == len(data["gaps"])
    plt.close(fig)


def test_figures_are_checked_for_width_and_text_size():
    """A figure wider than the column or with text under 9 pt is refused, naming it."""
    from bouncing.plotting.style import MAX_WIDTH, check_figure

    fig, ax = plt.subplots(figsize=(MAX_WIDTH + 1.0, 3.0))
    with pytest.raises(ValueError, match="figure width must be at most 6.8 in"):
        check_figure(fig)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(MAX_WIDTH, 3.0))
    ax.text(0.5, 0.5, "tiny", fontsize=7)
    with pytest.raises(ValueError, match=r"at least 9.0 pt, got 'tiny' \(7.0 pt\)"):
        check_figure(fig)
    plt.close(fig)


def test_every_figure_function_checks_its_figure():
    """Every public function of bouncing.plotting that makes a figure runs the check, so
    each figure the notebooks draw is checked as they execute."""
    import inspect

    makers = [
        name
        for name in plotting.__all__
        if callable(getattr(plotting, name))
        and "matplotlib.figure.Figure" in (inspect.getdoc(getattr(plotting, name)) or "")
        and "Returns\n-------\nmatplotlib.figure.Figure" in inspect.getdoc(getattr(plotting, name))
        or name.endswith("_figure")
    ]
    assert len(makers) >= 15
    missing = [n for n in makers if not getattr(getattr(plotting, n), "checks_figure", False)]
    assert missing == [], missing


def test_the_wide_figures_fit_the_column():
    """The summary's evidence picture, drawn from the registry, fits and is legible."""
    from bouncing.book import comparisons
    from bouncing.book.comparisons.evidence import picture

    fig = plotting.evidence_figure(**picture(comparisons.collect("chapter3")))
    assert fig.get_figwidth() <= 6.8
    plt.close(fig)


def test_stability_chart_draws_the_regions_over_the_labels():
    """The chart draws hatched circling, a grey no-orbit region and the marks, within the column."""
    import xarray as xr

    k2, h = np.arange(100.0, 1000.1, 100.0), np.array([0.1, 0.2, 0.3])
    shape = (h.size, k2.size)
    circled = np.zeros(shape, dtype="i1")
    circled[1:, :4] = 1
    elliptic = np.ones(shape, dtype="i2")
    elliptic[0, -2:] = 0
    chart = xr.Dataset({"circled": (("h", "K2"), circled), "elliptic": (("h", "K2"), elliptic)},
                       coords={"h": h, "K2": k2})  # fmt: skip
    label = xr.DataArray(np.zeros(shape, dtype="i1"), dims=("h", "K2"), coords={"h": h, "K2": k2},
                         attrs={"flag_meanings": "chaotic regular undecided"})  # fmt: skip
    from bouncing.orbits import BifurcationCurve

    curve = BifurcationCurve("flip", 1, np.array([300.0, 400.0]), np.array([0.1, 0.3]),
                             np.zeros((2, 2)), ("lost", "lost"))  # fmt: skip
    fig = plotting.stability_chart_figure(chart, xr.Dataset({"label": label}),
                                          [(500.0, 0.2, "flip")], [curve])  # fmt: skip
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "the drop circles an elliptic orbit (hatched)" in texts
    assert "no elliptic period-1 orbit found" in texts and "flip (trace -2)" in texts
    assert "flip curve (period 1)" in texts
    drawn = [ln for ln in fig.axes[0].lines if ln.get_label() == "flip curve (period 1)"]
    assert drawn and list(drawn[0].get_xdata()) == [300.0, 400.0]
    assert fig.get_figwidth() <= 6.8


def test_cut_island_figure_draws_the_returns_apart_from_the_detours():
    """The returns to the island and the touchdowns between them are drawn in two
    colours, each counted in its legend entry, with the orbit's point over the portrait."""
    t = 0.37 * np.arange(60)
    drop = np.column_stack([np.cos(t), np.sin(t)])
    island = np.arange(60) % 3 != 0
    drop[~island] += 5.0
    case = {"h": 0.2, "K2": 3080.0, "period": 1, "centre": (0.0, 0.0), "drop": drop,
            "island": island, "portrait": [np.zeros((4, 2)), np.ones((4, 2))]}  # fmt: skip
    fig = plotting.cut_island_figure(case)
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[:3] == ["its returns to the island (40)", "its touchdowns between them (20)",
                          "the elliptic period-1 orbit"]  # fmt: skip
    blue, orange = ax.lines[1], ax.lines[2]
    assert np.array_equal(blue.get_xydata(), drop[island])
    assert np.array_equal(orange.get_xydata(), drop[~island])
    assert "3080 N/m" in ax.get_title()
    plt.close(fig)
