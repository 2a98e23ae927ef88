"""The orbits page's tables, from the analyses of
:mod:`bouncing.book.chapters.orbits.diagrams` and :mod:`bouncing.book.chapters.orbits.branches`."""

from __future__ import annotations

import numpy as np

from ....criteria import PREDICTIONS
from ....lyapunov import LABELS
from ...comparisons import Table
from .branches import CONTINUED, ISLAND_PERIODS
from .circling import CIRCLING_RUN, LONGEST_STRIDE
from .diagrams import DIAGRAM_TOUCHDOWNS, case_orbits, page_cover

__all__ = [
    "checks_table",
    "damped_table",
    "case_table",
    "page_branch_table",
    "page_branch_shares",
    "branch_table",
    "zero_one_table",
    "circling_table",
    "circling_every_table",
]


def checks_table(c) -> Table:
    """The checks of the touchdown map and the periodic orbits.

    Parameters
    ----------
    c : dict
        :func:`.diagrams.checks`.

    Returns
    -------
    Table
    """
    return Table(
        ["check", "measured", "target"],
        [["exact Jacobian against central differences (relative, regular and chaotic drops)",
          f"{c['fd_error']:.1e}", "1e-6"],
         ["|m1 m2 - 1| of the period-1 orbits of the repeated-bouncing cases",
          f"{c['product_error']:.1e}", "1e-9"],
         ["one-DOF period against Appendix B's Eqs. B.2 + B.3 [s]", f"{c['one_dof_gap']:.1e}",
          "1e-12"]]
        + [[f"damped ($C_2$ = 25 N s/m), bounce {i + 1}: det J and exp(-C2 t_g / M2) v2 ratio",
            f"{d['det']:.4e} / {d['liouville']:.4e}", "equal, < 1"]
           for i, d in enumerate(c["damped"])],
        caption="Checks of the touchdown map and the periodic orbits",
        name="tab-orbit-checks",
    )  # fmt: skip


def damped_table(damped) -> Table:
    """The damping sweep of Section 4.3 through the touchdown map.

    Parameters
    ----------
    damped : list of dict
        :func:`.diagrams.damped_bounces`.

    Returns
    -------
    Table
    """
    return Table(
        ["$C_2$ [N s/m]", "thesis's bouncing cycles", "bounces of the map",
         "volume factor per bounce", "largest multiplier of the product"],
        [[f"{r['C2']:g}", r["thesis"], r["map_bounces"], f"{r['contraction']:.2e}",
          f"{r['radius']:.3f}"] for r in damped],
        caption="The damping sweep of Section 4.3 through the touchdown map (K2 = 1860 N/m, "
        "h = 0.5 m)",
        name="tab-orbit-damped",
    )  # fmt: skip


def case_table():
    """The periodic orbits of every case the thesis judges, with the book's verdict.

    Returns
    -------
    Table
        Per case: the thesis's verdict, the orbits found (period: stability),
        the one its drop circles, the exact-flow exponent and the book's verdict.
    """
    rows = []
    for v in case_orbits():
        found = ", ".join(f"{o.touchdowns}: {o.stability}" for o in v.orbits) or "none found"
        circled = v.readings["orbit"].removeprefix("circles ")
        mark = "✓" if v.agrees else f"✗ {v.cause()}"
        mark += " (indicators disagree)" if v.agrees and v.disagree else ""
        rows.append([v.case(), v.thesis, found, circled, f"{v.exact.median:.3f} ({v.exact.label})",
                     f"{v.words} {mark}"])  # fmt: skip
    return Table(
        ["case", "thesis", "orbits found (period: stability)", "the drop circles",
         "exponent, exact flow [1/s]", "book's verdict"],
        rows,
        caption="The periodic orbits of every case the thesis judges, beside the exponent and "
        "the book's one verdict",
        name="tab-orbit-cases",
    )  # fmt: skip


def page_branch_shares(diagrams) -> list[tuple]:
    """Per height, the share of regular drops on and off the page branch's elliptic points.

    Parameters
    ----------
    diagrams : list of dict
        :func:`.diagrams.diagrams`.

    Returns
    -------
    list of tuple
        ``(on, off)``: the share of drops with a regular exponent where the
        branch has an elliptic orbit, and where it has none.
    """
    shares = []
    for d in diagrams:
        on = page_cover(d)
        shares.append(
            (np.mean(d["labels"][on] == "regular"), np.mean(d["labels"][~on] == "regular"))
        )
    return shares


def page_branch_table(diagrams) -> Table:
    """The period-1 branch at each height continued from the thesis's spring.

    Parameters
    ----------
    diagrams : list of dict
        :func:`.diagrams.diagrams`.

    Returns
    -------
    Table
    """
    rows = []
    for d in diagrams:
        b = d["branch"]
        ell = [k for k, s in zip(b.K2, b.stability, strict=True) if s == "elliptic"]
        rows.append([
            d["h"], f"{b.K2[0]:g}-{b.K2[-1]:g}", len(b.K2), len(ell),
            "; ".join(f"{at:.0f} N/m ({a} to {c})" for at, a, c in b.changes) or "none",
            len(b.changes),
            (f"{len(b.grazes)}, from {min(b.grazes):g} N/m" if b.grazes else "none"),
        ])  # fmt: skip
    return Table(
        ["h [m]", "branch K2 [N/m]", "points", "elliptic", "stability changes", "changes",
         "grazing points"],
        rows,
        caption="The period-1 branch at each height, continued from the thesis's spring of "
        "Figures 4.1-4.3",
        name="tab-orbit-branches",
    )  # fmt: skip


def branch_table(every, collapse: str | None = None) -> Table:
    """Every branch of :func:`.branches.every_branch`: its range, its ends and its bifurcations.

    Parameters
    ----------
    every : list of dict
        :func:`.branches.every_branch`.
    collapse : str, optional
        Title of a dropdown to fold the table into
        (:class:`~bouncing.book.comparisons.tables.Table`).

    Returns
    -------
    Table
    """
    short = {"grazing in flight": "grazes in flight", "grazing in stance": "grazes in stance",
             "end of the interval": "interval's end", "flip": "born at a flip",
             "lower period": "meets a lower period", "closed": "closes on itself",
             "lost": "lost"}  # fmt: skip
    rows = []
    for e in every:
        for b in e["branches"]:
            low, high = sorted(b.ends, key=lambda end: end.K2)
            bifs = "; ".join(f"{x.kind} {x.K2:.3f}" for x in b.bifurcations) or "none"
            share = np.mean(np.asarray(b.stability) == "elliptic")
            born = b.period == 2 or any(end.kind == "flip" for end in b.ends)
            start = ("an island's centre" if any(b is c for c in e["from_islands"]) else
                     "a flip" if b.period > 1 and born else
                     "a curve's crossing" if any(b is c for c in e["from_curves"])
                     else "drops, grid")  # fmt: skip
            rows.append([f"{e['h']:g}", b.period, start, f"{b.K2.min():.1f}-{b.K2.max():.1f}",
                         f"{short[low.kind]}, {low.K2:.3f}; {short[high.kind]}, {high.K2:.3f}",
                         bifs, f"{100 * share:.0f} %"])  # fmt: skip
    return Table(
        ["h [m]", "period", "started from", "K2 [N/m]", "ends, low; high [N/m]",
         "bifurcations [N/m]", "elliptic points"],
        rows,
        caption="Every periodic branch found at the thesis's three heights (period 1 from the "
        "drops and a grid over the section, where a bifurcation curve of the chart "
        "crosses the height on no other branch, or from the centre of an island a drop "
        "circles; period 2 from the flips or an island's centre; periods 3 and 4 from the "
        "drops and the grid, the flips of period 2 or an island's centre)",
        name="tab-every-branch",
        collapse=collapse,
    )  # fmt: skip


def _by_label(matrix, columns, caption, name) -> Table:
    """A confusion matrix with one row per Lyapunov label."""
    return Table(
        ["Lyapunov label", *columns],
        [[lab] + [int(x) for x in matrix[i]] for i, lab in enumerate(LABELS)],
        caption=caption,
        name=name,
    )


def zero_one_table(m) -> Table:
    """The 0-1 test against the Lyapunov labels.

    Parameters
    ----------
    m : ndarray
        :func:`.diagrams.zero_one_confusion`.

    Returns
    -------
    Table
    """
    return _by_label(
        m, [f"0-1 test says {p}" for p in PREDICTIONS],
        "The 0-1 test against the Lyapunov labels, 100-4000 N/m at the heights of Figures "
        "3.2-3.4", "tab-orbit-zero-one",
    )  # fmt: skip


def circling_table(mo) -> Table:
    """Circling the page branch's elliptic period-1 orbit against the Lyapunov labels.

    Parameters
    ----------
    mo : ndarray
        :func:`.diagrams.orbit_confusion`.

    Returns
    -------
    Table
    """
    return _by_label(
        mo, ["does not circle the branch's orbit", "circles it"],
        "Circling the elliptic period-1 orbit against the Lyapunov labels, 100-4000 N/m at the "
        "heights of Figures 3.2-3.4", "tab-orbit-circling",
    )  # fmt: skip


def circling_every_table(me) -> Table:
    """Circling an elliptic orbit against the Lyapunov labels: not at all, only over
    the diagrams' touchdowns, or over the exponent's whole run, of a followed branch
    or only of the island search.

    Parameters
    ----------
    me : ndarray
        :func:`.circling.orbit_confusion_every`.

    Returns
    -------
    Table
    """
    run = f"{CIRCLING_RUN:g} s"
    return _by_label(
        me, ["circles no elliptic orbit found",
             f"circles one for {DIAGRAM_TOUCHDOWNS} touchdowns, leaves it within {run}",
             f"a followed branch's (period {min(CONTINUED)}-{max(CONTINUED)}) for {run}",
             f"only an island centre's (period {min(ISLAND_PERIODS)}-{max(ISLAND_PERIODS)}) "
             f"for {run}",
             f"only one found where its touchdowns return (every 1-{LONGEST_STRIDE}) "
             f"for {run}"],
        "Circling an elliptic orbit against the Lyapunov labels, the same drops, each in "
        "one column: of a branch followed from the search or the curves, or else of the "
        "orbit Newton finds from the centre of the island the drop circles, or else of one "
        "Newton finds from the island centres at a stride where the drop's touchdowns "
        f"return; over the first {DIAGRAM_TOUCHDOWNS} touchdowns (as the orbit diagrams "
        f"show them) and over the exponent's {run}",
        "tab-orbit-circling-every",
    )  # fmt: skip
