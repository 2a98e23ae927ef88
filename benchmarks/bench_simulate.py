"""Speed of one thesis drop: the compiled RK4 against scipy's solve_ivp.

Runs both in the same process on the same case (K2 = 1860 N/m, h = 0.5 m,
14 s), each the median of five runs, and prints wall times and their ratio.
solve_ivp uses RK45 with contact events (restarted at each mode switch) at
rtol = 1e-6, atol = 1e-9.

    .venv/bin/python benchmarks/bench_simulate.py
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402

from bouncing import TwoDOF, simulate  # noqa: E402
from bouncing.solvers.reference import solve_ivp_drop as solve_ivp_reference  # noqa: E402

DURATION = 14.0
H = 0.5


def solve_ivp_drop(system, h, duration):
    """The baseline: RK45 with contact events at rtol = 1e-6, atol = 1e-9."""
    return solve_ivp_reference(system, h, duration, method="RK45", rtol=1e-6, atol=1e-9)


def main():
    system = TwoDOF(K2=1860.0)
    simulate(system, H, 0.01)  # compile outside the timing
    t_rk4, _ = median_time(lambda: simulate(system, H, DURATION))
    t_ivp, _ = median_time(lambda: solve_ivp_drop(system, H, DURATION))
    print(f"case: K2 = 1860 N/m, h = {H} m, {DURATION} s simulated; median of {REPEAT} runs each")
    print(f"bouncing.simulate (RK4, dt = 1 ms): {t_rk4 * 1e3:8.2f} ms")
    print(f"solve_ivp (RK45 + contact events):  {t_ivp * 1e3:8.2f} ms")
    print(f"speed-up of bouncing.simulate: {t_ivp / t_rk4:.0f}x")


if __name__ == "__main__":
    main()
