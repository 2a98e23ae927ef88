"""Carry `make mutation`'s results from one machine to the next.

The whole run takes more hours of the 2 cores than one working session has, and
mutmut keeps its results in mutants/, which a fresh checkout lacks. ``save``
writes each source file's results (mutmut's ``*.py.meta``: an exit code per mutant
and a hash per function) to ``mutation_state.json`` beside this file, to be
committed; ``restore`` writes them back into mutants/ before ``mutmut run``.

mutmut itself runs again every mutant whose function's source changed since (it
compares the hashes), so a restored result stands only for unchanged code. The
state also records a hash of the test files it was run with: restored under other
tests, the survivors are dropped, so they run again against the new tests, while
killed mutants stay killed, and so do the survivors listed as equivalent
(``mutation_equivalent.txt``; each would run all its tests again for nothing).
Timeouts are always dropped: a mutant's time limit is a multiple of its tests'
time, and a busy machine turns slow tests into timeouts
(252 of the first 982 results here, with notebooks on both cores), so they run
again. Usage:
``python tests/mutation_state.py save|restore [--root mutants] [--state FILE]``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

#: The committed state, beside this file.
STATE = Path(__file__).with_name("mutation_state.json")
#: The survivors judged equivalent, with the reason: "name | reason" per line.
EQUIVALENT = Path(__file__).with_name("mutation_equivalent.txt")
TESTS = Path(__file__).parent
#: mutmut's exit code of a mutant that no test caught
SURVIVED = 0
#: mutmut's exit codes that a restore keeps whatever the tests: killed by a failing
#: test (1, 3), a crash (-11, -9), caught by the type check (37)
KEPT = {1, 3, -11, -9, 37}


def tests_hash(tests: Path = TESTS) -> str:
    """A hash of the test files (``test_*.py``, ``conftest.py``), in name order."""
    digest = hashlib.sha256()
    for path in sorted([*tests.glob("test_*.py"), *tests.glob("conftest.py")]):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def equivalent(path: Path | None = None) -> dict[str, str]:
    """Mutant name to the reason it is equivalent ("#" starts a comment line)."""
    path = EQUIVALENT if path is None else path
    if not path.exists():
        return {}
    out = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            name, _, reason = line.partition("|")
            out[name.strip()] = reason.strip()
    return out


def save(root: Path, state: Path = STATE, tests: Path = TESTS) -> int:
    """Write the results under ``root`` to ``state``; return the number of mutants run."""
    files, run = {}, 0
    for meta in sorted(root.rglob("*.py.meta")):
        data = json.loads(meta.read_text())
        codes = {k: v for k, v in sorted(data["exit_code_by_key"].items()) if v is not None}
        run += len(codes)
        files[str(meta.relative_to(root)).removesuffix(".meta")] = {
            "hash_by_function_name": dict(sorted(data.get("hash_by_function_name", {}).items())),
            "exit_code_by_key": codes,
        }
    text = json.dumps({"tests": tests_hash(tests), "files": files}, indent=1)
    state.write_text(text + "\n", encoding="utf-8")
    return run


def restore(
    root: Path, state: Path = STATE, tests: Path = TESTS, listed: Path | None = None
) -> int:
    """Write ``state``'s results into ``root`` as mutmut's meta files: the caught
    ones of KEPT, and the survivors if the tests are unchanged or the survivor is
    listed as equivalent in ``listed`` (EQUIVALENT by default: equivalent whatever
    the tests, it would only run all its tests again; taken off the list, it runs
    again); return the number of results restored.

    Raises
    ------
    FileExistsError
        If ``root`` already holds results: they are newer than the state.
    """
    if any(root.rglob("*.py.meta")):
        raise FileExistsError(f"{root}/ already holds mutmut results; remove it to restore")
    saved = json.loads(state.read_text(encoding="utf-8"))
    same_tests = saved["tests"] == tests_hash(tests)
    same = equivalent(listed)
    n = 0
    for path, data in saved["files"].items():
        codes = {k: v for k, v in data["exit_code_by_key"].items()
                 if v in KEPT or (v == SURVIVED and (same_tests or k in same))}  # fmt: skip
        n += len(codes)
        meta = root / (path + ".meta")
        meta.parent.mkdir(parents=True, exist_ok=True)
        meta.write_text(json.dumps({
            "exit_code_by_key": codes, "hash_by_function_name": data["hash_by_function_name"],
            "type_check_error_by_key": {}, "durations_by_key": {},
            "estimated_durations_by_key": {},
        }))  # fmt: skip
    return n


def main(argv=None) -> int:
    """Run ``save`` or ``restore`` and say how many results moved."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=("save", "restore"))
    parser.add_argument("--root", type=Path, default=Path("mutants"))
    parser.add_argument("--state", type=Path, default=STATE)
    args = parser.parse_args(argv)
    if args.action == "save":
        print(f"saved {save(args.root, args.state)} mutants' results to {args.state}")
        return 0
    if not args.state.exists():
        print(f"no saved state at {args.state}: every mutant runs")
        return 0
    try:
        print(f"restored {restore(args.root, args.state)} mutants' results from {args.state}")
    except FileExistsError as err:
        print(f"kept the results in place: {err}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
