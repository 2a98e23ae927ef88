"""The parameter maps more than one page shows, each computed once (:mod:`bouncing.maps`)."""

from __future__ import annotations

from functools import cache

from ..lyapunov import DURATION
from ..maps import cached_map
from ..sweep import MAP_HEIGHTS, MAP_K2

__all__ = ["exponent_map"]


@cache
def exponent_map():
    """Exact-flow largest exponent over MAP_HEIGHTS x MAP_K2 (the Beyond page's map,
    the orbits page's background).

    Returns
    -------
    xarray.Dataset
        The "lyapunov" map over (h, K2) at the exponents' run length, from its Zarr store.
    """
    run = cached_map("beyond_exponent_map", "lyapunov", K2=MAP_K2, h=MAP_HEIGHTS,
                     duration=DURATION)  # fmt: skip
    return run.dataset
