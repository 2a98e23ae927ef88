"""Tests of bouncing.lyapunov: tangent-vector Lyapunov spectra on the exact flow."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, TwoDOF
from bouncing.indicators import finite_time_lyapunov
from bouncing.lyapunov import largest_exponents, lyapunov_spectrum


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


T = 1000.0


def _regular_bound(T):
    """Twice ln(T)/T: a regular orbit's finite-time exponent is ln(c T)/T
    with c of order one in the scaled norm (ln c measured 0.3 to 2.9)."""
    return 2.0 * math.log(T) / T


@pytest.mark.parametrize("k, h", [(570.0, 0.2), (1860.0, 0.5), (2010.0, 1.0)])
def test_integrable_one_dof_exponent_is_within_ln_T_over_T(k, h):
    """One-DOF bouncing (integrable): over [T/2, T] within ln(T)/T of 0; over T below 2 ln(T)/T."""
    s = lyapunov_spectrum(OneDOF(M=11.0, K=k), h, T)
    assert abs(s.largest_late) < math.log(T) / T
    assert 0.0 <= s.largest < _regular_bound(T)


@pytest.mark.parametrize("k2, h", [(575.0, 0.2), (3080.0, 0.5), (430.0, 1.0)])
def test_regular_two_dof_orbit_exponent_is_within_ln_T_over_T(k2, h):
    """Regular two-DOF bouncing (thesis's repeated cases): same bounds as the one-DOF system."""
    b = largest_exponents(k2, h, T)
    assert abs(b.exponent_late[0]) < math.log(T) / T
    assert 0.0 <= b.exponent[0] < _regular_bound(T)


def test_late_exponent_keeps_chaos():
    """Over [T/2, T] a chaotic case keeps its positive exponent (within 30 % of the whole run)."""
    b = largest_exponents(1860.0, 0.5, T)
    assert b.exponent_late[0] == pytest.approx(b.exponent[0], rel=0.3) and b.exponent_late[0] > 0.2


def test_fast_kernel_follows_the_spectrum_code_event_for_event():
    """On a regular orbit the compiled kernel and the QR code see the same switches."""
    b = largest_exponents(575.0, 0.2, 400.0)
    s = lyapunov_spectrum(TwoDOF(K2=575.0), 0.2, 400.0)
    assert b.switches[0] == s.switches
    assert b.contact_fraction[0] == pytest.approx(s.contact_fraction, abs=1e-9)
    assert b.exponent[0] == pytest.approx(s.largest, abs=0.01)


@pytest.mark.parametrize("k2, h", [(1860.0, 0.5), (2010.0, 1.0), (3670.0, 0.2)])
def test_fast_kernel_and_two_trajectory_agree_on_chaotic_cases(k2, h):
    """Chaotic: exact-flow tangent, QR spectrum and RK4 two-trajectory agree to 30 % at 400 s."""
    fast = largest_exponents(k2, h, 400.0).exponent[0]
    two = largest_exponents(k2, h, 400.0, method="rk4").exponent[0]
    qr = lyapunov_spectrum(TwoDOF(K2=k2), h, 400.0).largest
    assert fast > 0.2
    assert fast == pytest.approx(qr, rel=0.3) and fast == pytest.approx(two, rel=0.3)


def test_batch_equals_single_runs_and_repeats_bit_for_bit():
    """A batch gives each pair exactly its single-run value, run after run."""
    k2 = [445.0, 1860.0, 575.0]
    h = [0.5, 0.5, 0.2]
    batch = largest_exponents(k2, h, 100.0)
    again = largest_exponents(k2, h, 100.0)
    single = [largest_exponents(k, x, 100.0).exponent[0] for k, x in zip(k2, h, strict=True)]
    assert np.array_equal(batch.exponent, again.exponent)
    assert np.array_equal(batch.exponent, single)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"K2": -5.0, "h": 0.2}, "K2 values must be finite and > 0"),
        ({"K2": 500.0, "h": float("nan")}, "h values must be finite and > 0"),
        ({"K2": [500.0, 600.0], "h": [0.2, 0.3, 0.4]}, "K2 and h must be"),
        ({"K2": 500.0, "h": 0.2, "method": "euler"}, "method must be one of"),
        ({"K2": 500.0, "h": 0.2, "duration": 0.0}, "duration must be > 0"),
        ({"K2": 500.0, "h": 0.2, "duration": 10.0, "method": "rk4", "dt": 0.5},
         "too coarse"),
    ],
)  # fmt: skip
def test_largest_exponents_rejects_bad_input(kwargs, match):
    """Bad stiffnesses, heights, methods, durations and steps raise ValueError naming them."""
    with pytest.raises(ValueError, match=match):
        largest_exponents(**kwargs)


def test_rejects_bad_arguments():
    """Bad heights and durations raise ValueError naming them."""
    with pytest.raises(ValueError, match="h must be > 0"):
        lyapunov_spectrum(TwoDOF(K2=1860.0), 0.0)
    with pytest.raises(ValueError, match="duration must be > 0"):
        lyapunov_spectrum(TwoDOF(K2=1860.0), 0.5, duration=-1.0)
    assert np.isfinite(lyapunov_spectrum(TwoDOF(K2=1000.0), 0.5, 2.0).largest)


def test_chunks_do_not_change_results_and_report_progress():
    """Chunked batches give the same bits as one batch and report each chunk."""
    k2 = [445.0, 1860.0, 575.0, 2010.0, 3080.0]
    seen = []
    whole = largest_exponents(k2, 0.5, 50.0)
    parts = largest_exponents(k2, 0.5, 50.0, chunk=2, progress=lambda d, t: seen.append((d, t)))
    assert np.array_equal(whole.exponent, parts.exponent)
    assert seen == [(2, 5), (4, 5), (5, 5)]
