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
notebook's code as myst-nb keys it. A notebook that fails is not stored; its
traceback is printed and the script exits with status 1 once the others end.

Usage: ``python book/_execute/parallel.py [--processes N]``.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import nbformat
import yaml
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn
from jupyter_cache.executors.utils import single_nb_execution

ROOT = Path(__file__).resolve().parents[2]

# Seconds each notebook took on the 2-core machine (fresh clone, December
# 2026). Used only to start the longest first, so the processes finish
# together; a notebook missing here starts last.
SECONDS = {
    "orbits": 420, "beyond": 395, "chapter2": 50, "spring_selection": 48, "chapter3": 46,
    "appendix_a": 30, "damping_study": 27, "summary": 20, "thesis_index": 15,
    "appendix_b": 13, "explorer": 13, "index": 10, "intro": 6,
}  # fmt: skip


def _settings() -> dict:
    """The execution cache's path and the cell timeout, from ``_config.yml``."""
    execute = yaml.safe_load((ROOT / "_config.yml").read_text())["execute"]
    return {"cache": ROOT / execute["cache"], "timeout": execute["timeout"],
            "allow_errors": execute["allow_errors"]}  # fmt: skip


def _execute(path: str, timeout: int, allow_errors: bool):
    """Run one notebook as myst-nb would; the executed notebook, seconds, error text."""
    nb = nbformat.read(path, as_version=4)
    result = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=timeout,
                                 allow_errors=allow_errors, meta_override=True)  # fmt: skip
    return result.nb, result.time, result.exc_string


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
    """Execute the uncached notebooks in parallel; 1 if any failed."""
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
    with ProcessPoolExecutor(processes, mp_context=context) as pool:
        futures = {
            pool.submit(_execute, str(p), settings["timeout"], settings["allow_errors"]): p
            for p in todo
        }
        for done, future in enumerate(as_completed(futures), 1):
            path = futures[future]
            nb, seconds, error = future.result()
            name = path.relative_to(ROOT)
            if error is None:
                cache.cache_notebook_bundle(
                    CacheBundleIn(nb, str(path), data={"execution_seconds": seconds}),
                    check_validity=False, overwrite=True,
                )  # fmt: skip
                print(f"  [{done}/{len(todo)}] {name}: {seconds:.0f} s", flush=True)
            else:
                failed.append(name)
                print(f"  [{done}/{len(todo)}] {name} FAILED\n{error}",
                      flush=True)  # fmt: skip
    print(f"notebooks: {time.perf_counter() - start:.0f} s", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
