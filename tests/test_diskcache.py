"""Tests of bouncing.diskcache: results kept per process and on disk, keyed by code and input."""

import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

from bouncing import diskcache
from bouncing.models import TwoDOF

CALLS = []


def _square(x, scale=1.0):
    CALLS.append(x)
    return np.asarray(x, dtype=float) ** 2 * scale


@pytest.fixture
def square(tmp_path, monkeypatch):
    monkeypatch.setenv("BOUNCING_CACHE", str(tmp_path))
    CALLS.clear()
    return diskcache.persistent(_square)


def test_computed_once_per_process(square):
    """A second call with the same arguments returns the same object without computing."""
    a = square(3.0)
    assert square(3.0) is a and CALLS == [3.0]


def test_read_from_disk_in_a_new_process(square):
    """With the in-process layer cleared (a new process), the file is read, not recomputed."""
    a = square(2.0, scale=0.5)
    square.cache_clear()
    b = square(2.0, scale=0.5)
    assert CALLS == [2.0] and b is not a and np.array_equal(a, b)


def test_file_in_the_code_fingerprints_directory(square, tmp_path):
    """The result is a pickle under $BOUNCING_CACHE/<code fingerprint>/ named after the function."""
    square(4.0)
    files = list((tmp_path / diskcache.code_fingerprint()).glob("*.pkl"))
    assert len(files) == 1 and "_square-" in files[0].name
    assert pickle.loads(files[0].read_bytes()) == 16.0
    assert not list(tmp_path.rglob("*.tmp"))  # written whole, then renamed


def test_arguments_are_part_of_the_key(square):
    """Different arguments (positional, keyword, a system's field) are different results."""
    square(1.0)
    square(1.0, scale=2.0)
    square(2.0)
    square.cache_clear()
    assert square(1.0, scale=2.0) == 2.0
    assert CALLS == [1.0, 1.0, 2.0]
    key = diskcache._key  # noqa: SLF001  (the key itself: systems differing in K2 differ)
    assert key(_square, {"x": TwoDOF(K2=1000.0)}) != key(_square, {"x": TwoDOF(K2=1000.5)})
    assert key(_square, {"x": TwoDOF(K2=1000.0)}) == key(_square, {"x": TwoDOF(K2=1000.0)})


def test_one_key_however_the_arguments_are_spelled(square):
    """f(x), f(x, 1.0), f(x=x) and f(x, scale=1.0) are one result, computed once."""
    a = square(5.0)
    assert square(5.0, 1.0) is a and square(x=5.0) is a and square(5.0, scale=1.0) is a
    assert CALLS == [5.0]


def test_default_directory_without_the_variable(monkeypatch):
    """Without BOUNCING_CACHE the results live in bouncing-cache in the temporary directory."""
    monkeypatch.delenv("BOUNCING_CACHE", raising=False)
    assert diskcache.cache_dir().parent.name == "bouncing-cache"


def test_fingerprint_covers_the_numeric_libraries():
    """The fingerprint is 16 hex digits and names the libraries whose arithmetic it depends on."""
    fp = diskcache.code_fingerprint()
    assert len(fp) == 16 and int(fp, 16) >= 0
    assert set(diskcache._NUMERIC) == {"numpy", "scipy", "numba"}  # noqa: SLF001


def test_wrapper_keeps_the_functions_name_and_doc():
    """The decorated function documents itself as the original (autodoc, help)."""
    wrapped = diskcache.persistent(_square)
    assert wrapped.__name__ == "_square" and wrapped.__wrapped__ is _square


SLOW_MODULE = """
import os, time
from bouncing.diskcache import persistent

@persistent
def slow(x):
    with open(os.environ["CALLS_FILE"], "a") as fh:
        fh.write(f"{os.getpid()}\\n")
    time.sleep(1.5)
    return 2 * x
"""


def test_processes_at_the_same_time_compute_once(tmp_path):
    """Two processes asking at once: one computes, the other waits and reads its file."""
    (tmp_path / "slow.py").write_text(SLOW_MODULE)
    calls = tmp_path / "calls.txt"
    env = {**os.environ, "BOUNCING_CACHE": str(tmp_path / "cache"), "CALLS_FILE": str(calls),
           "PYTHONPATH": os.pathsep.join([str(tmp_path), *sys.path])}  # fmt: skip
    runs = [
        subprocess.Popen(
            [sys.executable, "-c", "import slow; print(slow.slow(21))"],
            env=env,
            stdout=subprocess.PIPE,
            text=True,
        )  # fmt: skip
        for _ in range(2)
    ]
    outputs = [run.communicate(timeout=60)[0].strip() for run in runs]
    assert outputs == ["42", "42"]
    assert len(calls.read_text().split()) == 1
