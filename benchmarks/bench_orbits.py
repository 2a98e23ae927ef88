"""Speed of the periodic-orbit tools, each the median of five runs in this process.

* one Newton solve of a period-1 orbit (target at most 50 ms);
* the orbit diagram of 781 K2 x 300 touchdowns at h = 0.5 m (target 30 s on 2 cores);
* the continuation of the period-1 branch over 100-4000 N/m at h = 0.5 m (target 30 s),
  graze checks included.

    .venv/bin/python benchmarks/bench_orbits.py
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402

from bouncing import TwoDOF, periodic_orbit  # noqa: E402
from bouncing.book.chapters.orbits import DIAGRAM_K2, DIAGRAM_TOUCHDOWNS  # noqa: E402
from bouncing.orbits.diagram import continue_branch, orbit_diagram  # noqa: E402

H = 0.5


def main():
    periodic_orbit(TwoDOF(K2=3080.0), H)  # warm the caches outside the timing
    orbit_diagram(DIAGRAM_K2[:2], H, 10)
    print(f"median of {REPEAT} runs each")
    for k2 in (550.0, 3080.0):
        t, orbit = median_time(lambda k2=k2: periodic_orbit(TwoDOF(K2=k2), H))
        print(f"Newton, K2 = {k2:g} N/m: {t * 1e3:6.1f} ms ({orbit.steps} steps; target 50 ms)")
    t, d = median_time(lambda: orbit_diagram(DIAGRAM_K2, H, DIAGRAM_TOUCHDOWNS))
    print(f"orbit diagram, {d.K2.size} K2 x {DIAGRAM_TOUCHDOWNS} touchdowns: {t:6.2f} s "
          "(target 30 s)")  # fmt: skip
    t, b = median_time(lambda: continue_branch(DIAGRAM_K2, H, 3080.0))
    print(f"branch continuation, {b.K2.size} points: {t:6.2f} s (target 30 s)")


if __name__ == "__main__":
    main()
