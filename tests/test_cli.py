"""Tests of the python -m bouncing command line."""

import csv
import os
import subprocess
import sys
import textwrap

import pytest


def _run(*args):
    return subprocess.run(
        [sys.executable, "-m", "bouncing", *args], capture_output=True, text=True, check=False
    )


def test_sweep_writes_csv(tmp_path):
    """sweep writes one CSV row per K2 with the sum of std and the area."""
    out = tmp_path / "sweep.csv"
    proc = _run("sweep", "--h", "0.5", "--k2", "100:200:50", "--out", str(out), "--duration", "2")
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["K2_N_per_m", "sum_std_m", "area_m2_per_s"]
    assert [r[0] for r in rows[1:]] == ["100", "150", "200"]
    assert all(float(r[1]) >= 0 and float(r[2]) >= 0 for r in rows[1:])
    assert proc.stderr == ""  # no progress bar when stderr is not a terminal


@pytest.mark.parametrize(
    "k2, message",
    [
        ("100:4000", "range must be start:stop:step"),
        ("100:4000:-5", "step must be > 0"),
        ("x:4000:5", "three numbers"),
        ("-100:4000:5", "K2 must be finite and > 0"),
    ],
)
def test_sweep_rejects_malformed_ranges(tmp_path, k2, message):
    """A malformed K2 range exits with status 2 and a clear message, writing nothing."""
    out = tmp_path / "sweep.csv"
    proc = _run("sweep", "--h", "0.5", f"--k2={k2}", "--out", str(out))
    assert proc.returncode == 2 and message in proc.stderr
    assert not out.exists()


def test_sweep_rejects_bad_height(tmp_path):
    """A non-positive height is rejected by name."""
    proc = _run("sweep", "--h", "0", "--k2", "100:200:50", "--out", str(tmp_path / "s.csv"))
    assert proc.returncode == 2 and "h must be > 0" in proc.stderr


def test_lyapunov_writes_exponents_and_labels(tmp_path):
    """lyapunov writes one CSV row per K2 with both exponents and the verdict."""
    out = tmp_path / "lyap.csv"
    proc = _run("lyapunov", "--h", "0.5", "--k2", "1850:1860:10", "--out", str(out),
                "--duration", "100")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["K2_N_per_m", "exponent_per_s", "exponent_half_per_s", "label"]
    assert [r[0] for r in rows[1:]] == ["1850", "1860"]
    assert rows[2][3] == "chaotic" and float(rows[2][1]) > 0.1
    assert proc.stderr == ""


def test_lyapunov_rejects_bad_method(tmp_path):
    """An unknown method exits with status 2 and names the parameter."""
    out = tmp_path / "lyap.csv"
    proc = _run("lyapunov", "--h", "0.5", "--k2", "100:200:50", "--out", str(out),
                "--method", "euler")  # fmt: skip
    assert proc.returncode == 2 and "method must be one of" in proc.stderr
    assert not out.exists()


def test_orbit_prints_the_orbit():
    """orbit prints the state, period, multipliers and stability of the periodic orbit."""
    proc = _run("orbit", "--k2", "3080", "--h", "0.5")
    assert proc.returncode == 0, proc.stderr
    assert "period 1.081342" in proc.stdout and "elliptic" in proc.stdout


@pytest.mark.parametrize(
    "args, name",
    [
        (["--k2", "-3080", "--h", "0.5"], "K2"),
        (["--k2", "3080", "--h", "0"], "h"),
        (["--k2", "3080", "--h", "0.5", "--touchdowns", "0"], "touchdowns"),
        (["--k2", "3080", "--h", "0.5", "--guess", "0,0,5,-1"], "guess"),
    ],
)
def test_orbit_rejects_bad_input(args, name):
    """Bad input exits non-zero with a one-line error naming the parameter."""
    proc = _run("orbit", *args)
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and name in lines[0]


# output paths that cannot be written: one line naming the path, status 2, before any work


def _out_option(command, path):
    """The command line of ``command`` with its output at ``path``."""
    drops = ["--h", "0.5", "--k2", "100:200:50", "--duration", "2", "--quiet"]
    return {
        "sweep": ["sweep", *drops, "--out", path],
        "lyapunov": ["lyapunov", *drops, "--out", path],
        "reproduce": ["reproduce", "--section", "appendix_b", "--json", path],
        "map": ["map", "--k2", "100:200:50", "--h", "0.5", "--quantity", "orbit",
                "--workers", "1", "--quiet", "--out", path],
    }[command]  # fmt: skip


def _refused(capsys, argv, path):
    """``main(argv)`` exits 2 with one ``error:`` line on stderr that names ``path``."""
    from bouncing.cli import main

    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert err.count("\n") == 0 and err.startswith("error: ") and f"cannot write {path}" in err
    return err


@pytest.mark.parametrize("command", ["sweep", "lyapunov", "reproduce"])
def test_output_in_a_missing_directory_is_refused(tmp_path, capsys, command):
    """sweep, lyapunov and reproduce --json refuse a file in a missing directory, making none."""
    path = str(tmp_path / "missing" / "out.csv")
    err = _refused(capsys, _out_option(command, path), path)
    assert f"no directory {tmp_path / 'missing'}" in err
    assert not (tmp_path / "missing").exists()


@pytest.mark.parametrize("command", ["sweep", "lyapunov", "reproduce", "map"])
def test_output_under_a_file_is_refused(tmp_path, capsys, command):
    """Every command that writes refuses an output whose directory is a file."""
    (tmp_path / "file").write_text("not a directory\n")
    path = str(tmp_path / "file" / "out")
    err = _refused(capsys, _out_option(command, path), path)
    assert "is not a directory" in err
    assert (tmp_path / "file").read_text() == "not a directory\n"


@pytest.mark.parametrize("command", ["sweep", "lyapunov", "reproduce", "map"])
def test_output_that_cannot_be_created_is_refused(capsys, command):
    """A place where no file can be made (/proc, even for root) ends in the same one line."""
    path = "/proc/missing/out" if command == "map" else "/proc/bouncing-out.csv"
    _refused(capsys, _out_option(command, path), path)


def test_output_that_is_a_directory_is_refused(tmp_path, capsys):
    """A CSV output that names an existing directory is refused by name."""
    err = _refused(capsys, _out_option("sweep", str(tmp_path)), str(tmp_path))
    assert "it is a directory" in err


def test_unwritable_output_exits_2_from_the_command_line(tmp_path):
    """python -m bouncing itself: status 2 and one line on stderr, no traceback."""
    path = str(tmp_path / "missing" / "sweep.csv")
    proc = _run(*_out_option("sweep", path))
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip().splitlines() == [
        f"error: out: cannot write {path} (no directory {tmp_path / 'missing'})"
    ]


def test_branches_writes_every_branch_as_json(tmp_path, capsys):
    """`branches` prints one line per branch and writes period, K2, trace, stability,
    ends and bifurcations; the flip near 812 N/m at 0.5 m is among them."""
    import json

    from bouncing.cli import main

    out = tmp_path / "b.json"
    assert main(["branches", "--h", "0.5", "--k2", "790:830", "--seeds", "1",
                 "--json", str(out)]) == 0  # fmt: skip
    data = json.loads(out.read_text())["branches"]
    assert data and all({"period", "K2", "trace", "stability", "ends", "bifurcations"}
                        <= set(b) for b in data)  # fmt: skip
    flips = [x["K2"] for b in data for x in b["bifurcations"] if x["kind"] == "flip"]
    assert any(abs(k - 812.046) < 1e-2 for k in flips)
    assert "period 1: K2" in capsys.readouterr().out


@pytest.mark.parametrize("k2", ["100", "a:b", "1:2:3", "500:100"])
def test_branches_rejects_a_bad_interval(k2, tmp_path, capsys):
    """A malformed or empty --k2 interval exits 2 with one line naming k2 / K2."""
    from bouncing.cli import main

    assert main(["branches", "--h", "0.5", "--k2", k2]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("error:") and "k2" in err.lower()


def test_sweep_command_values_are_the_librarys():
    """The command's CSV holds the library's sweep, each value to 10 significant digits
    (the command runs numba without its cffi and BLAS support, which the kernels never use)."""
    import tempfile
    from pathlib import Path

    from bouncing.sweep import sweep

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "s.csv"
        proc = _run("sweep", "--h", "0.5", "--k2", "1800:1900:50", "--out", str(out),
                    "--duration", "3")  # fmt: skip
        assert proc.returncode == 0, proc.stderr
        rows = list(csv.reader(out.open()))[1:]
    lib = sweep([1800.0, 1850.0, 1900.0], 0.5, duration=3.0)
    assert [r[1] for r in rows] == [f"{v:.10g}" for v in lib.sum_std]
    assert [r[2] for r in rows] == [f"{v:.10g}" for v in lib.area]


def test_cached_kernels_load_without_the_compile_registries_and_give_the_same_bits():
    """In a fresh process, a sweep run inside cached_kernels() loads its cached kernels
    without numba's compile registries (numba.np.linalg stays unimported) and gives the
    bits that a process loading them as numba does gives; an uncached kernel compiles."""
    run = textwrap.dedent("""
        import sys, numpy as np, numba
        from bouncing.sweep import sweep
        from bouncing._imports import cached_kernels
        def bits():
            r = sweep([1800.0, 2900.0], 0.5, duration=2.0)
            return (r.sum_std.tobytes() + r.area.tobytes()).hex()
    """)
    plain = run + "print(bits())"
    light = run + textwrap.dedent("""
        with cached_kernels():
            print(bits())
            print("registries", "numba.np.linalg" in sys.modules)
            print("compiled", numba.njit(lambda x: np.empty(x).size)(3))  # not cached
    """)

    def lines(code):
        proc = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                              text=True)  # fmt: skip
        return proc.stdout.split("\n")

    outs = [lines(c) for c in (plain, plain, light)]
    assert outs[2][0] == outs[1][0]  # the second plain run read the kernels from the cache
    assert outs[2][1:3] == ["registries False", "compiled 3"]


@pytest.mark.parametrize("own_config", [False, True])
def test_sweep_command_imports_numba_without_coverage_or_a_yaml_parser(own_config, tmp_path):
    """The sweep command imports numba without coverage's API, and without PyYAML unless
    the working directory holds a .numba_config.yaml for numba to read (both are
    installed here: nbval needs coverage, jupyter-book PyYAML); OpenMP's idle threads
    sleep unless OMP_WAIT_POLICY is set already."""
    pytest.importorskip("coverage")
    pytest.importorskip("yaml")
    if own_config:
        (tmp_path / ".numba_config.yaml").write_text("num_threads: 1\n")
    code = textwrap.dedent(f"""
        import sys
        from bouncing.cli import main
        code = main(["sweep", "--h", "0.5", "--k2", "1800:1900:50", "--duration", "1",
                     "--out", {str(tmp_path / "s.csv")!r}, "--quiet"])
        import numba
        loaded = ["coverage" in sys.modules, "yaml" in sys.modules]
        print(code, *loaded, numba.config.NUMBA_NUM_THREADS, os.environ["OMP_WAIT_POLICY"])
    """)
    env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    env.update({"OMP_WAIT_POLICY": "active"} if own_config else {})
    proc = subprocess.run([sys.executable, "-c", "import os\n" + code], capture_output=True,
                          text=True, cwd=tmp_path, env=env, check=False)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    threads = "1" if own_config else str(__import__("numba").config.NUMBA_NUM_THREADS)
    policy = "active" if own_config else "passive"
    assert proc.stdout.splitlines()[-1].split() == ["0", "False", str(own_config), threads, policy]


def test_without_blocks_modules_only_while_it_runs():
    """Inside without() a module not yet imported cannot be imported; after it, it can; a
    module imported already is left alone."""
    import importlib

    from bouncing._imports import without

    name = "bouncing_test_never_imported_module"
    with without([name, "csv"]):
        with pytest.raises(ImportError):
            importlib.import_module(name)
        assert sys.modules["csv"] is csv  # imported already: untouched
    assert name not in sys.modules and sys.modules["csv"] is csv
