"""Tests of bouncing.modal: natural frequencies, mode shapes, equilibrium, fastest mode."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, natural_frequencies
from bouncing.book import thesis
from bouncing.modal import fastest_rate, ground_mode_shapes, mode_eigenvalues, static_equilibrium
from bouncing.models import mode_matrix
from bouncing.solvers import _exact_kernels


@pytest.mark.parametrize(
    "row", thesis.natural_frequency_rows(), ids=lambda r: f"T{r['table']}-{r['K2']}"
)
def test_natural_frequencies_match_thesis_tables(row):
    """Eqs. 3.1-3.3 give Tables 3.1, 3.10 and 3.19 to 4 decimals."""
    f = natural_frequencies(TwoDOF(K2=row["K2"]))
    for name in ("a1", "a2", "b", "c"):
        assert round(f[name], 4) == pytest.approx(row[name], abs=1e-12), name


@pytest.mark.parametrize("k2", [100.0, 570.0, 1860.0, 4500.0])
def test_natural_frequencies_agree_with_mode_eigenvalues(k2):
    """The closed forms equal the eigenfrequencies of the mode matrices."""
    s = TwoDOF(K2=k2)
    f = natural_frequencies(s)
    ground = np.sort(np.abs(np.linalg.eigvals(mode_matrix(s, True)).imag)) / (2 * math.pi)
    flight = np.sort(np.abs(np.linalg.eigvals(mode_matrix(s, False)).imag)) / (2 * math.pi)
    assert ground[::2] == pytest.approx([f["a1"], f["a2"]], rel=1e-10)
    assert flight[-1] == pytest.approx(f["b"], rel=1e-10)
    assert f["c"] == pytest.approx(s.one_dof_equivalent().omega_n / (2 * math.pi), rel=1e-14)


def test_natural_frequencies_rejects_one_dof():
    """natural_frequencies needs a TwoDOF."""
    with pytest.raises(ValueError, match="system must be a TwoDOF"):
        natural_frequencies(OneDOF(M=1.0, K=1.0))


@pytest.mark.parametrize("k2", [100.0, 445.0, 570.0, 1860.0, 3775.0, 4500.0])
def test_compiled_mode_shapes_equal_the_python_closed_form(k2):
    """The exact flow's compiled ground-mode shapes equal the Python closed form bit for bit."""
    assert _exact_kernels.ground_shapes(10.0, 1.0, 1000.0, k2) == ground_mode_shapes(
        10.0, 1.0, 1000.0, k2
    )


@pytest.mark.parametrize("system", [TwoDOF(K2=1860.0), OneDOF(M=11.0, K=570.0)])
def test_static_equilibrium_balances_gravity(system):
    """At static equilibrium the ground-mode force is zero."""
    x = static_equilibrium(system)
    a = mode_matrix(system, True)
    y = np.concatenate([x, np.zeros_like(x)])
    acc = (a @ y)[system.dof :] - system.g
    assert np.max(np.abs(acc)) < 1e-12


def test_fastest_rate_is_the_stiffer_ground_mode():
    """The fastest two-DOF mode is system a's second frequency (rad/s)."""
    s = TwoDOF(K2=1860.0)
    assert fastest_rate(s) == pytest.approx(2 * math.pi * natural_frequencies(s)["a2"], rel=1e-12)


def test_remembered_eigenvalues_are_the_mode_matrix_eigenvalues_and_read_only():
    """mode_eigenvalues is eigvals of the mode matrix, per system and mode, and read-only."""
    for system in (TwoDOF(K2=1860.0), TwoDOF(K2=1860.0, C2=3.0), OneDOF(M=11.0, K=1000.0)):
        for ground in (True, False):
            lams = mode_eigenvalues(system, ground)
            assert np.array_equal(lams, np.linalg.eigvals(mode_matrix(system, ground)))
            with pytest.raises(ValueError, match="read-only"):
                lams[0] = 0.0
    assert not np.array_equal(
        mode_eigenvalues(TwoDOF(K2=1860.0), True), mode_eigenvalues(TwoDOF(K2=1861.0), True)
    )


@pytest.mark.parametrize("k2", [445.0, 1860.0, 3775.0])
def test_compiled_equilibrium_equals_the_python_closed_form(k2):
    """The exact flow's compiled ground-mode equilibrium equals static_equilibrium bit for bit."""
    c = np.empty((2, 7))
    _exact_kernels.coefficients(c, True, 0.0, 0.0, 0.0, 0.0, 10.0, 1.0, 1000.0, k2, 9.81)
    assert [c[0, 0], c[1, 0]] == list(static_equilibrium(TwoDOF(K2=k2)))
