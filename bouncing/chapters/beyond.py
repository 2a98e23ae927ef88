"""Beyond the thesis: exact simulation and chaos indicators for the
thesis's cases (part of the planned chapter; the Lyapunov map and the test of
the thesis's criteria over the whole sweep are still to come)."""

from __future__ import annotations

from functools import cache

import numpy as np

from .. import thesis
from ..exact import touchdown_section
from ..indicators import CHAOTIC_ABOVE, REGULAR_BELOW, THESIS_WORDS, classify, verdict
from ..integrators import simulate
from ..lyapunov import lyapunov_spectrum
from ..models import TwoDOF
from ..reference import solve_ivp_drop
from ..reproduce import Comparison, register
from .chapter2 import LYAPUNOV_DURATION, two_trajectory_exponent

__all__ = [
    "LYAPUNOV_DURATION",
    "SECTION_DURATION",
    "thesis_cases",
    "exact_checks",
    "exponents",
    "sections",
    "comparisons",
]

#: Run length of the Poincare sections in s.
SECTION_DURATION = 300.0


def thesis_cases() -> list[dict]:
    """Every two-DOF case the thesis gives a verdict on: Chapter 2's six, the
    six chaotic selections of Chapter 3, the Section 4.2 examples and the
    two verification cases of Section 3.6."""
    cases = {}
    data = thesis.values()

    def add(k2, h, source, verdict):
        cases.setdefault((float(k2), h), {"source": source, "thesis": verdict})

    for c in thesis.two_dof_cases():
        add(c["K2"], c["h"], f"Figure {c['figure']}", c["behaviour"])
    for g in data["chapter_3_selected_chaotic_K2"]["by_height"]:
        for k in g["K2_N_per_m"]:
            add(k, g["h_m"], f"Section {g['section']}", "chaotic")
    for f in data["chapter_4_spring_selection"]["figures"]:
        add(f["K2_N_per_m"], f["h_m"], f"Figure {f['figure']}", "repeated bouncing")
    for v in data["section_3_6_verification"]["cases"]:
        word = "chaotic" if v["thesis_conclusion"].startswith("chaotic") else "repeated bouncing"
        add(v["K2_N_per_m"], v["h_m"], "Section 3.6", word)
    order = sorted(cases, key=lambda key: (key[1], key[0]))
    return [{"K2": k, "h": h, **cases[(k, h)]} for k, h in order]


def exact_checks() -> dict:
    """Energy conservation over 100 s and agreement with DOP853 over 5 s."""
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 100.0, method="exact")
    e = tr.energy()
    gaps = {}
    for table in ("3.2", "3.6", "3.11", "3.15", "3.20", "3.24"):
        case = thesis.table(table)["case"]
        s = TwoDOF(K2=float(case["K2_N_per_m"]))
        ex = simulate(s, case["h_m"], 5.0, method="exact")
        _, ref, _ = solve_ivp_drop(s, case["h_m"], 5.0)
        gaps[(float(case["K2_N_per_m"]), case["h_m"])] = float(np.max(np.abs(ex.x - ref[:, :2])))
    return {"energy_relative": float(np.max(np.abs(e - e[0])) / e[0]), "gaps": gaps}


@cache
def exponents() -> list[dict]:
    """Largest Lyapunov exponent of each thesis case: tangent vectors on the
    exact flow, beside the two-trajectory RK4 estimate of Chapter 2, with the
    same thresholds for both."""
    rows = []
    for case in thesis_cases():
        s = TwoDOF(K2=case["K2"])
        tan = lyapunov_spectrum(s, case["h"], LYAPUNOV_DURATION)
        rk4 = two_trajectory_exponent(case["K2"], case["h"])
        rows.append(
            {
                **case,
                "exact": tan.largest,
                "exact_half": float(tan.exponents_half[0]),
                "exact_sum": float(tan.exponents.sum()),
                "rk4": rk4.exponent,
                "rk4_half": rk4.exponent_half,
                "exact_verdict": classify(tan.largest, tan.exponents_half[0]),
                "rk4_verdict": verdict(rk4),
            }
        )
    return rows


def sections(cases) -> dict:
    """Touchdown Poincare sections (body x1, v1) of exact runs, keyed by (K2, h)."""
    out = {}
    for K2, h in cases:
        tr = simulate(TwoDOF(K2=float(K2)), h, SECTION_DURATION, method="exact", dt=0.01)
        out[(K2, h)] = touchdown_section(tr)
    return out


@register("beyond")
def comparisons() -> list[Comparison]:
    """Each thesis verdict against the exact-flow Lyapunov verdict."""
    items = []
    for row in exponents():
        items.append(
            Comparison(
                key=f"beyond.K2_{row['K2']:g}.h_{row['h']}.verdict",
                where=row["source"],
                quantity=f"behaviour, exact flow (K2 = {row['K2']:g} N/m, h = {row['h']} m)",
                unit="",
                thesis=row["thesis"],
                book=THESIS_WORDS[row["exact_verdict"]],
                tolerance=None,
                tolerance_reason=(
                    f"tangent-vector exponent over {LYAPUNOV_DURATION:g} s: chaotic above "
                    f"{CHAOTIC_ABOVE} 1/s at T and T/2, regular below {REGULAR_BELOW} 1/s"
                ),
                note=(
                    f"exact {row['exact']:.3f} 1/s (T/2: {row['exact_half']:.3f}); "
                    f"RK4 two-trajectory {row['rk4']:.3f} 1/s ({row['rk4_verdict']})"
                ),
            )
        )
    return items
