"""The sweep command against a plain numpy loop of the same work.

The command is what a user runs: ``python -m bouncing sweep`` for the 781 drops
of Figure 3.3 (h = 0.5 m, K2 = 100-4000 N/m in steps of 5, 14 s at 1 ms), a
fresh interpreter each time, start-up, the measures and the CSV included.
The baseline, in this process, is what a user would write without the package:
one RK4 step per iteration of a Python loop, numpy arrays across the 781
drops, the contact decided at every stage as the thesis's RK4 does, and the
sum of the body's standard deviations at the end (less work than the
command's measures, so the ratio is if anything too kind to the baseline).
Both are the median of five runs. Target on the 2-core reference machine: the
command at most half the baseline's time (ratio <= 0.5).

    .venv/bin/python benchmarks/bench_cli_sweep.py
"""

from __future__ import annotations

import csv
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import median_time  # noqa: E402

from bouncing import TwoDOF, simulate  # noqa: E402
from bouncing.models import THESIS_TWO_DOF, release_velocity  # noqa: E402

H = 0.5
K2 = np.arange(100.0, 4000.0 + 2.5, 5.0)  # the command's --k2 100:4000:5
DURATION, DT = 14.0, 1e-3
REGULAR = 3080.0  # N/m: repeated bouncing at 0.5 m (thesis Figure 2.9)


def command(out: Path) -> list:
    """The sweep command in a fresh interpreter; the CSV's rows."""
    subprocess.run(
        [sys.executable, "-m", "bouncing", "sweep", "--h", str(H), "--k2", "100:4000:5",
         "--out", str(out), "--quiet"],
        check=True, capture_output=True,
    )  # fmt: skip
    with out.open() as f:
        return list(csv.DictReader(f))


def numpy_loop() -> tuple:
    """RK4 across the drops with numpy, one step per loop iteration.

    Returns the sum of the standard deviations of x1 and v1 per drop and the
    body's displacement x1 at the end of each drop.
    """
    s = THESIS_TWO_DOF
    m1, m2, k1, g = s.M1, s.M2, s.K1, s.g
    k2 = K2

    def rhs(x1, x2, v1, v2):
        leg = k1 * (x1 - x2)
        foot = np.where(x2 <= 0.0, k2 * x2, 0.0)  # the foot spring acts in ground mode only
        return v1, v2, -leg / m1 - g, (leg - foot) / m2 - g

    n = K2.size
    v0 = -release_velocity(H)
    y = [np.zeros(n), np.zeros(n), np.full(n, v0), np.full(n, v0)]
    steps = round(DURATION / DT)
    x1s, v1s = np.empty((steps + 1, n)), np.empty((steps + 1, n))
    x1s[0], v1s[0] = y[0], y[2]
    for i in range(steps):
        a = rhs(*y)
        b = rhs(*(yi + 0.5 * DT * ai for yi, ai in zip(y, a, strict=True)))
        c = rhs(*(yi + 0.5 * DT * bi for yi, bi in zip(y, b, strict=True)))
        d = rhs(*(yi + DT * ci for yi, ci in zip(y, c, strict=True)))
        y = [
            yi + DT / 6.0 * (ai + 2.0 * bi + 2.0 * ci + di)
            for yi, ai, bi, ci, di in zip(y, a, b, c, d, strict=True)
        ]
        x1s[i + 1], v1s[i + 1] = y[0], y[2]
    return x1s.std(axis=0) + v1s.std(axis=0), y[0]


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "sweep.csv"
        command(out)  # the compiled kernels' cache is warm, as for a user's second run
        t_cmd, rows = median_time(lambda: command(out))
    t_np, (_, x1_end) = median_time(numpy_loop)
    print(f"{K2.size} drops of {DURATION:g} s at h = {H} m")
    print(f"python -m bouncing sweep      {t_cmd:6.2f} s   ({len(rows)} rows)")
    print(f"numpy loop (baseline)         {t_np:6.2f} s")
    print(f"ratio command / baseline      {t_cmd / t_np:6.2f}   (target <= 0.5)")
    # the same integration: the loop's end state against the package's RK4 on a
    # regular drop (a chaotic one parts from any other rounding within 14 s)
    k = int(np.flatnonzero(K2 == REGULAR)[0])
    run = simulate(TwoDOF(K2=REGULAR), H, DURATION)
    print(
        f"x1 at {DURATION:g} s, K2 = {REGULAR:g} N/m: loop vs simulate differ by "
        f"{abs(x1_end[k] - run.x[-1, 0]):.1e} m"
    )


if __name__ == "__main__":
    main()
