"""Chapter 3's tables that are not a thesis table: the FFT settings' scoreboard,
the sensitivity of the dominant frequencies and Section 3.6's relationships."""

from __future__ import annotations

from ...comparisons import Table

__all__ = ["scoreboard_table", "sensitivity_table", "verification_table", "common_table"]


def _holds(flag) -> str:
    return "holds" if flag else "does not hold"


def scoreboard_table(board) -> Table:
    """The 12 best candidate FFT settings, best first.

    Parameters
    ----------
    board : list of tuple
        :func:`bouncing.book.dominant.scoreboard`: (setting, score) pairs.

    Returns
    -------
    Table
    """
    rows = [
        [setting.label(), f"{s['star_near']}/{s['n_star']}", f"{s['listed_near']}/{s['n_listed']}",
         s["listed_exact"]]
        for setting, s in board[:12]
    ]  # fmt: skip
    return Table(
        ["setting", "starred within a bin", "listed within a bin", "listed in the same bin"],
        rows,
        caption=f"The 12 best of the {len(board)} candidate settings, best first",
        name="tab-scoreboard",
        collapse=f"The 12 best of the {len(board)} candidate settings",
    )


def sensitivity_table(sens) -> Table:
    """The most dominant frequency of each table and mode under a halved step and a nudged height.

    Parameters
    ----------
    sens : list of dict
        :func:`.spectra.sensitivity`.

    Returns
    -------
    Table
    """
    return Table(
        ["table", "mode", "1 ms [Hz]", "0.5 ms [Hz]", "h + 1e-9 m [Hz]", ""],
        [[f"Table {r['table']}", r["mode"], f"{r['base']:.4f}", f"{r['half_dt']:.4f}",
          f"{r['nudged']:.4f}", "**fragile**" if r["fragile"] else "robust"] for r in sens],
        caption="The most dominant frequency of each table and mode under a halved step and a "
        "nudged height",
        name="tab-ch3-sensitivity",
        collapse=f"Sensitivity of the {len(sens)} most dominant frequencies",
    )  # fmt: skip


def verification_table(verification) -> Table:
    """Section 3.6's verification cases: the frequencies, relationship 1 and the exponent.

    Parameters
    ----------
    verification : list of dict
        :func:`bouncing.book.relationships.verification`.

    Returns
    -------
    Table
    """
    return Table(
        ["case", "$\\Omega_{sg}$", "$\\Omega_g$", "$\\Omega_{dg}$", "$\\omega_c$",
         "relationship 1 (book / thesis)", "Lyapunov exponent, median (range)"],
        [[f"K2 = {r['K2']:g} N/m, h = {r['h']} m", f"{r['Omega_sg']:.4f}", f"{r['Omega_g']:.4f}",
          f"{r['Omega_dg']:.4f}", f"{r['omega_c']:.4f}",
          f"{_holds(r['relationship_1'])} / {_holds(r['thesis_relationship_1'])}",
          f"{r['lyapunov'].text()}: {r['lyapunov'].label}"] for r in verification],
        caption="Section 3.6's verification cases (frequencies in Hz)",
        name="tab-ch3-verification",
    )  # fmt: skip


def common_table(common) -> Table:
    """The two common relationships evaluated for every chaotic case.

    Parameters
    ----------
    common : list of dict
        :func:`bouncing.book.relationships.common_relationships`.

    Returns
    -------
    Table
    """
    return Table(
        ["case", "relationship 1", "stated by the thesis", "relationship 2",
         "stated by the thesis"],
        [[f"K2 = {r['K2']:g} N/m, h = {r['h']} m", _holds(r["relationship_1"]),
          "yes" if r["stated_1"] else "no", _holds(r["relationship_2"]),
          "yes" if r["stated_2"] else "no"] for r in common],
        caption="The two common relationships evaluated for every chaotic case",
        name="tab-ch3-common",
    )  # fmt: skip
