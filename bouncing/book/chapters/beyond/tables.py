"""Tables of the Beyond-the-thesis page: the verdicts of every thesis case,
the criterion scores with their confusion matrices, and the label flips
between the exact flow and RK4; and the held-out check of the verdict rule's
cut-offs."""

from __future__ import annotations

import numpy as np

from ....criteria import PREDICTIONS
from ....lyapunov import CHAOTIC_ABOVE, LABELS, REGULAR_BELOW
from ....orbits.zero_one import THRESHOLD as ZERO_ONE_THRESHOLD
from ...comparisons import Inference, Table, register_inference
from ...held_out import chance_agreement, interval_fit
from ...verdicts import case_verdicts
from ...verdicts import verdict_table as shared_verdict_table

__all__ = [
    "verdict_table",
    "score_table",
    "flip_table",
    "cutoff_inference",
    "exact_table",
    "spectrum_table",
    "sweep_table",
    "fine_table",
]


def verdict_table(verdicts=None, name="tab-beyond-cases") -> Table:
    """Every thesis case with each indicator and the book's one verdict.

    Parameters
    ----------
    verdicts : list of CaseVerdict, optional
        Default: :func:`bouncing.book.verdicts.case_verdicts`, every case the thesis judges.
    name : str, optional
        The table's label.

    Returns
    -------
    Table
    """
    verdicts = case_verdicts() if verdicts is None else verdicts
    caption = ("Every case the thesis judges: its verdict beside each indicator of this book "
               "and the book's one verdict (the same on every page)")  # fmt: skip
    return shared_verdict_table(verdicts, caption, name)


#: Units of the criteria's thresholds (the relationships are yes or no).
_UNITS = {"sum of standard deviations": "m", "area": "m²/s"}


def score_table(scores, reference: str, collapse=None) -> Table:
    """Balanced accuracy and confusion matrix of each criterion.

    Parameters
    ----------
    scores : list of dict
        :func:`.analyses.criterion_scores`.
    reference : str
        Which labels were the reference ("exact" or "rk4").
    collapse : str, optional
        Shown folded under this title.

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
        unit = _UNITS.get(r["criterion"], "")
        th = " / ".join("—" if s.threshold is None else f"{s.threshold:.3g}"
                        for s in r["per_sweep"].values())  # fmt: skip
        th = th + f" {unit}" if unit and th.strip("— /") else th
        rows.append([r["criterion"]] + [f"{m[i, 0]} / {m[i, 1]}" for i in range(len(LABELS))]
                    + [f"{r['balanced_accuracy']:.3f}", th])  # fmt: skip
    return Table(
        header,
        rows,
        caption=f"The thesis's criteria scored against the {reference} labels on the held-out "
        "half of the sweeps",
        name=f"tab-beyond-scores-{reference}",
        collapse=collapse,
    )


def flip_table(matrix) -> Table:
    """Label counts over the sweeps, exact flow (rows) against RK4 at 1 ms (columns).

    Parameters
    ----------
    matrix : ndarray
        :func:`.analyses.flips`.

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


@register_inference("beyond")
def cutoff_inference() -> list[Inference]:
    """The exponent cut-offs of the book's verdict rule, against the thesis's verdicts.

    Returns
    -------
    list of Inference
    """
    cases = case_verdicts()
    chaotic = np.array([v.thesis == "chaotic" for v in cases])
    low = np.array([min(v.exact.median, v.exact.median_half) for v in cases])
    keys = [f"beyond.K2_{v.K2:g}.h_{v.h}.verdict" for v in cases]
    keys += [
        f"figure_{v.source.split()[1].replace('.', '_')}.behaviour"
        for v in cases
        if v.source.startswith("Figure 2.")
    ]  # the Chapter 2 cases' own records
    items = []
    # chaotic: both medians above the cut; "accepted" when -low <= -cut
    fit = interval_fit(-low, chaotic, -CHAOTIC_ABOVE)
    items.append(
        (
            "chaotic_above",
            "above which (over T and T/2) a case is chaotic",
            CHAOTIC_ABOVE,
            (-fit.consistent_range[1], -fit.consistent_range[0]),
            fit,
        )
    )
    fit = interval_fit(np.array([v.exact.median for v in cases]), ~chaotic, REGULAR_BELOW)
    items.append(("regular_below", "below which a case is regular", REGULAR_BELOW,
                  fit.consistent_range, fit))  # fmt: skip
    return [
        Inference(
            name=f"exponent_{name}",
            question=f"The exponent (1/s, exact flow, ensemble median) {what}",
            chosen=chosen,
            in_sample=fit.in_sample,
            held_out=fit.held_out,
            chance=fit.chance,
            n=fit.n,
            consistent_range=rng,
            detail=(
                f"{fit.n} thesis verdicts ({int(chaotic.sum())} chaotic); the thesis judged by "
                "eye, so a cut-off that fits all of them need not exist; held out: each verdict "
                "left out of the fit in turn; the cut-offs' history is not recorded, so every "
                "verdict counts as in sample"
            ),
            fitted_on=keys,
        )
        for name, what, chosen, rng, fit in items
    ]


@register_inference("beyond")
def indicator_inference() -> list[Inference]:
    """The 0-1 test's cut and the circling test's thresholds, against the thesis's verdicts.

    Returns
    -------
    list of Inference
    """
    cases = case_verdicts()
    repeated = np.array([v.thesis != "chaotic" for v in cases])
    k = np.array([v.zero_one for v in cases])
    fit = interval_fit(k, repeated, ZERO_ONE_THRESHOLD)
    circled = np.array([v.labels["orbit"] == "regular" for v in cases])
    # the circling test decides the book's verdict only where the exponent is undecided
    decided = [f"beyond.K2_{v.K2:g}.h_{v.h}.verdict" for v in cases
               if v.labels["exact"] == "undecided"]  # fmt: skip
    return [
        Inference(
            name="zero_one_threshold",
            question="The 0-1 test's K above which a drop is chaotic",
            chosen=ZERO_ONE_THRESHOLD,
            in_sample=float(np.mean((k <= ZERO_ONE_THRESHOLD) == repeated)),
            held_out=fit.held_out,
            chance=fit.chance,
            n=fit.n,
            # K lies in [0, 1]: three decimals say all the range does
            consistent_range=tuple(round(x, 3) for x in fit.consistent_range),
            detail=(
                f"{fit.n} thesis verdicts ({int((~repeated).sum())} chaotic); K tends to 1 for "
                "chaos and 0 for regular motion (Gottwald and Melbourne), and 0.5 is the "
                "convention, taken before looking; it decides the 0-1 indicator beside each "
                "case, never the book's verdict; held out: a cut fitted without each verdict"
            ),
            fitted_on=(),
        ),
        Inference(
            name="orbit_circling",
            question=(
                "The circling test: at least 0.9 of the steps about an elliptic orbit turn one "
                "way, one full turn, and a median radius jump of at most 0.05"
            ),
            chosen="0.9 and 0.05",
            in_sample=float(np.mean(circled == repeated)),
            held_out=None,
            chance=chance_agreement(circled, repeated),
            n=len(cases),
            detail=(
                f"circling agrees with {int((circled == repeated).sum())} of {len(cases)} thesis "
                "verdicts; it decides the book's verdict only where the exponent is undecided "
                f"({len(decided)} {'case' if len(decided) == 1 else 'cases'}); the thresholds' "
                "history is not recorded, so those verdicts count as in sample; nothing is "
                "held out"
            ),
            fitted_on=decided,
        ),
    ]


def exact_table(checks) -> Table:
    """The exact solver against DOP853 and its energy conservation.

    Parameters
    ----------
    checks : dict
        :func:`.analyses.exact_checks`.

    Returns
    -------
    Table
    """
    return Table(
        ["case (5 s)", "largest |exact − DOP853| [m]"],
        [[f"K2 = {k2:g} N/m, h = {h} m", f"{gap:.1e}"] for (k2, h), gap in checks["gaps"].items()]
        + [["energy, K2 = 1860 N/m, h = 0.5 m, 100 s (relative)",
            f"{checks['energy_relative']:.1e}"]],
        caption="The exact solver against DOP853 (rtol = atol = 1e-12) and its energy "
        "conservation",
        name="tab-beyond-exact",
    )  # fmt: skip


def spectrum_table(sc, bound: float) -> Table:
    """Checks of the tangent-vector exponents: spectra, sums, damped traces, one DOF.

    Parameters
    ----------
    sc : dict
        :func:`.analyses.spectrum_checks`.
    bound : float
        ln(T)/T of the exponents' run length T, in 1/s (a regular drop's scale).

    Returns
    -------
    Table
    """
    rows = [
        [f"K2 = {r['K2']:g} N/m, h = {r['h']} m", ", ".join(f"{x:+.3f}" for x in r["spectrum"]),
         f"{r['sum']:+.1e}",
         f"{r['spectrum'][0]:.3f} / {r['fast']:.3f} / {r['two_trajectory']:.3f}"]
        for r in sc["chaotic"]
    ] + [
        [f"K2 = 1860 N/m, h = 0.5 m, C2 = {c2:g} N s/m", "—",
         f"{d['sum']:.6f} (trace {d['trace']:.6f})", "—"] for c2, d in sc["damped"].items()
    ] + [
        [f"one-DOF, K = {k:g} N/m, h = {h} m", "—", "—",
         f"{d['exponent']:.4f} = {d['exponent'] / bound:.2f} ln(T)/T; [T/2, T]: "
         f"{d['late'] / bound:+.2f} ln(T)/T"] for (k, h), d in sc["one_dof"].items()
    ]  # fmt: skip
    return Table(
        ["case", "spectrum [1/s]", "sum [1/s]", "largest: QR / single vector / RK4 [1/s]"],
        rows,
        caption="Checks of the tangent-vector exponents",
        name="tab-beyond-spectrum",
    )


def sweep_table(sweeps) -> Table:
    """The labels of the thesis's three sweeps on the exact flow.

    Parameters
    ----------
    sweeps : list of dict
        :func:`.analyses.sweep_labels`.

    Returns
    -------
    Table
    """
    return Table(
        ["thesis figure", "h [m]", "K2 values"] + [f"exact flow: {name}" for name in LABELS],
        [[sw["figure"], sw["h"], sw["K2"].size]
         + [int((sw["exact_label"] == n).sum()) for n in LABELS] for sw in sweeps],
    )  # fmt: skip


def fine_table(checks_fine, fine_dt: float) -> Table:
    """Regular-to-chaotic flips re-estimated with a finer RK4 step.

    Parameters
    ----------
    checks_fine : list of dict
        :func:`.analyses.flip_check`.
    fine_dt : float
        The finer step in s.

    Returns
    -------
    Table
    """
    return Table(
        ["sweep point", "exact [1/s]", "RK4 1 ms [1/s]", f"RK4 {fine_dt * 1e3:g} ms [1/s]",
         "verdict at the finer step"],
        [[f"K2 = {r['K2']:g} N/m, h = {r['h']} m", f"{r['exact']:.3f}", f"{r['rk4']:.3f}",
          f"{r['rk4_fine']:.3f}", r["fine_verdict"]] for r in checks_fine],
        caption="Regular-to-chaotic flips re-estimated with a finer RK4 step",
        name="tab-beyond-fine",
    )  # fmt: skip
