"""Start-up: `import bouncing` and the command line's help load only what they use."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

#: Heavy or book-only modules a bare `import bouncing` must not load.
NOT_ON_IMPORT = ("matplotlib", "xarray", "zarr", "dask", "distributed", "numba", "scipy",
                 "bouncing.book", "bouncing.maps", "bouncing.plotting",
                 "bouncing.solvers")  # fmt: skip


def _loaded(code: str) -> set:
    """Top-level and bouncing modules loaded by running ``code`` in a fresh interpreter."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          check=True, timeout=120)  # fmt: skip
    return set(json.loads(proc.stdout.strip().splitlines()[-1]))


def _hits(mods: set, names) -> list:
    return sorted(n for n in names if n in mods or any(m.startswith(n + ".") for m in mods))


def test_import_loads_no_heavy_or_book_module():
    """`import bouncing` loads neither matplotlib, xarray, zarr, dask, numba nor the book."""
    assert _hits(_loaded("import bouncing"), NOT_ON_IMPORT) == []


def test_names_load_on_first_use():
    """A public name imports its own module when used, and the book's registry is full."""
    mods = _loaded("import bouncing\nbouncing.TwoDOF(K2=1000.0)")
    assert "bouncing.models" in mods and _hits(mods, ("matplotlib", "xarray", "numba")) == []
    mods = _loaded("import bouncing\nassert len(bouncing.book.comparisons.sections()) > 5")
    assert "bouncing.book.chapters" in mods  # the registry loaded the pages that fill it


def test_unknown_attribute_is_an_attribute_error():
    """A name the package does not have raises AttributeError naming it."""
    import bouncing

    with pytest.raises(AttributeError, match="no_such_thing"):
        bouncing.no_such_thing  # noqa: B018


def test_help_loads_no_solver_map_or_book():
    """`python -m bouncing --help` answers without the solvers, the maps or the book."""
    mods = _loaded(
        "import sys\nfrom bouncing.cli import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit:\n    pass"
    )
    assert _hits(mods, NOT_ON_IMPORT + ("tqdm",)) == []


def test_sweep_command_loads_no_map_engine_or_book(tmp_path):
    """The sweep command runs without xarray, dask, the book's pages or scipy.optimize."""
    out = tmp_path / "s.csv"
    mods = _loaded(f"from bouncing.cli import main\nmain(['sweep', '--h', '0.5', '--k2', "
                   f"'1000:1010:5', '--out', {str(out)!r}, '--quiet'])")  # fmt: skip
    assert out.read_text().startswith("K2_N_per_m")
    assert _hits(mods, ("xarray", "zarr", "dask", "bouncing.book", "matplotlib")) == []
    # scipy.optimize (1 s to import) serves the exact solver's switch search only
    assert _hits(mods, ("scipy.optimize",)) == []
