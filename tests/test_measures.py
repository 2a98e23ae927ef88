"""Tests of bouncing.measures: the sum of standard deviations and the area."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, Trajectory, TwoDOF, simulate
from bouncing.measures import phase_plane_measures, scaled_band, thesis_band, velocity_grid


def _trajectory(x, v, contact):
    n = len(x)
    return Trajectory(
        t=np.arange(n) * 1e-3,
        x=np.asarray(x, dtype=float)[:, None],
        v=np.asarray(v, dtype=float)[:, None],
        contact=np.asarray(contact, dtype=bool),
        system=OneDOF(M=1.0, K=1.0),
        h=None,
        dt=1e-3,
    )


def test_periodic_orbit_scores_near_zero():
    """The exactly repeated one-DOF bounce scores < 1e-3 m; a chaotic two-DOF run > 10 m."""
    periodic = phase_plane_measures(simulate(OneDOF(M=11.0, K=570.0), 0.2, 14.0))
    chaotic = phase_plane_measures(simulate(TwoDOF(K2=1860.0), 0.5, 14.0))
    assert periodic.sum_std < 1e-3 and periodic.area < 1e-4
    assert chaotic.sum_std > 10.0 and chaotic.area > 0.1


def test_repeated_two_dof_orbit_is_small():
    """A repeated-bouncing two-DOF case (3080 N/m, 0.5 m) scores 1000x below a chaotic one."""
    regular = phase_plane_measures(simulate(TwoDOF(K2=3080.0), 0.5, 14.0))
    chaotic = phase_plane_measures(simulate(TwoDOF(K2=1860.0), 0.5, 14.0))
    assert regular.sum_std < 1e-3 * chaotic.sum_std


def test_known_scatter():
    """Passes through v = c at x = 0, 1, 2, 3 give std sqrt(5)/2 and area 3 * spacing."""
    # one rising pass per x level, all in flight, crossing every grid point once
    xs, vs = [], []
    for level in range(4):
        xs += [level, level]
        vs += [-0.5, 0.5]
    tr = _trajectory(xs, vs, [False] * len(xs))
    # the falling jumps between passes (v from 0.5 back to -0.5) form a second
    # branch at x levels 0->1, 1->2, 2->3 interpolated at each grid point
    m = phase_plane_measures(tr, band=(-0.5, 0.5), spacing=0.5)
    rising = math.sqrt(np.var([0, 1, 2, 3]))
    grid = np.array([-0.25, 0.25])
    falling = [np.std([lv + (0.5 - c) for lv in range(3)]) for c in grid]
    assert m.sum_std == pytest.approx(2 * rising + sum(falling), rel=1e-12)
    assert m.area == pytest.approx((2 * 3 + 2 * 2) * 0.5, rel=1e-12)


def test_branches_are_kept_apart():
    """Two repeated branches at different x give zero when split, a large value when pooled."""
    xs, vs, contact = [], [], []
    for _ in range(5):
        xs += [1.0, 1.0, 0.0, 0.0]
        vs += [-0.5, 0.5, 0.5, -0.5]
        contact += [False, False, True, True]
    tr = _trajectory(xs, vs, contact)
    split = phase_plane_measures(tr, band=(-0.5, 0.5), spacing=0.25)
    pooled = phase_plane_measures(tr, band=(-0.5, 0.5), spacing=0.25, split_branches=False)
    assert split.sum_std < 1e-12
    assert pooled.sum_std > 1.0


def test_thesis_bands():
    """The thesis's bands: +-1 m/s at 0.2 m, +-2 m/s at 0.5 and 1.0 m."""
    assert thesis_band(0.2) == (-1.0, 1.0)
    assert thesis_band(0.5) == (-2.0, 2.0) == thesis_band(1.0)
    lo, hi = thesis_band(0.3)
    assert hi == -lo == pytest.approx(0.5 * math.sqrt(2 * 9.81 * 0.3), abs=0.025)
    assert round(hi / 0.05, 9) == int(round(hi / 0.05, 9))  # a multiple of 0.05 m/s


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"band": (1.0, -1.0)}, "band must have low < high"),
        ({"band": 2.0}, "band must be a pair"),
        ({"band": (-1.0, float("nan"))}, r"band\[1\] must be finite"),
        ({"spacing": 0.0}, "spacing must be > 0"),
        ({"spacing": 0.3}, "spacing = 0.3 m/s must divide"),
    ],
)
def test_rejects_bad_arguments(kwargs, message):
    """Bad bands and spacings raise ValueError naming them."""
    tr = simulate(TwoDOF(K2=1000.0), 0.2, 1.0)
    with pytest.raises(ValueError, match=message):
        phase_plane_measures(tr, **kwargs)


def test_scaled_band_keeps_at_least_one_step_and_names_the_height():
    """A drop too low for one 0.05 m/s step still gets +-0.05 m/s; a height off the
    thesis's three scales; a non-positive height is refused by name."""
    assert scaled_band(1e-4) == (-0.05, 0.05)
    assert thesis_band(0.35) == scaled_band(0.35) != thesis_band(0.5)
    for func in (scaled_band, thesis_band):
        with pytest.raises(ValueError, match=r"^h must be > 0"):
            func(-1.0)


def test_velocity_grid_cells_and_the_tolerance_of_a_dividing_spacing():
    """A spacing that divides the band gives its cells, one cell included; one within
    1e-9 of the band's width of dividing it is accepted; one that does not divide is
    refused with the band's width; a band that is not a pair is refused with its unit."""
    assert velocity_grid((-1.0, 1.0), 0.5) == (-1.0, 1.0, 0.5, 4)
    assert velocity_grid((0.0, 0.01), 0.01)[3] == 1
    assert velocity_grid((-1.0, 1.0), 0.01 + 5e-12)[3] == 200  # off by 1e-9 m/s in all
    with pytest.raises(ValueError, match=r"^spacing = 0.3 m/s must divide the band width 2.0 "
                                         r"m/s into a whole number of cells$"):  # fmt: skip
        velocity_grid((-1.0, 1.0), 0.3)
    with pytest.raises(ValueError, match=r"band must be a pair \(low, high\) in m/s"):
        velocity_grid(5.0, 0.01)


def test_measures_report_their_band_and_spacing_and_need_a_band_without_a_height():
    """The result carries the band and spacing it used; a run with no dropping height
    needs a band, and a non-run is refused by its type."""
    run = simulate(TwoDOF(K2=1000.0), 0.2, 1.0)
    m = phase_plane_measures(run, spacing=0.05)
    assert m.band == thesis_band(0.2) and m.spacing == 0.05
    bare = _trajectory([1.0, 0.0, 1.0], [0.5, -0.5, 0.5], [False, True, False])
    with pytest.raises(
        ValueError, match="^band must be given for a trajectory without a dropping height$"
    ):
        phase_plane_measures(bare)
    with pytest.raises(ValueError, match="traj must be a bouncing.Trajectory, got int"):
        phase_plane_measures(5)
