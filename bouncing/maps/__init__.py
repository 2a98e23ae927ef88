"""Parameter maps: a quantity over a grid of any of K2, h, M1, M2, K1 and C2,
computed as Dask tasks and written chunk by chunk to a Zarr store.

:func:`~bouncing.maps.engine.compute_map` runs (or resumes) a map and returns a
:class:`~bouncing.maps.engine.MapRun` whose ``dataset`` is an xarray Dataset;
:func:`~bouncing.maps.store.open_map` reads a store back. The quantities are in
:data:`~bouncing.maps.quantities.QUANTITIES`; the grid rules in
:mod:`bouncing.maps.grid`. A map's values do not depend on the number of
workers, threads or the chunk size: every drop runs the same scalar code.
"""

from importlib import import_module as _import_module

#: Each public name and its module: xarray, zarr and dask load with the engine
#: and the store, on first use, so the grid's range parser costs nothing.
_NAMES = {
    "TASK_SECONDS": "engine", "MapRun": "engine", "cached_map": "engine",
    "code_fingerprint": "engine", "compute_map": "engine", "provenance": "engine",
    "PARAMETERS": "grid", "UNITS": "grid", "MapGrid": "grid", "map_grid": "grid",
    "parse_range": "grid", "QUANTITIES": "quantities", "MapSettings": "quantities",
    "Quantity": "quantities", "Variable": "quantities", "map_settings": "quantities",
    "MapStore": "store", "open_map": "store",
}  # fmt: skip


def __getattr__(name: str):
    if name not in _NAMES:
        raise AttributeError(f"module 'bouncing.maps' has no attribute {name!r}")
    value = getattr(_import_module(f".{_NAMES[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted([*globals(), *__all__])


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
