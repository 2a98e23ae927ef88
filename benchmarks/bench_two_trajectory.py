"""Speed of the RK4 two-trajectory exponents: drops stepped in lockstep against
one drop per call.

The Beyond page's sweep labels run 2 x 781 x 3 drops of 1000 s this way. In this
process, each timing the median of five runs on the same 64 drops of 100 s:

* the batch (:func:`bouncing.lyapunov._two_trajectory_kernels.two_trajectory_batch`),
  which steps LANE_DROPS drops and their displaced runs in lockstep;
* the baseline: the same compiled single-drop kernel
  (:func:`~bouncing.lyapunov._two_trajectory_kernels.two_trajectory_logs`) called
  once per drop from a parallel loop, as the batch did before lockstep stepping.

Both on every core and on one (``numba.set_num_threads(1)``). The logs are checked
equal bit for bit before any timing is reported.

    .venv/bin/python benchmarks/bench_two_trajectory.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import median_time  # noqa: E402

from bouncing import TwoDOF  # noqa: E402
from bouncing.lyapunov._two_trajectory_kernels import (  # noqa: E402
    LANE_DROPS,
    two_trajectory_batch,
    two_trajectory_logs,
)
from bouncing.models import release_velocity  # noqa: E402

N_DROPS, CHUNKS, STEPS = 64, 200, 500  # 200 chunks of 0.5 s: 100 s per drop


@njit(parallel=True)
def one_per_call(params, v0s, logs):
    for j in prange(params.shape[0]):
        y0 = np.array([0.0, 0.0, v0s[j], v0s[j]])
        two_trajectory_logs(2, params[j], y0, 1e-8, 1e-3, STEPS, False, False, logs[j])


def main():
    k2 = np.linspace(100.0, 4000.0, N_DROPS)
    params = np.array([TwoDOF(K2=float(k)).parameter_vector() for k in k2])
    v0s = np.full(N_DROPS, -release_velocity(0.5, 9.81))
    a, b = np.empty((N_DROPS, CHUNKS)), np.empty((N_DROPS, CHUNKS))
    batch = lambda: two_trajectory_batch(2, params, v0s, 1e-8, 1e-3, STEPS, False, False, a)  # noqa: E731
    looped = lambda: one_per_call(params, v0s, b)  # noqa: E731
    batch(), looped()  # compile
    if not np.array_equal(a, b):
        raise SystemExit("lockstep logs differ from the single-drop kernel's")
    steps = N_DROPS * CHUNKS * STEPS * 2  # RK4 steps, both runs of every drop
    print(f"{N_DROPS} drops x 100 s, both runs: {steps / 1e6:.0f} M RK4 steps; "
          f"{LANE_DROPS} drops in lockstep")  # fmt: skip
    for threads in (numba.config.NUMBA_NUM_THREADS, 1):
        numba.set_num_threads(threads)
        t_batch, _ = median_time(batch)
        t_loop, _ = median_time(looped)
        per_step = t_batch / steps * threads * 1e9
        print(f"{threads} thread(s): lockstep {t_batch:.2f} s ({per_step:.1f} ns per step and "
              f"thread), one per call {t_loop:.2f} s; ratio {t_loop / t_batch:.2f}x")  # fmt: skip


if __name__ == "__main__":
    main()
