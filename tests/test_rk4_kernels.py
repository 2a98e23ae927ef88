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


def test_lockstep_rows_equal_runs_of_their_own():
    """rk4_two_dof_lanes gives every row the bits of its own rk4_two_dof run, both mode rules."""
    from bouncing.solvers._rk4_kernels import rk4_two_dof, rk4_two_dof_lanes

    params = np.array([TwoDOF(K2=k, C2=c).parameter_vector() for k, c in
                       ((1860.0, 0.0), (3080.0, 25.0), (575.0, 0.0))])  # fmt: skip
    start = np.array([[0.0, 0.0, -3.1, -3.1], [0.01, -0.002, -1.0, -2.0], [0.0, 0.0, -1.98, -1.98]])
    for per_stage in (False, True):
        for no_tension in (False, True):
            states = start.copy()
            rk4_two_dof_lanes(params, states, 1e-3, 3000, per_stage, no_tension)
            for row, p, y in zip(states, params, start, strict=True):
                own = rk4_two_dof(*p, *y, 1e-3, 3000, per_stage, no_tension, 3000)[-1]
                assert np.array_equal(row, own)


def test_foot_stiffness_lanes_write_each_rows_own_run():
    """rk4_two_dof_lanes_into gives every row the samples of its own rk4_two_dof run,
    bit for bit, for both mode rules and both contact laws, damped or not, with 17 rows
    (a vector's width does not divide them) that bounce, rest and start apart."""
    from bouncing.solvers._rk4_kernels import rk4_two_dof, rk4_two_dof_lanes_into

    k2 = np.linspace(300.0, 4000.0, 17)
    start = np.zeros((17, 4))
    start[:, 2] = start[:, 3] = np.linspace(-3.1, -0.5, 17)
    start[3] = [0.01, -0.002, -1.0, -2.0]
    for c2 in (0.0, 25.0):
        for per_stage in (False, True):
            for no_tension in (False, True):
                out = np.empty((17, 1501, 4))
                rk4_two_dof_lanes_into(out, 10.0, 1.0, 1000.0, k2, c2, 9.81, start, 1e-3, 1500,
                                       per_stage, no_tension)  # fmt: skip
                for r in range(17):
                    own = rk4_two_dof(10.0, 1.0, 1000.0, k2[r], c2, 9.81, *start[r], 1e-3, 1500,
                                      per_stage, no_tension, 1)  # fmt: skip
                    assert np.array_equal(out[r], own)


def test_samples_every_few_steps_are_the_full_runs_samples():
    """save_every = 7 gives every 7th sample of the every-step run, the last one included."""
    from bouncing.solvers._rk4_kernels import rk4_two_dof

    p = TwoDOF(K2=1860.0).parameter_vector()
    full = rk4_two_dof(*p, 0.0, 0.0, -3.1, -3.1, 1e-3, 700, False, False, 1)
    every = rk4_two_dof(*p, 0.0, 0.0, -3.1, -3.1, 1e-3, 700, False, False, 7)
    assert every.shape == (101, 4) and np.array_equal(every, full[::7])
