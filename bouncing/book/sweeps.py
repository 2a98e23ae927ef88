"""The thesis's sweeps (Figures 3.2-3.4): its settings, run with the library's
:func:`bouncing.sweep.sweep`."""

from __future__ import annotations

from functools import cache

import numpy as np

from ..measures import SPACING
from ..sweep import DURATION, sweep
from . import thesis

__all__ = ["thesis_sweep_settings", "thesis_sweep"]


def thesis_sweep_settings() -> list[dict]:
    """The three sweeps of thesis Figures 3.2-3.4.

    Returns
    -------
    list of dict
        Per sweep: ``figure``, ``h`` (m), ``K2`` (the array of N/m, stop
        included) and ``band`` (the v1 band in m/s), from the thesis's values.
    """
    return [
        {
            "figure": s["figure"],
            "h": s["h_m"],
            "K2": np.arange(
                s["K2_min_N_per_m"],
                s["K2_max_N_per_m"] + 0.5 * s["K2_step_N_per_m"],
                s["K2_step_N_per_m"],
                dtype=float,
            ),
            "band": tuple(s["v1_range_m_per_s"]),
        }
        for s in thesis.values()["section_3_2_sweep"]["settings"]
    ]


@cache
def thesis_sweep(figure: str, duration=DURATION, spacing=SPACING, split_branches=True):
    """The sweep behind thesis Figure ``figure``, computed once per process.

    Parameters
    ----------
    figure : {"3.2", "3.3", "3.4"}
        The thesis figure.
    duration, spacing, split_branches : optional
        As for :func:`bouncing.sweep.sweep`.

    Returns
    -------
    SweepResult
    """
    settings = {s["figure"]: s for s in thesis_sweep_settings()}
    if figure not in settings:
        raise ValueError(f"figure must be one of {', '.join(settings)}, got {figure!r}")
    setting = settings[figure]
    return sweep(
        setting["K2"],
        setting["h"],
        duration=duration,
        band=setting["band"],
        spacing=spacing,
        split_branches=split_branches,
    )
