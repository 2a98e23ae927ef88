"""Chapter 2: phase planes of the one- and two-DOF bouncing systems
(Figures 2.2-2.11), and a measured verdict on each two-DOF case."""

from __future__ import annotations

import re

import numpy as np

from ...events import mode_intervals
from ...lyapunov import DURATION as LYAPUNOV_DURATION
from ...models import OneDOF, TwoDOF
from ...solvers import simulate
from .. import thesis
from ..comparisons import (
    Comparison,
    ComparisonTable,
    Inference,
    Table,
    register,
    register_inference,
)
from ..held_out import chance_agreement, interval_fit
from ..verdicts import RULE, case_verdicts

__all__ = [
    "PHASE_PLANE_DURATION",
    "REPEATED_SPREAD",
    "LYAPUNOV_DURATION",
    "one_dof_runs",
    "two_dof_runs",
    "one_dof_regularity",
    "two_dof_verdicts",
    "comparisons",
    "one_dof_table",
    "spread_table",
]

#: Length of the phase-plane runs in s (the thesis's time axes span ~14 s).
PHASE_PLANE_DURATION = 14.0


def one_dof_runs(duration=PHASE_PLANE_DURATION):
    """The six one-DOF cases of Figures 2.2-2.4.

    Parameters
    ----------
    duration : float, optional
        Length of each run in s.

    Returns
    -------
    list of tuple
        ``(case, trajectory)`` pairs.
    """
    return [
        (case, simulate(OneDOF(M=case["M"], K=case["K"]), case["h"], duration))
        for case in thesis.one_dof_cases()
    ]


def two_dof_runs(duration=PHASE_PLANE_DURATION):
    """The six two-DOF cases of Figures 2.6-2.11.

    Parameters
    ----------
    duration : float, optional
        Length of each run in s.

    Returns
    -------
    list of tuple
        ``(case, trajectory)`` pairs.
    """
    return [
        (case, simulate(TwoDOF(K2=case["K2"]), case["h"], duration))
        for case in thesis.two_dof_cases()
    ]


#: Largest relative spread of interval lengths still called repeated bouncing.
#: RK4's energy error makes the intervals of an exactly periodic motion
#: drift by ~1e-5 of their length over 14 s; a chaotic run spreads by tens of %.
REPEATED_SPREAD = 1e-3


def one_dof_regularity(traj) -> float:
    """Largest relative spread of the ground- or flight-mode durations of a run.

    Parameters
    ----------
    traj : Trajectory
        A run with at least one complete interval of each mode.

    Returns
    -------
    float
        ``(max - min) / mean`` of the worse mode: zero for exactly repeated
        bouncing.
    """
    intervals = mode_intervals(traj)
    spreads = []
    for ground in (True, False):
        p = intervals.periods(ground)
        if len(p) == 0:
            raise ValueError("the run has no complete interval of one mode; simulate longer")
        spreads.append(float((p.max() - p.min()) / p.mean()))
    return max(spreads)


def two_dof_verdicts(extra=((570, 0.2),)) -> list:
    """The book's verdict on each two-DOF case of Chapter 2, with every indicator.

    The verdicts are :func:`bouncing.book.verdicts.case_verdicts`', the same on
    every page.

    Parameters
    ----------
    extra : sequence of (float, float), optional
        Cases that are not in Chapter 2 (by default K2 = 570 N/m at h = 0.2 m,
        the value Chapters 3 and 4 use where Chapter 2 uses 575).

    Returns
    -------
    list of CaseVerdict
        Figures 2.6-2.11 in order, then ``extra``.
    """
    cases = [(c["K2"], c["h"]) for c in thesis.two_dof_cases()] + list(extra)
    return list(case_verdicts(tuple((float(k2), float(h)) for k2, h in cases)))


@register(
    "chapter2",
    title="Chapter 2: phase planes",
    page="chapter2",
    label="tab-ch2-verdicts",
)
def comparisons() -> list[Comparison]:
    """The thesis's verdicts on the Chapter 2 cases against measured ones.

    Returns
    -------
    list of Comparison
    """
    items = []
    for case, traj in one_dof_runs():
        spread = one_dof_regularity(traj)
        label = "stable repeated bouncing" if spread < REPEATED_SPREAD else "irregular"
        fig = case["figure"].replace(".", "_").replace("(", "").replace(")", "")
        items.append(
            Comparison(
                key=f"figure_{fig}.behaviour",
                where=f"Figure {case['figure']}, Section 2.3",
                quantity=(
                    f"one-DOF behaviour (M = {case['M']} kg, K = {case['K']} N/m, "
                    f"h = {case['h']} m)"
                ),
                unit="",
                thesis=case["behaviour"],
                book=label,
                tolerance=None,
                tolerance_reason="label: repeated when the ground and flight intervals "
                "of a 14 s run agree to 0.1 % of their length",
                depends_on=tuple(sorted(set(re.findall(r"OCR-\d+", " ".join(case["ocr_notes"]))))),
                note=(
                    f"parameters as corrected in the transcription; the caption prints "
                    f"'{case['printed_caption']}' ({'; '.join(case['ocr_notes'])})"
                    if case["ocr_notes"]
                    else ""
                ),
            )
        )
    for case, v in zip(thesis.two_dof_cases(), two_dof_verdicts(), strict=False):
        fig = case["figure"].replace(".", "_")
        items.append(
            Comparison(
                key=f"figure_{fig}.behaviour",
                where=f"Figure {case['figure']}, Section 2.5",
                quantity=f"two-DOF behaviour (K2 = {v.K2:g} N/m, h = {v.h:g} m)",
                unit="",
                thesis=v.thesis,
                book=v.words,
                tolerance=None,
                tolerance_reason=RULE,
                note=v.summary(),
                cause=v.cause(),
            )
        )
    return items


def one_dof_table():
    """The one-DOF comparisons of Figures 2.2-2.4 (the two-DOF cases are compared in
    the verdict table, with every indicator).

    Returns
    -------
    NumberedTable
    """
    rows = [c for c in comparisons() if c.quantity.startswith("one-DOF")]
    return ComparisonTable(rows).numbered(
        "tab-ch2-verdicts", "Thesis Figures 2.2-2.4: the verdicts on the one-DOF cases"
    )


def spread_table(one_dof) -> Table:
    """One-DOF runs: the largest relative spread of the ground and flight intervals.

    Parameters
    ----------
    one_dof : list of tuple
        (case, trajectory) pairs of the one-DOF figures.

    Returns
    -------
    Table
    """
    return Table(
        ["thesis figure", "K [N/m]", "h [m]", "relative spread of the interval lengths"],
        [[c["figure"], f"{c['K']:g}", c["h"], f"{one_dof_regularity(t):.1e}"]
         for c, t in one_dof],
        caption="One-DOF runs: largest relative spread of the ground and flight intervals",
        name="tab-ch2-spread",
    )  # fmt: skip


@register_inference("chapter2")
def spread_inference() -> list[Inference]:
    """The spread below which a one-DOF run is repeated bouncing, against the thesis.

    Returns
    -------
    list of Inference
    """
    spreads, repeated, keys = [], [], []
    for case, traj in one_dof_runs():
        spreads.append(one_dof_regularity(traj))
        repeated.append(case["behaviour"] == "stable repeated bouncing")
        fig = case["figure"].replace(".", "_").replace("(", "").replace(")", "")
        keys.append(f"figure_{fig}.behaviour")
    fit = interval_fit(np.array(spreads), np.array(repeated), REPEATED_SPREAD)
    return [
        Inference(
            name="repeated_spread",
            question="The largest relative spread of a one-DOF run's interval lengths that "
            "is still repeated bouncing",
            chosen=REPEATED_SPREAD,
            in_sample=float(np.mean((np.array(spreads) < REPEATED_SPREAD) == repeated)),
            held_out=fit.held_out,
            chance=chance_agreement(np.array(spreads) < REPEATED_SPREAD, repeated),
            n=fit.n,
            consistent_range=fit.consistent_range,
            detail=(
                f"{fit.n} thesis verdicts, all repeated bouncing, so any cut-off above the "
                f"largest spread ({max(spreads):.1e}) fits them and chance is already "
                "perfect: the item carries no evidence; 1e-3 was set from RK4's energy error "
                "(about 1e-5 of an interval over 14 s), not from the verdicts"
            ),
            fitted_on=(),
        )
    ]
