"""The damping page's choice of what a visible bounce is, against the thesis's counts."""

from __future__ import annotations

import numpy as np

from ...comparisons import Inference, register_inference
from .analyses import VISIBLE_HOP, sweep_cases, sweep_summary

__all__ = ["visible_hop_inference"]


@register_inference("damping_study")
def visible_hop_inference() -> list[Inference]:
    """The foot clearance a lift-off needs to count as a visible bounce.

    Returns
    -------
    list of Inference
    """
    counted = [c for c in sweep_cases() if c["cycles"] is not None]
    low, high, hits, plain = 0.0, np.inf, [], []
    for case in counted:
        s = sweep_summary(case["K2"], case["h"], case["C2"], "linear")
        d = np.sort(np.asarray(s["clearances"], dtype=float))[::-1]  # highest first
        c = int(case["cycles"])
        # exactly c lift-offs clear X when d[c] < X <= d[c - 1]
        above = d[c - 1] if 0 < c <= d.size else (np.inf if c == 0 else 0.0)
        below = d[c] if c < d.size else 0.0
        low, high = max(low, below), min(high, above)
        hits.append(s["visible"] == c)
        plain.append(s["bounces"] == c)
    rng = (low, high) if low < high else None
    return [
        Inference(
            name="visible_hop",
            question="Section 4.3: the foot clearance (m) a lift-off needs to be a visible "
            "bounce, as in the thesis's plots",
            chosen=VISIBLE_HOP,
            in_sample=float(np.mean(hits)),
            held_out=None,
            chance=float(np.mean(plain)),
            n=len(counted),
            consistent_range=rng,
            detail=(
                f"{len(counted)} bounce counts of the thesis (linear law): the visible count "
                f"equals {sum(hits)}, every lift-off counted equals {sum(plain)} (the chance "
                "level: no threshold); "
                + (
                    "no clearance makes every count agree"
                    if rng is None
                    else f"any clearance from {low * 1e3:.3g} to {high * 1e3:.3g} mm makes every "
                    "count agree"
                )
                + "; it explains a count in a note and decides no record, so none is in "
                "sample"
            ),
            fitted_on=(),
        )
    ]
