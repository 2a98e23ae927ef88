"""Tests of bouncing.models: parameter validation and natural frequencies."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF, natural_frequencies, thesis
from bouncing.models import mode_matrix


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"M": 0.0, "K": 100.0}, "M"),
        ({"M": -1.0, "K": 100.0}, "M"),
        ({"M": 1.0, "K": 0.0}, "K"),
        ({"M": 1.0, "K": -5.0}, "K"),
        ({"M": 1.0, "K": 100.0, "C": -0.1}, "C"),
        ({"M": float("nan"), "K": 100.0}, "M"),
        ({"M": 1.0, "K": float("inf")}, "K"),
        ({"M": 1.0, "K": 100.0, "g": 0.0}, "g"),
        ({"M": "10", "K": 100.0}, "M"),
        ({"M": True, "K": 100.0}, "M"),
    ],
)
def test_one_dof_rejects_bad_parameters(kwargs, name):
    """OneDOF raises ValueError naming the offending parameter."""
    with pytest.raises(ValueError, match=rf"^{name} must"):
        OneDOF(**kwargs)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"K2": 0.0}, "K2"),
        ({"K2": -570.0}, "K2"),
        ({"K2": 570.0, "M1": 0.0}, "M1"),
        ({"K2": 570.0, "M2": -1.0}, "M2"),
        ({"K2": 570.0, "K1": 0.0}, "K1"),
        ({"K2": 570.0, "C2": -1.0}, "C2"),
        ({"K2": float("nan")}, "K2"),
        ({"K2": 570.0, "C2": float("inf")}, "C2"),
        ({"K2": None}, "K2"),
    ],
)
def test_two_dof_rejects_bad_parameters(kwargs, name):
    """TwoDOF raises ValueError naming the offending parameter."""
    with pytest.raises(ValueError, match=rf"^{name} must"):
        TwoDOF(**kwargs)


def test_error_message_states_value_and_range():
    """A validation error quotes the bad value and the allowed range."""
    with pytest.raises(ValueError, match=r"M must be > 0 \(allowed range \(0, inf\)\), got -2.0"):
        OneDOF(M=-2.0, K=1.0)


def test_parameters_are_frozen_floats():
    """Systems are immutable and store their parameters as floats."""
    s = TwoDOF(K2=570)
    assert isinstance(s.K2, float) and s.K2 == 570.0
    with pytest.raises(AttributeError):
        s.K2 = 1.0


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


def test_one_dof_equivalent_is_system_c():
    """System c is M1 + M2 on the foot spring."""
    c = TwoDOF(K2=570.0).one_dof_equivalent()
    assert (c.M, c.K) == (11.0, 570.0)
