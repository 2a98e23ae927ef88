"""Tables of the Beyond-the-thesis page: the verdicts of every thesis case,
the criterion scores with their confusion matrices, and the label flips
between the exact flow and RK4."""

from __future__ import annotations

from ..comparisons import Table
from ..criteria import PREDICTIONS
from ..lyapunov import LABELS

__all__ = ["verdict_table", "score_table", "flip_table"]


def verdict_table(rows) -> Table:
    """Each thesis case with its exact-flow and RK4 exponents and verdicts.

    Parameters
    ----------
    rows : list of dict
        :func:`bouncing.chapters.beyond.exponents`.

    Returns
    -------
    Table
    """
    return Table(
        ["case", "source", "thesis", "exact: median λ(T) (range) / λ(T/2) [1/s]", "exact",
         "RK4: median λ(T) (range) [1/s]", "RK4"],
        [[f"K2 = {r['K2']:g} N/m, h = {r['h']} m", r["source"], r["thesis"],
          f"{_spread(r['exact_ensemble'])} / {r['exact_half']:.3f}", r["exact_verdict"],
          _spread(r["rk4_ensemble"]), r["rk4_verdict"]] for r in rows],
        caption="Every two-DOF case the thesis gives a verdict on, on the exact flow and with "
        "RK4: the median over nine nearby drops, and their range",
        name="tab-beyond-cases",
    )  # fmt: skip


def _spread(e) -> str:
    return f"{e.median:.3f} ({e.low:.3f}-{e.high:.3f})"


def score_table(scores, reference: str) -> Table:
    """Balanced accuracy and confusion matrix of each criterion.

    Parameters
    ----------
    scores : list of dict
        :func:`bouncing.chapters.beyond.criterion_scores`.
    reference : str
        Which labels were the reference ("exact" or "rk4").

    Returns
    -------
    Table
        One row per criterion; per reference label the number of orbits the
        criterion calls chaotic / regular on the held-out half, the balanced
        accuracy and the thresholds fitted per sweep.
    """
    header = ["criterion"] + [f"{label}: says {' / '.join(PREDICTIONS)}" for label in LABELS]
    header += ["balanced accuracy", "thresholds (Figures 3.2 / 3.3 / 3.4)"]
    rows = []
    for r in scores:
        m = r["matrix"]
        th = " / ".join("—" if s.threshold is None else f"{s.threshold:.3g}"
                        for s in r["per_sweep"].values())  # fmt: skip
        rows.append([r["criterion"]] + [f"{m[i, 0]} / {m[i, 1]}" for i in range(len(LABELS))]
                    + [f"{r['balanced_accuracy']:.3f}", th])  # fmt: skip
    return Table(
        header,
        rows,
        caption=f"The thesis's criteria scored against the {reference} labels on the held-out "
        "half of the sweeps",
        name=f"tab-beyond-scores-{reference}",
    )


def flip_table(matrix) -> Table:
    """Label counts over the sweeps, exact flow (rows) against RK4 at 1 ms (columns).

    Parameters
    ----------
    matrix : ndarray
        :func:`bouncing.chapters.beyond.flips`.

    Returns
    -------
    Table
    """
    return Table(
        ["exact flow \\ RK4 1 ms"] + list(LABELS),
        [[name] + [int(matrix[i, j]) for j in range(len(LABELS))] for i, name in enumerate(LABELS)],
        caption="Verdicts over the sweeps of Figures 3.2-3.4: exact flow against RK4 at 1 ms",
        name="tab-beyond-flips",
    )
