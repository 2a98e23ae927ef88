"""The orbits page's drops that circle an elliptic orbit for the exponent's whole
run, run several times as long: whether they keep circling it, and what their
exponents become."""

from __future__ import annotations

import numpy as np

from ....diskcache import persistent
from ....lyapunov import labels, lyapunov_exponents
from ....models import THESIS_TWO_DOF
from .circling import CIRCLING_RUN, circles_over, circling_every, circling_horizon, long_islands
from .diagrams import DIAGRAM_K2, diagrams

__all__ = ["longer_runs", "longer_summary", "LONGER"]

#: How many times the exponent's run the drops that circle for all of it are run
#: again (:func:`longer_runs`).
LONGER = (4, 16)


@persistent
def longer_runs() -> dict:
    """The drops that circle an elliptic orbit for the exponent's whole run
    (:func:`.circling.circling_horizon`; chaotic ones also at a stride where their
    touchdowns return, :func:`.circling.long_islands`), run LONGER times as long.

    Returns
    -------
    dict
        ``chaotic``: per chaotic such drop, ``h``, ``K2``, ``exponent`` and ``label``
        (the exponent and its label over CIRCLING_RUN and each LONGER multiple of
        it), ``period`` and ``stride`` (0 for an orbit of circling_horizon) and
        ``circles`` (whether the drop still circles the orbit over each of
        those spans, tested as in :func:`.circling.circling_horizon`);
        ``regular``: the median exponent of the regular such drops over
        CIRCLING_RUN and over LONGER[0] times it, and how many of them are
        labelled regular there.
    """
    spans = [CIRCLING_RUN * m for m in (1, *LONGER)]
    chaotic, regular = [], {"median": [], "regular": [], "n": 0}
    every = zip(diagrams(), circling_every(), circling_horizon(), long_islands(), strict=True)
    for d, c, t, g in every:
        h = d["h"]
        chaos = np.flatnonzero((d["labels"] == "chaotic") & (t["throughout"] | (g["period"] > 0)))
        runs = [lyapunov_exponents(THESIS_TWO_DOF, h, T, K2=DIAGRAM_K2[chaos])
                for T in spans] if chaos.size else []  # fmt: skip
        for j, i in enumerate(chaos):
            k2, stride = float(DIAGRAM_K2[i]), int(g["stride"][i])
            # an orbit at a stride where the touchdowns return is tested at that stride
            period, state = (int(g["period"][i]), g["state"][i]) if stride else (
                int(c["period"][i]), c["state"][i])  # fmt: skip
            strides = [stride] if stride else None
            chaotic.append({
                "h": h, "K2": k2, "exponent": [float(r.exponent[j]) for r in runs],
                "label": [str(labels(r.exponent[j], r.exponent_half[j])) for r in runs],
                "period": period, "stride": stride,
                "circles": [c for c, *_ in circles_over(h, k2, period, state, spans, strides)],
            })  # fmt: skip
        keep = np.flatnonzero((d["labels"] == "regular") & t["throughout"])
        regular["n"] += keep.size
        for T in spans[:2]:
            r = lyapunov_exponents(THESIS_TWO_DOF, h, T, K2=DIAGRAM_K2[keep])
            regular["median"].append(r.exponent)
            regular["regular"].append(labels(r.exponent, r.exponent_half) == "regular")
    # the lists hold (run, 4x run) per height: gather each span over the heights
    regular["median"] = [float(np.median(np.concatenate(regular["median"][j::2])))
                         for j in range(2)]  # fmt: skip
    regular["regular"] = [int(np.sum(np.concatenate(regular["regular"][j::2])))
                          for j in range(2)]  # fmt: skip
    return {"chaotic": chaotic, "regular": regular}


def longer_summary() -> dict:
    """:func:`longer_runs` in the numbers the page quotes.

    Returns
    -------
    dict
        ``n_sticky`` (chaotic drops that circle for the exponent's whole run),
        ``sticky_leave`` and ``sticky_leave_2`` (how many of them no longer circle
        over LONGER[0] and over LONGER[1] times it),
        ``sticky_chaotic`` (how many are labelled chaotic over the longest run),
        ``sticky_exp`` (the range of their exponents there, text), ``long_1`` and
        ``long_2`` (the two longer spans, text), ``reg_n``, ``reg_med_1``,
        ``reg_med_2`` (the regular drops' median exponent over the run and over
        LONGER[0] times it, 1/s) and ``reg_still`` (how many are labelled regular there).
    """
    runs = longer_runs()
    chaotic, regular = runs["chaotic"], runs["regular"]
    last = [c["exponent"][-1] for c in chaotic]
    return {
        "n_sticky": len(chaotic),
        "sticky_leave": sum(not c["circles"][1] for c in chaotic),
        "sticky_leave_2": sum(not c["circles"][2] for c in chaotic),
        "sticky_chaotic": sum(c["label"][-1] == "chaotic" for c in chaotic),
        "sticky_exp": f"{min(last):.2f}-{max(last):.2f}" if last else "none",
        "long_1": f"{CIRCLING_RUN * LONGER[0]:g} s", "long_2": f"{CIRCLING_RUN * LONGER[1]:g} s",
        "reg_n": regular["n"], "reg_med_1": regular["median"][0],
        "reg_med_2": regular["median"][1], "reg_still": regular["regular"][1],
    }  # fmt: skip
