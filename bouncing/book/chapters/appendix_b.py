"""Appendix B: ground- and flight-mode periods of the one-DOF system, in
closed form (Eqs. B.1-B.3) and measured from simulation, beside the periods
the thesis read off its period diagrams (Tables 3.5, 3.9, 3.14, 3.18, 3.23,
3.27; M = M1 + M2 = 11 kg, K = K2)."""

from __future__ import annotations

from functools import cache

import numpy as np

from ... import analytic
from ...events import mode_intervals
from ...models import G, OneDOF
from ...solvers import simulate
from .. import thesis
from ..comparisons import Comparison, Inference, Table, register, register_inference
from ..comparisons.format import as_printed

__all__ = [
    "measured_periods",
    "period_table",
    "period_error_vs_dt",
    "comparisons",
    "DURATION",
    "DT",
    "closed_table",
]

#: The thesis's period diagrams span about 14 s; its time step is 1 ms.
DURATION = 14.0
DT = 1e-3


def measured_periods(system: OneDOF, h: float, duration=DURATION, dt=DT) -> dict:
    """Ground and flight intervals of a simulated drop (RK4).

    Parameters
    ----------
    system : OneDOF
        The one-DOF system.
    h : float
        Dropping height in m.
    duration, dt : float, optional
        Length and RK4 step of the run in s.

    Returns
    -------
    dict
        Per mode ("ground", "flight"): ``mean``, ``min``, ``max`` (s) and ``n``
        of its complete intervals, switch times interpolated between samples.
    """
    intervals = mode_intervals(simulate(system, h, duration, dt=dt))
    out = {}
    for mode, ground in (("ground", True), ("flight", False)):
        p = intervals.periods(ground)
        out[mode] = {
            "mean": float(np.mean(p)),
            "min": float(p.min()),
            "max": float(p.max()),
            "n": len(p),
        }
    return out


@cache
def _period_table():
    rows = []
    for row in thesis.period_diagram_rows():
        system = OneDOF(M=row["M"], K=row["K"])
        measured = measured_periods(system, row["h"])
        rows.append(
            {
                **row,
                "closed_ground": analytic.ground_period(system, row["h"]),
                "closed_flight": analytic.flight_period(row["h"], system.g),
                "sim_ground": measured["ground"]["mean"],
                "sim_flight": measured["flight"]["mean"],
                "sim_ground_spread": measured["ground"]["max"] - measured["ground"]["min"],
                "sim_flight_spread": measured["flight"]["max"] - measured["flight"]["min"],
            }
        )
    return rows


def period_table() -> list[dict]:
    """One row per period-diagram table of the thesis.

    Returns
    -------
    list of dict
        The thesis's periods and frequencies, the closed-form periods and the
        simulated ones (s).
    """
    return [dict(r) for r in _period_table()]


def _note(row, mode, what) -> str:
    """Explanation attached to a comparison, built from computed values."""
    if row["table"] == "3.14" and mode == "ground":
        if what == "period":
            return (
                "the thesis did not read this period: it states that the ground and flight "
                f"periods are exactly the same ({row['flight_period']} s); Eq. B.2 gives "
                f"{row['closed_ground']:.4f} s for the ground mode and Eq. B.3 "
                f"{row['closed_flight']:.4f} s for the flight mode"
            )
        return "follows from the assumed ground period (see the period row)"
    period, closed = row[f"{mode}_period"], row[f"closed_{mode}"]
    if not row[f"{mode}_consistent"] and what == "frequency":
        return (
            f"the thesis prints {row[f'{mode}_f']} Hz for a {period} s period, "
            f"but 1/{period} s = {1.0 / period:.4f} Hz: an "
            "inconsistency within the thesis (TH-01), not a failure of the simulation"
        )
    sim = row[f"sim_{mode}"]
    if what == "period" and round(sim, 3) != period:
        return (
            f"Eq. B.{2 if mode == 'ground' else 3} gives {closed:.4f} s and the simulation "
            f"{sim:.4f} s; the thesis's {period} s lies {1e3 * (closed - period):.1f} ms below "
            "the closed form: read off a period diagram sampled every 1 ms (TH-08)"
        )
    if what == "frequency" and round(1.0 / sim, 4) != row[f"{mode}_f"]:
        return (
            f"1 / {sim:.4f} s (this book's period) = {1.0 / sim:.4f} Hz; the thesis's "
            f"{row[f'{mode}_f']} Hz is 1 / its own {period} s period"
        )
    return ""


def _repeat(first: dict, mode: str, row: dict, key: str) -> dict:
    """The flight period depends on the height alone (Eq. B.3): a second table at
    the same height repeats the first one's number, and is derived from it."""
    if mode != "flight":
        return {}
    if row["h"] in first:
        return {"evidence": "derived", "derived_from": first[row["h"]]}
    first[row["h"]] = key
    return {}


@register(
    "appendix_b",
    title="Appendix B: periods",
    page="appendix_b",
    label="tab-b-closed",
)
def comparisons() -> list[Comparison]:
    """Period-diagram periods and frequencies against the simulated periods.

    Returns
    -------
    list of Comparison
    """
    dt = DT
    items, flights = [], {}
    for row in _period_table():
        tab = row["table"].replace(".", "_")
        case = f"M = {row['M']} kg, K = {row['K']} N/m, h = {row['h']} m"
        for mode in ("ground", "flight"):
            period = row[f"sim_{mode}"]
            items.append(
                Comparison(
                    key=f"table_{tab}.{mode}.period",
                    where=f"Table {row['table']} (Figure {row['figure']})",
                    quantity=f"one-DOF {mode}-mode period ({case})",
                    unit="s",
                    thesis=row[f"{mode}_period"],
                    book=round(period, 6),
                    tolerance=dt,
                    tolerance_reason="the thesis read periods off diagrams sampled every 1 ms",
                    note=_note(row, mode, "period"),
                    depends_on=("g",),
                    **_repeat(flights, mode, row, f"table_{tab}.{mode}.period"),
                ).explained("thesis inconsistent")  # its note prints Eqs. B.2 and B.3
            )
            freq = 1.0 / period
            items.append(
                Comparison(
                    key=f"table_{tab}.{mode}.frequency",
                    where=f"Table {row['table']}",
                    quantity=f"one-DOF {mode}-mode frequency from the period diagram ({case})",
                    unit="Hz",
                    thesis=row[f"{mode}_f"],
                    book=round(freq, 6),
                    tolerance=round(freq * freq * dt, 6),
                    tolerance_reason="one 1 ms sample of period, propagated: f^2 * dt",
                    note=_note(row, mode, "frequency"),
                    evidence="derived",  # 1 / period
                    derived_from=f"table_{tab}.{mode}.period",
                    depends_on=("g",),
                ).explained("thesis inconsistent")  # its note prints 1 / period
            )
    return items


def period_error_vs_dt(system: OneDOF, h: float, dts, duration=DURATION) -> dict:
    """Error of the simulated intervals against Eqs. B.2 and B.3 per time step.

    Parameters
    ----------
    system : OneDOF
        The one-DOF system.
    h : float
        Dropping height in m.
    dts : sequence of float
        RK4 steps in s.
    duration : float, optional
        Length of each run in s.

    Returns
    -------
    dict
        ``dt``, ``ground`` and ``flight``: the steps and the largest interval
        errors (s) at each.
    """
    exact = {
        "ground": analytic.ground_period(system, h),
        "flight": analytic.flight_period(h, system.g),
    }
    errors = {"dt": np.asarray(dts, dtype=float), "ground": [], "flight": []}
    for dt in errors["dt"]:
        intervals = mode_intervals(simulate(system, h, duration, dt=float(dt)))
        for mode, ground in (("ground", True), ("flight", False)):
            errors[mode].append(float(np.max(np.abs(intervals.periods(ground) - exact[mode]))))
    errors["ground"] = np.array(errors["ground"])
    errors["flight"] = np.array(errors["flight"])
    return errors


#: Values of g a reader might assume, for the chance level of the choice g = 9.81.
G_CANDIDATES = (9.8, 9.80665, 9.81)


@cache
def _g_inputs() -> tuple:
    """The printed g-sensitive closed-form numbers: (key, printed, decimals, kind, h)."""
    values = thesis.values()["section_3_6_summary"]["cases"]["K2_570_h_0.2"]["values"]
    out = [
        ("section_3_6.K2_570.delta_st", values["delta_st_m"], 4, "delta", 0.2),
        ("section_3_6.K2_570.t_st", values["t_st_s"], 4, "travel", 0.2),
    ]
    for row in thesis.period_diagram_rows():
        key = f"table_{row['table'].replace('.', '_')}.flight.period"
        out.append((key, row["flight_period"], 3, "flight", row["h"]))
    return tuple(out)  # fmt: skip


def _g_values(g: float) -> list:
    """(key, printed, computed with ``g``, decimals) for every g-sensitive closed-form number."""
    delta = analytic.static_displacement(11.0, 570.0, g)
    computed = {"delta": lambda h: delta, "travel": lambda h: analytic.travel_time(delta, h, g),
                "flight": lambda h: analytic.flight_period(h, g)}  # fmt: skip
    return [(k, p, computed[kind](h), d) for k, p, d, kind, h in _g_inputs()]


def _g_score(g: float, keys=None) -> float:
    """Share of the printed values (of ``keys``) that ``g`` reproduces, rounded half up."""
    values = [(p, v, d) for k, p, v, d in _g_values(g) if keys is None or k in keys]
    hits = [float(as_printed(v, d)) == p for p, v, d in values]
    return float(np.mean(hits))


def _g_range(g_lo=9.78, g_hi=9.84, n=6001) -> tuple:
    """The g (m/s^2) that give every printed value, on a fine grid."""
    grid = np.linspace(g_lo, g_hi, n)
    ok = [g for g in grid if _g_score(g) == 1.0]
    return (float(min(ok)), float(max(ok))) if ok else (np.inf, -np.inf)


@register_inference("appendix_b")
def gravity_inference() -> list[Inference]:
    """g = 9.81 m/s^2, which the thesis does not state, against its printed numbers.

    Returns
    -------
    list of Inference
    """
    fit_key = "section_3_6.K2_570.delta_st"
    rest = [k for k, *_ in _g_values(G)[1:]]
    lo, hi = _g_range()
    chance = float(np.mean([_g_score(g) for g in G_CANDIDATES]))
    return [
        Inference(
            name="g",
            question="The gravitational acceleration, which the thesis does not state",
            chosen=G,
            in_sample=_g_score(G, {fit_key}),
            held_out=_g_score(G, set(rest)),
            chance=chance,
            n=len(rest) + 1,
            consistent_range=(lo, hi),
            detail=(
                f"fitted on the printed static displacement 0.1893 m (Eq. 3.4; g = 9.8 gives "
                f"{analytic.static_displacement(11.0, 570.0, 9.8):.4f} m); held out: the "
                f"travel time of Eq. 3.5 and the {len(rest) - 1} flight periods of Eq. B.3, as "
                f"printed; chance: the mean score of g = "
                + ", ".join(f"{g:g}" for g in G_CANDIDATES)
            ),
            fitted_on=(fit_key,),
        )
    ]


def closed_table(rows) -> Table:
    """Ground and flight periods: the thesis's, the closed form (Eqs. B.2, B.3) and simulation.

    Parameters
    ----------
    rows : list of dict
        :func:`period_table`.

    Returns
    -------
    Table
    """
    return Table(
        ["table", "K [N/m]", "h [m]", "ground, thesis", "Eq. B.2", "RK4", "flight, thesis",
         "Eq. B.3", "RK4"],
        [[r["table"], f"{r['K']:g}", r["h"], f"{r['ground_period']:.3f}",
          f"{r['closed_ground']:.4f}", f"{r['sim_ground']:.4f}", f"{r['flight_period']:.3f}",
          f"{r['closed_flight']:.4f}", f"{r['sim_flight']:.4f}"] for r in rows],
        caption="Ground and flight periods in s: the thesis's period diagrams, the closed form "
        "(Eqs. B.2, B.3) and simulation",
        name="tab-b-closed",
    )  # fmt: skip
