"""Start-up of the package and its command line, each a fresh interpreter.

Medians of five runs, each against the bare interpreter started the same way
(``python -c pass``) in this process: ``import bouncing``, ``python -m
bouncing --help``, ``import bouncing.solvers`` (numba and the compiled
kernels) and the book's registry (``bouncing.book.comparisons.sections()``, which
loads every page). Targets on the 2-core reference machine: the import at
most 1.0 s and the help at most 0.8 s.

    .venv/bin/python benchmarks/bench_startup.py
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _timing import median_time  # noqa: E402

CASES = {
    "python -c pass (baseline)": ["-c", "pass"],
    "import bouncing": ["-c", "import bouncing"],
    "python -m bouncing --help": ["-m", "bouncing", "--help"],
    "import bouncing.solvers": ["-c", "import bouncing.solvers"],
    "the book's registry (every page)": [
        "-c",
        "import bouncing.book.comparisons as c; c.sections()",
    ],
}


def main() -> None:
    base = None
    for name, args in CASES.items():
        seconds, _ = median_time(
            lambda a=args: subprocess.run([sys.executable, *a], check=True, capture_output=True)
        )
        base = base or seconds
        print(f"{name:36s} {seconds:6.2f} s   ({seconds / base:5.1f}x the bare interpreter)")


if __name__ == "__main__":
    main()
