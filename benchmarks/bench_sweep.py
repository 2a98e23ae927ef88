"""Speed of the full Figures 3.2-3.4 sweep (2,643 drops of 14 s, measures included).

Prints the wall time and throughput (trajectory-seconds simulated per wall
second) of :func:`bouncing.sweep.sweep`, and the same throughput for two
baselines measured in this run on a sample of K2 values:

* the same RK4 and measure code looping one trajectory at a time in plain
  Python (the package run with ``NUMBA_DISABLE_JIT=1`` in a subprocess);
* ``scipy.integrate.solve_ivp`` (RK45) with contact events, one mode at a time.

Targets on the 2-core reference machine: the full sweep in under 5 s and at
least 50x the throughput of the one-at-a-time loop.

    .venv/bin/python benchmarks/bench_sweep.py
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_simulate import solve_ivp_drop  # noqa: E402

from bouncing import TwoDOF  # noqa: E402
from bouncing.sweep import sweep  # noqa: E402
from bouncing.sweep import thesis_sweep_settings as sweep_settings  # noqa: E402

DURATION = 14.0
SAMPLE = [570.0, 1860.0, 3670.0]  # K2 values for the baselines, at h = 0.5 m

_LOOP = """
import json, sys, time
from bouncing import TwoDOF, simulate
from bouncing.measures import phase_plane_measures
k2s, h, duration = json.loads(sys.argv[1])
t0 = time.perf_counter()
for k2 in k2s:
    phase_plane_measures(simulate(TwoDOF(K2=k2), h, duration))
print(time.perf_counter() - t0)
"""


def full_sweep():
    settings = sweep_settings()
    n = sum(s["K2"].size for s in settings)
    sweep(settings[0]["K2"][:2], settings[0]["h"], duration=0.1)  # compile outside the timing
    t0 = time.perf_counter()
    for s in settings:
        sweep(s["K2"], s["h"], duration=DURATION, band=s["band"])
    return n, time.perf_counter() - t0


def python_loop(k2s, h):
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run(
        [sys.executable, "-c", _LOOP, json.dumps([k2s, h, DURATION])],
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    return float(out.stdout.strip())


def scipy_loop(k2s, h):
    t0 = time.perf_counter()
    for k2 in k2s:
        solve_ivp_drop(TwoDOF(K2=k2), h, DURATION)
    return time.perf_counter() - t0


def main():
    n, wall = full_sweep()
    rate = n * DURATION / wall
    py_rate = len(SAMPLE) * DURATION / python_loop(SAMPLE, 0.5)
    ivp_rate = len(SAMPLE) * DURATION / scipy_loop(SAMPLE, 0.5)
    print(f"full sweep: {n} drops x {DURATION:g} s in {wall:.2f} s (target < 5 s)")
    print(f"throughput, batched sweep:            {rate:12.0f} trajectory-s / s")
    print(f"throughput, one at a time, pure RK4:  {py_rate:12.1f} trajectory-s / s")
    print(f"throughput, solve_ivp + events:       {ivp_rate:12.1f} trajectory-s / s")
    print(f"ratio to the one-at-a-time loop: {rate / py_rate:.0f}x (target >= 50x)")
    print(f"ratio to solve_ivp:              {rate / ivp_rate:.0f}x")
    print(f"cores: {os.cpu_count()}")


if __name__ == "__main__":
    main()
