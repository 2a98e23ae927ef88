"""Section 3.6 of the thesis: the static correction (Eqs. 3.4-3.6) and the
frequency relationships it states, evaluated with the thesis's numbers and
with this book's, and as generic criteria for any foot stiffness and height.
Shared by the Chapter 3 page and Beyond the thesis.
"""

from __future__ import annotations

import ast
import re

import numpy as np

from .. import analytic
from ..diskcache import persistent
from ..lyapunov import DURATION, lyapunov_ensemble
from ..modal import natural_frequencies
from ..models import TwoDOF
from ..solvers import simulate
from ..spectrum import dominant, mode_spectrum
from . import thesis
from .dominant import (
    CASES,
    FIRST_DURATION,
    RUN_DT,
    SYMBOL,
    best_setting,
    book_frequencies,
    cases,
    dominant_tables,
    run_for_setting,
    within,
)

__all__ = [
    "CASE_KEYS",
    "APPROX_BINS",
    "EQUAL_BINS",
    "omega_g",
    "case_symbols",
    "relationships",
    "verification",
    "static_correction",
    "frequency_criteria",
    "common_relationships",
]

#: The thesis's keys of the six cases in its Section 3.6 summary.
CASE_KEYS = {(K2, h): f"K2_{K2:g}_h_{h}" for K2, h in CASES}
#: "~=" holds within two FFT bins, "=" within one (a frequency read off an
#: FFT is only known to a bin).
APPROX_BINS = 2
EQUAL_BINS = 1


def omega_g(f_ground, K2, h, t_st_decimals=None) -> float:
    """Eq. 3.6 (unrounded travel time unless asked) for system c, M1 + M2 on K2.

    Parameters
    ----------
    f_ground : float
        The one-DOF most dominant ground frequency in Hz.
    K2, h : float
        Foot stiffness (N/m) and dropping height (m).
    t_st_decimals : int, optional
        Round the travel time to this many decimals first, as the thesis does.

    Returns
    -------
    float
        The corrected ground frequency Omega_g in Hz.
    """
    mass = TwoDOF(K2=K2).one_dof_equivalent().M
    delta = analytic.static_displacement(mass, K2)
    return analytic.corrected_ground_frequency(f_ground, delta, h, t_st_decimals=t_st_decimals)


def case_symbols(K2: float, h: float) -> dict:
    """This book's value for every thesis symbol of one case.

    For Omega_xxN the nearest of our peaks to the thesis's N-th listed value;
    Omega_g from Eq. 3.6 applied to our Omega_sg2; omega_c in closed form.

    Parameters
    ----------
    K2, h : float
        Foot stiffness (N/m) and dropping height (m) of a case.

    Returns
    -------
    dict
        Symbol name to frequency in Hz.
    """
    values = {"omega_c": natural_frequencies(TwoDOF(K2=K2))["c"]}
    for table in dominant_tables():
        if (table["K2"], table["h"]) != (K2, h):
            continue
        ours = book_frequencies(table)
        for mode, data in table["modes"].items():
            sym = SYMBOL[(table["system"], mode)]
            for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
                values[f"{sym}{row['i']}"] = mine
            if sym == "Omega_sg":
                values["Omega_g"] = omega_g(ours[mode]["most"], K2, h)
                values["Omega_sg_most"] = ours[mode]["most"]
    return values


def _sides(expr: str):
    clean = re.sub(r"\([^()]*\)", lambda m: m.group(0) if "mega" in m.group(0) else "", expr)
    clean = clean.replace("Hz", "")
    op = "~=" if "~=" in clean else "="
    lhs, rhs = clean.split(op, 1)
    return lhs.strip(), rhs.strip(), op


def _evaluate(text: str, values: dict) -> float:
    tree = ast.parse(text, mode="eval")
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Expression, ast.BinOp, ast.Name, ast.Load, ast.Constant,
                                 ast.Add, ast.Sub, ast.Mult, ast.Div)):  # fmt: skip
            raise ValueError(f"unsupported expression {text!r}")
    return float(eval(compile(tree, "<relationship>", "eval"), {"__builtins__": {}}, values))


@persistent
def relationships() -> list[dict]:
    """Each case's stated frequency relationships, evaluated with the
    thesis's numbers and with this book's (computed once per process; do not
    modify the rows).

    Returns
    -------
    list of dict
        One row per relationship: the expression, both sides with both sets
        of numbers, and whether it holds.
    """
    summary = thesis.values()["section_3_6_summary"]["cases"]
    rows = []
    for (K2, h), key in CASE_KEYS.items():
        ours = case_symbols(K2, h)
        for k, rel in enumerate(summary[key]["relationships"], start=1):
            lhs, rhs, op = _sides(rel["expr"])
            t_l = rel.get("lhs_hz", rel.get("lhs_hz_corrected"))
            t_r = rel.get("rhs_hz", rel.get("rhs_hz_with_corrected_Omega_st3"))
            b_l, b_r = _evaluate(lhs, ours), _evaluate(rhs, ours)
            bins = APPROX_BINS if op == "~=" else EQUAL_BINS
            rows.append(
                {
                    "K2": K2, "h": h, "k": k, "expr": rel["expr"], "op": op,
                    "thesis_lhs": t_l, "thesis_rhs": t_r, "book_lhs": b_l, "book_rhs": b_r,
                    "holds": within(b_l, b_r, bins),
                    "thesis_holds": within(t_l, t_r, bins),
                }
            )  # fmt: skip
    return rows


def _most(system, K2, h, mode):
    setting = best_setting()
    f, a = mode_spectrum(run_for_setting(system, K2, h, setting), mode, setting)
    return dominant(f, a, 3)


@persistent
def verification() -> list[dict]:
    """The two verification cases of Section 3.6 through the same pipeline,
    computed once per process (do not modify the rows).

    Returns
    -------
    list of dict
        Per case: the thesis's values and conclusion, this book's, and the
        two-trajectory (RK4) Lyapunov ensemble of the drop (``lyapunov``, an
        :class:`~bouncing.lyapunov.ensemble.Ensemble`).
    """
    rows = []
    for case in thesis.values()["section_3_6_verification"]["cases"]:
        K2, h = float(case["K2_N_per_m"]), float(case["h_m"])
        _, sg = _most("1dof", K2, h, "ground")
        dg_top, dg = _most("2dof", K2, h, "ground")
        wc = natural_frequencies(TwoDOF(K2=K2))["c"]
        og = omega_g(sg, K2, h)
        rows.append(
            {
                "K2": K2, "h": h, "thesis": case["values"], "Omega_sg": sg, "Omega_g": og,
                "Omega_dg": dg, "omega_c": wc,
                "relationship_1": bool(
                    within(dg, wc, APPROX_BINS) and within(wc, og / 2.0, APPROX_BINS)
                ),
                "thesis_relationship_1": case["relationship_1_holds"],
                "thesis_conclusion": case["thesis_conclusion"],
                "lyapunov": lyapunov_ensemble(TwoDOF(K2=K2), h, DURATION, "rk4")[0],
            }
        )  # fmt: skip
    return rows


def static_correction() -> dict:
    """Eqs. 3.4 and 3.5 for the 570 N/m case, the one the thesis works through.

    Returns
    -------
    dict
        ``delta_st`` (m) and ``t_st`` (s).
    """
    K2, h = CASES[0]  # the case the thesis works through
    mass = TwoDOF(K2=K2).one_dof_equivalent().M
    delta = analytic.static_displacement(mass, K2)
    return {"delta_st": delta, "t_st": analytic.travel_time(delta, h)}


def _ground_flight_peaks(traj, setting):
    """(two strongest non-DC ground peaks, most dominant flight, most dominant ground)."""
    f, a = mode_spectrum(traj, "ground", setting)
    top, ground_most = dominant(f, a, 3)
    f, a = mode_spectrum(traj, "flight", setting)
    _, flight_most = dominant(f, a, 1)
    return [float(x) for x in top if x > 0][:2], flight_most, ground_most


def _filled_run(system, h, setting):
    """A run long enough for a 'first' record of both modes: FIRST_DURATION,
    doubled until both modes fill n_fft samples (at most 16 times longer)."""
    duration = FIRST_DURATION
    while True:
        traj = simulate(system, h, duration, dt=RUN_DT, mode_selection=setting.mode_selection)
        every = int(round(setting.sample_dt / RUN_DT))
        n_ground = int(np.count_nonzero(traj.contact[::every]))
        if min(n_ground, traj.t[::every].size - n_ground) >= setting.n_fft:
            return traj
        if duration >= 16 * FIRST_DURATION:
            raise ValueError(f"{system!r} at h = {h} m spends too little time in one mode "
                             f"to fill {setting.n_fft} samples in {duration:g} s")  # fmt: skip
        duration *= 2


def frequency_criteria(K2: float, h: float, setting=None) -> dict:
    """The two common relationships of Section 3.6 for any foot stiffness and
    height, from fresh runs through the chosen spectrum setting.

    1: a most or second most dominant two-DOF ground frequency ~= omega_c ~=
    Omega_g / 2; 2: the most dominant flight and ground frequencies agree,
    in the one-DOF (M = 11 kg on K2) or in the two-DOF system. "~=" within
    APPROX_BINS bins, agreement within EQUAL_BINS.

    Parameters
    ----------
    K2, h : float
        Foot stiffness (N/m) and dropping height (m).
    setting : SpectrumSetting, optional
        The analysis setting (default: :func:`bouncing.book.dominant.best_setting`).

    Returns
    -------
    dict
        ``relationship_1`` and ``relationship_2`` as bools.
    """
    setting = setting or best_setting()
    two = TwoDOF(K2=K2)
    ground2, flight2, most2 = _ground_flight_peaks(_filled_run(two, h, setting), setting)
    one = two.one_dof_equivalent()
    _, flight1, most1 = _ground_flight_peaks(_filled_run(one, h, setting), setting)
    wc = natural_frequencies(TwoDOF(K2=K2))["c"]
    og = omega_g(most1, K2, h)
    r1 = any(within(f, wc, APPROX_BINS) for f in ground2) and within(wc, og / 2, APPROX_BINS)
    r2 = within(flight1, most1, EQUAL_BINS) or within(flight2, most2, EQUAL_BINS)
    return {"relationship_1": bool(r1), "relationship_2": bool(r2)}


def common_relationships() -> list[dict]:
    """The two common relationships of Section 3.6 (:func:`frequency_criteria`)
    evaluated for every case, beside the cases where the thesis states them.

    Returns
    -------
    list of dict
        One row per case.
    """
    stated = thesis.values()["section_3_6_common_relationships"]
    rows = []
    for c in cases():
        key = CASE_KEYS[(c["K2"], c["h"])]
        rows.append(
            {
                "K2": c["K2"], "h": c["h"], **frequency_criteria(c["K2"], c["h"]),
                "stated_1": key in stated["relationship_1"]["cases_where_stated"],
                "stated_2": any(
                    s.startswith(key) for s in stated["relationship_2"]["cases_where_stated"]
                ),
            }
        )  # fmt: skip
    return rows
