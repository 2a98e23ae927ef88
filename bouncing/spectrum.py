"""Spectra of the separated flight-mode and ground-mode data (thesis
Chapter 3): separation, amplitude spectrum and peak picking.

The thesis joins the samples of each mode end to end "as if continuous" and
transforms them with an FFT. Its frequencies are multiples of 100/1024 Hz,
consistent with, e.g., 1024 points sampled every 0.01 s. The defaults here
are that setting.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ._validation import check_array, check_choice, check_positive
from .events import mode_intervals
from .trajectory import Trajectory

__all__ = [
    "separate",
    "amplitude_spectrum",
    "peaks",
    "SIGNALS",
    "SpectrumSetting",
    "mode_spectrum",
    "dominant",
    "ModeSpectrum",
    "period_diagram",
    "BIN_HZ",
]

#: The thesis's frequency resolution in Hz (every printed frequency is a multiple).
BIN_HZ = 100.0 / 1024.0

#: Signal names, displacement or velocity of the body (1) or foot (2).
SIGNALS = ("x1", "v1", "x2", "v2", "x", "v")


def _signal(traj, signal):
    check_choice("signal", signal, SIGNALS)
    s = traj.system
    for names, values in ((s.coordinates, traj.x), (s.velocities, traj.v)):
        if signal in names:
            return values[:, names.index(signal)]
    raise ValueError(
        f"signal must be one of {', '.join(s.coordinates + s.velocities)} for a "
        f"{s.dof}-DOF run, got {signal!r}"
    )


def separate(traj: Trajectory, mode: str, signal: str = "x1", every: int = 1) -> np.ndarray:
    """Samples of one mode joined end to end, as the thesis does.

    Parameters
    ----------
    traj : Trajectory
        The run.
    mode : {"flight", "ground", "total"}
        Which samples to keep ("total": all, no separation).
    signal : str, optional
        ``x1``, ``v1``, ``x2``, ``v2`` (two-DOF) or ``x``, ``v`` (one-DOF).
    every : int, optional
        Keep every ``every``-th sample of the run before separating (the
        sampling interval of the record is then ``every * traj.dt``).

    Returns
    -------
    ndarray
        The joined record.
    """
    if not isinstance(traj, Trajectory):
        raise ValueError(f"traj must be a bouncing.Trajectory, got {type(traj).__name__}")
    check_choice("mode", mode, ("flight", "ground", "total"))
    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ValueError(f"every must be a positive integer, got {every!r}")
    values = _signal(traj, signal)[::every]
    contact = traj.contact[::every]
    if mode == "total":
        return values.copy()
    return values[contact] if mode == "ground" else values[~contact]


def amplitude_spectrum(samples, dt, n_fft=1024, remove_mean=False):
    """One-sided amplitude spectrum of the first ``n_fft`` samples.

    A record shorter than ``n_fft`` is zero-padded. Amplitudes are scaled so
    that a sinusoid of amplitude A filling the record shows a peak of A
    (``2 |X_k| / n``, with n the number of real samples; the DC bin is
    ``|X_0| / n``, the mean).

    Parameters
    ----------
    samples : array_like
        The record.
    dt : float
        Its sampling interval in s.
    n_fft : int, optional
        FFT length.
    remove_mean : bool, optional
        Subtract the record's mean first.

    Returns
    -------
    freqs, amplitude : ndarray
        Frequencies in Hz (bin spacing ``1 / (n_fft dt)``) and amplitudes.
    """
    dt = check_positive("dt", dt)
    if isinstance(n_fft, bool) or not isinstance(n_fft, (int, np.integer)) or n_fft < 2:
        raise ValueError(f"n_fft must be an integer >= 2, got {n_fft!r}")
    x = check_array("samples", samples)[:n_fft]
    n = x.size
    if remove_mean:
        x = x - x.mean()
    spec = np.abs(np.fft.rfft(x, n=n_fft)) / n
    spec[1:] *= 2.0
    if n_fft % 2 == 0:
        spec[-1] /= 2.0  # the Nyquist bin has no mirror image
    return np.fft.rfftfreq(n_fft, dt), spec


def peaks(amplitude, n=None, include_dc=True):
    """Indices of the spectral peaks, strongest first.

    A peak is a bin higher than both neighbours (the DC bin only needs to be
    higher than bin 1). Ties keep the lower frequency first.

    Parameters
    ----------
    amplitude : array_like
        A one-sided amplitude spectrum.
    n : int, optional
        Keep only the ``n`` strongest.
    include_dc : bool, optional
        Whether the DC bin may be a peak.

    Returns
    -------
    ndarray of int
    """
    a = check_array("amplitude", amplitude)
    if a.size < 3:
        raise ValueError("amplitude must be a 1-D spectrum of at least 3 bins")
    inner = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] > a[2:])) + 1
    idx = inner
    if include_dc and a[0] > a[1]:
        idx = np.concatenate([[0], inner])
    order = np.lexsort((idx, -a[idx]))
    ranked = idx[order]
    return ranked if n is None else ranked[: int(n)]


@dataclass(frozen=True)
class SpectrumSetting:
    """One way of turning a run into spectra (the thesis states none of these).

    Attributes
    ----------
    sample_dt : float
        Sampling interval of the record in s (a multiple of the run's step).
    n_fft : int
        FFT length; ``n_fft * sample_dt`` = 10.24 s gives the thesis's bins.
    signal : str
        ``x1``, ``v1``, ``x2`` or ``v2`` for the two-DOF system; for the
        one-DOF system the index is dropped (``x`` or ``v``).
    record : {"first", "padded"}
        ``first``: the first ``n_fft`` samples of the separated set of a run
        long enough to fill it; ``padded``: a 14 s run's separated set,
        zero-padded to ``n_fft``.
    remove_mean : bool
        Subtract the record's mean before the transform.
    mode_selection : {"stage", "step"}
        How the RK4 step picks the mode (see :func:`~bouncing.solvers.drop.integrate`).
    """

    sample_dt: float = 0.01
    n_fft: int = 1024
    signal: str = "x1"
    record: str = "first"
    remove_mean: bool = False
    mode_selection: str = "stage"

    def __post_init__(self):
        check_positive("sample_dt", self.sample_dt)
        if isinstance(self.n_fft, bool) or not isinstance(self.n_fft, (int, np.integer)):
            raise ValueError(f"n_fft must be an integer, got {self.n_fft!r}")
        check_choice("signal", self.signal, ("x1", "v1", "x2", "v2"))
        check_choice("record", self.record, ("first", "padded"))
        check_choice("mode_selection", self.mode_selection, ("stage", "step"))

    def signal_for(self, system) -> str:
        """The setting's signal name for a system.

        Parameters
        ----------
        system : OneDOF or TwoDOF
            The system of the run.

        Returns
        -------
        str
            The signal itself where the system has it (``"x1"`` for the
            two-DOF system), else the body's of the same kind (``"x"`` for the
            one-DOF system).
        """
        names = system.coordinates if self.signal[0] == "x" else system.velocities
        return self.signal if self.signal in names else names[0]

    def label(self) -> str:
        """Short description for tables.

        Returns
        -------
        str
        """
        mean = "mean removed" if self.remove_mean else "mean kept"
        return (
            f"{self.sample_dt:g} s x {self.n_fft}, {self.signal}, {self.record}, {mean}, "
            f"mode per {self.mode_selection}"
        )


def mode_spectrum(traj: Trajectory, mode: str, setting: SpectrumSetting):
    """Amplitude spectrum of one mode's separated data under ``setting``.

    Parameters
    ----------
    traj : Trajectory
        The run.
    mode : {"flight", "ground", "total"}
        Which data.
    setting : SpectrumSetting
        The analysis setting.

    Returns
    -------
    freqs, amplitude : ndarray
        As :func:`amplitude_spectrum`.

    Raises
    ------
    ValueError
        When a ``first`` record is asked of a run too short to fill ``n_fft``
        samples.
    """
    every = int(round(setting.sample_dt / traj.dt))
    if every < 1 or abs(every * traj.dt - setting.sample_dt) > 1e-9:
        raise ValueError(
            f"sample_dt = {setting.sample_dt!r} s must be a multiple of the run's "
            f"sample interval {traj.dt!r} s"
        )
    rec = separate(traj, mode, setting.signal_for(traj.system), every=every)
    if setting.record == "first" and rec.size < setting.n_fft:
        raise ValueError(
            f"the {mode} record has {rec.size} samples, fewer than n_fft = {setting.n_fft}: "
            "simulate longer"
        )
    return amplitude_spectrum(rec, setting.sample_dt, setting.n_fft, setting.remove_mean)


class ModeSpectrum(NamedTuple):
    """The spectrum of one mode's separated data and its peaks.

    Attributes
    ----------
    freqs : ndarray
        Bin frequencies in Hz.
    amplitude : ndarray
        Amplitudes (m for a displacement signal).
    top : ndarray
        The strongest peaks in Hz, strongest first, DC included.
    most : float
        The most dominant frequency: the strongest peak above 0 Hz.
    """

    freqs: np.ndarray
    amplitude: np.ndarray
    top: np.ndarray
    most: float


def dominant(freqs, amplitude, n):
    """The strongest peaks of a spectrum and its most dominant frequency.

    Parameters
    ----------
    freqs, amplitude : ndarray
        A spectrum, as :func:`amplitude_spectrum` returns it.
    n : int
        Number of peaks to keep.

    Returns
    -------
    tuple
        ``(top, most)``: the ``n`` strongest peaks in Hz (strongest first, DC
        included) and the strongest peak above 0 Hz (NaN when there is none).
    """
    idx = peaks(amplitude)
    non_dc = idx[idx > 0]
    return freqs[idx[:n]], float(freqs[non_dc[0]]) if non_dc.size else float("nan")


def period_diagram(traj: Trajectory):
    """Mode against time as a step function.

    Parameters
    ----------
    traj : Trajectory
        The run.

    Returns
    -------
    t, mode : ndarray
        Switch times (interpolated between samples) and the mode from each:
        1 in flight, 0 in ground.
    """
    iv = mode_intervals(traj)
    t = np.concatenate([iv.start, [iv.end[-1]]])
    mode = np.concatenate([(~iv.ground).astype(float), [float(not iv.ground[-1])]])
    return t, mode
