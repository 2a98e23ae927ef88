"""Dominant frequencies of the separated flight and ground data (thesis
Sections 3.3-3.5): the thesis's 18 tables, the 96 candidate analysis
settings, the scoreboard that picks one setting for every case, and this
book's peaks under it. Shared by the Chapter 3 pages and Beyond the thesis.
"""

from __future__ import annotations

from functools import cache
from itertools import product

import numpy as np

from ..diskcache import persistent
from ..models import TwoDOF
from ..solvers import THESIS_DT, simulate
from ..spectrum import BIN_HZ, ModeSpectrum, SpectrumSetting, dominant, mode_spectrum
from . import thesis

__all__ = [
    "DOMINANT_TABLES",
    "RUN_DT",
    "FIRST_DURATION",
    "PADDED_DURATION",
    "BIN_TOLERANCE",
    "SYMBOL",
    "system_of",
    "within",
    "candidate_settings",
    "dominant_tables",
    "run_for_setting",
    "run_for",
    "table_spectra",
    "score",
    "scoreboard",
    "best_setting",
    "book_frequencies",
    "cases",
    "CASES",
]

#: Tables of dominant frequencies, in thesis order.
DOMINANT_TABLES = (
    "3.2", "3.3", "3.4", "3.6", "3.7", "3.8", "3.11", "3.12", "3.13",
    "3.15", "3.16", "3.17", "3.20", "3.21", "3.22", "3.24", "3.25", "3.26",
)  # fmt: skip
#: Step of every run (the thesis's), and run lengths for the two record kinds.
RUN_DT = THESIS_DT
FIRST_DURATION = 60.0  # s: fills 10.24 s of each mode in every case
PADDED_DURATION = 14.0  # s: the span of the thesis's period diagrams
#: A published frequency counts as reproduced when ours lies in its FFT bin
#: or a neighbouring one.
BIN_TOLERANCE = 1

SYMBOL = {
    ("2dof", "flight"): "Omega_df",
    ("2dof", "ground"): "Omega_dg",
    ("1dof", "total"): "Omega_st",
    ("1dof", "flight"): "Omega_sf",
    ("1dof", "ground"): "Omega_sg",
}


def candidate_settings() -> list:
    """Every analysis setting the scoreboard tries (3 x 4 x 2 x 2 x 2 = 96).

    Returns
    -------
    list of SpectrumSetting
    """
    return [
        SpectrumSetting(sample_dt=dt, n_fft=n, signal=sig, record=rec, remove_mean=rm,
                        mode_selection=sel)
        for (dt, n), sig, rec, rm, sel in product(
            ((0.01, 1024), (0.005, 2048), (0.001, 10240)),
            ("x1", "v1", "x2", "v2"),
            ("first", "padded"),
            (False, True),
            ("stage", "step"),
        )
    ]  # fmt: skip


def dominant_tables() -> list[dict]:
    """The 18 tables of dominant frequencies of the thesis.

    Returns
    -------
    list of dict
        Per table: number, system, K2, h, figure, and per mode the listed
        frequencies (corrected), their rows and the starred one.
    """
    out = []
    for number in DOMINANT_TABLES:
        tab = thesis.table(number)
        case = tab["case"]
        modes = {}
        for mode in ("flight", "ground", "total"):
            if mode in tab:
                modes[mode] = {
                    "listed": [r["f_hz"] for r in tab[mode]],
                    "rows": tab[mode],
                    "star": tab["most_dominant"][f"{mode}_hz"],
                }
        out.append(
            {
                "table": number,
                "system": case["system"],
                "K2": float(case["K2_N_per_m"]),
                "h": float(case["h_m"]),
                "figure": tab["figure"],
                "modes": modes,
            }
        )
    return out


def system_of(kind: str, K2: float):
    """The system of a table: the two-DOF system, or its one-DOF equivalent.

    Parameters
    ----------
    kind : {"2dof", "1dof"}
        The table's system.
    K2 : float
        Foot stiffness in N/m.

    Returns
    -------
    TwoDOF or OneDOF
        ``TwoDOF(K2=K2)``, or system c of the thesis (M1 + M2 on K2).
    """
    two = TwoDOF(K2=K2)
    return two if kind == "2dof" else two.one_dof_equivalent()


@cache
def _run(system, K2, h, duration, mode_selection, dt=RUN_DT, dh=0.0, method="rk4"):
    s = system_of(system, K2)
    if dt >= RUN_DT:
        return simulate(s, h + dh, duration, dt=dt, mode_selection=mode_selection, method=method)
    return simulate(
        s, h + dh, duration, dt=dt, mode_selection=mode_selection,
        save_every=int(round(RUN_DT / dt)), method=method,
    )  # fmt: skip


def run_for_setting(system, K2, h, setting, dt=RUN_DT, dh=0.0, method="rk4"):
    """The run a setting needs: long enough to fill 'first' records, else 14 s.

    Parameters
    ----------
    system : {"2dof", "1dof"}
        The table's system.
    K2, h : float
        Foot stiffness (N/m) and dropping height (m).
    setting : SpectrumSetting
        The analysis setting.
    dt : float, optional
        RK4 step in s (finer steps are sampled on the 1 ms grid).
    dh : float, optional
        A nudge of the dropping height in m.
    method : {"rk4", "exact"}, optional
        The solver (the exact flow is sampled on the same grid).

    Returns
    -------
    Trajectory
        The run, cached per process.
    """
    duration = FIRST_DURATION if setting.record == "first" else PADDED_DURATION
    return _run(system, K2, h, duration, setting.mode_selection, dt, dh, method)


def table_spectra(table: dict, setting, dt=RUN_DT, dh=0.0, method="rk4") -> dict:
    """Spectra of one table's case under ``setting``.

    Parameters
    ----------
    table : dict
        One of :func:`dominant_tables`.
    setting : SpectrumSetting
        The analysis setting.
    dt, dh, method : optional
        As for :func:`run_for_setting`.

    Returns
    -------
    dict
        Mode name to :class:`~bouncing.spectrum.ModeSpectrum`, with as many
        peaks as the thesis lists for that mode.
    """
    traj = run_for_setting(table["system"], table["K2"], table["h"], setting, dt, dh, method)
    out = {}
    for mode, data in table["modes"].items():
        f, a = mode_spectrum(traj, mode, setting)
        top, most = dominant(f, a, len(data["listed"]))
        out[mode] = ModeSpectrum(f, a, top, most)
    return out


def within(a, b, bins):
    """Whether two frequencies (Hz) lie within ``bins`` FFT bins of each other.

    Parameters
    ----------
    a, b : float
        Frequencies in Hz.
    bins : int
        Bins allowed (0: the same bin), with 1 % slack for printed values.

    Returns
    -------
    bool
    """
    return abs(a - b) <= (bins + 0.01) * BIN_HZ


def score(setting, dt=RUN_DT, dh=0.0) -> dict:
    """How many starred and listed frequencies a setting reproduces.

    Parameters
    ----------
    setting : SpectrumSetting
        The analysis setting.
    dt, dh : float, optional
        As for :func:`run_for_setting`.

    Returns
    -------
    dict
        Counts in the same bin (``*_exact``) and within one bin (``*_near``),
        and the totals ``n_star`` and ``n_listed``.
    """
    counts = dict(star_exact=0, star_near=0, listed_exact=0, listed_near=0, n_star=0, n_listed=0)
    for table in dominant_tables():
        spectra = table_spectra(table, setting, dt, dh)
        for mode, data in table["modes"].items():
            ours = spectra[mode]
            counts["n_star"] += 1
            counts["star_exact"] += within(ours.most, data["star"], 0)
            counts["star_near"] += within(ours.most, data["star"], BIN_TOLERANCE)
            for f in data["listed"]:
                gap = float(np.min(np.abs(ours.top - f)))
                counts["n_listed"] += 1
                counts["listed_exact"] += within(gap, 0.0, 0)
                counts["listed_near"] += within(gap, 0.0, BIN_TOLERANCE)
    return counts


@persistent
def scoreboard() -> list:
    """Every candidate setting with its score, best first, computed once per process.

    Sorted by starred values within a bin, then listed values within a bin,
    then exact matches.

    Returns
    -------
    list of tuple
        ``(setting, score)`` pairs.
    """
    rows = [(s, score(s)) for s in candidate_settings()]
    rows.sort(
        key=lambda r: (
            -r[1]["star_near"],
            -r[1]["listed_near"],
            -r[1]["listed_exact"],
            r[0].label(),
        )
    )
    return rows


def best_setting():
    """The single setting used for every case: the top of the scoreboard.

    Returns
    -------
    SpectrumSetting
    """
    return scoreboard()[0][0]


def book_frequencies(table: dict, setting=None, dt=RUN_DT, dh=0.0) -> dict:
    """This book's peaks beside a table's listed frequencies.

    Parameters
    ----------
    table : dict
        One of :func:`dominant_tables`.
    setting : SpectrumSetting, optional
        Default :func:`best_setting`.
    dt, dh : float, optional
        As for :func:`run_for_setting`.

    Returns
    -------
    dict
        Per mode: ``nearest`` (for each listed thesis frequency, the nearest of
        our n strongest peaks), ``most`` (our most dominant frequency) and
        ``top`` (the peaks), in Hz.
    """
    setting = setting or best_setting()
    spectra = table_spectra(table, setting, dt, dh)
    out = {}
    for mode, data in table["modes"].items():
        top = spectra[mode].top
        nearest = [float(top[np.argmin(np.abs(top - f))]) for f in data["listed"]]
        out[mode] = {"nearest": nearest, "most": spectra[mode].most, "top": top}
    return out


#: The six chaotic cases of Sections 3.3-3.5 (K2 in N/m, h in m), in thesis
#: order: the cases of its two-DOF dominant-frequency tables.
CASES = tuple(
    (float(c["K2_N_per_m"]), float(c["h_m"]))
    for c in (thesis.table(n)["case"] for n in DOMINANT_TABLES)
    if c["system"] == "2dof"
)


def cases() -> list[dict]:
    """The six chaotic cases of Sections 3.3-3.5 with their tables and figures.

    Returns
    -------
    list of dict
        Per case: ``K2``, ``h``, ``section``, the tables (``two_dof``,
        ``total``, ``separated``), the ``period`` row and the thesis's figure
        numbers.
    """
    out = []
    period = {(r["K"], r["h"]): r for r in thesis.period_diagram_rows()}
    for K2, h in CASES:
        tabs = [t for t in dominant_tables() if (t["K2"], t["h"]) == (K2, h)]
        two = next(t for t in tabs if t["system"] == "2dof")
        total = next(t for t in tabs if "total" in t["modes"])
        sep = next(t for t in tabs if t["system"] == "1dof" and "total" not in t["modes"])
        related = thesis.table(two["table"])["related_figures"]
        out.append(
            {
                "K2": K2,
                "h": h,
                "section": thesis.table(two["table"])["section"],
                "two_dof": two,
                "total": total,
                "separated": sep,
                "period": period[(K2, h)],
                "figures": {
                    "wave_forms": related["wave_forms"],
                    "spectrum": related["spectrum"],
                    "period_diagram": related["period_diagram"],
                    "total_spectrum": total["figure"],
                    "separated_spectrum": sep["figure"],
                    "one_dof_period_diagram": period[(K2, h)]["figure"],
                },
            }
        )
    return out


def run_for(table: dict, setting=None):
    """The run behind a table under a setting.

    Parameters
    ----------
    table : dict
        One of :func:`dominant_tables`.
    setting : SpectrumSetting, optional
        Default :func:`best_setting`.

    Returns
    -------
    Trajectory
    """
    setting = setting or best_setting()
    return run_for_setting(table["system"], table["K2"], table["h"], setting)
