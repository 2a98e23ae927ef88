"""Speed of the branch search: every branch of periods 1-4 at one height, and the
touchdown map it is built on.

* the touchdown map of the undamped two-DOF system, compiled, against the
  general exact path (``compiled=False``) in this process: the ratio;
* :func:`bouncing.orbits.branches` over 100-4000 N/m at h = 0.2, 0.5 and 1 m,
  periods 1 to 4 (period 2k seeded from the flips of period k as well), each the
  median of five runs. Target (issue 22): all branches of one height in at most
  60 s on the 2-core reference machine.

    .venv/bin/python benchmarks/bench_branches.py
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402

from bouncing import THESIS_TWO_DOF, TwoDOF  # noqa: E402
from bouncing.models import drop_state  # noqa: E402
from bouncing.orbits import branches, touchdown_map  # noqa: E402

HEIGHTS = (0.2, 0.5, 1.0)
K2 = (100.0, 4000.0)
MAPS = 300


def maps(compiled: bool):
    """MAPS touchdowns of the 3080 N/m drop from 0.5 m."""
    s = TwoDOF(K2=3080.0)
    y = drop_state(s, 0.5)
    for _ in range(MAPS):
        y = touchdown_map(s, y, compiled=compiled).state
    return y


def every_period(h):
    """Every branch of periods 1-4 at ``h``: (period, count) pairs."""
    out, found = [], {}
    for k in (1, 2, 3, 4):
        parents = found.get(k // 2) if k % 2 == 0 else None
        found[k] = branches(THESIS_TWO_DOF, h, K2, k, parents=parents)
        out.append((k, len(found[k])))
    return out


def main():
    every_period(0.5)  # compile and warm the caches outside the timing
    fast, end_fast = median_time(lambda: maps(True))
    slow, end_slow = median_time(lambda: maps(False))
    print(f"median of {REPEAT} runs each")
    print(f"touchdown map: compiled {fast / MAPS * 1e6:.1f} us, general path "
          f"{slow / MAPS * 1e6:.1f} us per map; ratio {fast / slow:.3f} "
          f"(end states differ by {abs(end_fast - end_slow).max():.1e})")  # fmt: skip
    for h in HEIGHTS:
        t, counts = median_time(lambda h=h: every_period(h))
        found = ", ".join(f"period {k}: {n}" for k, n in counts)
        print(f"h = {h:g} m: every branch of periods 1-4 in {t:5.1f} s ({found}; target 60 s)")


if __name__ == "__main__":
    main()
