"""The mutation score of `make mutation`, per module: what mutmut recorded in mutants/.

Killed mutants (a test failed, a timeout or a crash: the change did not pass
unnoticed) over the mutants that were run; mutants no test reaches count as
survivors, and ones not yet run are listed apart. Usage, after `mutmut run`:
``python tests/mutation_report.py [--survivors]``.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

from mutmut.stats import status_by_exit_code

CAUGHT = {"killed", "timeout", "segfault", "caught by type check"}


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
    total = Counter()
    print(f"{'module':46} {'run':>6} {'killed':>7} {'score':>7} {'not run':>8}")
    for module, by_name in table.items():
        counts = Counter(by_name.values())
        run = sum(n for status, n in counts.items() if status != "not checked")
        caught = sum(counts[s] for s in CAUGHT)
        total.update(run=run, caught=caught, pending=counts["not checked"])
        score = f"{100 * caught / run:.1f} %" if run else "-"
        print(f"{module:46} {run:6d} {caught:7d} {score:>7} {counts['not checked']:8d}")
    score = f"{100 * total['caught'] / total['run']:.1f} %" if total["run"] else "-"
    print(f"{'all':46} {total['run']:6d} {total['caught']:7d} {score:>7} {total['pending']:8d}")
    if args.survivors:
        for by_name in table.values():
            for name, status in by_name.items():
                if status not in CAUGHT and status != "not checked":
                    print(f"{status:12} {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
