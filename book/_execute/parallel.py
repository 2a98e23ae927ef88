"""Execute the book's notebooks on every core into jupyter-cache, before Sphinx reads them.

Jupyter Book (myst-nb's "cache" mode) executes a notebook when Sphinx reads it,
one after another, so a build used one of the machine's cores for its
notebooks. This script runs first (``make book``): it executes every notebook
that has no match in the execution cache, on as many processes as the machine
has cores, and stores each result there exactly as myst-nb does
(``single_nb_execution`` in the notebook's own directory, then
``cache_notebook_bundle``). Sphinx then finds every notebook cached and
executes none.

Results do not depend on the order or the parallelism: a notebook's results
come from :mod:`bouncing.diskcache` and the maps' cache, which compute each one
once however many processes ask at the same time, and the cache is keyed by the
notebook's code as myst-nb keys it.

Two guards for running kernels side by side:

- A kernel's reply is polled for in slices of :data:`POLL_SLICE` seconds,
  not in one wait as long as the cell's timeout. With the machine's cores
  busy, ``zmq.asyncio``'s poll can miss the wake-up of a reply that has
  arrived, and then returns only when its timeout ends. Measured beside a
  busy core: the explorer's widget cell (a burst of comm messages) waited
  out the whole cell timeout in 13 of 25 runs, and its reply was then found
  waiting (nbclient issue 312 reports hangs with ipywidgets too); with the
  slices, in none of 10 (8-15 s each).
- Kernels start one at a time (a lock held from a kernel's launch until it
  answers), a precaution: jupyter_client picks a kernel's ports free and
  the kernel binds them only later, so two starting at once could be given
  the same one.

A notebook that fails here is not stored: its traceback is printed and
Sphinx executes it again as it always did, so this script only ever saves
time.

Usage: ``python book/_execute/parallel.py [--processes N]``.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import multiprocessing
import os
import sys
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from queue import Empty

import nbformat
import yaml
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn
from jupyter_cache.executors.utils import single_nb_execution
from jupyter_client.channels import AsyncZMQSocketChannel
from nbclient import NotebookClient

from bouncing.diskcache import locked

ROOT = Path(__file__).resolve().parents[2]

# Seconds each notebook took on the 2-core machine (fresh clone, session 38,
# December 2026). Used only to start the longest first, so the processes finish
# together; a notebook missing here starts last.
SECONDS = {
    "orbits": 369, "beyond": 288, "spring_selection": 35, "chapter3": 20, "chapter2": 18,
    "appendix_a": 16, "damping_study": 12, "summary": 10, "thesis_index": 7,
    "appendix_b": 7, "explorer": 7, "intro": 3,
}  # fmt: skip


def _settings() -> dict:
    """The execution cache's path and the cell timeout, from ``_config.yml``."""
    execute = yaml.safe_load((ROOT / "_config.yml").read_text())["execute"]
    return {"cache": ROOT / execute["cache"], "timeout": execute["timeout"],
            "allow_errors": execute["allow_errors"]}  # fmt: skip


#: Longest single wait, in s, for a message from a kernel (see the module's docstring).
POLL_SLICE = 1.0


async def _get_msg_in_slices(self, timeout: float | None = None) -> dict:
    """``AsyncZMQSocketChannel.get_msg``, polling at most POLL_SLICE s at a time."""
    deadline = None if timeout is None else time.monotonic() + timeout
    while True:
        wait = POLL_SLICE if deadline is None else min(POLL_SLICE, deadline - time.monotonic())
        if await self.socket.poll(math.ceil(max(wait, 0.0) * 1000)):  # no 0 ms spin
            return await self._recv()
        if deadline is not None and time.monotonic() >= deadline:
            raise Empty


def _worker_setup(lock_path: str) -> None:
    """In a worker: poll kernels in slices, and start kernels one at a time."""
    AsyncZMQSocketChannel.get_msg = _get_msg_in_slices
    _one_kernel_start_at_a_time(lock_path)


def _one_kernel_start_at_a_time(lock_path: str) -> None:
    """Hold ``lock_path`` from a kernel's launch until its client is ready."""
    start = NotebookClient.async_start_new_kernel
    ready = NotebookClient.async_start_new_kernel_client
    held = contextlib.ExitStack()

    async def start_new_kernel(self, **kwargs):
        held.enter_context(locked(Path(lock_path)))  # released in held.close()
        try:
            await start(self, **kwargs)
        except BaseException:
            held.close()
            raise

    async def start_new_kernel_client(self):
        try:
            return await ready(self)
        finally:
            held.close()

    NotebookClient.async_start_new_kernel = start_new_kernel
    NotebookClient.async_start_new_kernel_client = start_new_kernel_client


#: A cell that takes longer than this (s) is named in the progress line.
SLOW_CELL = 20.0


def _execute(path: str, timeout: int, allow_errors: bool):
    """Run one notebook as myst-nb would.

    Returns the executed notebook, its seconds, the error text (None if
    none) and the slow cells as (cell index, seconds), slowest first.
    """
    nb = nbformat.read(path, as_version=4)
    started, cells = {}, []

    def on_start(cell, cell_index):
        started[cell_index] = time.perf_counter()

    def on_executed(cell, cell_index, execute_reply):
        cells.append((cell_index, time.perf_counter() - started.pop(cell_index)))

    try:
        result = single_nb_execution(
            nb, cwd=str(Path(path).parent), timeout=timeout, allow_errors=allow_errors,
            meta_override=True, on_cell_start=on_start, on_cell_executed=on_executed,
        )  # fmt: skip
    except Exception:  # a kernel that dies or never starts: Sphinx tries again
        return None, 0.0, traceback.format_exc(), []
    slow = sorted((c for c in cells if c[1] >= SLOW_CELL), key=lambda c: -c[1])
    return result.nb, result.time, result.exc_string, slow


def to_execute(notebooks, cache) -> list[Path]:
    """The notebooks without a match in the cache, the longest first."""
    todo = []
    for path in notebooks:
        try:
            cache.match_cache_notebook(nbformat.read(path, as_version=4))
        except KeyError:
            todo.append(path)
    return sorted(todo, key=lambda p: -SECONDS.get(p.stem, 0))


def main(argv=None) -> int:
    """Execute the uncached notebooks in parallel; 0 (a failure is Sphinx's to report)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--processes", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args(argv)
    settings = _settings()
    cache = get_cache(str(settings["cache"]))
    todo = to_execute(sorted((ROOT / "book").glob("*.ipynb")), cache)
    if not todo:
        print("notebooks: every one is in the execution cache")
        return 0
    processes = max(1, min(args.processes, len(todo)))
    print(f"notebooks: executing {len(todo)} on {processes} processes", flush=True)
    failed, start = [], time.perf_counter()
    context = multiprocessing.get_context("spawn")
    settings["cache"].parent.mkdir(parents=True, exist_ok=True)
    lock = str(settings["cache"].parent / ".kernel-start")  # locked() adds ".lock"
    with ProcessPoolExecutor(processes, mp_context=context, initializer=_worker_setup,
                             initargs=(lock,)) as pool:  # fmt: skip
        futures = {
            pool.submit(_execute, str(p), settings["timeout"], settings["allow_errors"]): p
            for p in todo
        }
        for done, future in enumerate(as_completed(futures), 1):
            path = futures[future]
            nb, seconds, error, slow = future.result()
            name = path.relative_to(ROOT)
            if error is None:
                cache.cache_notebook_bundle(
                    CacheBundleIn(nb, str(path), data={"execution_seconds": seconds}),
                    check_validity=False, overwrite=True,
                )  # fmt: skip
                cells = ", ".join(f"cell {i} {t:.0f} s" for i, t in slow)
                print(f"  [{done}/{len(todo)}] {name}: {seconds:.0f} s"
                      + (f" ({cells})" if cells else ""), flush=True)  # fmt: skip
            else:
                failed.append(name)
                print(f"  [{done}/{len(todo)}] {name} failed here; Sphinx executes it "
                      f"again\n{error}", flush=True)  # fmt: skip
    left = f", {len(failed)} left to Sphinx" if failed else ""
    print(f"notebooks: {time.perf_counter() - start:.0f} s{left}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
