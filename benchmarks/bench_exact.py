"""Speed of the exact event-driven solver against solve_ivp and RK4.

For each of the six Chapter 3 cases (14 s), times in one run:

* ``simulate(..., method="exact")`` (closed-form modes, switches to machine
  precision),
* ``solve_ivp`` DOP853 with contact events at rtol = atol = 1e-12 (the
  accuracy closest to the exact solver's), and
* the thesis's RK4 at 1 ms,

and prints the ratios and the agreement between exact and solve_ivp over
the first 5 s. Target: the exact solver at least 20x faster than solve_ivp
at equal or better accuracy.

    .venv/bin/python benchmarks/bench_exact.py
"""

from __future__ import annotations

import time

import numpy as np

from bouncing import TwoDOF, simulate
from bouncing.reference import solve_ivp_drop

CASES = [(570.0, 0.2), (3670.0, 0.2), (445.0, 0.5), (1860.0, 0.5), (2010.0, 1.0), (2745.0, 1.0)]
DURATION = 14.0


def _time(func, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = func()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main():
    simulate(TwoDOF(K2=570.0), 0.2, 0.1)  # compile RK4 outside the timing
    simulate(TwoDOF(K2=570.0), 0.2, 0.1, method="exact")
    total = {"exact": 0.0, "ivp": 0.0, "rk4": 0.0}
    head = ("case", "exact [ms]", "solve_ivp [ms]", "RK4 [ms]", "|exact - ivp| (5 s)")
    print(f"{head[0]:>18s} {head[1]:>10s} {head[2]:>14s} {head[3]:>9s} {head[4]:>20s}")
    for k2, h in CASES:
        s = TwoDOF(K2=k2)
        t_ex, ex = _time(lambda s=s, h=h: simulate(s, h, DURATION, method="exact"))
        t_ivp, (_, ref, _) = _time(lambda s=s, h=h: solve_ivp_drop(s, h, DURATION), repeat=1)
        t_rk, _ = _time(lambda s=s, h=h: simulate(s, h, DURATION))
        gap = np.max(np.abs(ex.x[:5001] - ref[:5001, :2]))
        total["exact"] += t_ex
        total["ivp"] += t_ivp
        total["rk4"] += t_rk
        times = f"{t_ex * 1e3:10.1f} {t_ivp * 1e3:14.1f} {t_rk * 1e3:9.2f}"
        print(f"K2 = {k2:5.0f}, h = {h}: {times} {gap:20.1e}")
    print(f"exact is {total['ivp'] / total['exact']:.1f}x faster than solve_ivp (target >= 20x)")
    print(f"exact is {total['exact'] / total['rk4']:.1f}x slower than RK4 at 1 ms")


if __name__ == "__main__":
    main()
