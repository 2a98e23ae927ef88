"""Speed of the full Figures 3.2-3.4 sweep (every drop of 14 s, measures included).

Everything runs in this process, each timing the median of five runs:

* the batched sweep (:func:`bouncing.sweep.sweep`) on every core, and on one
  core (``numba.set_num_threads(1)``);
* the same compiled code looping one drop per call, on one core: the
  baseline of the ratio that matters, batched against looped on one core;
* ``scipy.integrate.solve_ivp`` (RK45) with contact events on a sample of
  drops, one core.

Throughput is simulated trajectory-seconds per wall second. Targets on the
2-core reference machine: the full sweep in under 5 s, and batching worth at
least 1.5x on one core.

    .venv/bin/python benchmarks/bench_sweep.py
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numba

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402
from bench_simulate import solve_ivp_drop  # noqa: E402

from bouncing import TwoDOF  # noqa: E402
from bouncing.book.sweeps import thesis_sweep_settings as sweep_settings  # noqa: E402
from bouncing.sweep import sweep  # noqa: E402

DURATION = 14.0
SAMPLE = [570.0, 1860.0, 3670.0]  # K2 values for the solve_ivp baseline, at h = 0.5 m


def batched(settings):
    for s in settings:
        sweep(s["K2"], s["h"], duration=DURATION, band=s["band"])


def looped(settings):
    for s in settings:
        for k2 in s["K2"]:
            sweep([k2], s["h"], duration=DURATION, band=s["band"])


def scipy_loop():
    for k2 in SAMPLE:
        solve_ivp_drop(TwoDOF(K2=k2), 0.5, DURATION)


def main():
    settings = sweep_settings()
    n = sum(s["K2"].size for s in settings)
    sweep(settings[0]["K2"][:2], settings[0]["h"], duration=0.1)  # compile outside the timing
    cores = numba.get_num_threads()
    t_all, _ = median_time(lambda: batched(settings))
    numba.set_num_threads(1)
    t_one, _ = median_time(lambda: batched(settings))
    t_loop, _ = median_time(lambda: looped(settings))
    t_ivp, _ = median_time(scipy_loop)
    numba.set_num_threads(cores)
    work = n * DURATION
    ivp_rate = len(SAMPLE) * DURATION / t_ivp
    print(f"full sweep: {n:,} drops x {DURATION:g} s; median of {REPEAT} runs each")
    print(f"batched, {cores} cores: {t_all:7.2f} s  {work / t_all:9.0f} trajectory-s / s")
    print(f"batched, 1 core:  {t_one:7.2f} s  {work / t_one:9.0f} trajectory-s / s")
    print(f"looped, 1 core:   {t_loop:7.2f} s  {work / t_loop:9.0f} trajectory-s / s")
    print(f"solve_ivp + events, 1 core ({len(SAMPLE)} drops): {ivp_rate:9.1f} trajectory-s / s")
    print(f"batched / looped, both on 1 core: {t_loop / t_one:.2f}x (target >= 1.5x)")
    print(f"{cores} cores / 1 core, batched:      {t_one / t_all:.2f}x")
    print(f"batched 1 core / solve_ivp:       {work / t_one / ivp_rate:.0f}x")
    print(f"full sweep under 5 s: {t_all < 5.0} ({os.cpu_count()} cores on this machine)")


if __name__ == "__main__":
    main()
