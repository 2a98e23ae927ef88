"""The engine of the maps: chunks as Dask tasks, results written as they arrive.

:func:`compute_map` checks everything first (grid, settings, output path),
creates the store or checks the existing one, and submits one task per chunk
not yet done to a ``dask.distributed`` scheduler: by default a local cluster
started for the call (one worker process per core, or one worker thread in this
process for ``workers=1``), or an existing cluster at ``scheduler``. Workers only
compute; this process writes each chunk to the store as it arrives, so workers
need no shared file system. Each task carries about a second of work (at least
half a second on this machine), so scheduling costs stay a few per cent.
"""

from __future__ import annotations

import hashlib
import logging
import os
import subprocess
import tempfile
import time
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np
import xarray as xr

from .._validation import check_positive
from ..diskcache import code_fingerprint, locked
from .grid import MapGrid, map_grid
from .quantities import QUANTITIES, MapSettings, compute_points, map_settings
from .store import FORMAT, MapStore, open_map

__all__ = ["TASK_SECONDS", "MapRun", "compute_map", "cached_map", "code_fingerprint", "provenance"]

#: Work per task the chunks are sized for, in s on one core of this machine.
TASK_SECONDS = 1.0
_PACKAGE = Path(__file__).resolve().parents[1]


def provenance() -> dict:
    """Package version, git commit (when in a checkout) and code fingerprint.

    Returns
    -------
    dict
    """
    try:
        version = metadata.version("bouncing")
    except metadata.PackageNotFoundError:
        version = "unknown"
    commit = "none"
    try:
        run = subprocess.run(["git", "-C", str(_PACKAGE), "rev-parse", "HEAD"],
                             capture_output=True, text=True, timeout=10, check=True)  # fmt: skip
        commit = run.stdout.strip()
        dirty = subprocess.run(["git", "-C", str(_PACKAGE), "diff", "--quiet", "HEAD", "--", "."],
                               capture_output=True, timeout=10)  # fmt: skip
        commit += " (modified)" if dirty.returncode else ""
    except (OSError, subprocess.SubprocessError):
        pass
    return {
        "bouncing_version": version,
        "git_commit": commit,
        "code_fingerprint": code_fingerprint(),
    }


@dataclass(frozen=True, eq=False)
class MapRun:
    """What one call of :func:`compute_map` did.

    Attributes
    ----------
    path : Path
        The store.
    dataset : xarray.Dataset
        The complete map, read back from the store.
    computed, reused : int
        Chunks computed by this call and found done in the store.
    seconds : float
        Wall time of the computation in s (store set-up and read-back excluded).
    task_seconds : float
        Sum of the tasks' own compute times in s.
    workers : int
        Workers that ran the tasks.
    trajectory_seconds : float
        Simulated seconds of the drops computed by this call.
    """

    path: Path
    dataset: xr.Dataset
    computed: int
    reused: int
    seconds: float
    task_seconds: float
    workers: int
    trajectory_seconds: float

    def summary(self) -> str:
        """One line: what was written, what was reused, how fast.

        Returns
        -------
        str
        """
        ds = self.dataset
        q = ds.attrs["quantity"]
        rate = self.trajectory_seconds / self.seconds if self.seconds > 0 else 0.0
        text = (
            f"{q}: {ds[QUANTITIES[q].variables[0].name].size} drops ({ds.attrs['grid']}) "
            f"in {self.path}; "
            f"{self.computed} chunks computed, {self.reused} reused, in {self.seconds:.1f} s "
            f"on {self.workers} worker{'s' if self.workers != 1 else ''}"
        )
        if self.trajectory_seconds:
            text += f" ({rate:.3g} trajectory-s/s)"
        flags = QUANTITIES[q].variables
        coded = next((v for v in flags if v.flags), None)
        if coded is not None:
            values = ds[coded.name].values.ravel()
            shares = [f"{name} {np.count_nonzero(values == i) / values.size:.0%}"
                      for i, name in enumerate(coded.flags)]  # fmt: skip
            text += "; " + ", ".join(shares)
        return text


def _check_out(out, overwrite: bool) -> Path:
    """The output path, if a store can be made or found there."""
    path = Path(out)
    if path.exists() and not path.is_dir() and not overwrite:
        raise ValueError(f"out: {path} is a file, not a map store (give --overwrite to replace it)")
    parent = path.parent  # a bare name's parent is Path(".")
    while not parent.exists():
        parent = parent.parent
    try:  # the one sure test of writability: make (and remove) a directory there
        if not parent.is_dir():
            raise OSError(f"{parent} is not a directory")
        os.rmdir(tempfile.mkdtemp(prefix=".bouncing-write-test.", dir=parent))
    except OSError as exc:
        raise ValueError(f"out: cannot write {path} ({exc})") from None
    return path


def _task(spec: dict, chunk_id: tuple, threads: int):
    """One chunk of a map on a worker: the values, the worker's code and the time taken."""
    import numba  # noqa: PLC0415  (the worker's own thread count, per task thread)

    numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    grid = MapGrid.from_json(spec["grid"])
    start = time.perf_counter()
    values = compute_points(grid.points(chunk_id), MapSettings(**spec["settings"]))
    return chunk_id, values, code_fingerprint(), time.perf_counter() - start


def _client(scheduler, workers):
    """A client of the cluster at ``scheduler``, or of a local cluster made for the call."""
    from distributed import Client, LocalCluster  # noqa: PLC0415  (only when work is due)

    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except OSError as exc:
            raise ValueError(f"scheduler: cannot reach {scheduler!r} ({exc})") from None
        return client, None
    # one worker: a thread of this process (no start-up); more: one process each, on loopback
    where = {"processes": True, "host": "127.0.0.1"} if workers > 1 else {"processes": False}
    # no dashboard, but the scheduler's HTTP server (health and metrics routes) still
    # starts, on port 8787 unless told: with a second cluster running (two notebooks
    # of a parallel build) it warned "Port 8787 is already in use" on stderr. The
    # workers log only CRITICAL: a worker whose heartbeat is in flight
    # when the cluster closes logs "Failed to communicate with scheduler during
    # heartbeat" at ERROR (a known race of distributed's shutdown), which reached a
    # notebook cell's stderr; a failing chunk still raises in _gather
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None,
                           scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                           silence_logs=logging.CRITICAL, **where)  # fmt: skip
    return Client(cluster), cluster


def compute_map(
    quantity: str,
    out,
    *,
    method=None,
    duration=None,
    dt=None,
    per_chunk=None,
    scheduler=None,
    workers=None,
    threads: int = 1,
    overwrite: bool = False,
    progress=None,
    **values,
) -> MapRun:
    """Compute a quantity over a grid of parameters into a Zarr store, resuming it if begun.

    Parameters
    ----------
    quantity : str
        A key of :data:`~bouncing.maps.quantities.QUANTITIES`: "lyapunov",
        "sum_std", "area", "bounces", "orbit" or "elliptic".
    out : str or Path
        The store's directory. A store of the same map is resumed: only its
        missing chunks are computed.
    method, duration, dt : optional
        The quantity's solver, simulated time per drop (s) and RK4 step (s);
        defaults are the quantity's (:func:`~bouncing.maps.quantities.map_settings`).
    per_chunk : int, optional
        Drops per chunk (one task). Default: about TASK_SECONDS of work.
    scheduler : str, optional
        Address of a running ``dask.distributed`` scheduler; default a local cluster.
    workers : int, optional
        Workers of the local cluster (default: the machine's cores).
    threads : int, optional
        Compiled-kernel threads per task (results do not depend on it).
    overwrite : bool, optional
        Replace a store of another map at ``out`` instead of refusing.
    progress : callable, optional
        Called as ``progress(done, total)`` in drops, as chunks arrive.
    **values : float or array_like
        The grid: any of C2, K1, M2, M1, h and K2 (:func:`~bouncing.maps.grid.map_grid`).

    Returns
    -------
    MapRun

    Raises
    ------
    ValueError
        Before any work, for bad settings, a bad grid, an unwritable ``out``,
        an unreachable scheduler or a store of another map.
    """
    settings = map_settings(quantity, method, duration, dt)
    q = QUANTITIES[quantity]
    damped = bool(np.any(np.asarray(values.get("C2", 0.0), dtype=float) > 0))
    if per_chunk is None:
        per_chunk = max(1, round(TASK_SECONDS / settings.seconds_per_drop(damped)))
    grid = map_grid(per_chunk, **values)
    if q.undamped_only and (grid.fixed.get("C2", 0.0) > 0 or "C2" in grid.dims):
        raise ValueError(f"C2 must be 0 for quantity {quantity!r} (it needs undamped drops)")
    if scheduler and workers is not None:
        raise ValueError("workers applies to the local cluster only, not with a scheduler")
    workers = int(check_positive("workers", (os.cpu_count() or 1) if workers is None else workers))
    threads = int(check_positive("threads", threads))
    path = _check_out(out, overwrite)
    spec = {"format": FORMAT, "settings": settings.to_json(), "grid": grid.to_json(),
            "code": code_fingerprint()}  # fmt: skip
    store = MapStore(path, spec, grid)
    store.prepare(overwrite, _attributes(settings, grid))
    done = store.done()
    todo = [c for c in grid.chunk_ids() if c not in done]
    sizes = {c: int(np.prod([r.stop - r.start for r in grid.region(c)])) for c in grid.chunk_ids()}
    finished = sum(sizes[c] for c in done)
    if progress is not None:
        progress(finished, grid.size)
    start, task_seconds, used = time.perf_counter(), 0.0, workers
    if todo:
        client, cluster = _client(scheduler, workers)
        try:
            used = len(client.scheduler_info(n_workers=-1)["workers"]) if scheduler else workers
            task_seconds = _gather(client, spec, todo, threads, store, sizes, finished, progress,
                                   grid.size)  # fmt: skip
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    seconds = time.perf_counter() - start
    return MapRun(
        path=path, dataset=open_map(path), computed=len(todo), reused=len(done),
        seconds=seconds, task_seconds=task_seconds, workers=used,
        trajectory_seconds=settings.duration * sum(sizes[c] for c in todo),
    )  # fmt: skip


def cached_map(name: str, quantity: str, **kwargs) -> MapRun:
    """A map in the maps cache: computed once per version of the code, resumed if cut short.

    The store is ``$BOUNCING_MAP_CACHE/<code fingerprint>/<name>.zarr`` (default
    cache: ``bouncing-maps`` in the temporary directory), so the book's pages and a
    re-run of them share one computation, and a code change starts a new store.

    Parameters
    ----------
    name : str
        The store's name.
    quantity : str
        As for :func:`compute_map`.
    **kwargs
        As for :func:`compute_map` (grid and settings).

    Returns
    -------
    MapRun
    """
    root = os.environ.get("BOUNCING_MAP_CACHE") or Path(tempfile.gettempdir()) / "bouncing-maps"
    path = Path(root) / code_fingerprint() / f"{name}.zarr"
    # two processes asking for one map (notebooks run in parallel): the second
    # waits, then finds every chunk stored
    with locked(path):
        return compute_map(quantity, path, **kwargs)


def _gather(client, spec, todo, threads, store, sizes, finished, progress, total) -> float:
    """Submit the chunks, write each as it arrives; the tasks' summed compute time."""
    from distributed import as_completed  # noqa: PLC0415

    tag = hashlib.sha256(repr(spec).encode()).hexdigest()[:8]
    futures = [
        client.submit(
            _task, spec, c, threads, key=f"bouncing-map-{tag}-{'.'.join(map(str, c))}", pure=False
        )  # fmt: skip
        for c in todo
    ]
    busy = 0.0
    for future in as_completed(futures):
        chunk_id, values, fingerprint, seconds = future.result()
        if fingerprint != spec["code"]:
            raise RuntimeError(
                f"a worker runs other bouncing code (fingerprint {fingerprint}, here "
                f"{spec['code']}): install this checkout on every worker"
            )
        store.write(tuple(chunk_id), values)
        future.release()
        busy += seconds
        finished += sizes[tuple(chunk_id)]
        if progress is not None:
            progress(finished, total)
    return busy


def _attributes(settings: MapSettings, grid: MapGrid) -> dict:
    """The Dataset's attributes: what was computed, how, and by which code."""
    return {
        "title": f"{settings.quantity} over {grid.describe()}",
        "quantity": settings.quantity,
        "definition": QUANTITIES[settings.quantity].definition,
        "method": settings.method,
        "duration_s": settings.duration,
        "dt_s": settings.dt,
        "grid": grid.describe(),
        "dims": list(grid.dims),
        "fixed": grid.fixed,
        "chunks": list(grid.chunks),
        **provenance(),
    }
