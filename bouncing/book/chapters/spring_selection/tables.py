"""The spring-selection page's tables: the measures' checks, the sweeps, the robustness."""

from __future__ import annotations

from ....measures import phase_plane_measures
from ....models import OneDOF, TwoDOF
from ....solvers import simulate
from ...comparisons import Table
from .analyses import DURATION

__all__ = ["measure_checks_table", "sweeps_table", "robustness_table"]


def measure_checks_table() -> Table:
    """The measures of three drops, branches split (the book's choice) and pooled.

    Returns
    -------
    Table
    """
    checks = {
        "one-DOF, M = 11 kg, K = 570 N/m, h = 0.2 m": (OneDOF(M=11.0, K=570.0), 0.2),
        "two-DOF, K2 = 3080 N/m, h = 0.5 m (repeated)": (TwoDOF(K2=3080.0), 0.5),
        "two-DOF, K2 = 1860 N/m, h = 0.5 m (chaotic)": (TwoDOF(K2=1860.0), 0.5),
    }
    rows = []
    for name, (system, h) in checks.items():
        traj = simulate(system, h, DURATION)
        split = phase_plane_measures(traj)
        pooled = phase_plane_measures(traj, split_branches=False)
        rows.append([name, f"{split.sum_std:.4f}", f"{split.area:.5f}", f"{pooled.sum_std:.2f}"])
    return Table(
        ["drop", "sum of std [m]", "area [m²/s]", "pooled sum of std [m]"],
        rows,
        caption="The measures of three drops, branches split (the book's choice) and pooled",
        name="tab-spring-checks",
    )


def sweeps_table(sweeps) -> Table:
    """The thesis's three sweeps as the book runs them.

    Parameters
    ----------
    sweeps : dict
        Thesis figure to :func:`bouncing.book.sweeps.thesis_sweep`.

    Returns
    -------
    Table
    """
    return Table(
        ["thesis figure", "h [m]", "drops", "K2 [N/m]", "v1 band [m/s]"],
        [[f, r.h, r.K2.size, f"{r.K2[0]:g}-{r.K2[-1]:g}", f"{r.band[0]:g} to {r.band[1]:g}"]
         for f, r in sweeps.items()],
    )  # fmt: skip


def robustness_table(robust) -> Table:
    """The thesis's readings under other definitions of the measures.

    Parameters
    ----------
    robust : list of dict
        :func:`.analyses.robustness`.

    Returns
    -------
    Table
    """
    return Table(
        ["variant", "readings that hold", "smallest rank correlation with the default",
         "changed"],
        [[r["variant"], f"{r['agree']}/{r['total']}", f"{r['spearman_min']:+.3f}",
          "; ".join(r["flipped"]) if 0 < len(r["flipped"]) <= 3 else (
              f"{len(r['flipped'])} readings" if r["flipped"] else "none")] for r in robust],
        caption="The thesis's readings under other definitions of the measures",
        name="tab-spring-robustness",
    )  # fmt: skip
