"""Tests of bouncing.analytic against the thesis's Eqs. 3.4-3.6 and Appendix B."""

import math

import numpy as np
import pytest

from bouncing import OneDOF, analytic
from bouncing.book import thesis


def test_static_correction_of_the_570_case():
    """Eqs. 3.4-3.6 give 0.1893 m, 0.1911 s and 1.6602 Hz -> 2.4317 Hz (Section 3.6)."""
    delta = analytic.static_displacement(11.0, 570.0)
    assert round(delta, 4) == 0.1893
    assert round(analytic.travel_time(delta, 0.2), 4) == 0.1911
    f = analytic.corrected_ground_frequency(1.6602, delta, 0.2, t_st_decimals=4)
    assert round(f, 4) == 2.4317


@pytest.mark.parametrize(
    "check", thesis.values()["appendix_b_periods"]["checks"], ids=lambda c: str(c["K_N_per_m"])
)
def test_appendix_b_periods(check):
    """Eqs. B.2-B.3 give the transcription's recomputed periods to 4 decimals."""
    s = OneDOF(M=check["M_kg"], K=check["K_N_per_m"])
    assert round(analytic.ground_period(s, check["h_m"]), 4) == check["t_g_B2_s"]
    assert round(analytic.flight_period(check["h_m"]), 4) == check["t_f_B3_s"]


def test_ground_period_limits():
    """As h grows the ground mode tends to half an oscillation, pi / omega_n."""
    s = OneDOF(M=10.0, K=1000.0)
    assert analytic.ground_period(s, 1e6) == pytest.approx(math.pi / s.omega_n, rel=1e-3)
    assert analytic.ground_period(s, 1e-9) == pytest.approx(2 * math.pi / s.omega_n, rel=1e-3)


def test_one_dof_motion_is_continuous_and_periodic():
    """The closed-form motion is continuous at switches and periodic."""
    s = OneDOF(M=10.0, K=575.0)
    tg, tf = analytic.ground_period(s, 0.2), analytic.flight_period(0.2)
    eps = 1e-9
    x, v = analytic.one_dof_motion(s, 0.2, [tg - eps, tg + eps, tg + tf - eps, tg + tf + eps])
    assert x[0] == pytest.approx(x[1], abs=1e-8) and v[0] == pytest.approx(v[1], abs=1e-7)
    assert x[2] == pytest.approx(x[3], abs=1e-8) and v[2] == pytest.approx(v[3], abs=1e-7)
    x0, v0 = analytic.one_dof_motion(s, 0.2, np.array([0.0, tg + tf]))
    assert x0[0] == 0.0 and x0[1] == pytest.approx(0.0, abs=1e-12)
    assert v0[1] == pytest.approx(-math.sqrt(2 * 9.81 * 0.2), rel=1e-12)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: analytic.static_displacement(0.0, 1.0), "M"),
        (lambda: analytic.static_displacement(1.0, -1.0), "K"),
        (lambda: analytic.travel_time(0.1, -0.2), "h"),
        (lambda: analytic.flight_period(float("nan")), "h"),
        (lambda: analytic.ground_period(OneDOF(M=1.0, K=1.0), 0.0), "h"),
        (lambda: analytic.ground_period(OneDOF(M=1.0, K=1.0, C=1.0), 0.2), "system.C"),
        (lambda: analytic.corrected_ground_frequency(0.0, 0.1, 0.2), "f_ground"),
        (lambda: analytic.corrected_ground_frequency(50.0, 0.1, 0.2), "f_ground"),
        (lambda: analytic.one_dof_motion(OneDOF(M=1.0, K=1.0), 0.2, [-1.0]), "t"),
    ],
)
def test_rejects_bad_input(call, name):
    """Closed forms raise ValueError naming the bad argument."""
    with pytest.raises(ValueError, match=rf"^{name}"):
        call()
