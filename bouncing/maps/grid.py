"""The grid of a parameter map: which parameters vary, over which values.

A map varies any of the two-DOF system's parameters and the dropping height,
each over a 1-D coordinate array, and holds the others fixed. The varying ones
become the dimensions of the result, always in the order of
:data:`PARAMETERS` (so ``h`` comes before ``K2`` and a map over both is indexed
``[h, K2]``, as the book's figures are drawn). The grid is cut into chunks: one
chunk is one task of the engine and one chunk of every array in the store.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import check_array, check_positive
from ..models import THESIS_TWO_DOF

__all__ = ["PARAMETERS", "UNITS", "NAMES", "DEFAULTS", "MapGrid", "map_grid", "parse_range"]

#: The parameters a map can vary, in the order of the result's dimensions.
PARAMETERS = ("C2", "K1", "M2", "M1", "h", "K2")
#: Their units.
UNITS = {"C2": "N s/m", "K1": "N/m", "M2": "kg", "M1": "kg", "h": "m", "K2": "N/m"}
#: Their names in the thesis's vocabulary.
NAMES = {
    "C2": "foot damping",
    "K1": "leg stiffness",
    "M2": "foot mass",
    "M1": "body mass",
    "h": "dropping height",
    "K2": "foot stiffness",
}
#: Values of the parameters a map does not vary (the thesis's system, dropped from 0.5 m).
DEFAULTS = {
    "C2": THESIS_TWO_DOF.C2,
    "K1": THESIS_TWO_DOF.K1,
    "M2": THESIS_TWO_DOF.M2,
    "M1": THESIS_TWO_DOF.M1,
    "h": 0.5,
    "K2": THESIS_TWO_DOF.K2,
}


def parse_range(name: str, text: str, single: bool = True) -> np.ndarray:
    """Parse one value or ``start:stop:step`` (stop included) for parameter ``name``.

    The one range parser of the command line (the ``map``, ``sweep`` and
    ``lyapunov`` commands).

    Parameters
    ----------
    name : str
        The parameter, named in every error.
    text : str
        ``"0.5"`` or ``"100:4000:5"``.
    single : bool, optional
        Whether one value is allowed (the map's fixed parameters) or only a range.

    Returns
    -------
    ndarray
        The values, ``start, start + step, ...`` up to and including ``stop``.

    Raises
    ------
    ValueError
        For malformed or non-finite text, a step that is not > 0 and an empty range.
    """
    parts = str(text).split(":")
    if len(parts) not in ((1, 3) if single else (3,)):
        form = "a number or start:stop:step" if single else "start:stop:step (e.g. 100:4000:5)"
        raise ValueError(f"{name} must be {form}, got {text!r}")
    try:
        numbers = [float(p) for p in parts]
    except ValueError:
        count = "numbers" if single else "three numbers"
        raise ValueError(f"{name} must contain {count} (start:stop:step), got {text!r}") from None
    numbers = check_array(name, numbers, label=f"{name} {text!r}").tolist()
    if len(numbers) == 1:
        return np.array(numbers)
    start, stop, step = numbers
    if step <= 0:
        raise ValueError(f"{name} step must be > 0, got {step:g} in {text!r}")
    if stop < start:
        raise ValueError(
            f"{name} range {text!r} is empty: stop must be >= start (stop {stop:g} < {start:g})"
        )
    n = int(math.floor((stop - start) / step + 1e-9)) + 1
    # start + step * i, then rounded to the digits written, so 0.1:1.0:0.3 ends at 1.0
    # exactly (not 0.9999999999999999) and a coordinate can be selected by its value
    digits = max(_decimals(parts[0]), _decimals(parts[2]))
    return np.round(start + step * np.arange(n), digits)


def _decimals(text: str) -> int:
    """Digits after the decimal point as written (``"2.5e-3"`` has 4)."""
    mantissa, _, exponent = text.strip().lower().partition("e")
    written = len(mantissa.partition(".")[2])
    return max(0, written - int(exponent or 0))


def _check_values(name: str, values) -> np.ndarray:
    bound = "nonnegative" if name == "C2" else "positive"
    label = f"{name} ({NAMES[name]})"
    return check_array(
        name, values, scalar=True, bound=bound, unit=UNITS[name], label=label, distinct=True
    )


@dataclass(frozen=True, eq=False)
class MapGrid:
    """The points of a map and how they are cut into chunks.

    Attributes
    ----------
    dims : tuple of str
        The varying parameters, in :data:`PARAMETERS` order.
    coords : dict
        Each varying parameter's values (1-D float arrays).
    fixed : dict
        The value of every other parameter.
    chunks : tuple of int
        Points per chunk along each dimension.
    """

    dims: tuple  # the varying parameters, in PARAMETERS order
    coords: dict  # name -> 1-D ndarray of its values
    fixed: dict  # name -> float, the parameters held fixed
    chunks: tuple  # points per chunk along each dimension

    @property
    def shape(self) -> tuple:
        """Points along each dimension."""
        return tuple(self.coords[d].size for d in self.dims)

    @property
    def size(self) -> int:
        """Number of drops."""
        return math.prod(self.shape)

    @property
    def chunk_grid(self) -> tuple:
        """Chunks along each dimension."""
        return tuple(-(-n // c) for n, c in zip(self.shape, self.chunks, strict=True))

    def chunk_ids(self) -> list:
        """Every chunk's index tuple, in C order.

        Returns
        -------
        list of tuple of int
        """
        return [tuple(int(i) for i in ix) for ix in np.ndindex(*self.chunk_grid)]

    def region(self, chunk_id) -> tuple:
        """The slices of the arrays that a chunk covers.

        Parameters
        ----------
        chunk_id : tuple of int
            The chunk.

        Returns
        -------
        tuple of slice
        """
        return tuple(
            slice(i * c, min((i + 1) * c, n))
            for i, c, n in zip(chunk_id, self.chunks, self.shape, strict=True)
        )

    def points(self, chunk_id) -> dict:
        """Every parameter's value at each point of a chunk.

        Parameters
        ----------
        chunk_id : tuple of int
            The chunk.

        Returns
        -------
        dict
            Each of C2, K1, M2, M1, h and K2 as a flat array (C order).
        """
        region = self.region(chunk_id)
        axes = [self.coords[d][r] for d, r in zip(self.dims, region, strict=True)]
        mesh = np.meshgrid(*axes, indexing="ij") if axes else []
        n = math.prod(a.size for a in axes)
        out = {d: np.ascontiguousarray(m.ravel()) for d, m in zip(self.dims, mesh, strict=True)}
        out.update({k: np.full(n, v) for k, v in self.fixed.items()})
        return out

    def describe(self) -> str:
        """The dimensions and their sizes, in words.

        Returns
        -------
        str
            E.g. ``141 h x 781 K2``.
        """
        return " x ".join(f"{self.coords[d].size} {d}" for d in self.dims) or "1 point"

    @classmethod
    def from_json(cls, g: dict) -> MapGrid:
        """The grid a store's attributes describe (the inverse of :meth:`to_json`).

        Parameters
        ----------
        g : dict
            As written by :meth:`to_json`.

        Returns
        -------
        MapGrid
        """
        coords = {d: np.asarray(g["coords"][d], dtype=float) for d in g["dims"]}
        return cls(tuple(g["dims"]), coords, dict(g["fixed"]), tuple(g["chunks"]))

    def to_json(self) -> dict:
        """The grid as plain JSON values (for the store's attributes).

        Returns
        -------
        dict
        """
        return {
            "dims": list(self.dims),
            "coords": {d: [float(v) for v in self.coords[d]] for d in self.dims},
            "fixed": {k: float(v) for k, v in self.fixed.items()},
            "chunks": list(self.chunks),
        }


def _chunks(shape: tuple, per_chunk: int) -> tuple:
    """Whole trailing dimensions while they fit in ``per_chunk`` points, then an even split."""
    chunks = [1] * len(shape)
    budget = max(1, int(per_chunk))
    for axis in range(len(shape) - 1, -1, -1):
        n = shape[axis]
        if n <= budget:
            chunks[axis] = n
            budget //= n
        else:
            pieces = -(-n // budget)
            chunks[axis] = -(-n // pieces)  # equal pieces, not one full and one small
            break
    return tuple(chunks)


def map_grid(per_chunk: int, **values) -> MapGrid:
    """Make the grid of a map from each parameter's value(s).

    Parameters
    ----------
    per_chunk : int
        Drops per chunk (a chunk is cut to at most this many points).
    **values : float or array_like
        Any of C2, K1, M2, M1, h and K2 (units in :data:`UNITS`). A parameter
        with more than one value is a dimension; one value, or one left out,
        is fixed (at :data:`DEFAULTS` if left out).

    Returns
    -------
    MapGrid

    Raises
    ------
    ValueError
        For an unknown parameter, or values that are empty, repeated,
        non-finite or out of range (masses and stiffnesses > 0, h > 0, C2 >= 0).
    """
    unknown = sorted(set(values) - set(PARAMETERS))
    if unknown:
        raise ValueError(f"unknown map parameter {unknown[0]!r}; allowed: {', '.join(PARAMETERS)}")
    per_chunk = int(check_positive("per_chunk", per_chunk))
    coords, fixed = {}, {}
    for name in PARAMETERS:
        a = _check_values(name, values.get(name, DEFAULTS[name]))
        if a.size > 1:
            coords[name] = a
        else:
            fixed[name] = float(a[0])
    dims = tuple(coords)
    shape = tuple(coords[d].size for d in dims)
    return MapGrid(dims=dims, coords=coords, fixed=fixed, chunks=_chunks(shape, per_chunk))
