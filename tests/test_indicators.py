"""Tests of bouncing.indicators: the finite-time Lyapunov exponent."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF
from bouncing.indicators import LyapunovEstimate, finite_time_lyapunov, verdict


def test_one_dof_bouncing_is_not_chaotic():
    """The integrable one-DOF bouncer gives an exponent within 2 ln(T)/T of zero."""
    est = finite_time_lyapunov(OneDOF(M=11.0, K=570.0), 0.2, duration=1000.0)
    assert abs(est.exponent) < 2 * math.log(1000.0) / 1000.0
    assert verdict(est) == "regular"


def test_chaotic_two_dof_case_has_converged_positive_exponent():
    """K2 = 1860 N/m at h = 0.5 m: exponent > 0.2 1/s over T and T/2."""
    est = finite_time_lyapunov(TwoDOF(K2=1860.0), 0.5, duration=400.0)
    assert est.exponent > 0.2 and est.exponent_half > 0.2
    assert verdict(est) == "chaotic"


def test_estimate_does_not_depend_on_renormalisation_interval():
    """Renormalising every 0.5 s or 1 s gives the same chaotic exponent to 25 %."""
    a = finite_time_lyapunov(TwoDOF(K2=2010.0), 1.0, duration=400.0, renormalize_every=0.5)
    b = finite_time_lyapunov(TwoDOF(K2=2010.0), 1.0, duration=400.0, renormalize_every=1.0)
    assert a.exponent == pytest.approx(b.exponent, rel=0.25)


def test_verdict_bands():
    """Labels follow the fixed thresholds, with an undecided band."""
    est = lambda lam, half: LyapunovEstimate(lam, half, 1000.0, math.log(1000.0) / 1000.0)  # noqa: E731
    assert verdict(est(0.3, 0.3)) == "chaotic"
    assert verdict(est(0.3, 0.01)) == "undecided"
    assert verdict(est(0.01, 0.02)) == "regular"
    assert verdict(est(0.04, 0.04)) == "undecided"


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"h": -1.0}, "h"),
        ({"duration": 0.0}, "duration"),
        ({"d0": 0.0}, "d0"),
        ({"duration": 10.0, "renormalize_every": 3.0}, "duration"),
        ({"mode_selection": "x"}, "mode_selection"),
        ({"dt": 1.0}, "dt"),
    ],
)
def test_rejects_bad_arguments(kwargs, name):
    """finite_time_lyapunov raises ValueError naming the bad argument."""
    args = {"h": 0.5, "duration": 10.0} | kwargs
    with pytest.raises(ValueError, match=rf"^{name}"):
        finite_time_lyapunov(TwoDOF(K2=1860.0), **args)


def test_batch_two_trajectory_equals_single_estimates():
    """two_trajectory_batch gives finite_time_lyapunov's exponents bit for bit."""
    from bouncing.indicators import two_trajectory_batch

    k2, h = np.array([1860.0, 575.0]), np.array([0.5, 0.2])
    lam, half = two_trajectory_batch(k2, h, 50.0)
    for a, b, k, x in zip(lam, half, k2, h, strict=True):
        single = finite_time_lyapunov(TwoDOF(K2=float(k)), float(x), 50.0)
        assert a == single.exponent and b == single.exponent_half
