"""Tests of bouncing.sweep: batches give the same bits as single runs."""

import numpy as np
import pytest

from bouncing import TwoDOF, simulate
from bouncing.cli import parse_range
from bouncing.measures import phase_plane_measures
from bouncing.sweep import sweep


def test_batch_is_bit_identical_to_single_runs():
    """Each value of a batch equals, bit for bit, a simulate + measures run of it alone."""
    k2 = np.array([445.0, 570.0, 1860.0, 3670.0])
    batch = sweep(k2, 0.5, duration=5.0)
    for j, k in enumerate(k2):
        alone = phase_plane_measures(simulate(TwoDOF(K2=k), 0.5, 5.0))
        assert batch.sum_std[j] == alone.sum_std
        assert batch.area[j] == alone.area


def test_batch_order_and_chunking_do_not_matter():
    """Reversing the batch and splitting it in chunks changes no bit."""
    k2 = np.arange(100.0, 4500.0, 97.0)
    a = sweep(k2, 1.0, duration=3.0)
    b = sweep(k2[::-1], 1.0, duration=3.0, chunk=7)
    assert np.array_equal(a.sum_std, b.sum_std[::-1]) and np.array_equal(a.area, b.area[::-1])


def test_lanes_change_no_bit_and_long_drops_get_fewer(monkeypatch):
    """Drops stepped in lockstep (16 lanes, 3 lanes, one at a time) give the same bits,
    and each of 20 drops equals its own simulate + measures run; the lanes a thread holds
    shrink to fit LANE_BYTES of samples."""
    from bouncing import sweep as sweep_module

    k2 = np.arange(300.0, 4000.0, 185.0)  # 20 drops: one block of 16 and one of 4
    a = sweep(k2, 0.5, duration=2.0)
    steps = 2000 + 1  # 2 s at the thesis's 1 ms, and the start
    monkeypatch.setattr(sweep_module, "LANE_BYTES", 32 * steps * 3)  # room for 3 drops
    b = sweep(k2, 0.5, duration=2.0)
    monkeypatch.setattr(sweep_module, "LANE_BYTES", 1)  # less than one drop: one at a time
    c = sweep(k2, 0.5, duration=2.0)
    for r in (b, c):
        assert np.array_equal(a.sum_std, r.sum_std) and np.array_equal(a.area, r.area)
    for j in (0, 15, 16, 19):  # the ends of both blocks
        alone = phase_plane_measures(simulate(TwoDOF(K2=k2[j]), 0.5, 2.0))
        assert (a.sum_std[j], a.area[j]) == (alone.sum_std, alone.area)


@pytest.mark.parametrize("threads", [1, 3, 8])
def test_worker_count_changes_no_bit(threads, monkeypatch):
    """However many workers share the blocks of drops (one, three, more than the 5
    blocks), each drop's measures are the same bits."""
    from bouncing import sweep as sweep_module

    k2 = np.arange(300.0, 4000.0, 50.0)  # 74 drops: 5 blocks of up to 16
    a = sweep(k2, 0.5, duration=1.0)
    monkeypatch.setattr(sweep_module, "get_num_threads", lambda: threads)
    b = sweep(k2, 0.5, duration=1.0)
    assert np.array_equal(a.sum_std, b.sum_std) and np.array_equal(a.area, b.area)


def test_sweep_uses_the_thesis_band_by_default():
    """The default band follows the dropping height."""
    assert sweep([1000.0], 0.2, duration=1.0).band == (-1.0, 1.0)
    assert sweep([1000.0], 0.5, duration=1.0).band == (-2.0, 2.0)


def test_progress_is_reported_per_chunk():
    """The progress callback sees every chunk end and the total."""
    seen = []
    sweep(
        np.arange(100.0, 200.0, 10.0),
        0.5,
        duration=1.0,
        chunk=4,
        progress=lambda d, n: seen.append((d, n)),
    )
    assert seen == [(4, 10), (8, 10), (10, 10)]


@pytest.mark.parametrize(
    "k2, message",
    [
        ([], "K2 must be a non-empty"),
        ([100.0, -5.0], "K2 must be finite and > 0"),
        ([np.nan], "K2 must be finite and > 0"),
    ],
)
def test_rejects_bad_stiffness(k2, message):
    """Empty, negative or NaN stiffness values raise ValueError."""
    with pytest.raises(ValueError, match=message):
        sweep(k2, 0.5, duration=1.0)


def test_rejects_step_too_coarse_for_stiffest_spring():
    """The time step is checked against the stiffest spring of the batch."""
    with pytest.raises(ValueError, match="dt = 0.05 s is too coarse"):
        sweep([100.0, 20000.0], 0.5, duration=1.0, dt=0.05)


def test_parse_range():
    """start:stop:step includes stop; the thesis's h = 0.5 m sweep has 781 values."""
    values = parse_range("100:4000:5")
    assert values.size == 781 and values[0] == 100.0 and values[-1] == 4000.0


@pytest.mark.parametrize(
    "text, message",
    [
        ("100:4000", "range must be start:stop:step"),
        ("a:b:c", "three numbers"),
        ("100:4000:0", "step must be > 0"),
        ("4000:100:5", "stop must be >= start"),
        ("100:inf:5", "finite"),
    ],
)
def test_parse_range_rejects_malformed(text, message):
    """Malformed ranges raise ValueError with a clear message."""
    with pytest.raises(ValueError, match=message):
        parse_range(text)


def test_bouncing_sweep_is_callable_however_imported():
    """``bouncing.sweep(K2, h)`` works after ``import bouncing.sweep`` as well as before."""
    import subprocess
    import sys

    code = (
        "import bouncing.maps.quantities, bouncing\n"
        "from bouncing import sweep\n"
        "import bouncing.sweep as mod\n"
        "assert sweep is mod and callable(sweep)\n"
        "r = bouncing.sweep([1000.0], 0.2, duration=2.0)\n"
        "assert r.sum_std.shape == (1,)\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "ok", out.stderr
