"""Tests of bouncing.models: parameter validation and natural frequencies."""

import pytest

from bouncing import OneDOF, TwoDOF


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


def test_one_dof_equivalent_is_system_c():
    """System c is M1 + M2 on the foot spring."""
    c = TwoDOF(K2=570.0).one_dof_equivalent()
    assert (c.M, c.K) == (11.0, 570.0)
