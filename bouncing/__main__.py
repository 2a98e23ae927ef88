"""Command line: ``python -m bouncing reproduce | sweep | lyapunov | orbit | map``."""

from .cli import main

# guarded: the worker processes of a local Dask cluster import this module again
if __name__ == "__main__":
    raise SystemExit(main())
