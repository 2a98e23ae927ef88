"""Speed of the orbits page's (K2, h) chart (map quantity "elliptic").

In this process, each timing the median of five runs on a 20 x 8 sample of the
chart's grid (K2 100-3900 N/m every 200, h 0.1-1.5 m every 0.2):

* the map on the local cluster's workers (one per core), into a fresh store;
* the baseline: the same points computed here, one after another
  (:func:`bouncing.maps.quantities.compute_points`).

It prints the ratio, and the full chart's time at the sample's rate. Then, once
each from an empty results cache, what the chart's figure adds to the map: the
branch search at the thesis's heights, the flip and fold curves followed from
it (:func:`~bouncing.book.chapters.orbits.chart.chart_curves`) and the branch
search at the 29 heights of the atlas
(:func:`~bouncing.book.chapters.orbits.chart.atlas`), and the grazing curves
(:func:`~bouncing.book.chapters.orbits.grazing.chart_grazes`, after every branch
at the thesis's heights that they start from). The whole against the issue's
target of 10 minutes on 2 cores.

    .venv/bin/python benchmarks/bench_chart.py
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
# an empty results cache, so the curves and the atlas are computed here
os.environ["BOUNCING_CACHE"] = tempfile.mkdtemp(prefix="bench-chart-")

from _timing import median_time  # noqa: E402

from bouncing.book.chapters import orbits  # noqa: E402
from bouncing.book.chapters.orbits import CHART_H, CHART_K2  # noqa: E402
from bouncing.maps import compute_map  # noqa: E402
from bouncing.maps.quantities import compute_points, map_settings  # noqa: E402

K2 = np.arange(100.0, 3900.1, 200.0)
H = np.round(np.arange(0.1, 1.5001, 0.2), 3)


def main():
    kk, hh = np.meshgrid(K2, H)
    n = kk.size
    points = {"K2": kk.ravel(), "h": hh.ravel(), "M1": np.full(n, 10.0), "M2": np.full(n, 1.0),
              "K1": np.full(n, 1000.0), "C2": np.zeros(n)}  # fmt: skip
    settings = map_settings("elliptic")
    root = Path(tempfile.mkdtemp())

    def mapped():
        shutil.rmtree(root / "chart.zarr", ignore_errors=True)
        return compute_map("elliptic", root / "chart.zarr", K2=K2, h=H).dataset

    t_serial, serial = median_time(lambda: compute_points(points, settings))
    t_map, ds = median_time(mapped)
    if not np.array_equal(ds.circled.values.ravel(), serial["circled"]):
        raise SystemExit("the map differs from the points computed here")
    full = CHART_K2.size * CHART_H.size
    print(f"{n} points: map {t_map:.1f} s, one by one here {t_serial:.1f} s; "
          f"ratio {t_serial / t_map:.2f}x")  # fmt: skip
    t_full = t_map / n * full
    print(f"the chart's {full} points at the map's rate: {t_full:.0f} s")
    shutil.rmtree(root)
    parts = {}
    for name, func in (("branch search at the thesis's heights", orbits.searched_branches),
                       ("flip and fold curves", orbits.chart_curves),
                       ("branch search at the atlas's heights", orbits.atlas),
                       ("every branch at the thesis's heights", orbits.every_branch),
                       ("grazing curves", orbits.chart_grazes)):  # fmt: skip
        start = time.perf_counter()
        func()
        parts[name] = time.perf_counter() - start
        print(f"{name}: {parts[name]:.0f} s (once)")
    total = t_full + sum(parts.values())
    print(f"the chart with its curves, atlas and grazes: {total:.0f} s (target 600 s)")
    shutil.rmtree(os.environ["BOUNCING_CACHE"], ignore_errors=True)


if __name__ == "__main__":
    main()
