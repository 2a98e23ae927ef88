"""Chapter 2: phase planes of the one- and two-DOF bouncing systems
(Figures 2.2-2.11), and a measured verdict on each two-DOF case."""

from __future__ import annotations

from .. import thesis
from ..comparisons import Comparison, register
from ..events import mode_intervals
from ..lyapunov import DURATION as LYAPUNOV_DURATION
from ..lyapunov import THESIS_WORDS, case_ensembles
from ..models import OneDOF, TwoDOF
from ..solvers import simulate

__all__ = [
    "PHASE_PLANE_DURATION",
    "REPEATED_SPREAD",
    "LYAPUNOV_DURATION",
    "one_dof_runs",
    "two_dof_runs",
    "one_dof_regularity",
    "two_dof_verdicts",
    "comparisons",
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


def two_dof_verdicts(extra=((570, 0.2),)) -> list[dict]:
    """Thesis verdict and measured Lyapunov verdict of each two-DOF case.

    The verdict is the RK4 two-trajectory ensemble's (median of the drop and
    8 nudged drops); the exact-flow ensemble is given beside it.

    Parameters
    ----------
    extra : sequence of (float, float), optional
        Cases that are not in Chapter 2 (by default K2 = 570 N/m at h = 0.2 m,
        the value Chapters 3 and 4 use where Chapter 2 uses 575).

    Returns
    -------
    list of dict
        The thesis's case with ``exponent`` and ``exponent_half`` (ensemble
        medians), ``ensemble`` and ``exact`` (the two
        :class:`~bouncing.lyapunov.ensemble.Ensemble`), ``verdict`` and
        ``book_behaviour`` (the verdict in the thesis's words).
    """
    cases = thesis.two_dof_cases() + [
        {"figure": None, "h": h, "K2": k2, "behaviour": None} for k2, h in extra
    ]
    key = tuple((float(c["K2"]), float(c["h"])) for c in cases)
    rows = []
    rk4, exact = case_ensembles(key, "rk4"), case_ensembles(key, "exact")
    for case, est, ex in zip(cases, rk4, exact, strict=True):
        rows.append(
            {
                **case,
                "exponent": est.median,
                "exponent_half": est.median_half,
                "ensemble": est,
                "exact": ex,
                "verdict": est.label,
                "book_behaviour": THESIS_WORDS[est.label],
            }
        )
    return rows


def _measured(row) -> str:
    e, x = row["ensemble"], row["exact"]
    return (
        f"RK4 two-trajectory {e.text()}, {e.agree} {row['verdict']}; exact flow {x.text()}, "
        f"{x.agree} {x.label}"
    )


def _note(row, rows) -> dict:
    """Note and cause: where the thesis and the measured verdict differ, what was
    measured and what it hinges on."""
    note = _measured(row)
    if row["book_behaviour"] == row["behaviour"]:
        return {"note": note}
    if (
        row["exact"].label != row["verdict"]
        and THESIS_WORDS[row["exact"].label] == row["behaviour"]
    ):
        # the exact flow agrees with the thesis: RK4's 1 ms step decides the verdict
        return {"note": note, "cause": "discretisation"}
    if row["K2"] == 575:
        alt = next(r for r in rows if r["K2"] == 570 and r["h"] == row["h"])
        note += (
            f"; at K2 = 570 N/m, the value of Chapters 3-4 for this drop, {_measured(alt)}; "
            "the thesis judged its verdicts by eye from the phase planes"
        )
    return {"note": note, "cause": "thesis unclear"}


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
                note=(
                    f"parameters as corrected in the transcription; the caption prints "
                    f"'{case['printed_caption']}' ({'; '.join(case['ocr_notes'])})"
                    if case["ocr_notes"]
                    else ""
                ),
            )
        )
    rows = two_dof_verdicts()
    for row in rows:
        if row["figure"] is None:
            continue  # not a thesis case
        fig = row["figure"].replace(".", "_")
        items.append(
            Comparison(
                key=f"figure_{fig}.behaviour",
                where=f"Figure {row['figure']}, Section 2.5",
                quantity=f"two-DOF behaviour (K2 = {row['K2']} N/m, h = {row['h']} m)",
                unit="",
                thesis=row["behaviour"],
                book=row["book_behaviour"],
                tolerance=None,
                tolerance_reason="label from the median finite-time Lyapunov exponent "
                "over 1000 s of the drop and 8 drops nudged by 1e-9 to 1e-6 m (chaotic "
                "above 0.05 1/s at T and T/2, regular below 0.025 1/s)",
                **_note(row, rows),
            )
        )
    return items
