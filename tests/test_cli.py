"""Tests of the python -m bouncing command line."""

import csv
import subprocess
import sys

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
        ("-100:4000:5", "K2 values must be finite and > 0"),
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
