"""Beyond the thesis: exact simulation, chaos indicators for the thesis's
cases, a map of the largest Lyapunov exponent over foot stiffness and
dropping height, and a test of the thesis's chaos criteria against
Lyapunov labels over the sweeps of Figures 3.2-3.4."""

from __future__ import annotations

import re

import numpy as np

from ....criteria import balanced_accuracy, score_criterion
from ....diskcache import persistent
from ....lyapunov import DURATION as LYAPUNOV_DURATION
from ....lyapunov import (
    LABELS,
    case_ensembles,
    classify,
    labels,
    lyapunov_exponents,
)
from ....models import THESIS_TWO_DOF, TwoDOF
from ....solvers import simulate, touchdown_section
from ....solvers.reference import solve_ivp_drop
from ... import thesis
from ...comparisons import Comparison, register
from ...dominant import best_setting
from ...relationships import frequency_criteria
from ...shared_maps import exponent_map
from ...sweeps import thesis_sweep, thesis_sweep_settings
from ...verdicts import RULE, case_verdicts

__all__ = [
    "LYAPUNOV_DURATION",
    "SECTION_DURATION",
    "exact_checks",
    "exponents",
    "SPECTRUM_DURATION",
    "spectrum_checks",
    "sections",
    "exponent_map",
    "sweep_labels",
    "CRITERIA",
    "criterion_scores",
    "flips",
    "map_summary",
    "FINE_DT",
    "flip_check",
    "comparisons",
]


#: Run length of the Poincare sections in s.
SECTION_DURATION = 300.0


def exact_checks() -> dict:
    """Energy conservation of the exact solver over 100 s and its agreement with
    DOP853 over 5 s.

    Returns
    -------
    dict
        ``energy_relative`` (largest relative energy change) and ``gaps``
        ((K2, h) to the largest displacement difference in m).
    """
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


@persistent
def exponents() -> list[dict]:
    """Largest Lyapunov exponent of each thesis case over LYAPUNOV_DURATION,
    as an ensemble of the drop and 8 drops nudged by 1e-9 to 1e-6 m.

    The tangent vector on the exact flow beside the two-trajectory RK4 (1 ms)
    estimate of Chapter 2, through the same batch code and thresholds as the
    sweeps and the map; each verdict is the ensemble medians'.

    Returns
    -------
    list of dict
        :func:`bouncing.book.thesis.verdict_cases` with ``exact``, ``exact_half``, ``rk4``,
        ``rk4_half`` (ensemble medians, 1/s), both verdicts, and both
        :class:`~bouncing.lyapunov.ensemble.Ensemble` (``exact_ensemble``,
        ``rk4_ensemble``).
    """
    cases = thesis.verdict_cases()
    key = tuple((c["K2"], c["h"]) for c in cases)
    exact = case_ensembles(key, "exact", LYAPUNOV_DURATION)
    rk4 = case_ensembles(key, "rk4", LYAPUNOV_DURATION)
    return [
        {
            **case,
            "exact": e.median,
            "exact_half": e.median_half,
            "rk4": r.median,
            "rk4_half": r.median_half,
            "exact_verdict": e.label,
            "rk4_verdict": r.label,
            "exact_ensemble": e,
            "rk4_ensemble": r,
        }
        for case, e, r in zip(cases, exact, rk4, strict=True)
    ]


#: Run length of the full-spectrum checks in s.
SPECTRUM_DURATION = 400.0


@persistent
def spectrum_checks() -> dict:
    """Checks of the tangent-vector method.

    The full spectrum (QR) pairs and sums to ~0 without damping and to
    -(C2/M2) x contact fraction with it; the fast single-vector kernel agrees
    with it; regular orbits stay near ln(T)/T.

    Returns
    -------
    dict
        ``chaotic`` (rows per case), ``damped`` (per C2) and ``one_dof`` (per
        case).
    """
    chaotic = [(1860.0, 0.5), (3670.0, 0.2), (2010.0, 1.0)]
    rows = []
    k2s, hs = [k for k, _ in chaotic], [h for _, h in chaotic]
    fast = lyapunov_exponents(THESIS_TWO_DOF, hs, SPECTRUM_DURATION, K2=k2s)
    two = lyapunov_exponents(THESIS_TWO_DOF, hs, SPECTRUM_DURATION, "rk4", K2=k2s)
    for i, (k2, h) in enumerate(chaotic):
        spec = lyapunov_exponents(TwoDOF(K2=k2), h, SPECTRUM_DURATION, spectrum=True).spectrum
        rows.append(
            {
                "K2": k2, "h": h, "spectrum": spec, "sum": float(spec.sum()),
                "fast": float(fast.exponent[i]), "two_trajectory": float(two.exponent[i]),
            }
        )  # fmt: skip
    damped = {}
    for c2 in (10.0, 25.0):
        system = TwoDOF(K2=1860.0, C2=c2)
        res = lyapunov_exponents(system, 0.5, 20.0, spectrum=True)
        damped[c2] = {"sum": float(res.spectrum.sum()),
                      "trace": float(-c2 / system.M2 * res.contact_fraction)}  # fmt: skip
    one = {}
    for k, h in ((570.0, 0.2), (1860.0, 0.5), (2010.0, 1.0)):
        res = lyapunov_exponents(
            TwoDOF(K2=k).one_dof_equivalent(), h, LYAPUNOV_DURATION, spectrum=True
        )
        one[(k, h)] = {"exponent": res.exponent, "half": res.exponent_half,
                       "late": res.exponent_late}  # fmt: skip
    return {"chaotic": rows, "damped": damped, "one_dof": one}


def sections(cases) -> dict:
    """Touchdown Poincare sections of exact runs.

    Parameters
    ----------
    cases : iterable of (float, float)
        (K2 in N/m, h in m) pairs.

    Returns
    -------
    dict
        (K2, h) to the states at every touchdown (rows x1, x2, v1, v2).
    """
    out = {}
    for K2, h in cases:
        tr = simulate(TwoDOF(K2=float(K2)), h, SECTION_DURATION, method="exact", dt=0.01)
        out[(K2, h)] = touchdown_section(tr)
    return out


#: The thesis's criteria tested over the sweeps, the two measures of
#: Figures 3.2-3.4 (high = chaotic) and the relationships of Section 3.6
#: (holding = chaotic), alone and either of the two.
CRITERIA = ("sum of standard deviations", "area", "relationship 1", "relationship 2",
            "relationship 1 or 2")  # fmt: skip


@persistent
def sweep_labels() -> list[dict]:
    """Exponents, labels and criteria over the sweeps of Figures 3.2-3.4.

    Returns
    -------
    list of dict
        Per sweep: the K2 values, the exact-flow and RK4 (1 ms) two-trajectory
        exponents and labels at LYAPUNOV_DURATION (also as LyapunovResult),
        the measures (SweepResult, from the thesis's 14 s RK4 runs) and every
        criterion's value.
    """
    setting = best_setting()
    out = []
    for st in thesis_sweep_settings():
        k2 = st["K2"]
        exact = lyapunov_exponents(THESIS_TWO_DOF, st["h"], LYAPUNOV_DURATION, K2=k2)
        rk4 = lyapunov_exponents(THESIS_TWO_DOF, st["h"], LYAPUNOV_DURATION, "rk4", K2=k2)
        measures = thesis_sweep(st["figure"])
        freq = [frequency_criteria(float(k), st["h"], setting) for k in k2]
        r1 = np.array([f["relationship_1"] for f in freq])
        r2 = np.array([f["relationship_2"] for f in freq])
        out.append(
            {
                "figure": st["figure"], "h": st["h"], "K2": k2,
                "exact": exact.exponent, "exact_half": exact.exponent_half,
                "rk4": rk4.exponent, "rk4_half": rk4.exponent_half,
                "exact_label": labels(exact.exponent, exact.exponent_half),
                "rk4_label": labels(rk4.exponent, rk4.exponent_half),
                "exact_result": exact, "rk4_result": rk4, "measures": measures,
                "criteria": dict(zip(CRITERIA, (measures.sum_std, measures.area, r1, r2, r1 | r2),
                                     strict=True)),
            }
        )  # fmt: skip
    return out


def criterion_scores(reference="exact", swap=False) -> list[dict]:
    """Each criterion scored against Lyapunov labels on held-out K2 values.

    Parameters
    ----------
    reference : {"exact", "rk4"}, optional
        Which labels are the reference.
    swap : bool, optional
        Exchange the fit and score halves.

    Returns
    -------
    list of dict
        Per criterion: the confusion matrix summed over the three sweeps, its
        balanced accuracy and the per-sweep :class:`~bouncing.criteria.CriterionScore`.
    """
    rows = []
    for name in CRITERIA:
        per_sweep = [
            score_criterion(name, sw["criteria"][name], sw[f"{reference}_label"], swap=swap)
            for sw in sweep_labels()
        ]
        total = sum(s.matrix for s in per_sweep)
        rows.append(
            {
                "criterion": name,
                "matrix": total,
                "balanced_accuracy": balanced_accuracy(total),
                "per_sweep": {sw["figure"]: s for sw, s in zip(sweep_labels(), per_sweep,
                                                                strict=True)},
            }
        )  # fmt: skip
    return rows


def flips() -> np.ndarray:
    """Label counts over all sweeps, exact flow against RK4.

    Returns
    -------
    ndarray
        (3, 3) counts: rows the exact-flow label, columns the RK4 label (both in
        :data:`~bouncing.lyapunov.verdict.LABELS` order).
    """
    m = np.zeros((3, 3), dtype=int)
    for sw in sweep_labels():
        for a, b in zip(sw["exact_label"], sw["rk4_label"], strict=True):
            m[LABELS.index(a), LABELS.index(b)] += 1
    return m


def map_summary() -> dict:
    """Label counts of the map and how well its chaotic exponents converge.

    Returns
    -------
    dict
        ``n``, ``counts`` per label, ``chaotic_within_20pct`` and
        ``chaotic_median_change`` (``|exponent(T) - exponent(T/2)| / exponent(T)``),
        and the ``labels`` array.
    """
    m = exponent_map()
    lam, half = m.exponent.values.ravel(), m.exponent_half.values.ravel()
    lab = np.array(m.label.attrs["flag_meanings"].split())[m.label.values.ravel()]  # stored
    chaotic = lab == "chaotic"
    rel = np.abs(lam - half) / lam
    return {
        "n": int(lab.size),
        "counts": {name: int(np.count_nonzero(lab == name)) for name in LABELS},
        "chaotic_within_20pct": int(np.count_nonzero(chaotic & (rel < 0.2))),
        "chaotic_median_change": float(np.median(rel[chaotic])) if chaotic.any() else np.nan,
        "labels": lab.reshape(m.exponent.shape),
    }


#: Finer RK4 step of the flip check in s.
FINE_DT = 1e-4


def flip_check(n=5) -> list[dict]:
    """Regular-to-chaotic RK4 flips re-estimated with a finer step.

    Parameters
    ----------
    n : int, optional
        Number of sweep points, evenly spread over those regular on the exact
        flow but chaotic with RK4 at 1 ms.

    Returns
    -------
    list of dict
        Per point: the exact, RK4 1 ms and RK4 FINE_DT exponents (1/s) and the
        fine verdict.
    """
    pts = [
        (float(k), sw["h"], float(a), float(b))
        for sw in sweep_labels()
        for k, a, b, le, lr in zip(sw["K2"], sw["exact"], sw["rk4"], sw["exact_label"],
                                   sw["rk4_label"], strict=True)
        if le == "regular" and lr == "chaotic"
    ]  # fmt: skip
    picks = [pts[i] for i in np.linspace(0, len(pts) - 1, min(n, len(pts))).round().astype(int)]
    rows = []
    for k2, h, exact, rk4 in picks:
        fine = lyapunov_exponents(TwoDOF(K2=k2), h, LYAPUNOV_DURATION, "rk4", dt=FINE_DT)
        rows.append({"K2": k2, "h": h, "exact": exact, "rk4": rk4, "rk4_fine": fine.exponent,
                     "fine_verdict": classify(fine.exponent, fine.exponent_half)})  # fmt: skip
    return rows


def _chapter2_claim(source: str) -> dict:
    """A verdict Chapter 2 already compares (Figures 2.6-2.11) is derived from it."""
    m = re.fullmatch(r"Figure 2\.(\d+)", source)
    if not m:
        return {}
    return {"evidence": "derived", "derived_from": f"figure_2_{m[1]}.behaviour"}


@register(
    "beyond",
    title="Beyond the thesis: the book's verdicts",
    page="beyond",
    label="tab-beyond-cases",
)
def comparisons() -> list[Comparison]:
    """Each thesis verdict against the book's one verdict (:mod:`bouncing.book.verdicts`).

    Returns
    -------
    list of Comparison
    """
    items = []
    for v in case_verdicts():
        items.append(
            Comparison(
                key=f"beyond.K2_{v.K2:g}.h_{v.h}.verdict",
                where=v.source,
                quantity=f"behaviour (K2 = {v.K2:g} N/m, h = {v.h:g} m)",
                unit="",
                thesis=v.thesis,
                book=v.words,
                tolerance=None,
                tolerance_reason=RULE,
                note=v.summary(),
                cause=v.cause(),
                **_chapter2_claim(v.source),
            )
        )
    return items
