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
    from bouncing import comparisons
    from bouncing.comparisons.evidence import picture
    from bouncing.plotting import evidence_figure

    data = picture(comparisons.collect())
    fig = evidence_figure(**data)
    bars, points = fig.axes[0], fig.axes[1]
    assert len(bars.patches) == 3 * len(data["chapters"])
    drawn = sum(len(ln.get_xdata()) for ln in points.get_lines() if ln.get_linestyle() == "None")
    assert drawn == len(data["gaps"])
    plt.close(fig)
