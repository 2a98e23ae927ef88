"""Tests of bouncing.book.explorer: the update function behind the explorer's sliders."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from bouncing import TwoDOF, lyapunov_exponents  # noqa: E402
from bouncing.book import explorer  # noqa: E402


def test_update_draws_the_three_panels_and_reports_the_exponent():
    """update() draws phase planes and spectrum and gives the book's Lyapunov verdict."""
    view = explorer.update(K2=1860.0, h=0.5, C2=0.0, method="exact")
    assert len(view.figure.axes) == 3
    expected = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, explorer.LYAPUNOV_DURATION)
    assert view.exponent == expected.exponent and view.label == "chaotic"
    assert 0.0 < view.most_dominant < 15.0
    plt.close(view.figure)


def test_update_redraws_into_the_same_figure():
    """A slider move redraws the figure it is given instead of making a new one."""
    first = explorer.update(K2=3080.0, h=0.5, method="rk4")
    again = explorer.update(K2=570.0, h=0.2, C2=25.0, method="rk4", figure=first.figure)
    assert again.figure is first.figure and len(again.figure.axes) == 3
    assert again.label == "regular"  # the damper brings the foot to rest
    plt.close(first.figure)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"K2": -1.0}, "K2"),
        ({"h": 0.0}, "h"),
        ({"C2": -1.0}, "C2"),
        ({"method": "euler"}, "method"),
    ],
)
def test_update_rejects_bad_settings(kwargs, name):
    """Bad slider values raise ValueError naming the parameter."""
    with pytest.raises(ValueError, match=rf"^{name}"):
        explorer.update(**kwargs)
