"""Tests of bouncing.lyapunov: tangent-vector Lyapunov spectra on the exact flow."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF
from bouncing.indicators import finite_time_lyapunov
from bouncing.lyapunov import lyapunov_spectrum


def test_undamped_spectrum_pairs_and_sums_to_zero():
    """Undamped (volume preserving): exponents come in +- pairs and sum to ~0."""
    s = lyapunov_spectrum(TwoDOF(K2=1860.0), 0.5, 200.0)
    assert abs(s.exponents.sum()) < 1e-9
    assert s.exponents[0] == pytest.approx(-s.exponents[-1], abs=0.02)


def test_damped_sum_is_the_contact_trace():
    """With a foot damper the exponents sum to -(C2 / M2) times the contact fraction."""
    s = lyapunov_spectrum(TwoDOF(K2=1860.0, C2=25.0), 0.5, 20.0)
    assert s.exponents.sum() == pytest.approx(-25.0 / 1.0 * s.contact_fraction, rel=1e-9)


def test_tangent_and_two_trajectory_estimates_agree_on_a_chaotic_case():
    """K2 = 1860 N/m, h = 0.5 m: tangent (exact flow) and two-trajectory (RK4) agree to 25 %."""
    tangent = lyapunov_spectrum(TwoDOF(K2=1860.0), 0.5, 400.0).largest
    two = finite_time_lyapunov(TwoDOF(K2=1860.0), 0.5, 400.0).exponent
    assert tangent > 0.2 and tangent == pytest.approx(two, rel=0.25)


def test_integrable_one_dof_exponent_decays():
    """The one-DOF bouncer (integrable) has an exponent that decays like ln(T)/T."""
    short = lyapunov_spectrum(OneDOF(M=11.0, K=570.0), 0.2, 100.0).largest
    long = lyapunov_spectrum(OneDOF(M=11.0, K=570.0), 0.2, 800.0).largest
    assert 0.0 <= long < short
    assert long < 4.0 * math.log(800.0) / 800.0


def test_rejects_bad_arguments():
    """Bad heights and durations raise ValueError naming them."""
    with pytest.raises(ValueError, match="h must be > 0"):
        lyapunov_spectrum(TwoDOF(K2=1860.0), 0.0)
    with pytest.raises(ValueError, match="duration must be > 0"):
        lyapunov_spectrum(TwoDOF(K2=1860.0), 0.5, duration=-1.0)
    assert np.isfinite(lyapunov_spectrum(TwoDOF(K2=1000.0), 0.5, 2.0).largest)
