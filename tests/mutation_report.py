"""The mutation score of `make mutation`, per module: what mutmut recorded in mutants/.

Killed mutants (a test failed, a crash, or the type check refused it: the change
did not pass unnoticed) over the mutants run to a verdict; mutants no test reaches
count as survivors. Timeouts are listed apart and left out of the score: a
mutant's limit is a few times its tests' time in mutmut's first pass (plus
pyproject's ``timeout_constant``), where earlier tests had already filled the
results cache, so a mutant whose tests must compute the comparison registry
afresh (3 min here) times out whatever it changed. Mutants not yet run are listed
apart too.
Usage, after `mutmut run`: ``python tests/mutation_report.py [--survivors]``.

Survivors judged equivalent (no test can tell them from the code: a ``strict=``
of a zip whose lengths agree by construction, ``float("INF")`` for
``float("inf")``) are listed with the reason in ``mutation_equivalent.txt``
beside this file, one ``name | reason`` per line; the report scores the run
with and without them, names any listed mutant that a test has caught after
all, and ``--survivors`` prints each survivor's reason or "-" where none is
written.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

from mutation_state import EQUIVALENT, equivalent
from mutmut.stats import status_by_exit_code

#: mutmut's statuses of a mutant that a test or a check caught
CAUGHT = {"killed", "segfault", "caught by type check"}
#: statuses that are no verdict: not run yet, or stopped at the time limit
OPEN = {"not checked", "timeout"}


def statuses(root: Path) -> dict[str, dict[str, str]]:
    """Module path to {mutant name: mutmut's status}."""
    out = {}
    for meta in sorted(root.rglob("*.py.meta")):
        codes = json.loads(meta.read_text())["exit_code_by_key"]
        if codes:
            module = str(meta.relative_to(root)).removesuffix(".meta")
            out[module] = {name: status_by_exit_code[code] for name, code in codes.items()}
    return out


def main(argv=None) -> int:
    """Print the table; 0 even below target (a report, not a gate)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=Path("mutants"))
    parser.add_argument("--survivors", action="store_true", help="list every survivor too")
    args = parser.parse_args(argv)
    table = statuses(args.root)
    if not table:
        print(f"no mutmut results under {args.root}/: run `make mutation` first")
        return 1
    same = equivalent(EQUIVALENT)
    total = Counter()
    print(f"{'module':46} {'run':>6} {'killed':>7} {'score':>7} {'equiv':>6} {'timeout':>8} "
          f"{'not run':>8}")  # fmt: skip
    for module, by_name in table.items():
        counts = Counter(by_name.values())
        run = sum(n for status, n in counts.items() if status not in OPEN)
        caught = sum(counts[s] for s in CAUGHT)
        equiv = sum(n in same for n, s in by_name.items() if s not in CAUGHT | OPEN)
        total.update(run=run, caught=caught, equiv=equiv, timeout=counts["timeout"],
                     pending=counts["not checked"])  # fmt: skip
        score = f"{100 * caught / run:.1f} %" if run else "-"
        print(f"{module:46} {run:6d} {caught:7d} {score:>7} {equiv:6d} {counts['timeout']:8d} "
              f"{counts['not checked']:8d}")  # fmt: skip
    score = f"{100 * total['caught'] / total['run']:.1f} %" if total["run"] else "-"
    print(f"{'all':46} {total['run']:6d} {total['caught']:7d} {score:>7} {total['equiv']:6d} "
          f"{total['timeout']:8d} {total['pending']:8d}")  # fmt: skip
    if total["run"] > total["equiv"]:
        print(f"score without the equivalent survivors: "
              f"{100 * total['caught'] / (total['run'] - total['equiv']):.1f} %")  # fmt: skip
    stale = sorted(n for by_name in table.values() for n, s in by_name.items()
                   if s in CAUGHT and n in same)  # fmt: skip
    if stale:  # a listed reason that a test has since disproved
        print(f"listed as equivalent but caught ({len(stale)}): {', '.join(stale)}")
    if args.survivors:
        for by_name in table.values():
            for name, status in by_name.items():
                if status not in CAUGHT | OPEN:
                    print(f"{status:12} {name} | {same.get(name, '-')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
