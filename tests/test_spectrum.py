"""Tests of bouncing.spectrum: separation, amplitude spectrum, peaks."""

import numpy as np
import pytest

from bouncing import OneDOF, Trajectory, TwoDOF, simulate
from bouncing.spectrum import amplitude_spectrum, peaks, separate


def test_pure_sinusoid_lands_in_its_bin_with_its_amplitude():
    """A sinusoid on a bin frequency gives one peak of its amplitude in that bin."""
    dt, n = 0.01, 1024
    k = 29
    t = np.arange(n) * dt
    x = 0.7 * np.sin(2 * np.pi * k / (n * dt) * t)
    f, a = amplitude_spectrum(x, dt, n)
    assert f[1] == pytest.approx(100.0 / 1024)
    top = peaks(a, 1)[0]
    assert top == k and a[top] == pytest.approx(0.7, rel=1e-12)


def test_mean_is_the_dc_bin_unless_removed():
    """The DC bin carries the mean; remove_mean clears it."""
    x = 2.5 + np.sin(np.arange(1024) * 0.3)
    _, a = amplitude_spectrum(x, 0.01, 1024)
    _, b = amplitude_spectrum(x, 0.01, 1024, remove_mean=True)
    assert a[0] == pytest.approx(2.5 + np.mean(np.sin(np.arange(1024) * 0.3)))
    assert b[0] == pytest.approx(0.0, abs=1e-12)


def test_peaks_are_ranked_local_maxima():
    """Peaks are strict local maxima ordered by amplitude."""
    a = np.array([5.0, 1.0, 3.0, 1.0, 4.0, 4.0, 0.0, 2.0, 0.0])
    assert list(peaks(a)) == [0, 2, 7]  # the flat top at 4-5 is no strict maximum
    assert list(peaks(a, include_dc=False)) == [2, 7]
    assert list(peaks(a, 1)) == [0]


def test_separation_keeps_each_mode():
    """Flight and ground samples together are the whole record."""
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 3.0)
    f = separate(tr, "flight", "x1")
    g = separate(tr, "ground", "x1")
    assert f.size + g.size == tr.n
    assert np.array_equal(np.sort(np.concatenate([f, g])), np.sort(tr.x[:, 0]))
    assert np.all(separate(tr, "ground", "x2") <= 0.0)


def test_separation_on_synthetic_intervals():
    """Samples of a known flight interval come out in order."""
    n = 10
    contact = np.array([1, 1, 0, 0, 0, 1, 1, 0, 1, 1], dtype=bool)
    x = np.arange(n, dtype=float)
    tr = Trajectory(
        t=x * 0.1,
        x=x[:, None],
        v=x[:, None],
        contact=contact,
        system=OneDOF(M=1.0, K=1.0),
        h=None,
        dt=0.1,
    )
    assert list(separate(tr, "flight", "x")) == [2.0, 3.0, 4.0, 7.0]
    assert list(separate(tr, "ground", "v", every=2)) == [0.0, 6.0, 8.0]


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda tr: separate(tr, "air", "x1"), "mode must be one of"),
        (lambda tr: separate(tr, "flight", "x"), "signal must be one of x1"),
        (lambda tr: separate(tr, "flight", "x1", every=0), "every must be a positive integer"),
        (lambda tr: amplitude_spectrum([], 0.01), "samples must be a non-empty"),
        (lambda tr: amplitude_spectrum([1.0, np.nan], 0.01), "samples must be finite"),
        (lambda tr: amplitude_spectrum([1.0, 2.0], 0.0), "dt must be > 0"),
        (lambda tr: peaks([1.0, 2.0]), "at least 3 bins"),
    ],
)
def test_rejects_bad_input(call, message):
    """Bad arguments raise ValueError naming them."""
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 0.5)
    with pytest.raises(ValueError, match=message):
        call(tr)


def test_period_diagram_steps_at_the_switch_times():
    """The period diagram steps between flight (1) and ground (0) at each switch."""
    from bouncing import mode_intervals
    from bouncing.spectrum import period_diagram

    tr = simulate(OneDOF(M=11.0, K=570.0), 0.2, 3.0)
    t, mode = period_diagram(tr)
    iv = mode_intervals(tr)
    assert np.array_equal(t[1:-1], iv.start[1:])
    assert mode[0] == 0.0 and set(np.unique(mode)) == {0.0, 1.0}
    assert np.all(np.diff(mode[:-1]) != 0)  # modes alternate
    assert t[1] == pytest.approx(0.6038, abs=1e-4)  # the first ground mode (Eq. B.2)


def test_spectrum_setting_validation():
    """Bad analysis settings raise ValueError naming the field."""
    from bouncing.spectrum import SpectrumSetting

    with pytest.raises(ValueError, match="signal must be one of"):
        SpectrumSetting(signal="y1")
    with pytest.raises(ValueError, match="record must be one of"):
        SpectrumSetting(record="middle")
    with pytest.raises(ValueError, match="sample_dt must be > 0"):
        SpectrumSetting(sample_dt=0.0)
    with pytest.raises(ValueError, match="^mode_selection must be one of 'stage', 'step'"):
        SpectrumSetting(mode_selection="half")


def test_spectrum_setting_accepts_every_signal_and_mode_selection():
    """Each of the four signals and both mode selections is a valid setting."""
    from bouncing.spectrum import SpectrumSetting

    for signal in ("x1", "v1", "x2", "v2"):
        for mode in ("stage", "step"):
            assert SpectrumSetting(signal=signal, mode_selection=mode).signal == signal


def test_first_record_needs_a_long_enough_run():
    """A 'first' record longer than the separated data is refused, not padded."""
    from bouncing.spectrum import SpectrumSetting, mode_spectrum

    tr = simulate(TwoDOF(K2=1860.0), 0.5, 5.0)
    with pytest.raises(ValueError, match="fewer than n_fft"):
        mode_spectrum(tr, "flight", SpectrumSetting())
    f, a = mode_spectrum(tr, "flight", SpectrumSetting(record="padded"))
    assert f.size == 513 and np.all(np.isfinite(a))


def test_one_dof_ground_frequency_is_the_inverse_ground_period():
    """For the periodic one-DOF run the ground spectrum peaks in the bin of 1/t_g."""
    from bouncing import analytic
    from bouncing.spectrum import BIN_HZ, SpectrumSetting, dominant, mode_spectrum

    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 60.0)
    f, a = mode_spectrum(tr, "ground", SpectrumSetting(signal="x1"))
    _, most = dominant(f, a, 3)
    assert abs(most - 1.0 / analytic.ground_period(s, 0.2)) <= BIN_HZ / 2


def test_dc_and_nyquist_bins_are_not_doubled_and_bin_one_is():
    """A constant shows its value at DC, a cosine at the first bin its amplitude, and the
    alternating sequence (the Nyquist frequency of an even FFT) its amplitude."""
    n, dt = 64, 0.01
    j = np.arange(n)
    for record, k, amplitude in [(np.full(n, 0.3), 0, 0.3),
                                 (0.7 * np.cos(2 * np.pi * j / n), 1, 0.7),
                                 (0.4 * (-1.0) ** j, n // 2, 0.4)]:  # fmt: skip
        freqs, spec = amplitude_spectrum(record, dt, n_fft=n)
        assert spec[k] == pytest.approx(amplitude, rel=1e-12)
        assert np.max(np.delete(spec, k)) < 1e-12
    assert freqs[-1] == pytest.approx(0.5 / dt)


def test_spectrum_length_defaults_and_zero_padding():
    """By default 1024 points (513 bins at 1/(1024 dt)); a short record is zero-padded to
    n_fft, with amplitudes over its own length; two points are the least, as integers."""
    freqs, spec = amplitude_spectrum(np.ones(2000), 0.01)
    assert spec.size == freqs.size == 513 and freqs[1] == pytest.approx(1 / 10.24)
    freqs, spec = amplitude_spectrum(np.ones(10), 0.01, n_fft=64)
    assert spec.size == 33 and spec[0] == pytest.approx(1.0)
    assert amplitude_spectrum([1.0, -1.0], 0.5, n_fft=2)[1].tolist() == [0.0, 1.0]
    for bad in (2.0, True, 1):
        with pytest.raises(ValueError, match="n_fft must be an integer >= 2"):
            amplitude_spectrum(np.ones(8), 0.01, n_fft=bad)


def test_signal_for_picks_the_systems_own_name_of_the_same_kind():
    """A two-DOF signal is kept for the two-DOF system; for the one-DOF system a
    displacement becomes x and a velocity v."""
    from bouncing.spectrum import SpectrumSetting

    one, two = OneDOF(M=11.0, K=1860.0), TwoDOF(K2=1860.0)
    for signal, single in (("x1", "x"), ("x2", "x"), ("v1", "v"), ("v2", "v")):
        setting = SpectrumSetting(signal=signal)
        assert setting.signal_for(two) == signal and setting.signal_for(one) == single


def test_mode_spectrum_sampling_record_and_mean_follow_the_setting():
    """The record is sampled every sample_dt (a multiple of the run's step, 1 ms itself
    allowed), must fill n_fft exactly or more for a first record, and the setting's
    mean removal is applied; other sample intervals are refused by name."""
    from bouncing.spectrum import SpectrumSetting, mode_spectrum

    run = simulate(TwoDOF(K2=1860.0), 0.5, 14.0)
    kept = mode_spectrum(run, "total", SpectrumSetting(sample_dt=0.001, n_fft=14001))
    assert kept[1].size == 7001
    removed = mode_spectrum(run, "total", SpectrumSetting(sample_dt=0.001, n_fft=14001,
                                                          remove_mean=True))  # fmt: skip
    assert removed[1][0] < 1e-12 < kept[1][0]
    with pytest.raises(ValueError, match=r"^sample_dt = 0.0015 s must be a multiple of the "
                                         r"run's sample interval 0.001 s$"):  # fmt: skip
        mode_spectrum(run, "total", SpectrumSetting(sample_dt=0.0015))
    with pytest.raises(ValueError, match="fewer than n_fft = 14002: simulate longer$"):
        mode_spectrum(run, "total", SpectrumSetting(sample_dt=0.001, n_fft=14002))


def test_peaks_at_three_bins_and_a_dc_tie():
    """Three bins are enough; DC counts as a peak only when above the first bin (a tie is
    not a peak), whatever the second bin holds."""
    assert peaks([0.0, 1.0, 0.0]).tolist() == [1]
    assert peaks([2.0, 1.0, 3.0, 0.0]).tolist() == [2, 0]
    assert peaks([1.0, 1.0, 0.0, 0.5, 0.0]).tolist() == [3]
    assert peaks([2.0, 1.0, 5.0, 0.0], include_dc=True).tolist() == [2, 0]
    with pytest.raises(ValueError, match="^amplitude must be a 1-D spectrum of at least 3 bins$"):
        peaks([1.0, 0.0])


def test_dominant_is_the_strongest_peak_above_zero_or_nan():
    """The most dominant frequency is the strongest peak above 0 Hz, the first bin
    included; with no peak above 0 Hz it is NaN."""
    from bouncing.spectrum import dominant

    freqs = np.array([0.0, 0.1, 0.2, 0.3, 0.4])
    top, most = dominant(freqs, np.array([0.1, 3.0, 0.5, 2.0, 0.0]), 2)
    assert top.tolist() == [0.1, 0.3] and most == 0.1
    top, most = dominant(freqs, np.array([4.0, 3.0, 2.0, 1.0, 0.0]), 2)
    assert top.tolist() == [0.0] and np.isnan(most)


def test_period_diagram_ends_at_the_run_end_in_its_last_mode():
    """The step function ends at the last interval's end and holds the last interval's
    mode there (1 in flight, 0 in ground)."""
    from bouncing import mode_intervals
    from bouncing.spectrum import period_diagram

    for duration in (2.5, 3.0):  # ending in ground mode, and in flight
        tr = simulate(TwoDOF(K2=1860.0), 0.5, duration)
        t, mode = period_diagram(tr)
        iv = mode_intervals(tr)
        assert t[-1] == iv.end[-1] and t.size == iv.start.size + 1
        assert mode.dtype == float and mode[-1] == mode[-2] == float(not iv.ground[-1])


def test_separate_total_and_its_checks():
    """The total record is every sample (the first signal by default), a copy; the mode
    and every are checked by name; a non-run is refused by its type."""
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 2.0)
    total = separate(tr, "total")
    assert np.array_equal(total, tr.x[:, 0]) and total is not tr.x[:, 0]
    assert separate(tr, "total", every=10).size == tr.x[::10, 0].size
    with pytest.raises(ValueError, match="every must be a positive integer, got 2.0"):
        separate(tr, "total", every=2.0)
    with pytest.raises(ValueError, match="traj must be a bouncing.Trajectory, got int"):
        separate(5, "total")


def test_signal_names_and_the_setting_label():
    """An unknown signal is refused by name; one the run's system lacks lists the
    system's own; a setting's label says whether the mean is removed."""
    from bouncing.spectrum import SpectrumSetting

    tr = simulate(TwoDOF(K2=1860.0), 0.5, 1.0)
    with pytest.raises(ValueError, match="^signal must be one of"):
        separate(tr, "total", signal="y1")
    with pytest.raises(ValueError, match=r"^signal must be one of x1, x2, v1, v2 for a 2-DOF run"):
        separate(tr, "total", signal="x")
    assert SpectrumSetting().label() == "0.01 s x 1024, x1, first, mean kept, mode per stage"
    assert SpectrumSetting(remove_mean=True).label().split(", ")[3] == "mean removed"
