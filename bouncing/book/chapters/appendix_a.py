"""Appendix A: the effect of the time step, for K2 = 1860 N/m, h = 0.5 m.

The thesis shows the body phase plane at a coarse step (0.02 s in the text,
0.05 s in the caption of Figure A.1) and at 1 ms (Figure A.2), and states that
responses at 1 ms and 10 µs are identical. Here the runs are compared on a
common 1 ms grid with a 1 µs reference, with the mode rule of the book's FFT
setting and, beside it, the other rule."""

from __future__ import annotations

import dataclasses

import numpy as np

from ...damping import count_bounces
from ...diskcache import persistent
from ...events import mode_intervals
from ...measures import phase_plane_measures
from ...models import TwoDOF
from ...solvers import MODE_SELECTIONS, simulate
from ...spectrum import amplitude_spectrum, peaks, separate
from .. import thesis
from ..comparisons import Comparison, Table, register
from ..dominant import best_setting

__all__ = [
    "SYSTEM",
    "H",
    "DURATION",
    "COARSE_STEPS",
    "STUDY_STEPS",
    "REFERENCE_STEP",
    "book_rule",
    "runs",
    "parting",
    "rule_table",
    "separation_times",
    "statistics",
    "comparisons",
    "statistics_table",
]

_CASE = thesis.values()["appendix_a_time_step"]["case"]
SYSTEM = TwoDOF(K2=float(_CASE["K2_N_per_m"]))
H = float(_CASE["h_m"])
#: Long enough for the runs to part at the 1 mm level (the thesis's figures
#: span about 14 s; the statistics below use the first 14 s).
DURATION = 40.0
STATISTICS_DURATION = 14.0
#: the two coarse steps the thesis quotes for Figure A.1 (text and caption)
COARSE_STEPS = (0.02, 0.05)
#: the thesis's step and the finer one it compared it with
STUDY_STEPS = (1e-3, 1e-5)
#: reference for both
REFERENCE_STEP = 1e-6
GRID = 1e-3  # s, the common sampling grid


def book_rule() -> str:
    """The mode rule of the book's FFT setting (Chapter 3), used here too.

    Returns
    -------
    str
        One of ``bouncing.solvers.MODE_SELECTIONS``.
    """
    return best_setting().mode_selection


@persistent
def runs(mode_selection: str | None = None):
    """Trajectories at every step of the study.

    Parameters
    ----------
    mode_selection : {"stage", "step"}, optional
        How RK4 picks the mode (default :func:`book_rule`).

    Returns
    -------
    dict
        Time step (s) to :class:`~bouncing.trajectory.Trajectory`; the fine runs are
        sampled on the common 1 ms grid.
    """
    rule = book_rule() if mode_selection is None else mode_selection
    out = {}
    for dt in COARSE_STEPS:
        out[dt] = simulate(SYSTEM, H, DURATION, dt=dt, mode_selection=rule)
    for dt in (*STUDY_STEPS, REFERENCE_STEP):
        out[dt] = simulate(SYSTEM, H, DURATION, dt=dt, save_every=int(round(GRID / dt)),
                           mode_selection=rule)  # fmt: skip
    return out


def separation(a, b) -> np.ndarray:
    """Largest displacement difference of the two masses at each sample.

    Parameters
    ----------
    a, b : Trajectory
        Two runs on the same time grid.

    Returns
    -------
    ndarray
        ``max(|x1a - x1b|, |x2a - x2b|)`` in m per sample.
    """
    return np.max(np.abs(a.x - b.x), axis=1)


def separation_times(thresholds=(1e-6, 1e-3), mode_selection=None) -> list[dict]:
    """How long pairs of runs stay within each threshold of each other.

    Parameters
    ----------
    thresholds : sequence of float, optional
        Displacement differences in m.
    mode_selection : {"stage", "step"}, optional
        The runs' mode rule (default :func:`book_rule`).

    Returns
    -------
    list of dict
        Per pair of time steps, the first time (s) each threshold is exceeded
        (infinite when never within the run).
    """
    r = runs(mode_selection)
    pairs = [
        ("1 ms vs 10 µs", r[1e-3], r[1e-5]),
        ("1 ms vs 1 µs", r[1e-3], r[REFERENCE_STEP]),
        ("10 µs vs 1 µs", r[1e-5], r[REFERENCE_STEP]),
    ]
    rows = []
    for name, a, b in pairs:
        d = separation(a, b)
        row = {"pair": name, "separation": d, "t": a.t}
        for thr in thresholds:
            above = np.flatnonzero(d > thr)
            row[thr] = float(a.t[above[0]]) if above.size else float("inf")
        rows.append(row)
    return rows


def _dominant(traj, mode):
    record = separate(traj, mode, "x1", every=int(round(0.01 / traj.dt)))
    freqs, amp = amplitude_spectrum(record, 0.01, 1024, remove_mean=True)
    return float(freqs[peaks(amp, 1, include_dc=False)[0]])


def statistics(mode_selection=None) -> list[dict]:
    """The chapter's measures for each time step.

    Parameters
    ----------
    mode_selection : {"stage", "step"}, optional
        The runs' mode rule (default :func:`book_rule`).

    Returns
    -------
    list of dict
        Per step: sum of std, area, mean flight and ground interval, bounce
        count, and the dominant flight and ground frequencies of x1 (0.01 s
        sampling, 1024-point FFT, mean removed).
    """
    rows = []
    for dt, full in runs(mode_selection).items():
        keep = full.t <= STATISTICS_DURATION + 1e-9
        traj = dataclasses.replace(
            full, t=full.t[keep], x=full.x[keep], v=full.v[keep], contact=full.contact[keep]
        )
        m = phase_plane_measures(traj)
        iv = mode_intervals(traj)
        rows.append(
            {
                "dt": dt,
                "sum_std": m.sum_std,
                "area": m.area,
                "flight": float(np.mean(iv.periods(False))),
                "ground": float(np.mean(iv.periods(True))),
                "bounces": count_bounces(traj),
                "f_flight": _dominant(traj, "flight") if dt <= GRID else float("nan"),
                "f_ground": _dominant(traj, "ground") if dt <= GRID else float("nan"),
            }
        )
    return rows


def parting(mode_selection=None) -> dict:
    """When the 1 ms and 10 µs runs part by 1 mm, and whether they stay together over
    the thesis's 14 s and over the whole run.

    Parameters
    ----------
    mode_selection : {"stage", "step"}, optional
        The runs' mode rule (default :func:`book_rule`).

    Returns
    -------
    dict
        ``rule``, ``t6`` and ``t3`` (s within 1 µm and 1 mm), ``short`` and
        ``long`` ("identical" or "part after ... s" over 14 s and DURATION).
    """
    rule = book_rule() if mode_selection is None else mode_selection
    row = separation_times(mode_selection=rule)[0]
    t6, t3 = row[1e-6], row[1e-3]

    def verdict(window):
        return "identical" if t3 > window else f"part after {t3:.1f} s"

    return {"rule": rule, "t6": t6, "t3": t3, "short": verdict(STATISTICS_DURATION),
            "long": verdict(DURATION)}  # fmt: skip


@register(
    "appendix_a",
    title="Appendix A: time step",
    page="appendix_a",
    label="tab-a",
)
def comparisons() -> list[Comparison]:
    """The thesis's claim that 1 ms and 10 µs give identical responses, over its 14 s,
    with the book's mode rule and (as the alternative) the other.

    Returns
    -------
    list of Comparison
    """
    items = []
    for rule in (book_rule(), *(r for r in MODE_SELECTIONS if r != book_rule())):
        p = parting(rule)
        stats = {r["dt"]: r for r in statistics(rule)}
        rel = abs(stats[1e-3]["sum_std"] / stats[1e-5]["sum_std"] - 1.0)
        alt = rule != book_rule()
        items.append(
            Comparison(
                key="appendix_a.dt_1ms_vs_10us.response" + (f".{rule}" if alt else ""),
                where="Appendix A",
                quantity=f"RK4 responses at 1 ms and 10 µs, mode per {rule} (K2 = {SYSTEM.K2:g} "
                f"N/m, h = {H} m, {STATISTICS_DURATION:g} s)",
                unit="",
                thesis="identical",
                book=p["short"],
                tolerance=None,
                tolerance_reason=f"identical: displacements within 1 mm over the thesis's "
                f"{STATISTICS_DURATION:g} s",
                note=(
                    f"within 1 µm for {p['t6']:.2f} s and within 1 mm for {p['t3']:.2f} s; "
                    f"over {DURATION:g} s: {p['long']}; over the first {STATISTICS_DURATION:g} s "
                    f"their sums of standard deviations differ by {100 * rel:.1f} %"
                ),
                depends_on=("fft_setting",),
                **({"evidence": "alternative",
                    "derived_from": "appendix_a.dt_1ms_vs_10us.response"} if alt else {}),
            ).explained("chaos sensitivity")  # chaotic: trajectories part, statistics agree
        )  # fmt: skip
    return items


def rule_table() -> Table:
    """When 1 ms and 10 µs part, under each mode rule, over 14 s and over the whole run.

    Returns
    -------
    Table
    """
    rows = []
    for rule in MODE_SELECTIONS:
        p = parting(rule)
        name = f"mode per {rule}" + (" (the FFT setting's)" if rule == book_rule() else "")
        rows.append([name, f"{p['t6']:.2f}", f"{p['t3']:.2f}", p["short"], p["long"]])
    return Table(
        ["RK4 mode rule", "within 1 µm for [s]", "within 1 mm for [s]",
         f"over {STATISTICS_DURATION:g} s", f"over {DURATION:g} s"],
        rows,
        caption="The 1 ms and 10 µs runs under both mode rules",
        name="tab-a-rules",
    )  # fmt: skip


def statistics_table(stats) -> Table:
    """The chapter's statistics at each time step.

    Parameters
    ----------
    stats : list of dict
        :func:`statistics`.

    Returns
    -------
    Table
    """

    def hz(f):
        return "—" if f != f else f"{f:.4f}"  # no spectrum for the coarse steps

    return Table(
        ["dt [s]", "sum of std [m]", "area [m²/s]", "flight [s]", "ground [s]", "bounces",
         "f flight [Hz]", "f ground [Hz]"],
        [[f"{r['dt']:g}", f"{r['sum_std']:.3f}", f"{r['area']:.4f}", f"{r['flight']:.4f}",
          f"{r['ground']:.4f}", r["bounces"], hz(r["f_flight"]), hz(r["f_ground"])]
         for r in stats],
        caption="The chapter's statistics at each time step",
        name="tab-a-stats",
    )  # fmt: skip
