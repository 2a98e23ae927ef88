"""The Zarr store of a map: created whole, filled chunk by chunk, read back only
where a chunk is known complete.

A store holds the coordinates, the fixed parameters (0-d arrays), one array per
variable (chunked as the grid), and ``chunk_digest``: one 64-bit digest per
chunk of the grid, written after the chunk's data. A chunk counts as done only
when its digest is set and equals the digest of the data read back, so a chunk
cut short by a kill, or deleted or truncated later, is computed again and never
read as data. The store's attributes hold the map's specification; a store made
with another grid, quantity, settings or code is refused. The metadata is
consolidated into the root's ``zarr.json`` when the store is made; nothing
changes it afterwards (chunks write data only), so ``xr.open_zarr(path)`` reads
it in one go, finished or resumed.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
import xarray as xr
import zarr

from .grid import NAMES, UNITS, MapGrid
from .quantities import QUANTITIES

__all__ = ["FORMAT", "MapStore", "open_map"]

#: Version of this layout (part of the specification a store is checked against).
FORMAT = 1
#: Name of the array of chunk digests.
DIGEST = "chunk_digest"


def _digest(chunk_id, arrays: dict, names) -> int:
    """64 bits of the SHA-256 of a chunk's index and data (0 is kept for "not done")."""
    h = hashlib.sha256(json.dumps(list(chunk_id)).encode())
    for name in names:
        a = np.ascontiguousarray(arrays[name])
        h.update(a.dtype.str.encode())
        h.update(a.tobytes())
    return int.from_bytes(h.digest()[:8], "little") or 1


class MapStore:
    """A map's Zarr store on disk (see the module docstring).

    Parameters
    ----------
    path : str or Path
        The store's directory.
    spec : dict
        The map's specification (grid, settings, code), as JSON values.
    grid : MapGrid
        The grid the specification describes.
    """

    def __init__(self, path, spec: dict, grid: MapGrid):
        self.path = Path(path)
        self.spec = spec
        self.grid = grid
        self.variables = QUANTITIES[spec["settings"]["quantity"]].variables
        self._root = None

    # creation and checking ------------------------------------------------

    def prepare(self, overwrite: bool = False, attrs: dict | None = None) -> None:
        """Create the store, or check that the one at ``path`` is this map's.

        Parameters
        ----------
        overwrite : bool, optional
            Replace a store (or directory) of another map instead of refusing.
        attrs : dict, optional
            Provenance attributes written on creation.

        Returns
        -------
        None

        Raises
        ------
        ValueError
            For a path that holds something else, or a store of another map.
        """
        if self.path.exists():
            problem = self._mismatch()
            if problem is None:
                return
            if not overwrite:
                raise ValueError(
                    f"out: {self.path} {problem}; refusing to touch it (give --overwrite, or "
                    "overwrite=True, to replace it)"
                )
            shutil.rmtree(self.path) if self.path.is_dir() else self.path.unlink()
        self._create(attrs or {})

    def _mismatch(self):
        """Why the existing store is not this map's, or None."""
        try:
            stored = zarr.open_group(str(self.path), mode="r").attrs.get("bouncing_map")
        except Exception:  # noqa: BLE001  (anything unreadable is "not a store")
            return "is not a bouncing map store"
        if stored is None:
            return "is not a bouncing map store"
        for key, part in _PARTS:
            a, b = stored.get(key, {}), self.spec.get(key, {})
            if part is not None:
                a, b = a.get(part), b.get(part)
            if a != b:
                what = part or key
                return f"holds a map with another {what} ({_short(a)}, not {_short(b)})"
        return None

    def _create(self, attrs: dict) -> None:
        """Build the whole store in a temporary directory, then move it into place."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{self.path.name}.", dir=self.path.parent))
        try:
            g = self.grid
            root = zarr.open_group(str(tmp / "s"), mode="w", zarr_format=3,
                                   attributes={"bouncing_map": self.spec, **attrs})  # fmt: skip
            for d in g.dims:
                a = root.create_array(d, shape=(g.coords[d].size,), dtype="f8",
                                      dimension_names=[d], attributes=_param_attrs(d))  # fmt: skip
                a[:] = g.coords[d]
            for k, v in g.fixed.items():
                a = root.create_array(k, shape=(), dtype="f8", attributes=_param_attrs(k))
                a[()] = v
            for v in self.variables:
                root.create_array(
                    v.name, shape=g.shape, chunks=g.chunks, dtype=v.dtype, fill_value=v.fill,
                    dimension_names=list(g.dims), attributes=_variable_attrs(v, g),
                )  # fmt: skip
            root.create_array(
                DIGEST, shape=g.chunk_grid, chunks=(1,) * len(g.dims), dtype="u8",
                fill_value=0, dimension_names=[f"chunk_{d}" for d in g.dims],
                attributes={"long_name": "digest of each complete chunk"},
            )  # fmt: skip
            _consolidate(tmp / "s")
            os.replace(tmp / "s", self.path)  # the store appears whole or not at all
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    # chunks ----------------------------------------------------------------

    @property
    def root(self):
        if self._root is None:
            self._root = zarr.open_group(str(self.path), mode="r+")
        return self._root

    def done(self) -> set:
        """The chunks whose data read back matches their digest.

        Returns
        -------
        set of tuple
            Their index tuples.
        """
        digests = np.asarray(self.root[DIGEST][...])
        marked = [c for c in self.grid.chunk_ids() if int(digests[c]) != 0]
        if not marked:
            return set()
        names = [v.name for v in self.variables]
        whole = {}
        for name in names:
            try:
                whole[name] = np.asarray(self.root[name][...])
            except Exception:  # noqa: BLE001  (a truncated chunk: read chunk by chunk below)
                whole[name] = None
        out = set()
        for c in marked:
            region = self.grid.region(c)
            try:
                arrays = {n: (whole[n][region] if whole[n] is not None
                              else np.asarray(self.root[n][region])) for n in names}  # fmt: skip
            except Exception:  # noqa: BLE001  (unreadable: not done)
                continue
            if _digest(c, arrays, names) == int(digests[c]):
                out.add(c)
        return out

    def write(self, chunk_id, flat: dict) -> None:
        """Write one chunk's variables, then its digest.

        Parameters
        ----------
        chunk_id : tuple of int
            The chunk.
        flat : dict
            Each variable's values over the chunk's points, flat in C order.

        Returns
        -------
        None
        """
        region = self.grid.region(chunk_id)
        shape = tuple(s.stop - s.start for s in region)
        arrays = {v.name: np.asarray(flat[v.name], dtype=v.dtype).reshape(shape)
                  for v in self.variables}  # fmt: skip
        for name, a in arrays.items():
            self.root[name][region] = a
        digest = _digest(chunk_id, arrays, list(arrays))
        cell = tuple(slice(i, i + 1) for i in chunk_id)
        self.root[DIGEST][cell] = np.full((1,) * len(chunk_id), digest, dtype="u8")


#: What a store must share with the map asked for, in the order the refusal names it.
_PARTS = (("format", None), ("settings", "quantity"), ("settings", "method"),
          ("settings", "duration"), ("settings", "dt"), ("grid", "dims"), ("grid", "coords"),
          ("grid", "fixed"), ("grid", "chunks"), ("code", None))  # fmt: skip


def _consolidate(path: Path) -> None:
    """Consolidate the metadata of every array into the root group's ``zarr.json``."""
    with warnings.catch_warnings():  # zarr's note that format 3 has no spec for it yet
        warnings.filterwarnings("ignore", "Consolidated metadata is currently not part")
        zarr.consolidate_metadata(str(path))


def _variable_attrs(v, grid: MapGrid) -> dict:
    """Units and name; the fixed parameters as coordinates; CF flags for a code."""
    attrs = {"units": v.units, "long_name": v.long_name}
    if grid.fixed:
        attrs["coordinates"] = " ".join(grid.fixed)
    if v.flags:
        attrs["flag_values"] = list(range(len(v.flags)))
        attrs["flag_meanings"] = " ".join(f.replace(" ", "_") for f in v.flags)
    return attrs


def _param_attrs(name: str) -> dict:
    return {"units": UNITS[name], "long_name": NAMES[name]}


def _short(value) -> str:
    text = json.dumps(value)
    return text if len(text) <= 80 else text[:77] + "..."


def open_map(path, allow_incomplete: bool = False) -> xr.Dataset:
    """Read a map's store as an xarray Dataset, in memory.

    Parameters
    ----------
    path : str or Path
        The store.
    allow_incomplete : bool, optional
        Return a map with chunks still missing, their points masked (NaN for
        floats, the fill value for codes) instead of refusing.

    Returns
    -------
    xarray.Dataset
        The variables over the grid's coordinates, with the fixed parameters as
        scalar coordinates and the units, definition and provenance as attributes.

    Raises
    ------
    ValueError
        For a path that is not a map's store, or one with chunks missing (unless
        ``allow_incomplete``).
    """
    path = Path(path)
    try:
        spec = zarr.open_group(str(path), mode="r").attrs["bouncing_map"]
    except Exception:  # noqa: BLE001
        raise ValueError(f"path: {path} is not a bouncing map store") from None
    grid = MapGrid.from_json(spec["grid"])
    store = MapStore(path, spec, grid)
    done = store.done()
    missing = [c for c in grid.chunk_ids() if c not in done]
    if missing and not allow_incomplete:
        raise ValueError(
            f"path: {path} is incomplete ({len(missing)} of {len(grid.chunk_ids())} chunks "
            "missing); run the same map again to finish it, or pass allow_incomplete=True"
        )
    ds = xr.open_zarr(str(path), consolidated=False).drop_vars(DIGEST)
    if missing:  # read only the complete chunks: a damaged one may not even decode
        done_ids = [c for c in grid.chunk_ids() if c in done]
        for v in store.variables:
            values = np.full(grid.shape, v.fill, dtype=v.dtype)
            for c in done_ids:
                region = grid.region(c)
                values[region] = store.root[v.name][region]
            ds[v.name] = (grid.dims, values, ds[v.name].attrs)
    ds = ds[[v.name for v in store.variables]].load()  # the quantity's order, whatever the disk's
    ds.attrs["chunks_missing"] = len(missing)
    return ds
