"""Independent tasks on threads, results in order.

For loops whose work runs without the GIL: the compiled exact solver
(``nogil``) and numpy's array operations. Each task computes from its own
inputs only, so the results are the same bits on one thread or many; only the
wall time changes.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

__all__ = ["ordered_map"]


def ordered_map(func, items, workers=None) -> list:
    """``[func(x) for x in items]``, the calls spread over threads.

    Parameters
    ----------
    func : callable
        A function of one item that touches no shared state.
    items : iterable
        The items.
    workers : int, optional
        Threads (default the machine's cores; 1 runs the plain loop).

    Returns
    -------
    list
        ``func(x)`` per item, in the items' order.
    """
    items = list(items)
    n = min(len(items), (os.cpu_count() or 1) if workers is None else int(workers))
    if n <= 1:
        return [func(x) for x in items]
    with ThreadPoolExecutor(max_workers=n) as pool:
        return list(pool.map(func, items))
