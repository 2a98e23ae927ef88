"""The orbits page's drops: the orbit diagrams over K2, the period-1 branch
continued from the thesis's spring, the 0-1 test and the touchdown map's checks."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from ...._parallel import ordered_map
from ....criteria import confusion
from ....diskcache import persistent
from ....lyapunov import DURATION as LYAPUNOV_DURATION
from ....lyapunov import labels, lyapunov_exponents
from ....models import THESIS_TWO_DOF, TwoDOF
from ....orbits import periodic_orbit, touchdown_map
from ....orbits.diagram import continue_branch, orbit_diagram, touchdown_sequence
from ....orbits.islands import circles_any
from ....orbits.zero_one import zero_one_k, zero_one_label
from ... import thesis
from ...verdicts import SECTION_TOUCHDOWNS, ZERO_ONE_TOUCHDOWNS, case_verdicts

__all__ = [
    "DIAGRAM_K2",
    "DIAGRAM_TOUCHDOWNS",
    "ZERO_ONE_TOUCHDOWNS",
    "HEIGHTS",
    "case_orbits",
    "diagrams",
    "branch_start",
    "zero_one_confusion",
    "orbit_confusion",
    "circling",
    "page_cover",
    "damped_bounces",
    "checks",
]

#: The orbit diagrams' stiffness grid (N/m) and touchdowns per drop (as the cases').
DIAGRAM_K2 = np.arange(100.0, 4000.0 + 2.5, 5.0)
DIAGRAM_TOUCHDOWNS = SECTION_TOUCHDOWNS
#: The heights of the thesis's sweeps (Figures 3.2-3.4).
HEIGHTS = tuple(s["h_m"] for s in thesis.values()["section_3_2_sweep"]["settings"])


def branch_start(h: float) -> float:
    """Where the period-1 branch at a height is first found: the thesis's
    repeated-bouncing spring of Figures 4.1-4.3 at that height.

    Parameters
    ----------
    h : float
        Dropping height in m.

    Returns
    -------
    float
        K2 in N/m.
    """
    figs = thesis.values()["chapter_4_spring_selection"]["figures"]
    return float(next(f["K2_N_per_m"] for f in figs if f["h_m"] == h))


def case_orbits() -> tuple:
    """For every two-DOF case the thesis judges: its period-1 to period-6 orbits and
    every indicator, with the book's one verdict (:func:`bouncing.book.verdicts.case_verdicts`).

    Returns
    -------
    tuple of CaseVerdict
    """
    return case_verdicts()


@persistent
def diagrams() -> list[dict]:
    """The orbit diagram, the continued period-1 branch, the Lyapunov labels and
    the 0-1 test over DIAGRAM_K2 at each thesis height.

    Returns
    -------
    list of dict
        Per height: ``h``, ``diagram`` (OrbitDiagram), ``branch`` (Branch),
        ``labels`` (exact-flow Lyapunov labels), ``zero_one`` (K per K2) and
        the thesis's ``chaotic`` and ``repeated`` choices there.
    """
    out = []
    for h in HEIGHTS:
        diagram = orbit_diagram(DIAGRAM_K2, h, DIAGRAM_TOUCHDOWNS)
        branch = continue_branch(DIAGRAM_K2, h, branch_start(h))
        lyap = lyapunov_exponents(THESIS_TWO_DOF, h, LYAPUNOV_DURATION, K2=DIAGRAM_K2)
        k01 = np.array(ordered_map(functools.partial(_zero_one, h), DIAGRAM_K2))
        cases = [c for c in thesis.verdict_cases() if c["h"] == h]
        out.append({
            "h": h, "diagram": diagram, "branch": branch,
            "labels": labels(lyap.exponent, lyap.exponent_half), "zero_one": k01,
            "chaotic": [c["K2"] for c in cases if c["thesis"] == "chaotic"],
            "repeated": [c["K2"] for c in cases if c["thesis"] != "chaotic"],
        })  # fmt: skip
    return out


def _zero_one(h, k):
    """The 0-1 test's K of the drop of the thesis's system with foot stiffness k."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=float(k))
    return zero_one_k(touchdown_sequence(system, h, ZERO_ONE_TOUCHDOWNS)[:, 0])


def damped_bounces() -> list[dict]:
    """The touchdown map of the damped drops of Section 4.3, iterated to rest.

    Returns
    -------
    list of dict
        Per damping with a thesis count: ``C2``, ``thesis`` (its bouncing
        cycles), ``map_bounces`` (touchdowns the map carries on to a lift-off),
        ``contraction`` (geometric mean of the phase-volume factor per bounce, by
        Liouville's formula: det J itself falls below the rounding of its own
        entries once the damping is strong, 1e-26 at 100 N s/m, and is then a
        different number on every processor), ``radius``
        (the largest absolute multiplier of the product of the Jacobians), ``dets``
        and ``liouville`` (per bounce, det J and its prediction from Liouville's
        formula) and ``speeds`` (the foot's touchdown speeds, m/s).
    """
    from ....models import drop_state
    from ....orbits import section_coordinates

    sweep = thesis.values()["chapter_4_damping_study"]["sweep"]
    rows = []
    for case in sweep["cases"]:
        if case.get("bouncing_cycles") is None:
            continue
        s = TwoDOF(K2=float(sweep["K2_N_per_m"]), C2=float(case["C2_N_s_per_m"]))
        y = drop_state(s, float(sweep["h_m"]))
        free = section_coordinates(s)
        jac, dets, liouville, speeds = np.eye(len(free)), [], [], [float(-y[3])]
        while True:
            try:
                step = touchdown_map(s, y)
            except ValueError:  # no lift-off: the drop has come to rest on the ground
                break
            j = step.jacobian[np.ix_(free, free)]
            jac = j @ jac
            dets.append(float(np.linalg.det(j)))
            # Liouville: exp(trace A t) in the ground phase, times the flux ratio
            liouville.append(float(np.exp(-s.C2 / s.M2 * step.ground_time) * y[3] / step.state[3]))
            y = step.state
            speeds.append(float(-y[3]))
        rows.append({
            "C2": s.C2, "thesis": int(case["bouncing_cycles"]), "map_bounces": len(dets),
            "contraction": float(np.exp(np.mean(np.log(liouville)))) if dets else float("nan"),
            "dets": dets, "liouville": liouville,
            "radius": float(np.max(np.abs(np.linalg.eigvals(jac)))), "speeds": speeds,
        })  # fmt: skip
    return rows


def page_cover(d) -> np.ndarray:
    """For one height of :func:`diagrams`: whether the page's branch has an elliptic
    orbit at each K2 of DIAGRAM_K2.

    Parameters
    ----------
    d : dict
        One entry of :func:`diagrams`.

    Returns
    -------
    ndarray of bool
    """
    b = d["branch"]
    return np.isin(DIAGRAM_K2, b.K2[np.asarray(b.stability) == "elliptic"])


def circling(d) -> np.ndarray:
    """For one height of :func:`diagrams`: whether each drop circles the
    branch's elliptic period-1 orbit at its K2 (False off the branch).

    Parameters
    ----------
    d : dict
        One entry of :func:`diagrams`.

    Returns
    -------
    ndarray of bool
    """
    b = d["branch"]
    where = {float(k): (x, v) for k, x, v, s in zip(b.K2, b.x1, b.v1, b.stability,
                                                    strict=True) if s == "elliptic"}  # fmt: skip
    dg = d["diagram"]
    return np.array([float(k) in where and circles_any(np.column_stack([dg.x1[i], dg.v1[i]]),
                     [where[float(k)]], [1]) for i, k in enumerate(dg.K2)], dtype=bool)  # fmt: skip


def orbit_confusion() -> np.ndarray:
    """Circling the elliptic period-1 orbit against the Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the drop does not
        circle the orbit ("chaotic"), it does ("regular").
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    around = np.concatenate([circling(d) for d in diagrams()])
    return confusion(~around, lab)


def zero_one_confusion() -> np.ndarray:
    """The 0-1 test's verdicts against the exact-flow Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns: the test says
        chaotic, regular.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    says = np.concatenate([[zero_one_label(k) == "chaotic" for k in d["zero_one"]]
                           for d in diagrams()])  # fmt: skip
    return confusion(says, lab)


def checks() -> dict:
    """The checks of the touchdown map and the orbits, computed.

    Returns
    -------
    dict
        ``fd_error`` (largest relative gap of the exact Jacobian to central
        differences, regular and chaotic drops), ``product_error`` (largest
        ``|m1 m2 - 1|`` over the period-1 orbits of the repeated-bouncing
        cases), ``one_dof_gap`` (s, the one-DOF period against Appendix B) and
        ``damped`` (per bounce of a damped drop: det J and the Liouville
        prediction).
    """
    from ....analytic import flight_period, ground_period
    from ....models import OneDOF, drop_state
    from ....orbits import difference_jacobian, section_coordinates

    worst = 0.0
    for k2, h in ((3080.0, 0.5), (1860.0, 0.5)):
        s = TwoDOF(K2=k2)
        y = touchdown_map(s, drop_state(s, h)).state
        free = section_coordinates(s)
        exact = touchdown_map(s, y).jacobian[np.ix_(free, free)]
        fd = difference_jacobian(s, y)
        worst = max(worst, float(np.max(np.abs(exact - fd)) / np.max(np.abs(exact))))
    products = [
        abs(complex(np.prod(o.multipliers)) - 1.0)
        for r in case_orbits() if r.thesis != "chaotic" for o in r.orbits[:1]
    ]  # fmt: skip
    one = OneDOF(M=11.0, K=570.0)
    gap = abs(periodic_orbit(one, 0.2).period - ground_period(one, 0.2) - flight_period(0.2))
    row = next(r for r in damped_bounces() if r["C2"] == 25.0)
    damped = [{"det": d, "liouville": p} for d, p in zip(row["dets"][:3], row["liouville"][:3],
                                                         strict=True)]  # fmt: skip
    return {"fd_error": worst, "product_error": max(products), "one_dof_gap": gap,
            "damped": damped}  # fmt: skip
