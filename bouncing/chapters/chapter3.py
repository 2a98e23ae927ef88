"""Chapter 3: the natural frequencies of systems a, b and c (Tables 3.1,
3.10, 3.19). Later sections of the chapter (spectra, period diagrams) build
on these."""

from __future__ import annotations

from functools import cache

import numpy as np

from .. import thesis
from ..models import TwoDOF, natural_frequencies
from ..reproduce import Comparison, register

__all__ = [
    "natural_frequency_table",
    "comparisons",
    "candidate_settings",
    "dominant_tables",
    "table_spectra",
    "score",
    "scoreboard",
    "best_setting",
    "book_frequencies",
    "sensitivity",
    "accurate_score",
    "spectra_comparisons",
    "omega_g",
    "case_symbols",
    "relationships",
    "verification",
    "relationship_comparisons",
    "cases",
    "run_for",
    "compare_lines",
    "static_correction",
    "common_relationships",
]

_SYMBOLS = {"a1": "omega_a1", "a2": "omega_a2", "b": "omega_b", "c": "omega_c"}
_NAMES = {
    "a1": "system a, first natural frequency",
    "a2": "system a, second natural frequency",
    "b": "system b, natural frequency",
    "c": "system c, natural frequency",
}
#: printed to 4 decimals: half a unit of the last digit
TOLERANCE_HZ = 5e-5


def natural_frequency_table() -> list[dict]:
    """Thesis rows of Tables 3.1, 3.10, 3.19 with this book's values (Hz)."""
    out = []
    for row in thesis.natural_frequency_rows():
        book = natural_frequencies(TwoDOF(K2=row["K2"]))
        out.append({**row, "book": book})
    return out


@register("chapter3")
def comparisons() -> list[Comparison]:
    """Natural frequencies of systems a, b, c for the six chaotic cases."""
    items = []
    for row in natural_frequency_table():
        for name, symbol in _SYMBOLS.items():
            items.append(
                Comparison(
                    key=f"table_{row['table'].replace('.', '_')}.K2_{row['K2']}.{symbol}",
                    where=f"Table {row['table']}",
                    quantity=f"{_NAMES[name]} (K2 = {row['K2']} N/m, h = {row['h']} m)",
                    unit="Hz",
                    thesis=row[name],
                    book=round(row["book"][name], 10),
                    tolerance=TOLERANCE_HZ,
                    tolerance_reason="printed to 4 decimals: half a unit of the last digit",
                )
            )
    return items


# --- Spectra of the separated modes (Sections 3.3-3.5) -----------------------

#: Tables of dominant frequencies, in thesis order.
DOMINANT_TABLES = (
    "3.2", "3.3", "3.4", "3.6", "3.7", "3.8", "3.11", "3.12", "3.13",
    "3.15", "3.16", "3.17", "3.20", "3.21", "3.22", "3.24", "3.25", "3.26",
)  # fmt: skip
#: Step of every run (the thesis's), and run lengths for the two record kinds.
RUN_DT = 1e-3
FIRST_DURATION = 60.0  # s: fills 10.24 s of each mode in every case
PADDED_DURATION = 14.0  # s: the span of the thesis's period diagrams
#: A published frequency counts as reproduced when ours lies in its FFT bin
#: or a neighbouring one.
BIN_TOLERANCE = 1

_SYMBOL = {
    ("2dof", "flight"): "Omega_df",
    ("2dof", "ground"): "Omega_dg",
    ("1dof", "total"): "Omega_st",
    ("1dof", "flight"): "Omega_sf",
    ("1dof", "ground"): "Omega_sg",
}


def candidate_settings() -> list:
    """Every analysis setting the scoreboard tries (3 x 4 x 2 x 2 x 2 = 96)."""
    from itertools import product

    from ..spectrum import SpectrumSetting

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
    """The 18 tables of dominant frequencies: number, system, case, and per
    mode the listed frequencies (corrected) and the starred one."""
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


@cache
def _run(system, K2, h, duration, mode_selection, dt=RUN_DT, dh=0.0):
    from ..integrators import simulate
    from ..models import OneDOF

    s = TwoDOF(K2=K2) if system == "2dof" else OneDOF(M=11.0, K=K2)
    if dt >= RUN_DT:
        return simulate(s, h + dh, duration, dt=dt, mode_selection=mode_selection)
    return simulate(
        s, h + dh, duration, dt=dt, mode_selection=mode_selection,
        save_every=int(round(RUN_DT / dt)),
    )  # fmt: skip


def _run_for_setting(system, K2, h, setting, dt=RUN_DT, dh=0.0):
    """The run a setting needs: long enough to fill 'first' records, else 14 s."""
    duration = FIRST_DURATION if setting.record == "first" else PADDED_DURATION
    return _run(system, K2, h, duration, setting.mode_selection, dt, dh)


def table_spectra(table: dict, setting, dt=RUN_DT, dh=0.0) -> dict:
    """Spectra of one table's case under ``setting``: per mode the
    frequencies, amplitudes, the n strongest peaks (n = rows listed) and the
    most dominant frequency."""
    from ..spectrum import dominant, mode_spectrum

    traj = _run_for_setting(table["system"], table["K2"], table["h"], setting, dt, dh)
    out = {}
    for mode, data in table["modes"].items():
        f, a = mode_spectrum(traj, mode, setting)
        top, most = dominant(f, a, len(data["listed"]))
        out[mode] = {"freqs": f, "amp": a, "top": top, "most": most}
    return out


def _within(a, b, bins):
    from ..spectrum import BIN_HZ

    return abs(a - b) <= (bins + 0.01) * BIN_HZ


def score(setting, dt=RUN_DT, dh=0.0) -> dict:
    """How many starred and listed frequencies ``setting`` reproduces, in the
    same bin (exact) and within one bin (near)."""
    counts = dict(star_exact=0, star_near=0, listed_exact=0, listed_near=0, n_star=0, n_listed=0)
    for table in dominant_tables():
        spectra = table_spectra(table, setting, dt, dh)
        for mode, data in table["modes"].items():
            ours = spectra[mode]
            counts["n_star"] += 1
            counts["star_exact"] += _within(ours["most"], data["star"], 0)
            counts["star_near"] += _within(ours["most"], data["star"], BIN_TOLERANCE)
            for f in data["listed"]:
                gap = float(np.min(np.abs(ours["top"] - f)))
                counts["n_listed"] += 1
                counts["listed_exact"] += _within(gap, 0.0, 0)
                counts["listed_near"] += _within(gap, 0.0, BIN_TOLERANCE)
    return counts


@cache
def scoreboard() -> list:
    """Every candidate with its score, best first (starred values within a
    bin, then listed values within a bin, then exact matches)."""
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
    """The single setting used for every case: the top of the scoreboard."""
    return scoreboard()[0][0]


def book_frequencies(table: dict, setting=None, dt=RUN_DT, dh=0.0) -> dict:
    """Per mode of a table: for each listed thesis frequency, the nearest of
    our n strongest peaks, and our most dominant frequency."""
    setting = setting or best_setting()
    spectra = table_spectra(table, setting, dt, dh)
    out = {}
    for mode, data in table["modes"].items():
        top = spectra[mode]["top"]
        nearest = [float(top[np.argmin(np.abs(top - f))]) for f in data["listed"]]
        out[mode] = {"nearest": nearest, "most": spectra[mode]["most"], "top": top}
    return out


def sensitivity() -> list[dict]:
    """Do the most dominant frequencies survive a halved time step and a
    1e-9 m change of the dropping height? One row per table and mode."""
    setting = best_setting()
    rows = []
    for table in dominant_tables():
        base = book_frequencies(table, setting)
        half = book_frequencies(table, setting, dt=RUN_DT / 2)
        nudged = book_frequencies(table, setting, dh=1e-9)
        for mode in table["modes"]:
            b, d, n = base[mode]["most"], half[mode]["most"], nudged[mode]["most"]
            rows.append(
                {
                    "table": table["table"],
                    "mode": mode,
                    "base": b,
                    "half_dt": d,
                    "nudged": n,
                    "fragile": not (_within(b, d, 0) and _within(b, n, 0)),
                }
            )
    return rows


def accurate_score() -> dict:
    """The chosen setting applied to RK4 at 10 us (the most accurate
    integrator the book has), sampled on the same grid."""
    return score(best_setting(), dt=1e-5)


def _symbol(table, mode):
    return _SYMBOL[(table["system"], mode)]


def _listed_note(row, mine, n) -> str:
    notes = []
    if row.get("corrected"):
        notes.append(
            f"thesis value corrected from the printed {row['printed']} ({row['correction_id']})"
        )
    if not _within(mine, row["f_hz"], BIN_TOLERANCE):
        notes.append(
            f"not among this book's {n} strongest peaks within one bin (nearest {mine:.4f} Hz): "
            "the thesis does not say how it chose the peaks it lists, and the weak peaks of "
            "a chaotic spectrum move with the arithmetic"
        )
    return "; ".join(notes)


@register("chapter3_spectra")
def spectra_comparisons() -> list[Comparison]:
    """Every frequency of the dominant-frequency tables, and each starred one."""
    from ..spectrum import BIN_HZ

    # 1 % slack: the values are compared as printed, to 4 decimals
    tol = round((BIN_TOLERANCE + 0.01) * BIN_HZ, 6)
    reason = "the same FFT bin (100/1024 Hz) or a neighbouring one"
    items = []
    for table in dominant_tables():
        ours = book_frequencies(table)
        tab = table["table"].replace(".", "_")
        system = "two-DOF" if table["system"] == "2dof" else "one-DOF (M = 11 kg, K = K2)"
        case = f"K2 = {table['K2']:g} N/m, h = {table['h']} m"
        for mode, data in table["modes"].items():
            sym = _symbol(table, mode)
            for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
                items.append(
                    Comparison(
                        key=f"table_{tab}.{mode}.{sym}{row['i']}",
                        where=f"Table {table['table']}",
                        quantity=f"{system} {mode} dominant frequency {sym}{row['i']} ({case})",
                        unit="Hz",
                        thesis=row["f_hz"],
                        book=round(mine, 4),
                        tolerance=tol,
                        tolerance_reason=reason,
                        thesis_printed=row["printed"] if row.get("corrected") else None,
                        note=_listed_note(row, mine, len(data["rows"])),
                    )
                )  # fmt: skip
            items.append(
                Comparison(
                    key=f"table_{tab}.{mode}.most_dominant",
                    where=f"Table {table['table']}",
                    quantity=f"{system} {mode} most dominant frequency ({case})",
                    unit="Hz",
                    thesis=data["star"],
                    book=round(ours[mode]["most"], 4),
                    tolerance=tol,
                    tolerance_reason=reason,
                )
            )
    return items


# --- Section 3.6: static correction and frequency relationships -------------

_CASE_KEYS = {
    (570.0, 0.2): "K2_570_h_0.2",
    (3670.0, 0.2): "K2_3670_h_0.2",
    (445.0, 0.5): "K2_445_h_0.5",
    (1860.0, 0.5): "K2_1860_h_0.5",
    (2010.0, 1.0): "K2_2010_h_1.0",
    (2745.0, 1.0): "K2_2745_h_1.0",
}
#: "~=" holds within two FFT bins, "=" within one (a frequency read off an
#: FFT is only known to a bin).
APPROX_BINS = 2
EQUAL_BINS = 1


def omega_g(f_ground, K2, h) -> float:
    """Eq. 3.6 (unrounded travel time) for the one-DOF system M = 11 kg on K2."""
    from .. import analytic

    return analytic.corrected_ground_frequency(f_ground, analytic.static_displacement(11.0, K2), h)


def case_symbols(K2: float, h: float) -> dict:
    """This book's value for every thesis symbol of one case (Hz): for
    Omega_xxN the nearest of our peaks to the thesis's N-th listed value;
    Omega_g from Eq. 3.6 applied to our Omega_sg2; omega_c in closed form."""
    values = {"omega_c": natural_frequencies(TwoDOF(K2=K2))["c"]}
    for table in dominant_tables():
        if (table["K2"], table["h"]) != (K2, h):
            continue
        ours = book_frequencies(table)
        for mode, data in table["modes"].items():
            sym = _SYMBOL[(table["system"], mode)]
            for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
                values[f"{sym}{row['i']}"] = mine
            if sym == "Omega_sg":
                values["Omega_g"] = omega_g(ours[mode]["most"], K2, h)
    return values


def _sides(expr: str):
    import re

    clean = re.sub(r"\([^()]*\)", lambda m: m.group(0) if "mega" in m.group(0) else "", expr)
    clean = clean.replace("Hz", "")
    op = "~=" if "~=" in clean else "="
    lhs, rhs = clean.split(op, 1)
    return lhs.strip(), rhs.strip(), op


def _evaluate(text: str, values: dict) -> float:
    import ast

    tree = ast.parse(text, mode="eval")
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Expression, ast.BinOp, ast.Name, ast.Load, ast.Constant,
                                 ast.Add, ast.Sub, ast.Mult, ast.Div)):  # fmt: skip
            raise ValueError(f"unsupported expression {text!r}")
    return float(eval(compile(tree, "<relationship>", "eval"), {"__builtins__": {}}, values))


def relationships() -> list[dict]:
    """Each case's stated frequency relationships, evaluated with the
    thesis's numbers and with this book's."""

    summary = thesis.values()["section_3_6_summary"]["cases"]
    rows = []
    for (K2, h), key in _CASE_KEYS.items():
        ours = case_symbols(K2, h)
        for k, rel in enumerate(summary[key]["relationships"], start=1):
            lhs, rhs, op = _sides(rel["expr"])
            t_l = rel.get("lhs_hz", rel.get("lhs_hz_corrected"))
            t_r = rel.get("rhs_hz", rel.get("rhs_hz_with_corrected_Omega_st3"))
            b_l, b_r = _evaluate(lhs, ours), _evaluate(rhs, ours)
            bins = APPROX_BINS if op == "~=" else EQUAL_BINS
            rows.append(
                {
                    "K2": K2, "h": h, "k": k, "expr": rel["expr"], "op": op,
                    "thesis_lhs": t_l, "thesis_rhs": t_r, "book_lhs": b_l, "book_rhs": b_r,
                    "holds": _within(b_l, b_r, bins),
                    "thesis_holds": _within(t_l, t_r, bins),
                }
            )  # fmt: skip
    return rows


def _most(system, K2, h, mode):
    from ..spectrum import dominant, mode_spectrum

    setting = best_setting()
    f, a = mode_spectrum(_run_for_setting(system, K2, h, setting), mode, setting)
    return dominant(f, a, 3)


def verification() -> list[dict]:
    """The two verification cases of Section 3.6 through the same pipeline."""
    rows = []
    for case in thesis.values()["section_3_6_verification"]["cases"]:
        K2, h = float(case["K2_N_per_m"]), float(case["h_m"])
        _, sg = _most("1dof", K2, h, "ground")
        dg_top, dg = _most("2dof", K2, h, "ground")
        wc = natural_frequencies(TwoDOF(K2=K2))["c"]
        og = omega_g(sg, K2, h)
        rows.append(
            {
                "K2": K2, "h": h, "thesis": case["values"], "Omega_sg": sg, "Omega_g": og,
                "Omega_dg": dg, "omega_c": wc,
                "relationship_1": bool(
                    _within(dg, wc, APPROX_BINS) and _within(wc, og / 2.0, APPROX_BINS)
                ),
                "thesis_relationship_1": case["relationship_1_holds"],
                "thesis_conclusion": case["thesis_conclusion"],
            }
        )  # fmt: skip
    return rows


def _verification_note(row) -> str:
    note = (
        f"Omega_dg - omega_c = {row['Omega_dg'] - row['omega_c']:+.4f} Hz, "
        f"omega_c - Omega_g/2 = {row['omega_c'] - row['Omega_g'] / 2:+.4f} Hz"
    )
    if row["relationship_1"] != row["thesis_relationship_1"]:
        s1860 = case_symbols(1860.0, 0.5)
        note += (
            f"; the thesis accepts |omega_c - Omega_dg2| = "
            f"{abs(s1860['omega_c'] - s1860['Omega_dg2']):.4f} Hz at 1860 N/m as '~=', so no "
            "single threshold gives both of its verdicts: an inconsistency in the thesis"
        )
    return note


def static_correction() -> dict:
    """Eqs. 3.4 and 3.5 for the 570 N/m case, the one the thesis works through."""
    from .. import analytic

    delta = analytic.static_displacement(11.0, 570.0)
    return {"delta_st": delta, "t_st": analytic.travel_time(delta, 0.2)}


@register("chapter3_relationships")
def relationship_comparisons() -> list[Comparison]:
    """Eq. 3.6 results, the stated relationships, and the verification cases."""
    from ..spectrum import BIN_HZ

    items = []
    summary = thesis.values()["section_3_6_summary"]["cases"]
    sc = static_correction()
    values_570 = summary["K2_570_h_0.2"]["values"]
    for name, unit, what in (
        ("delta_st", "m", "static displacement (Eq. 3.4)"),
        ("t_st", "s", "static-displacement travel time (Eq. 3.5)"),
    ):
        items.append(
            Comparison(
                key=f"section_3_6.K2_570.{name}",
                where="Section 3.6",
                quantity=f"{what}, M = 11 kg, K = 570 N/m, h = 0.2 m",
                unit=unit,
                thesis=values_570[f"{name}_{unit}"],
                book=round(sc[name], 6),
                tolerance=5e-5,
                tolerance_reason="printed to 4 decimals: half a unit of the last digit",
            )
        )  # fmt: skip
    for (K2, h), key in _CASE_KEYS.items():
        printed = summary[key]["values"].get("Omega_g_hz")
        if printed is None:
            continue
        ours = case_symbols(K2, h)["Omega_g"]
        items.append(
            Comparison(
                key=f"section_3_6.K2_{K2:g}.Omega_g",
                where="Section 3.6, Eq. 3.6",
                quantity=f"corrected one-DOF ground frequency (K2 = {K2:g} N/m, h = {h} m)",
                unit="Hz",
                thesis=printed,
                book=round(ours, 4),
                tolerance=0.0015,
                tolerance_reason="the thesis rounds the travel time to 4 decimals first "
                "(up to 0.0012 Hz), from the same FFT bin",
            )
        )
    for row in relationships():
        items.append(
            Comparison(
                key=f"section_3_6.K2_{row['K2']:g}.relationship_{row['k']}",
                where="Section 3.6",
                quantity=f"{row['expr']} (K2 = {row['K2']:g} N/m, h = {row['h']} m)",
                unit="",
                thesis="holds",
                book="holds" if row["holds"] else "does not hold",
                tolerance=None,
                tolerance_reason=f"'~=' within {APPROX_BINS} FFT bins, '=' within {EQUAL_BINS}",
                note=(
                    f"this book: {row['book_lhs']:.4f} vs {row['book_rhs']:.4f} Hz; thesis: "
                    f"{row['thesis_lhs']:.4f} vs {row['thesis_rhs']:.4f} Hz"
                    + ("" if row["thesis_holds"] else " (outside the band even with its numbers)")
                ),
            )
        )
    for row in verification():
        t = row["thesis"]
        case = f"K2 = {row['K2']:g} N/m, h = {row['h']} m"
        for sym, name, tol in (
            ("Omega_sg", "one-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("Omega_g", "corrected ground frequency (Eq. 3.6)", 0.0015),
            ("Omega_dg", "two-DOF most dominant ground frequency", 1.01 * BIN_HZ),
            ("omega_c", "natural frequency of system c", 5e-5),
        ):
            items.append(
                Comparison(
                    key=f"section_3_6.verification.K2_{row['K2']:g}.{sym}",
                    where="Section 3.6 (verification)",
                    quantity=f"{name} ({case})",
                    unit="Hz",
                    thesis=t[f"{sym}_hz"],
                    book=round(row[sym], 4),
                    tolerance=round(tol + 1e-6, 6),
                    tolerance_reason=(
                        "as for the tables (one FFT bin; Eq. 3.6 rounding; 4 decimals)"
                    ),
                )
            )
        items.append(
            Comparison(
                key=f"section_3_6.verification.K2_{row['K2']:g}.relationship_1",
                where="Section 3.6 (verification)",
                quantity=f"relationship 1, Omega_dg ~= omega_c ~= Omega_g / 2 ({case})",
                unit="",
                thesis="holds" if row["thesis_relationship_1"] else "does not hold",
                book="holds" if row["relationship_1"] else "does not hold",
                tolerance=None,
                tolerance_reason=f"each '~=' within {APPROX_BINS} FFT bins",
                note=_verification_note(row),
            )
        )
    return items


def cases() -> list[dict]:
    """The six chaotic cases of Sections 3.3-3.5 with their tables and figures."""
    out = []
    period = {(r["K"], r["h"]): r for r in thesis.period_diagram_rows()}
    for K2, h in _CASE_KEYS:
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
    """The run behind a table under ``setting`` (default: the chosen one)."""
    setting = setting or best_setting()
    return _run_for_setting(table["system"], table["K2"], table["h"], setting)


def compare_lines(table: dict) -> list[str]:
    """Text lines: each listed thesis frequency beside this book's."""
    ours = book_frequencies(table)
    lines = []
    for mode, data in table["modes"].items():
        sym = _SYMBOL[(table["system"], mode)]
        for row, mine in zip(data["rows"], ours[mode]["nearest"], strict=True):
            star = "*" if row.get("most_dominant") else " "
            ok = "ok" if _within(mine, row["f_hz"], BIN_TOLERANCE) else "differs"
            lines.append(
                f"Table {table['table']:5s} {mode:6s} {sym}{row['i']:<3d}{star} thesis "
                f"{row['f_hz']:8.4f}  book {mine:8.4f} Hz  {ok}"
            )
        lines.append(
            f"Table {table['table']:5s} {mode:6s} most dominant: thesis {data['star']:.4f}, "
            f"book {ours[mode]['most']:.4f} Hz"
        )
    return lines


def _ground_flight_peaks(traj, setting):
    """(two strongest non-DC ground peaks, most dominant flight, most dominant ground)."""
    from ..spectrum import dominant, mode_spectrum

    f, a = mode_spectrum(traj, "ground", setting)
    top, ground_most = dominant(f, a, 3)
    f, a = mode_spectrum(traj, "flight", setting)
    _, flight_most = dominant(f, a, 1)
    return [float(x) for x in top if x > 0][:2], flight_most, ground_most


def _filled_run(system, h, setting):
    """A run long enough for a 'first' record of both modes: FIRST_DURATION,
    doubled until both modes fill n_fft samples (at most 16 times longer)."""
    from ..integrators import simulate

    duration = FIRST_DURATION
    while True:
        traj = simulate(system, h, duration, dt=RUN_DT, mode_selection=setting.mode_selection)
        every = int(round(setting.sample_dt / RUN_DT))
        n_ground = int(np.count_nonzero(traj.contact[::every]))
        if min(n_ground, traj.t[::every].size - n_ground) >= setting.n_fft:
            return traj
        if duration >= 16 * FIRST_DURATION:
            raise ValueError(f"{system!r} at h = {h} m spends too little time in one mode "
                             f"to fill {setting.n_fft} samples in {duration:g} s")  # fmt: skip
        duration *= 2


def frequency_criteria(K2: float, h: float, setting=None) -> dict:
    """The two common relationships of Section 3.6 for any foot stiffness and
    height, from fresh runs through the chosen spectrum setting.

    1: a most or second most dominant two-DOF ground frequency ~= omega_c ~=
    Omega_g / 2; 2: the most dominant flight and ground frequencies agree,
    in the one-DOF (M = 11 kg on K2) or in the two-DOF system. "~=" within
    APPROX_BINS bins, agreement within EQUAL_BINS.
    """
    from ..models import OneDOF

    setting = setting or best_setting()
    ground2, flight2, most2 = _ground_flight_peaks(_filled_run(TwoDOF(K2=K2), h, setting), setting)
    _, flight1, most1 = _ground_flight_peaks(_filled_run(OneDOF(M=11.0, K=K2), h, setting), setting)
    wc = natural_frequencies(TwoDOF(K2=K2))["c"]
    og = omega_g(most1, K2, h)
    r1 = any(_within(f, wc, APPROX_BINS) for f in ground2) and _within(wc, og / 2, APPROX_BINS)
    r2 = _within(flight1, most1, EQUAL_BINS) or _within(flight2, most2, EQUAL_BINS)
    return {"relationship_1": bool(r1), "relationship_2": bool(r2)}


def common_relationships() -> list[dict]:
    """The two common relationships of Section 3.6 (:func:`frequency_criteria`)
    evaluated for every case, beside the cases where the thesis states them."""

    stated = thesis.values()["section_3_6_common_relationships"]
    rows = []
    for c in cases():
        key = _CASE_KEYS[(c["K2"], c["h"])]
        rows.append(
            {
                "K2": c["K2"], "h": c["h"], **frequency_criteria(c["K2"], c["h"]),
                "stated_1": key in stated["relationship_1"]["cases_where_stated"],
                "stated_2": any(
                    s.startswith(key) for s in stated["relationship_2"]["cases_where_stated"]
                ),
            }
        )  # fmt: skip
    return rows
