"""Tests of bouncing.solvers._rk4_kernels: compiled arithmetic equals plain Python."""

import os
import subprocess
import sys

import numpy as np

from bouncing import TwoDOF, simulate
from bouncing.measures import phase_plane_measures

_SCRIPT = """
import sys, numpy as np
from bouncing import TwoDOF, simulate
from bouncing.measures import phase_plane_measures
tr = simulate(TwoDOF(K2=1860.0), 0.5, 1.5)
m = phase_plane_measures(tr)
np.save(sys.argv[1], np.concatenate([tr.x.ravel(), tr.v.ravel(), [m.sum_std, m.area]]))
"""


def test_compiled_kernels_are_bit_identical_to_pure_python(tmp_path):
    """With NUMBA_DISABLE_JIT=1 (plain Python floats) the RK4 and measures give the same bits.

    This is what makes results portable: the compiled code performs exactly
    the IEEE operations written in the source, with no fused or reordered ones.
    """
    out = tmp_path / "python.npy"
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    subprocess.run([sys.executable, "-c", _SCRIPT, str(out)], env=env, check=True)
    tr = simulate(TwoDOF(K2=1860.0), 0.5, 1.5)
    m = phase_plane_measures(tr)
    compiled = np.concatenate([tr.x.ravel(), tr.v.ravel(), [m.sum_std, m.area]])
    assert np.array_equal(np.load(out), compiled)
