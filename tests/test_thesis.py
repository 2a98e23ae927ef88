"""Tests of bouncing.book.thesis: the transcription is read, never re-typed."""

import json
from pathlib import Path

import pytest

from bouncing.book import thesis

SHARED = Path(__file__).resolve().parents[2] / "shared" / "thesis" / "published_values.json"


def test_table_lookup():
    """table() returns the transcription's table by number."""
    t = thesis.table("3.2")
    assert t["most_dominant"] == {"flight_hz": 2.832, "ground_hz": 1.1719}


def test_table_rejects_unknown_numbers():
    """An unknown table number raises ValueError listing the valid ones."""
    with pytest.raises(ValueError, match=r"number must be a thesis table \(3\.1, "):
        thesis.table("9.9")


def test_values_are_copies():
    """Mutating a returned dict does not change the data."""
    thesis.values()["table_3_1"]["rows"].clear()
    assert len(thesis.table("3.1")["rows"]) == 2


def test_case_lists():
    """Six one-DOF, six two-DOF cases, six natural-frequency rows, six period tables."""
    assert len(thesis.one_dof_cases()) == 6
    assert [c["K2"] for c in thesis.two_dof_cases()] == [575, 1900, 1860, 3080, 430, 2010]
    assert len(thesis.natural_frequency_rows()) == 6
    assert [r["table"] for r in thesis.period_diagram_rows()] == [
        "3.5",
        "3.9",
        "3.14",
        "3.18",
        "3.23",
        "3.27",
    ]


def test_corrections():
    """Corrections are looked up by id; OCR-01 is the 1990 -> 1900 N/m caption."""
    assert thesis.correction("OCR-01")["corrected"] == "(b) K = 1900 N/m"
    with pytest.raises(ValueError, match="correction_id"):
        thesis.correction("XYZ-99")


@pytest.mark.skipif(not SHARED.exists(), reason="shared/ transcription not beside the checkout")
def test_project_copy_matches_shared_transcription():
    """The project's data file is an unmodified copy of the shared transcription."""
    assert json.loads(SHARED.read_text("utf-8")) == thesis.values()
