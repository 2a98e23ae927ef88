"""The orbits page's drops against the orbits they circle: which elliptic orbit
each drop goes round over the orbit diagrams' touchdowns and over the exponent's
whole run, the confusion with the Lyapunov labels and the cases where the
indicators disagreed (where the regular drops that circle none are:
:mod:`.uncircled`)."""

from __future__ import annotations

import dataclasses

import numpy as np

from ...._parallel import ordered_map
from ....criteria import confusion
from ....diskcache import persistent
from ....lyapunov import DURATION as LYAPUNOV_DURATION
from ....models import THESIS_TWO_DOF
from ....orbits import periodic_orbit
from ....orbits.diagram import touchdowns_within
from ....orbits.islands import circles_any, island_returns
from ....orbits.returns import LONGEST_STRIDE, long_island_orbit
from ....orbits.returns import NEAR as RETURN_NEAR
from ....orbits.search import orbit_states, section_portrait
from .branches import ISLAND_PERIODS, circling_followed, island_orbits
from .diagrams import DIAGRAM_K2, DIAGRAM_TOUCHDOWNS, HEIGHTS, circling, diagrams

__all__ = ["circling_every", "circling_horizon", "circles_over", "long_islands", "returns_only",
           "cut_island_case", "target_verdict", "CIRCLING_TARGET",
           "orbit_confusion_every", "named_circling", "island_periods", "long_periods",
           "CIRCLING_RUN",
           "LONGEST_STRIDE", "RETURN_NEAR"]  # fmt: skip

#: The span (s) of the exponent's run, over which the circling is tested too
#: (:func:`circling_horizon`): the two indicators judge the same touchdowns.
CIRCLING_RUN = LYAPUNOV_DURATION
#: Share (%) of the regular drops that the issue set out to explain by an elliptic
#: orbit they circle for the exponent's whole run.
CIRCLING_TARGET = 95.0


def circling_every() -> list[dict]:
    """Per drop of the diagrams: the elliptic orbit it circles, of a followed branch
    (:func:`.branches.circling_followed`) or found from its island's centre
    (:func:`.branches.island_orbits`).

    Returns
    -------
    list of dict
        Per height: ``h``; ``circles`` (bool per K2 of DIAGRAM_K2); ``period`` (the
        circled orbit's period, 0 where none); ``island`` (True where the orbit was
        found from the island's centre); ``state`` (the orbit's touchdown (x1, v1),
        NaN where none).
    """
    out = []
    for c, isl in zip(circling_followed(), island_orbits(), strict=True):
        followed = c["period"] > 0
        period = np.where(followed, c["period"], isl["period"])
        state = np.where(followed[:, None], c["state"], isl["state"])
        out.append({"h": c["h"], "circles": period > 0, "period": period,
                    "island": isl["period"] > 0, "state": state})  # fmt: skip
    return out


@persistent
def circling_horizon() -> list[dict]:
    """Per drop of the diagrams that circles an elliptic orbit (:func:`circling_every`)
    over its first DIAGRAM_TOUCHDOWNS touchdowns: whether it still circles it over
    every touchdown of the exponent's run (CIRCLING_RUN s from the release).

    The test is the island search's (:func:`bouncing.orbits.islands.circles_any`):
    every k-th touchdown, for some k that is a multiple of the orbit's period up to
    the longest of ISLAND_PERIODS, or the drop's returns to an island
    (:func:`bouncing.orbits.islands.island_returns`), circles one of the orbit's
    points.

    Returns
    -------
    list of dict
        Per height: ``h``; ``throughout`` (bool per K2 of DIAGRAM_K2, False where
        the drop circles none); ``strided`` (per K2, whether every k-th touchdown
        alone circles it, without the returns to an island); ``touchdowns`` (per
        K2, the touchdowns tested; 0 where none).
    """
    out = []
    for c in circling_every():
        h = c["h"]
        at = np.flatnonzero(c["circles"])
        jobs = [(float(DIAGRAM_K2[i]), int(c["period"][i]), c["state"][i]) for i in at]
        res = ordered_map(lambda job, h=h: _throughout(h, *job), jobs)
        throughout = np.zeros(DIAGRAM_K2.size, dtype=bool)
        strided = np.zeros(DIAGRAM_K2.size, dtype=bool)
        touchdowns = np.zeros(DIAGRAM_K2.size, dtype=int)
        for i, (keeps, n, alone) in zip(at, res, strict=True):
            throughout[i], touchdowns[i], strided[i] = keeps, n, alone
        out.append({"h": h, "throughout": throughout, "strided": strided,
                    "touchdowns": touchdowns})  # fmt: skip
    return out


def _throughout(h, k2, period, state) -> tuple[bool, int, bool]:
    """Whether the drop at (k2, h) circles its period-``period`` orbit through
    ``state`` over the exponent's run, the touchdowns tested, and whether it does
    at the strides alone."""
    return circles_over(h, k2, period, state, [CIRCLING_RUN])[0]


def circles_over(h, k2, period, state, spans, strides=None) -> list[tuple[bool, int, bool]]:
    """Whether the drop at (k2, h) circles its elliptic period-``period`` orbit through
    ``state`` over each span from the release, tested as :func:`circling_horizon` does.

    Parameters
    ----------
    h, k2 : float
        Dropping height (m) and foot stiffness (N/m) of the drop.
    period : int
        The orbit's period (touchdowns).
    state : array_like
        The orbit's ``(x1, v1)`` at a touchdown.
    spans : iterable of float
        Simulated times (s) from the release.
    strides : list of int, optional
        The strides tried; by default the multiples of ``period`` in ISLAND_PERIODS
        (an orbit of :func:`long_islands`: its stride).

    Returns
    -------
    list of (bool, int, bool)
        Per span: whether it circles the orbit, the touchdowns tested, and whether
        it does at the strides alone (``returns=False`` of
        :func:`bouncing.orbits.islands.circles_any`).
    """
    system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
    orbit = periodic_orbit(system, h, period, [state[0], 0.0, state[1], -1.0], max_steps=15)
    centres = orbit_states(system, orbit)[:, [0, 2]]
    if strides is None:
        strides = [k for k in ISLAND_PERIODS if k % period == 0]
    out = []
    for span in spans:
        sec = touchdowns_within(system, h, span)[:, [0, 2]]
        alone = circles_any(sec, centres, strides, returns=False)
        # no strides: the islands' returns alone, the strides are tested already
        out.append((alone or circles_any(sec, centres, ()), len(sec), alone))
    return out


@persistent
def long_islands() -> list[dict]:
    """Per drop of the diagrams that does not circle an elliptic orbit for the
    exponent's whole run (:func:`circling_horizon`), whatever its label: the elliptic
    orbit it circles for that run at a stride where its touchdowns return, up to
    LONGEST_STRIDE (:func:`bouncing.orbits.returns.long_island_orbit`).

    Returns
    -------
    list of dict
        Per height: ``h``; ``period`` (per K2 of DIAGRAM_K2, the orbit's minimal
        period; 0 where none or not searched); ``stride`` (the stride at which the
        drop circles it; 0 where none); ``state`` (per K2, the orbit's touchdown
        (x1, v1); NaN where none).
    """
    out = []
    for hz in circling_horizon():
        h = hz["h"]
        at = np.flatnonzero(~hz["throughout"])
        res = ordered_map(lambda k2, h=h: _long(h, k2), [float(DIAGRAM_K2[i]) for i in at])
        period = np.zeros(DIAGRAM_K2.size, dtype=int)
        stride = np.zeros(DIAGRAM_K2.size, dtype=int)
        state = np.full((DIAGRAM_K2.size, 2), np.nan)
        for i, (p, k, x) in zip(at, res, strict=True):
            period[i], stride[i], state[i] = p, k, x
        out.append({"h": h, "period": period, "stride": stride, "state": state})
    return out


def _long(h, k2) -> tuple[int, int, tuple]:
    """The minimal period, stride and touchdown (x1, v1) of the orbit
    :func:`long_islands` finds for the drop at (k2, h) over the exponent's run,
    (0, 0, NaNs) for none."""
    system = dataclasses.replace(THESIS_TWO_DOF, K2=k2)
    sec = touchdowns_within(system, h, CIRCLING_RUN)[:, [0, 2]]
    orbit, stride = long_island_orbit(system, h, sec)
    if orbit is None:
        return 0, 0, (np.nan, np.nan)
    return orbit.touchdowns, stride, (orbit.x[0], orbit.v[0])


def orbit_confusion_every() -> np.ndarray:
    """Circling an elliptic orbit against the Lyapunov labels, all heights.

    Returns
    -------
    ndarray
        Rows: Lyapunov chaotic, regular, undecided; columns (each drop in one): the
        drop circles no elliptic orbit found; it circles one over its first
        DIAGRAM_TOUCHDOWNS touchdowns but not over the exponent's run
        (:func:`circling_horizon`) and no other is found; it circles one of a
        followed branch (:func:`.branches.circling_followed`) over the whole run;
        one found only from its island's centre (:func:`.branches.island_orbits`)
        over the whole run; one found only at a stride where its touchdowns return
        (:func:`long_islands`) over the whole run.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    c = circling_every()
    island = np.concatenate([e["island"] for e in c])
    around = np.concatenate([e["circles"] for e in c])
    keeps = np.concatenate([e["throughout"] for e in circling_horizon()])
    long = np.concatenate([e["period"] for e in long_islands()]) > 0
    # confusion()'s first column counts the drops of each label where the flag is set
    cols = [~around & ~long, around & ~keeps & ~long, keeps & ~island, keeps & island, long]
    return np.column_stack([confusion(flag, lab)[:, 0] for flag in cols])


def returns_only(label: str = "regular") -> int:
    """How many drops of a Lyapunov label circle an elliptic orbit for the exponent's
    whole run (:func:`circling_horizon`) only through their returns to the orbit's
    island, at no stride alone (a cut island: :func:`bouncing.orbits.islands.island_returns`).

    Parameters
    ----------
    label : str, optional
        The exponent's label of the drops counted.

    Returns
    -------
    int
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    hz = circling_horizon()
    keeps = np.concatenate([e["throughout"] for e in hz])
    alone = np.concatenate([e["strided"] for e in hz])
    return int(np.sum((lab == label) & keeps & ~alone))


def cut_island_case() -> dict:
    """A drop that circles its orbit only through its returns to a cut island, for the
    page's figure: at the first thesis height that has such regular drops
    (:func:`returns_only`), the one at the median of their stiffnesses (the lower middle
    of an even count). Chosen by rule, not by hand.

    Returns
    -------
    dict
        ``h``, ``K2``, ``period`` and ``centre`` (the circled orbit's (x1, v1)),
        ``drop`` (its touchdowns' (x1, v1) over the orbit diagram), ``island`` (bool
        per touchdown, :func:`bouncing.orbits.islands.island_returns`) and
        ``portrait`` (:func:`bouncing.orbits.search.section_portrait`, 12 x 12
        starts, 300 touchdowns each).
    """
    for d, c, hz in zip(diagrams(), circling_every(), circling_horizon(), strict=True):
        at = np.flatnonzero((d["labels"] == "regular") & hz["throughout"] & ~hz["strided"])
        if not at.size:
            continue
        i = int(at[(at.size - 1) // 2])
        drop = np.column_stack([d["diagram"].x1[i], d["diagram"].v1[i]])
        isl = island_returns(drop, c["state"][i])
        system = dataclasses.replace(THESIS_TWO_DOF, K2=float(DIAGRAM_K2[i]))
        return {"h": d["h"], "K2": float(DIAGRAM_K2[i]), "period": int(c["period"][i]),
                "centre": tuple(c["state"][i]), "drop": drop,
                "island": (drop[:, None] == isl[None]).all(axis=2).any(axis=1),
                "portrait": section_portrait(system, d["h"], grid=12, n=300)}  # fmt: skip
    raise ValueError("no regular drop circles its orbit through a cut island alone")


def target_verdict(confusion_every) -> str:
    """Whether the regular drops that circle an elliptic orbit for the whole run reach
    CIRCLING_TARGET: "meets" or "falls short of", for the page's sentence.

    Parameters
    ----------
    confusion_every : ndarray
        :func:`orbit_confusion_every`.

    Returns
    -------
    str
    """
    regular = confusion_every[1]
    share = 100.0 * regular[2:].sum() / regular.sum()
    return "meets" if share >= CIRCLING_TARGET else "falls short of"


def island_periods(label: str = "regular") -> str:
    """The periods of the orbits that the island search alone finds circled for the
    exponent's whole run (:func:`circling_horizon`), in words.

    Parameters
    ----------
    label : str, optional
        The drops' exact-flow Lyapunov label.

    Returns
    -------
    str
        For example "period 1 (307 drops), period 3 (21)"; "none" when there are none.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    c = circling_every()
    keeps = np.concatenate([t["throughout"] for t in circling_horizon()])
    period = np.concatenate([e["period"] for e in c])[
        np.concatenate([e["island"] for e in c]) & keeps & (lab == label)]  # fmt: skip
    ks, counts = np.unique(period, return_counts=True)
    words = [f"period {k} ({n}{' drops' if j == 0 else ''})"
             for j, (k, n) in enumerate(zip(ks, counts, strict=True))]  # fmt: skip
    return ", ".join(words) or "none"


def long_periods(label: str = "regular") -> str:
    """The minimal periods of the orbits found only at a stride where the drops
    return (:func:`long_islands`), in words, shortest first.

    Parameters
    ----------
    label : str, optional
        The drops' exact-flow Lyapunov label.

    Returns
    -------
    str
        For example "the commonest periods 7 (17 drops), 9 (7), 12 (9); the other 50
        have periods from 1 to 60"; "none" when there are none.
    """
    lab = np.concatenate([d["labels"] for d in diagrams()])
    period = np.concatenate([e["period"] for e in long_islands()])
    ks, counts = np.unique(period[(period > 0) & (lab == label)], return_counts=True)
    top = sorted(np.argsort(-counts, kind="stable")[:3])
    words = [f"{ks[j]} ({counts[j]}{' drops' if n == 0 else ''})" for n, j in enumerate(top)]
    rest = int(counts.sum() - counts[top].sum())
    more = f"; the other {rest} have periods from {ks.min()} to {ks.max()}" if rest else ""
    return "the commonest periods " + ", ".join(words) + more if words else "none"


def _span(k2) -> str:
    """The range "lo-hi" of stiffnesses, or its one value."""
    lo, hi = float(np.min(k2)), float(np.max(k2))
    return f"{lo:g}" if lo == hi else f"{lo:g}-{hi:g}"


def named_circling() -> dict:
    """What every branch says of the cases where the indicators disagreed, in words.

    Returns
    -------
    dict
        ``named_575`` and ``named_3670``: the drop's exact-flow label and the
        elliptic orbit it circles, if any, and for how long (:func:`circling_horizon`);
        ``chaos_circling``: where the chaotic drops that circle one for the whole
        run are; ``chaos_leaving``: where those that circle one and then leave it are.
    """
    every, horizon = circling_every(), circling_horizon()
    out = {}
    for key, keeps in (("chaos_circling", True), ("chaos_leaving", False)):
        where = [f"{int(np.sum(m))} at h = {d['h']:g} m, {_span(d['diagram'].K2[m])} N/m"
                 for d, c, t in zip(diagrams(), every, horizon, strict=True)
                 if (m := (d["labels"] == "chaotic") & c["circles"]
                     & (t["throughout"] == keeps)).any()]  # fmt: skip
        out[key] = "; ".join(where) or "none"
    i_h = HEIGHTS.index(0.2)
    d, c, t, g = diagrams()[i_h], every[i_h], horizon[i_h], long_islands()[i_h]
    for k2 in (575.0, 3670.0):
        i = int(np.argmin(np.abs(DIAGRAM_K2 - k2)))
        period = int(c["period"][i])
        how = " (found from its island's centre)" if c["island"][i] else ""
        page = " (the diagrams' branch's own)" if period == 1 and circling(d)[i] else ""
        keeps = (f"keeps circling it for all {t['touchdowns'][i]} touchdowns of the "
                 f"exponent's {CIRCLING_RUN:g} s" if t["throughout"][i] else
                 f"leaves it within the {t['touchdowns'][i]} touchdowns of the exponent's "
                 f"{CIRCLING_RUN:g} s")  # fmt: skip
        late = (f"circles an elliptic period-{g['period'][i]} orbit for the whole run, "
                f"found where its touchdowns return every {g['stride'][i]}" if g["period"][i]
                else "circles no elliptic orbit found at the strides where its touchdowns "
                f"return (up to {LONGEST_STRIDE})")  # fmt: skip
        what = (f"circles an elliptic period-{period} orbit{how}{page} over its first "
                f"{DIAGRAM_TOUCHDOWNS} touchdowns and {keeps}" if period
                else "circles no elliptic orbit of period 1-6 found")  # fmt: skip
        if not t["throughout"][i]:
            what += f"; it {late}"
        out[f"named_{k2:g}"] = f"{k2:g} N/m at h = 0.2 m has a {d['labels'][i]} exponent and {what}"
    return out
