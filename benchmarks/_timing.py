"""The one repetition rule of every benchmark: the median of at least five runs,
for the measured code and its baseline alike, in the same process."""

from __future__ import annotations

import statistics
import time

REPEAT = 5


def median_time(func, repeat=REPEAT):
    """Median wall time of ``func()`` over ``repeat`` runs, and its last result.

    Parameters
    ----------
    func : callable
        The work, called with no arguments.
    repeat : int, optional
        Runs (at least 5).

    Returns
    -------
    tuple
        ``(seconds, result)``.
    """
    if repeat < REPEAT:
        raise ValueError(f"repeat must be >= {REPEAT}, got {repeat}")
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = func()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out
