"""Tests of tests/mutation_state.py: `make mutation`'s results saved and restored."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import mutation_state  # noqa: E402


def _meta(root, codes, hashes):
    """Write one mutmut meta file of bouncing/m.py under root."""
    meta = root / "bouncing" / "m.py.meta"
    meta.parent.mkdir(parents=True, exist_ok=True)
    meta.write_text(json.dumps({"exit_code_by_key": codes, "hash_by_function_name": hashes,
                                "type_check_error_by_key": {}, "durations_by_key": {"x": 1.0},
                                "estimated_durations_by_key": {}}))  # fmt: skip
    return meta


@pytest.fixture
def tests_dir(tmp_path):
    """A tests directory of one test file."""
    tests = tmp_path / "tests"
    tests.mkdir()
    (tests / "test_a.py").write_text("def test_a():\n    assert 1\n")
    return tests


def test_a_saved_state_restores_the_killed_and_the_survivors_not_timeouts(tmp_path, tests_dir):
    """Save then restore under the same tests gives back the killed (1) and surviving (0)
    mutants and the function hashes; a timeout (-24) and the not-run stay out."""
    codes = {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_2": -24, "m.x_f__mutmut_3": 0,
             "m.x_f__mutmut_4": None}  # fmt: skip
    _meta(tmp_path / "a", codes, {"f": "abc"})
    state = tmp_path / "state.json"
    assert mutation_state.save(tmp_path / "a", state, tests_dir) == 3
    assert mutation_state.restore(tmp_path / "b", state, tests_dir) == 2
    back = json.loads((tmp_path / "b" / "bouncing" / "m.py.meta").read_text())
    assert back["exit_code_by_key"] == {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_3": 0}
    assert back["hash_by_function_name"] == {"f": "abc"}
    assert set(back) == {"exit_code_by_key", "hash_by_function_name", "type_check_error_by_key",
                         "durations_by_key", "estimated_durations_by_key"}  # fmt: skip


def test_under_changed_tests_the_survivors_are_dropped_and_the_killed_kept(tmp_path, tests_dir):
    """A test file edited after the save: the survivor and the timeout are dropped (they
    run again), the killed mutants (1 and a crash, -11) are restored."""
    _meta(tmp_path / "a", {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_2": -24,
                           "m.x_f__mutmut_3": 0, "m.x_f__mutmut_4": -11}, {"f": "abc"})  # fmt: skip
    state = tmp_path / "state.json"
    mutation_state.save(tmp_path / "a", state, tests_dir)
    (tests_dir / "test_a.py").write_text("def test_a():\n    assert 2\n")
    assert mutation_state.restore(tmp_path / "b", state, tests_dir) == 2
    back = json.loads((tmp_path / "b" / "bouncing" / "m.py.meta").read_text())
    assert back["exit_code_by_key"] == {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_4": -11}


def test_the_tests_hash_sees_test_files_and_conftest_only(tests_dir):
    """Editing a test file or conftest.py changes the hash; another file does not."""
    first = mutation_state.tests_hash(tests_dir)
    (tests_dir / "helper.txt").write_text("x")
    assert mutation_state.tests_hash(tests_dir) == first
    (tests_dir / "conftest.py").write_text("")
    assert mutation_state.tests_hash(tests_dir) != first


def test_restore_keeps_results_already_in_place(tmp_path, tests_dir, capsys):
    """A mutants/ that already holds results is newer than the state: restore refuses,
    and the command says so and leaves the file as it was."""
    meta = _meta(tmp_path / "a", {"m.x_f__mutmut_1": 1}, {"f": "abc"})
    state = tmp_path / "state.json"
    mutation_state.save(tmp_path / "a", state, tests_dir)
    with pytest.raises(FileExistsError, match="already holds mutmut results"):
        mutation_state.restore(tmp_path / "a", state, tests_dir)
    before = meta.read_text()
    assert mutation_state.main(["restore", "--root", str(tmp_path / "a"),
                                "--state", str(state)]) == 0  # fmt: skip
    assert "kept the results in place" in capsys.readouterr().out
    assert meta.read_text() == before
    assert mutation_state.main(["restore", "--state", str(tmp_path / "none.json")]) == 0
    assert "every mutant runs" in capsys.readouterr().out


def test_a_survivor_listed_as_equivalent_is_kept_under_changed_tests(tmp_path, tests_dir):
    """Under edited tests the listed equivalent survivor is restored with the killed one,
    the unlisted survivor dropped."""
    _meta(tmp_path / "a", {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_2": 0, "m.x_f__mutmut_3": 0},
          {"f": "abc"})  # fmt: skip
    state, listed = tmp_path / "state.json", tmp_path / "equivalent.txt"
    listed.write_text("# reasons\nm.x_f__mutmut_3 | a zip whose lengths agree\n")
    mutation_state.save(tmp_path / "a", state, tests_dir)
    (tests_dir / "test_a.py").write_text("def test_a():\n    assert 2\n")
    assert mutation_state.restore(tmp_path / "b", state, tests_dir, listed) == 2
    back = json.loads((tmp_path / "b" / "bouncing" / "m.py.meta").read_text())
    assert back["exit_code_by_key"] == {"m.x_f__mutmut_1": 1, "m.x_f__mutmut_3": 0}
    assert mutation_state.equivalent(listed) == {"m.x_f__mutmut_3": "a zip whose lengths agree"}
    assert mutation_state.equivalent(tmp_path / "none.txt") == {}


def test_a_mutants_tests_run_file_by_file_the_quickest_first(tmp_path):
    """Files in order of their summed time, tests by their own, unknown ones as 0 s."""
    import conftest  # noqa: PLC0415  (pytest's own copy: tests/ is on the path)

    class Item:
        def __init__(self, nodeid):
            self.nodeid, self.path = nodeid, Path(nodeid.partition("::")[0])

    names = ["a.py::slow", "b.py::one", "a.py::fast", "b.py::two", "a.py::new", "c.py::x"]
    seconds = {"a.py::slow": 34.0, "a.py::fast": 0.1, "b.py::one": 2.0, "b.py::two": 1.0,
               "c.py::x": 2.0}  # fmt: skip
    order = [item.nodeid for item in conftest.quickest_first([Item(n) for n in names], seconds)]
    # c (2 s), b (3 s), a (34.1 s); a test without a time first; ties keep collection order
    assert order == ["c.py::x", "b.py::two", "b.py::one", "a.py::new", "a.py::fast", "a.py::slow"]
    assert [i.nodeid for i in conftest.quickest_first([Item(n) for n in names], {})] == [
        "a.py::slow", "a.py::fast", "a.py::new", "b.py::one", "b.py::two", "c.py::x"]  # fmt: skip
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": seconds}))
    assert conftest._mutmut_durations(tmp_path) == seconds
    assert conftest._mutmut_durations(tmp_path / "none") == {}


def test_a_mutants_test_may_take_a_floor_plus_twenty_times_its_unmutated_time():
    """15 s for a test that took no time, and 20 x the recorded time above it, rounded up."""
    import conftest  # noqa: PLC0415

    assert conftest.mutant_test_limit(0.0) == 15
    assert conftest.mutant_test_limit(1.2) == 39
    assert conftest.mutant_test_limit(0.01) == 16


def test_a_mutants_test_that_outlasts_its_limit_fails_and_others_are_not_timed(
    tmp_path, monkeypatch
):
    """Under a mutant, a call or a set-up past its limit raises TimeoutError and the alarm
    is gone afterwards (a set-up gets the floor, a call its recorded time's limit);
    without a mutant (or in mutmut's stats run) no alarm is set at all."""
    import signal  # noqa: PLC0415
    import time  # noqa: PLC0415
    import types  # noqa: PLC0415

    import conftest  # noqa: PLC0415

    item = types.SimpleNamespace(config=types.SimpleNamespace(rootpath=tmp_path), nodeid="t")
    (tmp_path / "mutmut-stats.json").write_text(json.dumps({"duration_by_test": {"t": 0.1}}))
    monkeypatch.setattr(conftest, "MUTANT_TEST_FLOOR", 1)
    phases = (conftest.pytest_runtest_setup, conftest.pytest_runtest_call)
    for mutant in ("", "stats"):
        monkeypatch.setenv("MUTANT_UNDER_TEST", mutant)
        for phase in phases:
            wrapped = phase(item)
            next(wrapped)
            assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
            wrapped.close()
    monkeypatch.setenv("MUTANT_UNDER_TEST", "m.x_f__mutmut_1")
    for phase, limit in zip(phases, (1, 3), strict=True):
        wrapped = phase(item)
        next(wrapped)
        assert limit - 1 < signal.getitimer(signal.ITIMER_REAL)[0] <= limit
        with pytest.raises(TimeoutError, match=f"^test took longer than {limit} s$"):
            time.sleep(limit + 2)
        wrapped.close()
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
