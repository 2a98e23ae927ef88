"""Sections 3.2 and 4.2: the sum of standard deviations and area against foot
stiffness (Figures 3.2-3.4), and the choice of springs that bounce
repeatedly (Figures 4.1-4.3)."""

from __future__ import annotations

import numpy as np
from scipy.stats import spearmanr

from ....criteria import HIGH_PERCENTILE, LOW_PERCENTILE, rank_label
from ....diskcache import persistent
from ....maps import cached_map
from ....sweep import DURATION
from ... import thesis
from ...comparisons import Comparison, Inference, register, register_inference
from ...held_out import interval_fit
from ...sweeps import thesis_sweep, thesis_sweep_settings

__all__ = [
    "DURATION",
    "HIGH_PERCENTILE",
    "LOW_PERCENTILE",
    "rank_label",
    "selections",
    "repeated_figures",
    "marked_stiffnesses",
    "marked_cases",
    "robustness",
    "height_map",
    "comparisons",
]

#: Share of a K2 range that must be "low" for the range to read as low.
RANGE_SHARE = 0.75


def selections() -> list[dict]:
    """The thesis's K2 choices by height.

    Returns
    -------
    list of dict
        The chaotic selections (expected "high") and the repeated-bouncing
        springs and ranges (expected "low"), with their figure.
    """
    out = []
    figure_of = {s["h"]: s["figure"] for s in thesis_sweep_settings()}
    for group in thesis.values()["chapter_3_selected_chaotic_K2"]["by_height"]:
        for k2 in group["K2_N_per_m"]:
            out.append(
                {"h": group["h_m"], "K2": float(k2), "expected": "high", "source": "3.3-3.5"}
            )
    for group in thesis.values()["chapter_4_spring_selection"]["by_height"]:
        for k2 in group.get("K2_values_N_per_m") or []:
            out.append({"h": group["h_m"], "K2": float(k2), "expected": "low", "source": "4.2"})
        if group.get("K2_range_N_per_m"):
            out.append(
                {
                    "h": group["h_m"],
                    "K2": float(group["example_K2_N_per_m"]),
                    "expected": "low",
                    "source": "4.2",
                }
            )
            out.append(
                {
                    "h": group["h_m"],
                    "K2_range": tuple(float(k) for k in group["K2_range_N_per_m"]),
                    "expected": "low",
                    "source": "4.2",
                }
            )
    for row in out:
        row["figure"] = figure_of[row["h"]]
    return out


def repeated_figures() -> list[dict]:
    """The thesis's Figures 4.1-4.3: the repeated-bouncing spring shown at each height.

    Returns
    -------
    list of dict
        ``figure``, ``K2`` (N/m), ``h`` (m) and, at heights where the thesis
        gives one, the low ``K2_range`` (N/m).
    """
    ranges = {
        g["h_m"]: tuple(float(k) for k in g["K2_range_N_per_m"])
        for g in thesis.values()["chapter_4_spring_selection"]["by_height"]
        if g.get("K2_range_N_per_m")
    }
    return [
        {"figure": f["figure"], "K2": float(f["K2_N_per_m"]), "h": float(f["h_m"]),
         "K2_range": ranges.get(f["h_m"])}
        for f in thesis.values()["chapter_4_spring_selection"]["figures"]
    ]  # fmt: skip


def marked_stiffnesses(figure: str) -> tuple:
    """The thesis's single choices on one sweep, for marking its figure.

    Parameters
    ----------
    figure : {"3.2", "3.3", "3.4"}
        The thesis figure of the sweep.

    Returns
    -------
    tuple of list
        ``(high, low)``: foot stiffnesses (N/m) chosen as chaotic and as
        repeated bouncing (ranges left out).
    """
    rows = [r for r in selections() if r["figure"] == figure and "K2" in r]
    return (
        [r["K2"] for r in rows if r["expected"] == "high"],
        [r["K2"] for r in rows if r["expected"] == "low"],
    )


def marked_cases() -> tuple:
    """The thesis's single choices at every height, for marking a map.

    Returns
    -------
    tuple of list
        ``(high, low)``: (K2, h) pairs chosen as chaotic and as repeated
        bouncing.
    """
    rows = [r for r in selections() if "K2" in r]
    return (
        [(r["K2"], r["h"]) for r in rows if r["expected"] == "high"],
        [(r["K2"], r["h"]) for r in rows if r["expected"] == "low"],
    )


def _evaluate(row, result, measure):
    values = getattr(result, measure)
    if "K2_range" in row:
        lo, hi = row["K2_range"]
        inside = (result.K2 >= lo) & (result.K2 <= hi)
        low_cut = np.percentile(values, LOW_PERCENTILE)
        frac = float(np.mean(values[inside] <= low_cut))
        # a range is "low" when at least three quarters of it is low
        return frac, ("low" if frac >= RANGE_SHARE else "mixed")
    i = int(np.flatnonzero(np.isclose(result.K2, row["K2"]))[0])
    return rank_label(values, values[i])


@persistent
def robustness() -> list[dict]:
    """Labels of the thesis's choices under other readings of the measure.

    Other velocity spacings, the area instead of the sum, a longer run, and
    pooled (unsplit) branches, with rank agreement against the default sweep.

    Returns
    -------
    list of dict
        Per variant: agreements, total, the smallest Spearman rank correlation
        and the choices whose label flipped.
    """
    variants = [
        ("default: sum of std, spacing 0.01 m/s, 14 s", {}, "sum_std"),
        ("area instead of sum of std", {}, "area"),
        ("spacing 0.005 m/s", {"spacing": 0.005}, "sum_std"),
        ("spacing 0.05 m/s", {"spacing": 0.05}, "sum_std"),
        ("28 s instead of 14 s", {"duration": 28.0}, "sum_std"),
        ("branches pooled (literal reading)", {"split_branches": False}, "sum_std"),
    ]
    rows = []
    for name, kwargs, measure in variants:
        agree, total, rho, flipped = 0, 0, [], []
        for setting in thesis_sweep_settings():
            base = thesis_sweep(setting["figure"]).sum_std
            result = thesis_sweep(setting["figure"], **kwargs)
            rho.append(float(spearmanr(base, getattr(result, measure)).statistic))
            for row in selections():
                if row["figure"] != setting["figure"]:
                    continue
                _, label = _evaluate(row, result, measure)
                total += 1
                agree += label == row["expected"]
                if label != row["expected"]:
                    flipped.append(f"{_quantity(row)}: {label}")
        rows.append(
            {
                "variant": name,
                "agree": agree,
                "total": total,
                "spearman_min": min(rho),
                "flipped": flipped,
            }
        )
    return rows


def height_map(heights, K2, duration=DURATION):
    """Sum of standard deviations per velocity grid point over heights and stiffnesses,
    through :mod:`bouncing.maps` (quantity "sum_std", a Zarr store in the maps cache).

    One band rule for every row, the thesis's heights included
    (:func:`bouncing.measures.scaled_band`); dividing by the number of grid
    points keeps rows with wider bands comparable.

    Parameters
    ----------
    heights : array_like
        Dropping heights in m.
    K2 : array_like
        Foot stiffnesses in N/m.
    duration : float, optional
        Length of each drop in s.

    Returns
    -------
    xarray.DataArray
        Over (h, K2), in m.
    """
    ds = cached_map("spring_selection_height_map", "sum_std", K2=K2, h=heights,
                    duration=duration).dataset  # fmt: skip
    grid = ds.sum_std / ds.grid_points
    grid.attrs = {"units": "m", "long_name": "sum of standard deviations per grid point"}
    return grid.rename("sum_std_per_point")


def _key(row, figure_part, key_k, measure):
    return f"figure_{row['figure'].replace('.', '_')}{figure_part}.{key_k}.{measure}"


def _derived(derived, key_k, row, measure):
    """Evidence fields: derived from the sum-of-std record of the same choice."""
    if not derived:
        return {}
    return {"evidence": "derived", "derived_from": _key(row, "a", key_k, measure)}


def _choices(row) -> tuple:
    """The inference items a reading rests on."""
    if "K2_range" in row:
        return ("spring_selection_low_percentile", "spring_selection_range_rule")
    if row["expected"] == "high":
        return ("spring_selection_high_percentile",)
    return ("spring_selection_low_percentile",)


def _single_keys() -> list:
    """Keys of the records of the thesis's single choices (the percentiles' fit)."""
    return [_key(row, part, f"K2_{row['K2']:g}", measure) for row in selections()
            if "K2" in row for measure, part in (("sum_std", "a"), ("area", "b"))]  # fmt: skip


def _quantity(row):
    if "K2_range" in row:
        lo, hi = row["K2_range"]
        return f"K2 = {lo:g}-{hi:g} N/m at h = {row['h']} m"
    return f"K2 = {row['K2']:g} N/m at h = {row['h']} m"


@register(
    "spring_selection",
    title="Sections 3.2 and 4.2: spring selection",
    page="spring_selection",
    label="tab-spring-selection",
)
def comparisons() -> list[Comparison]:
    """Are the thesis's chaotic choices high and its repeated choices low?

    Returns
    -------
    list of Comparison
    """
    items = []
    for row in selections():
        result = thesis_sweep(row["figure"])
        for measure, figure_part in (("sum_std", "a"), ("area", "b")):
            value, label = _evaluate(row, result, measure)
            what = "sum of standard deviations" if measure == "sum_std" else "area"
            if "K2_range" in row:
                key_k = f"K2_{row['K2_range'][0]:g}_{row['K2_range'][1]:g}"
                criterion = (
                    f"low when >= {RANGE_SHARE:.0%} of the range lies at or below the "
                    f"{LOW_PERCENTILE:g}th percentile of the sweep"
                )
                note = f"{100 * value:.0f} % of the range is low"
            else:
                key_k = f"K2_{row['K2']:g}"
                criterion = (
                    f"high: at or above the {HIGH_PERCENTILE:g}th percentile of the sweep; "
                    f"low: at or below the {LOW_PERCENTILE:g}th"
                )
                note = f"percentile {value:.0f} of the sweep"
            section = "Section 4.2" if row["source"] == "4.2" else "Sections 3.3-3.5"
            items.append(
                Comparison(
                    key=_key(row, figure_part, key_k, measure),
                    where=f"Figure {row['figure']}({figure_part}), {section}",
                    quantity=f"{what} for {_quantity(row)}",
                    unit="",
                    thesis=row["expected"],
                    book=label,
                    tolerance=None,
                    tolerance_reason=criterion,
                    note=note,
                    depends_on=_choices(row),
                    # the area ranks the sweeps as the sum does (Spearman 0.99)
                    **_derived(measure == "area", key_k, row, "sum_std"),
                )
            )
    return items


@register_inference("spring_selection")
def percentile_inference() -> list[Inference]:
    """The high and low percentile cut-offs, against the thesis's single choices.

    Returns
    -------
    list of Inference
    """
    pct, high = [], []
    for row in selections():
        if "K2" in row:  # a range's verdict depends on the low cut-off and a fraction
            pct.append(_evaluate(row, thesis_sweep(row["figure"]), "sum_std")[0])
            high.append(row["expected"] == "high")
    pct, high = np.array(pct), np.array(high)
    items = []
    # "high" when the percentile is at or above the cut: fit on -percentile
    fit = interval_fit(-pct, high, -HIGH_PERCENTILE)
    lo, hi = fit.consistent_range
    items.append((fit, "high", HIGH_PERCENTILE, (-hi, -lo), "at or above"))
    fit = interval_fit(pct, ~high, LOW_PERCENTILE)
    items.append((fit, "low", LOW_PERCENTILE, fit.consistent_range, "at or below"))
    return [
        Inference(
            name=f"spring_selection_{label}_percentile",
            question=f"Sections 3.2, 4.2: percentile of a sweep {where} which K2 is {label}",
            chosen=chosen,
            in_sample=fit.in_sample,
            held_out=fit.held_out,
            chance=fit.chance,
            n=fit.n,
            consistent_range=rng,
            detail=(
                f"{fit.n} single choices of the thesis ({int(high.sum())} chaotic, "
                f"{int((~high).sum())} repeated), sum of standard deviations; the cut-off "
                f"must lie in the range given"
            ),
            fitted_on=_single_keys(),
        )
        for fit, label, chosen, rng, where in items
    ] + [_range_inference()]


def _range_inference() -> Inference:
    """The rule that reads a range of springs as "low" (one thesis range: 1000-2000 N/m)."""
    row = next(r for r in selections() if "K2_range" in r)
    result = thesis_sweep(row["figure"])
    frac, label = _evaluate(row, result, "sum_std")
    lo, hi = row["K2_range"]
    inside = (result.K2 >= lo) & (result.K2 <= hi)
    # chance: the share of equally wide windows of the same sweep that the rule calls low
    width = int(inside.sum())
    values = result.sum_std
    cut = np.percentile(values, LOW_PERCENTILE)
    low = values <= cut
    windows = [np.mean(low[i : i + width]) >= RANGE_SHARE for i in range(values.size - width + 1)]
    key_k = f"K2_{lo:g}_{hi:g}"
    return Inference(
        name="spring_selection_range_rule",
        question=f"Section 4.2: a K2 range is low when at least {RANGE_SHARE:.0%} of it lies "
        f"at or below the {LOW_PERCENTILE:g}th percentile",
        chosen=RANGE_SHARE,
        in_sample=float(label == row["expected"]),
        held_out=None,
        chance=float(np.mean(windows)),
        n=1,
        consistent_range=(0.0, frac),
        detail=(
            f"one range in the thesis ({lo:g}-{hi:g} N/m at h = {row['h']} m); "
            f"{100 * frac:.0f} % of it is low, so any share up to {100 * frac:.0f} % reads it "
            f"as low; chance: the share of the sweep's {len(windows)} windows of the same width "
            "that the rule calls low; no answer is left to hold out"
        ),
        fitted_on=[_key(row, part, key_k, m) for m, part in (("sum_std", "a"), ("area", "b"))],
    )
