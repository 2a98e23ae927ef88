"""Section 4.2's springs through the orbits: does the drop from each spring the
thesis selects for repeated bouncing circle an elliptic periodic orbit of the
branches found (:func:`.circling.circling_every`)?

This is the orbits page's answer to the thesis's question, put to the thesis's
own answers, and the section ``orbits`` of the comparisons. A spring that
another page already judges with the book's one verdict (a case of
:func:`bouncing.book.thesis.verdict_cases`) gets an ``alternative`` record beside
that verdict, counted nowhere; the others, which no other page judges by their
motion, are independent evidence.
"""

from __future__ import annotations

import numpy as np

from ... import thesis
from ...comparisons import Comparison, Inference, Table, register, register_inference
from ...held_out import chance_agreement
from .branches import ISLAND_PERIODS
from .circling import circling_every
from .diagrams import DIAGRAM_K2, DIAGRAM_TOUCHDOWNS, diagrams

__all__ = ["SELECTION_RULE", "selection_rows", "selection_range", "selection_table"]

#: The inference item of the circling test as these records read it.
CIRCLING_ITEM = "orbit_circling_springs"

#: How a drop's circling reads as the thesis's words.
SELECTION_RULE = (
    f"repeated bouncing when the first {DIAGRAM_TOUCHDOWNS} touchdowns of the drop circle an "
    f"elliptic periodic orbit (period {min(ISLAND_PERIODS)}-{max(ISLAND_PERIODS)}) of any branch "
    "found, or found from the centre of its island"
)
#: The thesis's words for a drop that circles an elliptic orbit.
REPEATED = "repeated bouncing"
NONE_CIRCLED = "no elliptic orbit circled"
SOME_CIRCLED = "not every drop circles an elliptic orbit"


def _picks() -> list[tuple]:
    """(h, K2) of every spring Section 4.2 selects by value, by height then K2."""
    out = []
    for g in thesis.values()["chapter_4_spring_selection"]["by_height"]:
        ks = g.get("K2_values_N_per_m") or [g["example_K2_N_per_m"]]
        out += [(float(g["h_m"]), float(k)) for k in sorted(ks)]
    return out


def _drop(h: float, k2: float) -> dict:
    """The drop at (K2, h) of the orbit diagrams: its circling and exponent label."""
    i_h = [d["h"] for d in diagrams()].index(h)
    i = int(np.flatnonzero(DIAGRAM_K2 == k2)[0])
    c, d = circling_every()[i_h], diagrams()[i_h]
    return {"period": int(c["period"][i]), "island": bool(c["island"][i]),
            "label": str(d["labels"][i])}  # fmt: skip


def _circled(drop: dict) -> str:
    if not drop["period"]:
        return "none found"
    how = "found from its island's centre" if drop["island"] else "of a followed branch"
    return f"the elliptic period-{drop['period']} orbit {how}"


def _cell(drop: dict) -> str:
    """The table's short form of :func:`_circled`."""
    if not drop["period"]:
        return "none found"
    return f"period {drop['period']} ({'its island' if drop['island'] else 'a followed branch'})"


def selection_rows() -> list[dict]:
    """Every spring Section 4.2 selects by value: what its drop circles.

    Returns
    -------
    list of dict
        ``h``, ``K2``, ``period`` (of the elliptic orbit circled, 0 if none),
        ``island`` (found from the island's centre), ``label`` (the drop's
        exact-flow Lyapunov label), ``book`` (in the thesis's words) and
        ``verdict_key`` (the key of the book's one verdict on the case, None
        where no page gives one).
    """
    judged = {(c["h"], c["K2"]) for c in thesis.verdict_cases()}
    rows = []
    for h, k2 in _picks():
        drop = _drop(h, k2)
        key = f"beyond.K2_{k2:g}.h_{h}.verdict" if (h, k2) in judged else None
        rows.append({"h": h, "K2": k2, **drop, "book": REPEATED if drop["period"] else
                     NONE_CIRCLED, "verdict_key": key})  # fmt: skip
    return rows


def selection_range() -> dict:
    """The 0.2 m range Section 4.2 gives ("approximately" 1000-2000 N/m), drop by drop.

    Returns
    -------
    dict
        ``h``, ``lo``, ``hi``, ``n`` (drops of the diagrams in the range),
        ``circling`` and ``regular`` (how many circle an elliptic orbit, and
        how many have a regular exponent).
    """
    g = next(g for g in thesis.values()["chapter_4_spring_selection"]["by_height"]
             if g.get("K2_range_N_per_m"))  # fmt: skip
    lo, hi = (float(k) for k in g["K2_range_N_per_m"])
    i_h = [d["h"] for d in diagrams()].index(float(g["h_m"]))
    m = (DIAGRAM_K2 >= lo) & (DIAGRAM_K2 <= hi)
    c, d = circling_every()[i_h], diagrams()[i_h]
    return {"h": float(g["h_m"]), "lo": lo, "hi": hi, "n": int(m.sum()),
            "circling": int(c["circles"][m].sum()),
            "regular": int(np.sum(d["labels"][m] == "regular"))}  # fmt: skip


def _note(r: dict) -> str:
    return f"the drop circles {_circled(r)}; its exact-flow exponent is {r['label']}"


def _record(key, quantity, book, reason, note, regular, **extra) -> Comparison:
    """One record of the section; a difference's cause as the book's verdict names it:
    another indicator (a regular exponent) with the thesis, or none."""
    cause = None if book == REPEATED else ("indicators disagree" if regular else "thesis unclear")
    return Comparison(key=key, where="Section 4.2", quantity=quantity, unit="", thesis=REPEATED,
                      book=book, tolerance=None, tolerance_reason=reason, note=note, cause=cause,
                      depends_on=(CIRCLING_ITEM,), **extra)  # fmt: skip


@register(
    "orbits",
    title="Section 4.2 through the periodic orbits",
    page="orbits",
    label="tab-orbit-selection",
)
def comparisons() -> list[Comparison]:
    """Each spring Section 4.2 selects for repeated bouncing: does its drop circle an
    elliptic orbit?

    Returns
    -------
    list of Comparison
    """
    items = []
    for r in selection_rows():
        extra = ({"evidence": "alternative", "derived_from": r["verdict_key"]}
                 if r["verdict_key"] else {})  # fmt: skip
        items.append(_record(
            f"orbits.K2_{r['K2']:g}.h_{r['h']}.circles",
            f"the drop circles an elliptic orbit (K2 = {r['K2']:g} N/m, h = {r['h']:g} m)",
            r["book"], SELECTION_RULE, _note(r), r["label"] == "regular", **extra,
        ))  # fmt: skip
    g = selection_range()
    items.append(_record(
        f"orbits.K2_{g['lo']:g}_{g['hi']:g}.h_{g['h']}.circles",
        f"every drop circles an elliptic orbit (K2 = {g['lo']:g}-{g['hi']:g} N/m, "
        f"h = {g['h']:g} m)",
        REPEATED if g["circling"] == g["n"] else SOME_CIRCLED,
        f"{SELECTION_RULE}, at every stiffness of the range on the orbit diagrams' "
        f"{DIAGRAM_K2[1] - DIAGRAM_K2[0]:g} N/m grid",
        f"{g['circling']} of the {g['n']} drops circle an elliptic orbit; "
        f"{g['regular']} have a regular exact-flow exponent",
        g["regular"] > 0,
    ))  # fmt: skip
    return items


@register_inference("orbits")
def circling_inference() -> list[Inference]:
    """The circling test's thresholds, read on Section 4.2's springs.

    Returns
    -------
    list of Inference
    """
    recs = comparisons()
    agree = np.array([c.status == "reproduced" for c in recs])
    circled = np.array([c.book == REPEATED for c in recs])
    return [
        Inference(
            name=CIRCLING_ITEM,
            question=(
                "The circling test (the thresholds of orbit_circling) read as the repeated "
                "bouncing of Section 4.2's springs"
            ),
            chosen="0.9 and 0.05",
            in_sample=float(agree.mean()),
            held_out=None,
            chance=chance_agreement(circled, np.ones(circled.size, dtype=bool)),
            n=len(recs),
            detail=(
                f"the drops circle an elliptic orbit for {int(agree.sum())} of the {len(recs)} "
                "springs and ranges the thesis selects for repeated bouncing; the thresholds' "
                "history is not recorded, so every record they decide counts as in sample; "
                "nothing is held out"
            ),
            fitted_on=tuple(c.key for c in recs if c.evidence == "independent"),
        )
    ]


def selection_table(collapse: str | None = None) -> Table:
    """The springs of Section 4.2 and the orbits their drops circle.

    Parameters
    ----------
    collapse : str, optional
        Show the table in a closed dropdown with this title.

    Returns
    -------
    Table
    """
    rows = []
    for r in selection_rows():
        mark = "✓" if r["book"] == REPEATED else "✗"
        star = "*" if r["verdict_key"] else ""
        rows.append([f"{r['K2']:g}{star}", f"{r['h']:g}", _cell(r), r["label"], mark])
    g = selection_range()
    mark = "✓" if g["circling"] == g["n"] else "✗"
    rows.append([f"{g['lo']:g}-{g['hi']:g} (about, the thesis says)", f"{g['h']:g}",
                 f"{g['circling']} of the {g['n']} drops circle one",
                 f"{g['regular']} of {g['n']} regular", mark])  # fmt: skip
    return Table(
        ["K2 [N/m]", "h [m]", "elliptic orbit the drop circles", "exponent, exact flow",
         "repeated bouncing, as the thesis says?"],
        rows,
        caption="The springs Section 4.2 selects for repeated bouncing: the elliptic orbit "
        "each drop circles, of every branch found. *: a case the book's one verdict judges "
        "(the table of cases above); its row here stands beside that verdict and is not counted",
        name="tab-orbit-selection",
        collapse=collapse,
    )  # fmt: skip
