"""Tests of tests/mutation_report.py: the score of `make mutation` read back from mutmut's files."""

import json
import sys
from pathlib import Path

import pytest

pytest.importorskip("mutmut")  # installed by `make mutation` only

sys.path.insert(0, str(Path(__file__).parent))

import mutation_report  # noqa: E402


def test_report_scores_each_module_with_and_without_the_equivalent_survivors(
    tmp_path, capsys, monkeypatch
):
    """Two killed, one timeout, two survivors (one documented as equivalent) and one not
    run: the timeout is no verdict, so 2 of 4 caught (50 %), 2 of 3 without the
    equivalent one (66.7 %); a killed mutant listed as equivalent is named; --survivors
    prints each survivor with its reason or "-"."""
    meta = tmp_path / "mutants" / "bouncing" / "m.py.meta"
    meta.parent.mkdir(parents=True)
    codes = {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_2": 1, "m.x_f__mutmut_3": -24,
             "m.x_f__mutmut_4": 0, "m.x_f__mutmut_5": 0, "m.x_f__mutmut_6": None}  # fmt: skip
    meta.write_text(json.dumps({"exit_code_by_key": codes}))
    same = tmp_path / "equivalent.txt"
    same.write_text("# comment\nm.x_f__mutmut_5 | zip lengths agree\nm.x_f__mutmut_2 | no\n",
                    encoding="utf-8")  # fmt: skip
    assert mutation_report.equivalent(same) == {"m.x_f__mutmut_5": "zip lengths agree",
                                                "m.x_f__mutmut_2": "no"}  # fmt: skip
    monkeypatch.setattr(mutation_report, "EQUIVALENT", same)
    assert mutation_report.main(["--root", str(tmp_path / "mutants"), "--survivors"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split() == ["bouncing/m.py", "4", "2", "50.0", "%", "1", "1", "1"]
    assert out[3] == "score without the equivalent survivors: 66.7 %"
    assert out[4] == "listed as equivalent but caught (1): m.x_f__mutmut_2"
    assert out[5:] == ["survived     m.x_f__mutmut_4 | -",
                       "survived     m.x_f__mutmut_5 | zip lengths agree"]  # fmt: skip
    assert mutation_report.equivalent(tmp_path / "none.txt") == {}
