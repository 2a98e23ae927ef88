"""The damping page's sweep of Figures 4.4-4.8: every drop under both contact laws and its table."""

from __future__ import annotations

import numpy as np

from ....models import CONTACT_LAWS
from ...comparisons import Table
from .analyses import DURATION, sweep_summary

__all__ = ["sweep_summaries", "sweep_table"]


def sweep_summaries(cases) -> dict:
    """Every drop of the damping sweep under both contact laws.

    Parameters
    ----------
    cases : list of dict
        :func:`.analyses.sweep_cases`.

    Returns
    -------
    dict
        ``(C2, contact law)`` to :func:`.analyses.sweep_summary`.
    """
    return {
        (case["C2"], law): sweep_summary(case["K2"], case["h"], case["C2"], law)
        for case in cases
        for law in CONTACT_LAWS
    }


def sweep_table(cases, summaries) -> Table:
    """Bounces of the damping sweep (Figures 4.4-4.8) under both contact laws.

    Parameters
    ----------
    cases : list of dict
        :func:`.analyses.sweep_cases`.
    summaries : dict
        :func:`sweep_summaries`.

    Returns
    -------
    Table
    """
    rows = []
    for case in cases:
        for law in CONTACT_LAWS:
            s = summaries[(case["C2"], law)]
            rest = "not within the run" if np.isnan(s["settling"]) else f"{s['settling']:.2f}"
            cycles = "—" if case["cycles"] is None else case["cycles"]
            rows.append([f"{case['C2']:g}", law, s["bounces"], s["visible"], cycles, rest])
    return Table(
        ["$C_2$ [N s/m]", "contact law", "lift-offs", "clear 1 mm", "thesis's cycles",
         "at rest after [s]"],
        rows,
        caption=f"Bounces of the damping sweep (Figures 4.4-4.8) in {DURATION:g} s runs",
        name="tab-damping-sweep",
    )  # fmt: skip
