"""The thesis's published values, read from the project's copy of the shared
transcription (``bouncing/book/data/published_values.json``).

Notebooks and comparisons take thesis numbers from here and never re-type
them. The transcription records OCR corrections: ``f_hz`` is the corrected
value and ``f_hz_printed`` the printed one where they differ.
"""

from __future__ import annotations

import copy
import json
from functools import lru_cache
from importlib import resources

__all__ = [
    "verdict_cases",
    "values",
    "table",
    "natural_frequency_rows",
    "one_dof_cases",
    "two_dof_cases",
    "period_diagram_rows",
    "correction",
    "SOURCE",
]

#: Where the data came from, for citations in the book.
SOURCE = "shared/thesis/published_values.json (transcribed from the thesis's OCR text)"

_NATURAL_FREQUENCY_TABLES = ("3.1", "3.10", "3.19")
_PERIOD_DIAGRAM_TABLES = ("3.5", "3.9", "3.14", "3.18", "3.23", "3.27")


@lru_cache(maxsize=1)
def _load() -> dict:
    data = resources.files("bouncing.book").joinpath("data/published_values.json")
    return json.loads(data.read_text("utf-8"))


def values() -> dict:
    """The whole transcription of the thesis's published values.

    Returns
    -------
    dict
        A copy: callers may modify it.
    """
    return copy.deepcopy(_load())


def table(number: str) -> dict:
    """One table of the thesis by its number.

    Parameters
    ----------
    number : str
        E.g. ``"3.2"``.

    Returns
    -------
    dict
        The table as transcribed (a copy).
    """
    key = "table_" + str(number).replace(".", "_")
    data = _load()
    if key not in data:
        tables = sorted(k[6:].replace("_", ".") for k in data if k.startswith("table_"))
        raise ValueError(f"number must be a thesis table ({', '.join(tables)}), got {number!r}")
    return copy.deepcopy(data[key])


def natural_frequency_rows() -> list[dict]:
    """Rows of Tables 3.1, 3.10 and 3.19.

    Returns
    -------
    list of dict
        Natural frequencies in Hz of systems a (``a1``, ``a2``), b and c, with
        the table, ``h`` and ``K2``.
    """
    rows = []
    for number in _NATURAL_FREQUENCY_TABLES:
        tab = table(number)
        for row in tab["rows"]:
            rows.append(
                {
                    "table": number,
                    "h": tab["h_m"],
                    "K2": row["K2_N_per_m"],
                    "a1": row["omega_a1_hz"],
                    "a2": row["omega_a2_hz"],
                    "b": row["omega_b_hz"],
                    "c": row["omega_c_hz"],
                }
            )
    return rows


def one_dof_cases() -> list[dict]:
    """The six one-DOF cases of Section 2.3 (Figures 2.2-2.4).

    Returns
    -------
    list of dict
        Figure, h, M, K, the thesis's behaviour and, where the caption was
        misprinted, the printed caption and the OCR notes.
    """
    return [
        {
            "figure": c["figure"],
            "h": c["h_m"],
            "M": c["M_kg"],
            "K": c["K_N_per_m"],
            "behaviour": c["behaviour"],
            "printed_caption": c.get("printed_caption"),
            "ocr_notes": c.get("ocr_notes", []),
        }
        for c in _load()["chapter_2_one_dof_cases"]["cases"]
    ]


def two_dof_cases() -> list[dict]:
    """The six two-DOF cases of Section 2.5 (Figures 2.6-2.11).

    Returns
    -------
    list of dict
        Figure, h, K2 and the thesis's verdict (``"chaotic"`` or
        ``"repeated bouncing"``).
    """
    return [
        {
            "figure": c["figure"],
            "h": c["h_m"],
            "K2": c["K2_N_per_m"],
            "behaviour": c["behaviour"],
            "ocr_notes": c.get("ocr_notes", []),
        }
        for c in _load()["chapter_2_two_dof_cases"]["cases"]
    ]


def period_diagram_rows() -> list[dict]:
    """Tables 3.5, 3.9, 3.14, 3.18, 3.23 and 3.27: the one-DOF periods.

    One-DOF (M = 11 kg, K = K2) ground- and flight-mode periods (s) read from
    the period diagrams and the frequencies the thesis prints for them (Hz).

    Returns
    -------
    list of dict
    """
    rows = []
    for number in _PERIOD_DIAGRAM_TABLES:
        tab = table(number)
        case = tab["case"]
        rows.append(
            {
                "table": number,
                "figure": tab["figure"],
                "h": case["h_m"],
                "M": case["M_kg"],
                "K": case["K_N_per_m"],
                "ground_period": tab["ground"]["period_s"],
                "ground_f": tab["ground"]["f_hz"],
                "flight_period": tab["flight"]["period_s"],
                "flight_f": tab["flight"]["f_hz"],
                "flight_consistent": tab["flight"]["consistent"],
                "ground_consistent": tab["ground"]["consistent"],
                "notes": tab.get("ocr_notes", []),
            }
        )
    return rows


def correction(correction_id: str) -> dict:
    """One recorded correction of the transcription by its id.

    Parameters
    ----------
    correction_id : str
        ``OCR-..``, ``FFT-..`` or ``TH-..``.

    Returns
    -------
    dict
    """
    data = _load()
    for key in ("ocr_corrections", "fft_bin_corrections", "thesis_internal_inconsistencies"):
        for item in data[key]:
            if item["id"] == correction_id:
                return copy.deepcopy(item)
    raise ValueError(f"correction_id must be a recorded correction id, got {correction_id!r}")


def verdict_cases() -> list[dict]:
    """Every two-DOF case the thesis gives a verdict on.

    Chapter 2's six, the six chaotic selections of Chapter 3, the Section 4.2
    examples and the two verification cases of Section 3.6.

    Returns
    -------
    list of dict
        ``K2``, ``h``, ``source`` and ``thesis`` (its verdict), by height then K2.
    """
    cases = {}
    data = values()

    def add(k2, h, source, verdict):
        cases.setdefault((float(k2), h), {"source": source, "thesis": verdict})

    for c in two_dof_cases():
        add(c["K2"], c["h"], f"Figure {c['figure']}", c["behaviour"])
    for g in data["chapter_3_selected_chaotic_K2"]["by_height"]:
        for k in g["K2_N_per_m"]:
            add(k, g["h_m"], f"Section {g['section']}", "chaotic")
    for f in data["chapter_4_spring_selection"]["figures"]:
        add(f["K2_N_per_m"], f["h_m"], f"Figure {f['figure']}", "repeated bouncing")
    for v in data["section_3_6_verification"]["cases"]:
        word = "chaotic" if v["thesis_conclusion"].startswith("chaotic") else "repeated bouncing"
        add(v["K2_N_per_m"], v["h_m"], "Section 3.6", word)
    order = sorted(cases, key=lambda key: (key[1], key[0]))
    return [{"K2": k, "h": h, **cases[(k, h)]} for k, h in order]
