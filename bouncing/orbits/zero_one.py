"""The 0-1 test for chaos (Gottwald and Melbourne) on a touchdown sequence.

For a scalar sequence ``phi(j)`` and a frequency ``c``, the translation
variables ``p(n) = sum phi(j) cos(j c)``, ``q(n) = sum phi(j) sin(j c)`` stay
bounded for regular dynamics and diffuse for chaotic dynamics. The mean square
displacement ``M(n)``, corrected by its oscillatory term, grows linearly in
``n`` under chaos; ``K_c`` is its correlation with ``n``, and ``K`` the
median over many ``c``: near 1 for chaos, near 0 for regular motion. The
frequencies are fixed (not random), so the test is deterministic.
"""

from __future__ import annotations

import functools

import numpy as np

from .._validation import check_array

__all__ = ["FREQUENCIES", "THRESHOLD", "zero_one_k", "zero_one_label"]

#: The test's frequencies, 100 evenly spaced in (pi/5, 4 pi/5), away from resonance.
FREQUENCIES = np.linspace(np.pi / 5, 4 * np.pi / 5, 100)
#: K above this counts as chaotic.
THRESHOLD = 0.5


def zero_one_k(phi, frequencies=FREQUENCIES) -> float:
    """The 0-1 test's K of a sequence (the median of K_c over the frequencies).

    Parameters
    ----------
    phi : array_like
        The observable at successive touchdowns (at least 100 values).
    frequencies : array_like, optional
        The frequencies c.

    Returns
    -------
    float
        K in [-1, 1]: near 1 for chaos, near 0 for regular motion.
    """
    phi = check_array("phi", phi, min_size=100)
    n_total = phi.size
    ncut = n_total // 10
    c = np.asarray(frequencies, dtype=float)[:, None]
    lags = np.arange(1, ncut + 1)
    cos_jc, sin_jc = _phases(n_total, tuple(c[:, 0]))
    # translation variables of every frequency at once (rows: c)
    p = np.cumsum(phi * cos_jc, axis=1)
    q = np.cumsum(phi * sin_jc, axis=1)
    m = _mean_square_displacement(p, lags) + _mean_square_displacement(q, lags)
    d = m - phi.mean() ** 2 * (1.0 - np.cos(lags * c)) / (1.0 - np.cos(c))
    dc = d - d.mean(axis=1, keepdims=True)
    lc = lags - lags.mean()
    norm = np.sqrt((dc**2).sum(axis=1) * (lc**2).sum())
    kc = np.where(norm > 0.0, (dc * lc).sum(axis=1) / np.where(norm > 0.0, norm, 1.0), 0.0)
    return float(np.median(kc))


@functools.lru_cache(maxsize=4)
def _phases(n_total: int, frequencies: tuple) -> tuple:
    """cos(j c) and sin(j c) for j = 1..n_total (columns) and each c (rows).

    The same for every sequence of a length, so computed once per length (an
    orbit diagram tests thousands of drops of 1000 touchdowns each); read-only.
    """
    jc = np.arange(1, n_total + 1)[None, :] * np.asarray(frequencies)[:, None]
    out = np.cos(jc), np.sin(jc)
    for a in out:
        a.flags.writeable = False
    return out


def _mean_square_displacement(x, lags):
    """mean_j (x[j + n] - x[j])**2 for every lag n, each row of ``x`` at once.

    The cross term sum_j x[j] x[j + n] is an autocorrelation, taken by FFT.
    """
    n_total = x.shape[1]
    sq = x * x
    csum = np.concatenate([np.zeros((x.shape[0], 1)), np.cumsum(sq, axis=1)], axis=1)
    spec = np.fft.rfft(x, 2 * n_total, axis=1)
    auto = np.fft.irfft(spec * np.conj(spec), 2 * n_total, axis=1)[:, lags]
    count = n_total - lags
    head = csum[:, count]  # sum of x[j]**2, j < N - n
    tail = csum[:, -1][:, None] - csum[:, lags]  # sum of x[j]**2, j >= n
    return (head + tail - 2.0 * auto) / count


def zero_one_label(k: float) -> str:
    """The test's verdict.

    Parameters
    ----------
    k : float
        :func:`zero_one_k`'s value.

    Returns
    -------
    str
        "chaotic" when ``k > THRESHOLD``, else "regular".
    """
    return "chaotic" if k > THRESHOLD else "regular"
