"""The wheel: built from the checkout, installed into a fresh environment outside it, run there.

The module's fixture builds the wheel from a copy of the package's files (so
setuptools' ``build/`` and ``*.egg-info`` stay out of the checkout), creates a
virtual environment in pytest's temporary directory, installs the wheel with the
``maps`` extra under the pins of ``requirements.txt``, and runs the command line
from a directory outside the checkout, as a user of the package would.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
#: What the wheel is built from (the rest of the checkout is not the package's).
SOURCES = ("pyproject.toml", "README.md", "LICENSE", "CITATION.cff", "bouncing")
#: Seconds each step took, printed at the end (pytest -s shows them).
TIMES: dict = {}


def _timed(name, command, **kwargs):
    start = time.perf_counter()
    proc = subprocess.run(command, capture_output=True, text=True, check=False, **kwargs)
    TIMES[name] = time.perf_counter() - start
    assert proc.returncode == 0, f"{name} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The wheel, the fresh environment's Python, and where to run it (all outside the checkout)."""
    base = tmp_path_factory.mktemp("wheel")
    assert not base.resolve().is_relative_to(ROOT), "the environment must be outside the checkout"
    src, dist, env, run = base / "src", base / "dist", base / "env", base / "run"
    src.mkdir()
    run.mkdir()
    for name in SOURCES:
        if (ROOT / name).is_dir():
            ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc")
            shutil.copytree(ROOT / name, src / name, ignore=ignore)
        else:
            shutil.copy2(ROOT / name, src / name)
    # The checkout's setuptools builds it, as `make venv` installs it; without one, pip
    # fetches the build requirements into an isolated build environment.
    isolation = ["--no-build-isolation"] if importlib.util.find_spec("setuptools") else []
    pip = [sys.executable, "-m", "pip"]
    _timed("build the wheel", [*pip, "wheel", "--quiet", "--no-deps", *isolation, str(src),
                               "-w", str(dist)])  # fmt: skip
    (wheel,) = dist.glob("bouncing-*.whl")
    _timed("create the environment", [sys.executable, "-m", "venv", "--without-pip", str(env)])
    python = env / "bin" / "python"
    # The checkout's installer puts it into the new environment (--python), which
    # saves bootstrapping a pip there; the bytecode is left to the first import, which
    # compiles only the modules it loads. uv (which `make venv` installs) takes the
    # wheels from its cache in about 1 s where pip took 17 s; pip where uv is absent.
    uv = Path(sys.executable).with_name("uv")
    if uv.exists():
        install = [str(uv), "pip", "install", "--quiet", "--python", str(python)]
    else:
        install = [*pip, "--python", str(python), "install", "--quiet", "--no-compile"]
    _timed("install the wheel [maps]", [*install, f"{wheel}[maps]",
                                        "-c", str(ROOT / "requirements.txt")])  # fmt: skip
    environ = {k: v for k, v in os.environ.items()
               if k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONDONTWRITEBYTECODE",
                            "VIRTUAL_ENV")}  # fmt: skip
    yield {"wheel": wheel, "python": python, "env": env, "run": run, "environ": environ}
    print("\n" + "\n".join(f"{k}: {v:.1f} s" for k, v in TIMES.items()))


def _in_env(installed, name, *args):
    """Run the environment's Python from the directory outside the checkout."""
    return _timed(name, [str(installed["python"]), *args], cwd=installed["run"],
                  env=installed["environ"], timeout=600)  # fmt: skip


def test_the_wheel_holds_every_subpackage_its_data_and_license(installed):
    """Every package directory of the checkout (an __init__.py), every module, data and LICENSE."""
    names = set(zipfile.ZipFile(installed["wheel"]).namelist())
    packages = sorted(p.parent.relative_to(ROOT).as_posix()
                      for p in (ROOT / "bouncing").rglob("__init__.py")
                      if "__pycache__" not in p.parts)  # fmt: skip
    expected = {"bouncing", "bouncing/solvers", "bouncing/maps", "bouncing/book/chapters"}
    assert expected <= set(packages)
    missing = [p for p in packages if f"{p}/__init__.py" not in names]
    assert missing == [], f"subpackages left out of the wheel: {missing}"
    src = installed["wheel"].parents[1] / "src"
    modules = sorted(p.relative_to(src).as_posix() for p in (src / "bouncing").rglob("*.py"))
    assert [m for m in modules if m not in names] == []
    assert "bouncing/book/data/published_values.json" in names
    info = f"bouncing-{VERSION}.dist-info"  # setuptools >= 69 puts it in licenses/
    assert {f"{info}/LICENSE", f"{info}/licenses/LICENSE"} & names
    assert installed["wheel"].name.startswith(f"bouncing-{VERSION}-")


def test_the_installed_package_is_the_wheels_with_the_pyproject_version(installed):
    """import bouncing, outside the checkout, loads the environment's copy and its metadata."""
    proc = _in_env(installed, "import bouncing", "-c",
                   "import json, bouncing; print(json.dumps([bouncing.__version__, "
                   "bouncing.__file__]))")  # fmt: skip
    version, where = json.loads(proc.stdout)
    assert version == VERSION
    assert Path(where).is_relative_to(installed["env"]), where


def test_orbit_runs_from_the_installed_wheel(installed):
    """python -m bouncing orbit --k2 3080 --h 0.5 prints the orbit's period and stability."""
    proc = _in_env(installed, "orbit", "-m", "bouncing", "orbit", "--k2", "3080", "--h", "0.5")
    assert "period 1.081342" in proc.stdout and "elliptic" in proc.stdout, proc.stdout


def test_a_small_map_runs_from_the_installed_wheel(installed):
    """A three-drop orbit map on one worker writes a store that xarray and open_map read."""
    store = installed["run"] / "orbit.zarr"
    proc = _in_env(installed, "map", "-m", "bouncing", "map", "--quantity", "orbit",
                   "--k2", "3000:3100:50", "--h", "0.5", "--workers", "1", "--quiet",
                   "--out", str(store))  # fmt: skip
    assert "orbit: 3 drops" in proc.stdout and "1 chunks computed" in proc.stdout, proc.stdout
    assert (store / "zarr.json").is_file()
    check = (
        "import json, sys, warnings\n"
        "import xarray as xr\n"
        "from bouncing.maps import open_map\n"
        "with warnings.catch_warnings(record=True) as caught:\n"
        "    warnings.simplefilter('always')\n"
        "    raw = xr.open_zarr(sys.argv[1])\n"
        "ds = open_map(sys.argv[1])\n"
        "print(json.dumps({'warnings': [str(w.message) for w in caught],\n"
        "                  'K2': ds.K2.values.tolist(), 'period': ds.period.values.tolist(),\n"
        "                  'raw_period': raw.period.values.tolist(),\n"
        "                  'version': ds.attrs['bouncing_version']}))\n"
    )
    opened = json.loads(_in_env(installed, "open the store", "-c", check, str(store)).stdout)
    assert opened["warnings"] == []
    assert opened["K2"] == [3000.0, 3050.0, 3100.0]
    assert all(1.0 < p < 1.2 for p in opened["period"]) and opened["raw_period"] == opened["period"]
    assert opened["version"] == VERSION
