"""Spectra of the separated flight-mode and ground-mode data (thesis
Chapter 3): separation, amplitude spectrum and peak picking.

The thesis joins the samples of each mode end to end "as if continuous" and
transforms them with an FFT. Its frequencies are multiples of 100/1024 Hz,
consistent with, e.g., 1024 points sampled every 0.01 s. The defaults here
are that setting.
"""

from __future__ import annotations

import numpy as np

from ._validation import check_choice, check_positive
from .trajectory import Trajectory

__all__ = ["separate", "amplitude_spectrum", "peaks", "SIGNALS"]

#: Signal names: displacement or velocity of the body (1) or foot (2).
SIGNALS = ("x1", "v1", "x2", "v2", "x", "v")


def _signal(traj, signal):
    check_choice("signal", signal, SIGNALS)
    if traj.system.dof == 1 and signal not in ("x", "v"):
        raise ValueError(f"signal must be 'x' or 'v' for a one-DOF trajectory, got {signal!r}")
    if traj.system.dof == 2 and signal in ("x", "v"):
        raise ValueError(f"signal must be one of x1, v1, x2, v2 for a two-DOF run, got {signal!r}")
    col = 0 if signal in ("x", "v") else int(signal[1]) - 1
    return (traj.x if signal[0] == "x" else traj.v)[:, col]


def separate(traj: Trajectory, mode: str, signal: str = "x1", every: int = 1) -> np.ndarray:
    """Samples of one mode joined end to end, as the thesis does.

    Parameters
    ----------
    traj : Trajectory
    mode : {"flight", "ground", "total"}
        Which samples to keep ("total": all, no separation).
    signal : str, optional
        ``x1``, ``v1``, ``x2``, ``v2`` (two-DOF) or ``x``, ``v`` (one-DOF).
    every : int, optional
        Keep every ``every``-th sample of the run before separating (the
        sampling interval of the record is then ``every * traj.dt``).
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

    Returns
    -------
    freqs, amplitude : ndarray
        Frequencies in Hz (bin spacing ``1 / (n_fft dt)``) and amplitudes.
    """
    dt = check_positive("dt", dt)
    if isinstance(n_fft, bool) or not isinstance(n_fft, (int, np.integer)) or n_fft < 2:
        raise ValueError(f"n_fft must be an integer >= 2, got {n_fft!r}")
    x = np.asarray(samples, dtype=float)[:n_fft]
    if x.size == 0:
        raise ValueError("samples must not be empty")
    if not np.all(np.isfinite(x)):
        raise ValueError("samples must be finite")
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
    """
    a = np.asarray(amplitude, dtype=float)
    if a.ndim != 1 or a.size < 3:
        raise ValueError("amplitude must be a 1-D spectrum of at least 3 bins")
    inner = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] > a[2:])) + 1
    idx = inner
    if include_dc and a[0] > a[1]:
        idx = np.concatenate([[0], inner])
    order = np.lexsort((idx, -a[idx]))
    ranked = idx[order]
    return ranked if n is None else ranked[: int(n)]
