"""Speed of the maps (:mod:`bouncing.maps`): Dask workers, Dask overhead, throughput.

One map, the exact-flow largest Lyapunov exponent of 1000 s drops over
K2 = 100:4000:10 N/m and h = 0.2:1.0:0.2 m (1,955 drops), each timing the median
of five runs in this process:

* on warm local clusters of 1 and 2 worker processes (started once, outside the
  timing, and reached by address as ``--scheduler`` reaches a cluster): the
  speed-up of the second worker (target at least 1.8x on 2 cores);
* the whole call with ``workers=2``, cluster start-up included (what
  ``python -m bouncing map`` costs on this machine);
* ``workers=1`` (one worker thread in this process) against the compiled batch
  called directly (:func:`bouncing.lyapunov_exponents`) on one core, over the
  same drops: the overhead of the Dask path, store writes and read-back
  included (target under 10 %).

Throughput is simulated trajectory-seconds per wall second; the work per task
is the tasks' summed compute time over their number.

    .venv/bin/python benchmarks/bench_maps.py
"""

from __future__ import annotations

import logging
import shutil
import sys
import tempfile
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402

from bouncing import THESIS_TWO_DOF, lyapunov_exponents  # noqa: E402
from bouncing.maps import compute_map, parse_range  # noqa: E402

K2 = parse_range("K2", "100:4000:10")
H = parse_range("h", "0.2:1.0:0.2")
DURATION = 1000.0


def _map(tmp, **kw):
    """One fresh map (the store removed first, so nothing is reused)."""
    out = Path(tmp) / "bench.zarr"
    shutil.rmtree(out, ignore_errors=True)
    return compute_map("lyapunov", out, K2=K2, h=H, duration=DURATION, **kw)


def _direct():
    numba.set_num_threads(1)
    k2, h = np.meshgrid(K2, H)
    return lyapunov_exponents(THESIS_TWO_DOF, h, DURATION, K2=k2)


def main():
    from distributed import LocalCluster

    drops = K2.size * H.size
    print(f"map: lyapunov (exact), {drops} drops of {DURATION:g} s, median of {REPEAT} runs")
    with tempfile.TemporaryDirectory() as tmp:
        t_direct, direct = median_time(_direct)
        t_one, run = median_time(lambda: _map(tmp, workers=1))
        assert run.dataset.exponent.values.tobytes() == direct.exponent.tobytes()
        per_task = run.task_seconds / run.computed
        warm = {}
        for n in (1, 2):
            with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address=None,
                              silence_logs=logging.ERROR) as cluster:  # fmt: skip
                address = cluster.scheduler_address
                _map(tmp, scheduler=address)  # warm-up: the workers load the compiled kernels
                warm[n], r = median_time(lambda a=address: _map(tmp, scheduler=a))
                assert r.dataset.exponent.values.tobytes() == direct.exponent.tobytes()
        t_cold, cold = median_time(lambda: _map(tmp, workers=2))
    print(f"  compiled batch, direct, 1 core:        {t_direct:6.2f} s "
          f"({drops * DURATION / t_direct:.3g} trajectory-s/s, "
          f"{1e3 * t_direct / drops:.2f} ms per drop)")  # fmt: skip
    print(f"  Dask, workers=1 (thread, in process):  {t_one:6.2f} s "
          f"(overhead {100 * (t_one / t_direct - 1):+.1f} %, target < 10 %; "
          f"{run.computed} tasks of {per_task:.2f} s each)")  # fmt: skip
    print(f"  warm cluster, 1 worker process:        {warm[1]:6.2f} s")
    print(f"  warm cluster, 2 worker processes:      {warm[2]:6.2f} s "
          f"(speed-up {warm[1] / warm[2]:.2f}x, target >= 1.8x; "
          f"{drops * DURATION / warm[2]:.3g} trajectory-s/s)")  # fmt: skip
    print(f"  workers=2, cluster start-up included:  {t_cold:6.2f} s "
          f"({t_direct / t_cold:.2f}x the direct batch on 1 core; "
          f"{cold.workers} workers)")  # fmt: skip
    print("  every timed map equals the direct batch bit for bit")


if __name__ == "__main__":
    main()
