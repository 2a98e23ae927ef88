"""The ``python -m bouncing`` command line."""

from __future__ import annotations

import argparse
import csv
import os
import sys
from pathlib import Path

import numpy as np

# Each command imports what it uses when it runs (PLC0415 below), so `--help` and a
# bad argument answer at once, and `sweep` never loads the map engine or the book.

__all__ = ["main", "parse_range", "text_progress"]


def parse_range(text: str) -> np.ndarray:
    """Parse the ``--k2`` range ``start:stop:step`` (stop included) of ``sweep`` and ``lyapunov``.

    Parameters
    ----------
    text : str
        The range, e.g. ``"100:4000:5"``.

    Returns
    -------
    ndarray
        ``start, start + step, ...`` up to and including ``stop``
        (:func:`bouncing.maps.grid.parse_range`, the one parser).

    Raises
    ------
    ValueError
        For malformed, non-finite or empty ranges and steps <= 0.
    """
    from .maps.grid import parse_range as parse_values  # noqa: PLC0415

    return parse_values("range", text, single=False)


def text_progress(stream=sys.stderr):
    """A progress callback drawing a tqdm bar (count, rate and ETA) on ``stream``.

    Parameters
    ----------
    stream : file, optional
        Where to draw (standard error by default).

    Returns
    -------
    callable
        ``report(done, total)``; the bar closes when ``done == total``.
    """
    bar = None

    def report(done, total):
        nonlocal bar
        if bar is None:
            from tqdm import tqdm  # noqa: PLC0415

            bar = tqdm(total=total, unit="drop", file=stream, dynamic_ncols=True)
        bar.update(done - bar.n)
        if done >= total:
            bar.close()

    return report


def _check_writable(option: str, path: str) -> None:
    """Refuse, before any work, an output file that cannot be written (ValueError naming it)."""
    target = Path(path)
    parent = target.parent  # Path("x.csv").parent is Path(".")
    if target.is_dir():
        problem = "it is a directory"
    elif not parent.exists():
        problem = f"no directory {parent}"
    elif not parent.is_dir():
        problem = f"{parent} is not a directory"
    elif not os.access(parent, os.W_OK) or (target.exists() and not os.access(target, os.W_OK)):
        problem = "permission denied"
    else:
        return
    raise ValueError(f"{option}: cannot write {path} ({problem})")


def _write_failed(option: str, path: str, exc: OSError) -> int:
    """The one-line error and status 2 for an output file that could not be written after all."""
    print(f"error: {option}: cannot write {path} ({exc.strerror or exc})", file=sys.stderr)
    return 2


def _reproduce(args) -> int:
    from .book import comparisons  # noqa: PLC0415  (the book's registry, filled by its pages)
    from .book.comparisons.evidence import headline  # noqa: PLC0415

    try:
        if args.json:
            _check_writable("json", args.json)
        table = comparisons.table(args.section)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        try:
            n, k = comparisons.write_json(args.json, args.section)
        except OSError as exc:
            return _write_failed("json", args.json, exc)
        print(f"wrote {n} records and {k} inference items to {args.json}")
    else:
        print(table)
        for item in comparisons.inference(args.section):
            print(_inference_line(item))
    print("\n".join(headline(table.comparisons, comparisons.in_sample()).lines()))
    return 0


def _inference_line(item) -> str:
    lo, hi = item.consistent_range or (0.0, 0.0)
    rng = f"; every thesis verdict holds for cut-offs between {lo:.4g} and {hi:.4g}"
    rng = rng if item.consistent_range is not None else ""
    held = "none" if item.held_out is None else f"{item.held_out:.0%}"  # all fitted on
    return (
        f"inference {item.name}: chosen {item.chosen}; in sample {item.in_sample:.0%}, "
        f"held out {held}, chance {item.chance:.0%} (n = {item.n}){rng}"
    )


def _sweep(args) -> int:
    from ._imports import quick_kernels  # noqa: PLC0415

    try:
        k2 = parse_range(args.k2)
        _check_writable("out", args.out)
        step = {} if args.dt is None else {"dt": args.dt}  # None: the thesis's step
        with quick_kernels():  # numba and the sweep's kernels, with the least start-up
            from .sweep import sweep  # noqa: PLC0415

            result = sweep(k2, args.h, duration=args.duration, **step, **_batching(k2, args))
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    rows = [[f"{k:.10g}", f"{s:.10g}", f"{a:.10g}"]
            for k, s, a in zip(result.K2, result.sum_std, result.area, strict=True)]  # fmt: skip
    try:
        _write_csv(args.out, ["K2_N_per_m", "sum_std_m", "area_m2_per_s"], rows)
    except OSError as exc:
        return _write_failed("out", args.out, exc)
    print(
        f"wrote {result.K2.size} drops (h = {result.h} m, band {result.band} m/s, "
        f"{result.duration} s each) to {args.out}"
    )
    return 0


def _lyapunov(args) -> int:
    from .lyapunov import classify, lyapunov_exponents  # noqa: PLC0415
    from .models import THESIS_TWO_DOF  # noqa: PLC0415

    try:
        k2 = parse_range(args.k2)
        _check_writable("out", args.out)
        result = lyapunov_exponents(
            THESIS_TWO_DOF, args.h, args.duration, args.method, K2=k2, **_batching(k2, args)
        )
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    rows = [[f"{k:.10g}", f"{lam:.10g}", f"{half:.10g}", classify(lam, half)]
            for k, lam, half in zip(result.K2, result.exponent, result.exponent_half,
                                    strict=True)]  # fmt: skip
    try:
        _write_csv(args.out, ["K2_N_per_m", "exponent_per_s", "exponent_half_per_s", "label"], rows)
    except OSError as exc:
        return _write_failed("out", args.out, exc)
    print(
        f"wrote {result.K2.size} exponents (h = {args.h} m, {result.duration} s each, "
        f"method {result.method}) to {args.out}"
    )
    return 0


def _write_csv(path: str, header: list, rows: list) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)


def _orbit(args) -> int:
    from .models import TwoDOF  # noqa: PLC0415
    from .orbits import periodic_orbit  # noqa: PLC0415

    try:
        guess = None if args.guess is None else [float(v) for v in args.guess.split(",")]
        orbit = periodic_orbit(TwoDOF(K2=args.k2, C2=args.c2), args.h, args.touchdowns, guess)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    mult = ", ".join(f"{m.real:+.6f}{m.imag:+.6f}j" for m in orbit.multipliers)
    print(
        f"period-{orbit.touchdowns} orbit of K2 = {args.k2:g} N/m at the energy of h = "
        f"{args.h:g} m\n"
        f"state at touchdown: x1 = {orbit.x[0]:+.9f} m, x2 = {orbit.x[1]:+.9f} m, "
        f"v1 = {orbit.v[0]:+.9f} m/s, v2 = {orbit.v[1]:+.9f} m/s\n"
        f"period {orbit.period:.9f} s; multipliers {mult} (|product - 1| = "
        f"{abs(np.prod(orbit.multipliers) - 1):.1e}); {orbit.stability}\n"
        f"lowest foot point {orbit.lowest:+.6f} m; Newton: {orbit.steps} steps, relative "
        f"residual {orbit.residual:.1e}"
    )
    return 0


def _branches(args) -> int:
    import json  # noqa: PLC0415

    from .models import THESIS_TWO_DOF  # noqa: PLC0415
    from .orbits import branches  # noqa: PLC0415

    try:
        try:
            interval = tuple(float(p) for p in args.k2.split(":"))
        except ValueError:
            interval = ()
        if len(interval) != 2:
            raise ValueError(f"k2 must be low:high in N/m (e.g. 100:4000), got {args.k2!r}")
        if args.json:
            _check_writable("json", args.json)
        found = branches(THESIS_TWO_DOF, args.h, interval, args.period, seeds=args.seeds)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for b in found:
        ends = " and ".join(f"{e.kind} at {e.K2:.3f}" for e in b.ends)
        bifs = ", ".join(f"{x.kind} {x.K2:.6f}" for x in b.bifurcations) or "none"
        print(f"period {b.period}: K2 {b.K2.min():.3f}-{b.K2.max():.3f} N/m, ends {ends}; "
              f"bifurcations: {bifs}")  # fmt: skip
    if args.json:
        try:
            with open(args.json, "w", encoding="utf-8") as fh:
                json.dump({"branches": [b.to_json() for b in found]}, fh, indent=1)
        except OSError as exc:
            return _write_failed("json", args.json, exc)
        print(f"wrote {len(found)} branches to {args.json}")
    return 0


#: The map's grid options and the parameter each sets.
MAP_OPTIONS = {"k2": "K2", "h": "h", "m1": "M1", "m2": "M2", "k1": "K1", "c2": "C2"}


def _map(args) -> int:
    from .maps import compute_map  # noqa: PLC0415
    from .maps.grid import parse_range as parse_values  # noqa: PLC0415

    try:
        values = {
            name: parse_values(name, getattr(args, option))
            for option, name in MAP_OPTIONS.items()
            if getattr(args, option) is not None
        }
        show = sys.stderr.isatty() and not args.quiet
        run = compute_map(
            args.quantity, args.out, method=args.method, duration=args.duration, dt=args.dt,
            per_chunk=args.chunk, scheduler=args.scheduler or None, workers=args.workers,
            threads=args.threads, overwrite=args.overwrite,
            progress=text_progress(sys.stderr) if show else None, **values,
        )  # fmt: skip
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(run.summary())
    return 0


def _map_arguments(parser) -> None:
    parser.add_argument(
        "--quantity", required=True, help="lyapunov, sum_std, area, bounces or orbit"
    )
    parser.add_argument("--out", required=True, help="Zarr store to write (or resume)")
    for option, name in MAP_OPTIONS.items():
        parser.add_argument(
            f"--{option.replace('_', '-')}",
            help=f"{name}: one value or start:stop:step (stop included)",
        )
    parser.add_argument("--method", help="the quantity's solver (exact or rk4)")
    parser.add_argument("--duration", type=float, help="simulated time per drop in s")
    parser.add_argument("--dt", type=float, help="RK4 time step in s (method rk4)")
    parser.add_argument("--chunk", type=int, help="drops per task (default: about 1 s of work)")
    parser.add_argument(
        "--scheduler",
        default=os.environ.get("DASK_SCHEDULER_ADDRESS"),
        help="address of a dask.distributed scheduler (default: $DASK_SCHEDULER_ADDRESS, "
        "else a local cluster)",
    )
    parser.add_argument("--workers", type=int, help="local cluster workers (default: cores)")
    parser.add_argument("--threads", type=int, default=1, help="kernel threads per task")
    parser.add_argument("--overwrite", action="store_true", help="replace a store of another map")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _range_arguments(parser, duration):
    """The options shared by the commands that run one drop per K2."""
    parser.add_argument("--h", type=float, required=True, help="dropping height in m")
    parser.add_argument(
        "--k2", required=True, help="foot stiffness range start:stop:step in N/m (stop included)"
    )
    parser.add_argument("--out", required=True, help="CSV file to write")
    parser.add_argument(
        "--duration", type=float, default=duration, help="simulated time per drop in s"
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _batching(k2, args) -> dict:
    """Chunks of about 5 % and a bar on a terminal (unless --quiet); else one batch."""
    show = sys.stderr.isatty() and not args.quiet
    return {
        "chunk": max(1, min(64, k2.size // 20 or 1)) if show else None,
        "progress": text_progress(sys.stderr) if show else None,
    }


def main(argv=None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status.
    """
    parser = argparse.ArgumentParser(prog="python -m bouncing", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="list every thesis value beside this book's")
    rep.add_argument("--section", help="only this section (e.g. chapter2, chapter3, appendix_b)")
    rep.add_argument(
        "--json",
        metavar="FILE",
        help='write {"records": [...], "inference": [...]} as JSON to FILE',
    )
    rep.set_defaults(func=_reproduce)
    swp = sub.add_parser(
        "sweep", help="sum of standard deviations and area for a range of foot stiffnesses"
    )
    _range_arguments(swp, duration=14.0)
    swp.add_argument("--dt", type=float, help="RK4 time step in s (default the thesis's 1 ms)")
    swp.set_defaults(func=_sweep)
    lya = sub.add_parser(
        "lyapunov",
        help="largest Lyapunov exponent and its label for a range of foot stiffnesses",
    )
    _range_arguments(lya, duration=1000.0)
    lya.add_argument(
        "--method", default="exact", help="exact (tangent vector) or rk4 (two-trajectory, 1 ms)"
    )
    lya.set_defaults(func=_lyapunov)
    orb = sub.add_parser(
        "orbit", help="a periodic orbit of the two-DOF system, its period and multipliers"
    )
    orb.add_argument("--k2", type=float, required=True, help="foot stiffness in N/m")
    orb.add_argument("--h", type=float, required=True, help="height whose drop fixes the energy")
    orb.add_argument("--touchdowns", type=int, default=1, help="touchdowns per period (>= 1)")
    orb.add_argument("--c2", type=float, default=0.0, help="foot damping in N s/m")
    orb.add_argument("--guess", help="x1,x2,v1,v2 at a touchdown to start Newton from")
    orb.set_defaults(func=_orbit)
    br = sub.add_parser(
        "branches", help="every periodic branch over an interval of K2: ends and bifurcations"
    )
    br.add_argument("--h", type=float, required=True, help="height whose drop fixes the energy")
    br.add_argument("--k2", default="100:4000", help="interval low:high in N/m")
    br.add_argument("--period", type=int, default=1, help="touchdowns per period (1-6)")
    br.add_argument("--seeds", type=int, default=9, help="stiffnesses where Newton starts")
    br.add_argument("--json", metavar="FILE", help='write {"branches": [...]} to FILE')
    br.set_defaults(func=_branches)
    mp = sub.add_parser(
        "map", help="a quantity over a grid of K2, h, M1, M2, K1, C2 into a Zarr store (Dask)"
    )
    _map_arguments(mp)
    mp.set_defaults(func=_map)
    args = parser.parse_args(_join_negative(sys.argv[1:] if argv is None else list(argv)))
    return args.func(args)


def _join_negative(argv: list) -> list:
    """``--k2 -5:100:5`` as ``--k2=-5:100:5``, so a negative range reaches the range check."""
    options = {f"--{o}" for o in MAP_OPTIONS}
    out = []
    for arg in argv:
        negative = len(arg) > 1 and arg[0] == "-" and arg[1] in "0123456789."
        if negative and out and out[-1] in options:
            out[-1] = f"{out[-1]}={arg}"
        else:
            out.append(arg)
    return out
