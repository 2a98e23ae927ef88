"""Parameter maps: a quantity over a grid of any of K2, h, M1, M2, K1 and C2,
computed as Dask tasks and written chunk by chunk to a Zarr store.

:func:`~bouncing.maps.engine.compute_map` runs (or resumes) a map and returns a
:class:`~bouncing.maps.engine.MapRun` whose ``dataset`` is an xarray Dataset;
:func:`~bouncing.maps.store.open_map` reads a store back. The quantities are in
:data:`~bouncing.maps.quantities.QUANTITIES`; the grid rules in
:mod:`bouncing.maps.grid`. A map's values do not depend on the number of
workers, threads or the chunk size: every drop runs the same scalar code.
"""

from .engine import TASK_SECONDS, MapRun, cached_map, code_fingerprint, compute_map, provenance
from .grid import PARAMETERS, UNITS, MapGrid, map_grid, parse_range
from .quantities import QUANTITIES, MapSettings, Quantity, Variable, map_settings
from .store import MapStore, open_map

__all__ = [
    "compute_map",
    "cached_map",
    "open_map",
    "MapRun",
    "MapGrid",
    "map_grid",
    "parse_range",
    "PARAMETERS",
    "UNITS",
    "QUANTITIES",
    "Quantity",
    "Variable",
    "MapSettings",
    "map_settings",
    "MapStore",
    "TASK_SECONDS",
    "code_fingerprint",
    "provenance",
]
