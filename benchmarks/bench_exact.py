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

Then the largest Lyapunov exponent over 1000 s for the same cases, three
ways: the compiled single tangent vector (``lyapunov_exponents``, the path of
the map and the sweeps), the general QR spectrum (``spectrum=True``) and
the RK4 two-trajectory estimate (``method="rk4"``). Every timing is the
median of five runs, in this process.

    .venv/bin/python benchmarks/bench_exact.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import REPEAT, median_time  # noqa: E402

from bouncing import TwoDOF, simulate  # noqa: E402
from bouncing.lyapunov import DURATION as LYAPUNOV_DURATION  # noqa: E402
from bouncing.lyapunov import lyapunov_exponents  # noqa: E402
from bouncing.solvers.reference import solve_ivp_drop  # noqa: E402

CASES = [(570.0, 0.2), (3670.0, 0.2), (445.0, 0.5), (1860.0, 0.5), (2010.0, 1.0), (2745.0, 1.0)]
DURATION = 14.0


def _time(func):
    return median_time(func)


def _exact_general(system, h):
    """The general (uncompiled) exact path, as damped systems use it."""
    from bouncing.solvers.exact import simulate_exact

    v0 = -np.sqrt(2.0 * system.g * h)
    return simulate_exact(system, [0.0, 0.0, v0, v0], DURATION, 1e-3, compiled=False)


def main():
    simulate(TwoDOF(K2=570.0), 0.2, 0.1)  # compile RK4 outside the timing
    simulate(TwoDOF(K2=570.0), 0.2, 0.1, method="exact")
    total = {"exact": 0.0, "general": 0.0, "ivp": 0.0, "rk4": 0.0}
    head = ("case", "exact [ms]", "general [ms]", "solve_ivp [ms]", "RK4 [ms]", "|exact - ivp|")
    print(
        f"{head[0]:>18s} {head[1]:>10s} {head[2]:>12s} {head[3]:>14s} {head[4]:>9s} {head[5]:>14s}"
    )
    for k2, h in CASES:
        s = TwoDOF(K2=k2)
        t_ex, ex = _time(lambda s=s, h=h: simulate(s, h, DURATION, method="exact"))
        t_gen, _ = _time(lambda s=s, h=h: _exact_general(s, h))
        t_ivp, (_, ref, _) = _time(lambda s=s, h=h: solve_ivp_drop(s, h, DURATION))
        t_rk, _ = _time(lambda s=s, h=h: simulate(s, h, DURATION))
        gap = np.max(np.abs(ex.x[:5001] - ref[:5001, :2]))
        for key, value in (("exact", t_ex), ("general", t_gen), ("ivp", t_ivp), ("rk4", t_rk)):
            total[key] += value
        times = f"{t_ex * 1e3:10.2f} {t_gen * 1e3:12.1f} {t_ivp * 1e3:14.1f} {t_rk * 1e3:9.2f}"
        print(f"K2 = {k2:5.0f}, h = {h}: {times} {gap:14.1e}")
    print(f"(|exact - ivp|: largest gap over the first 5 s, m; median of {REPEAT} runs each)")
    print(f"exact is {total['ivp'] / total['exact']:.0f}x faster than solve_ivp (target >= 20x)")
    print(f"the general exact path is {total['ivp'] / total['general']:.1f}x faster than solve_ivp")
    print(f"exact takes {total['exact'] / total['rk4']:.2f}x the time of RK4 at 1 ms")
    lyapunov()


def lyapunov():
    """Largest exponent over LYAPUNOV_DURATION for each case, three ways."""
    lyapunov_exponents(TwoDOF(K2=570.0), 0.2, 10.0)  # compile outside the timing
    lyapunov_exponents(TwoDOF(K2=570.0), 0.2, 10.0, "rk4")
    t = {"fast": 0.0, "qr": 0.0, "rk4": 0.0}
    print(f"\nlargest Lyapunov exponent over {LYAPUNOV_DURATION:g} s [ms per case]")
    print(f"{'case':>18s} {'compiled tangent':>16s} {'QR spectrum':>12s} {'RK4 two-traj.':>14s}")
    for k2, h in CASES:
        s = TwoDOF(K2=k2)
        t_fast, _ = _time(lambda s=s, h=h, T=LYAPUNOV_DURATION: lyapunov_exponents(s, h, T))
        t_qr, _ = _time(
            lambda s=s, h=h, T=LYAPUNOV_DURATION: lyapunov_exponents(s, h, T, spectrum=True),
        )
        t_rk, _ = _time(lambda s=s, h=h, T=LYAPUNOV_DURATION: lyapunov_exponents(s, h, T, "rk4"))
        t["fast"] += t_fast
        t["qr"] += t_qr
        t["rk4"] += t_rk
        ms = f"{t_fast * 1e3:16.1f} {t_qr * 1e3:12.0f} {t_rk * 1e3:14.0f}"
        print(f"K2 = {k2:5.0f}, h = {h}: {ms}")
    print(f"compiled tangent is {t['qr'] / t['fast']:.0f}x faster than the QR spectrum code")
    ratio = t["rk4"] / t["fast"]
    print(f"compiled tangent is {ratio:.1f}x faster than the RK4 two-trajectory estimate")


if __name__ == "__main__":
    main()
