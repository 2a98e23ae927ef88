"""The ``python -m bouncing`` command line."""

from __future__ import annotations

import argparse
import sys

from . import reproduce

__all__ = ["main"]


def _reproduce(args) -> int:
    try:
        table = reproduce.table(args.section)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        n = reproduce.write_json(args.json, args.section)
        print(f"wrote {n} records to {args.json}")
    else:
        print(table)
    return 0


def main(argv=None) -> int:
    """Run the command line; return the exit status."""
    parser = argparse.ArgumentParser(prog="python -m bouncing", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="list every thesis value beside this book's")
    rep.add_argument("--section", help="only this section (e.g. chapter2, chapter3, appendix_b)")
    rep.add_argument("--json", metavar="FILE", help="write the records as JSON to FILE")
    rep.set_defaults(func=_reproduce)
    args = parser.parse_args(argv)
    return args.func(args)
