"""Command line: ``python -m bouncing reproduce | sweep | lyapunov | orbit | map``."""

import gc

from .cli import main

# guarded: the worker processes of a local Dask cluster import this module again
if __name__ == "__main__":
    code = main()
    # The command is done and its files are closed: exit without the interpreter's
    # last collections over every object numba made (0.1-0.3 s of a sweep command).
    gc.freeze()
    raise SystemExit(code)
