"""Tests of bouncing.lyapunov.two_trajectory: the RK4 two-trajectory estimate."""

import math

import numpy as np
import pytest

from bouncing import THESIS_TWO_DOF, OneDOF, TwoDOF, lyapunov_exponents


def _rk4(system, h, duration, **kwargs):
    return lyapunov_exponents(system, h, duration, "rk4", **kwargs)


def test_one_dof_bouncing_is_not_chaotic():
    """The integrable one-DOF bouncer gives an exponent within 2 ln(T)/T of zero."""
    est = _rk4(OneDOF(M=11.0, K=570.0), 0.2, 1000.0)
    assert abs(est.exponent) < 2 * math.log(1000.0) / 1000.0
    assert est.label == "regular"


def test_chaotic_two_dof_case_has_converged_positive_exponent():
    """K2 = 1860 N/m at h = 0.5 m: exponent > 0.2 1/s over T and T/2."""
    est = _rk4(TwoDOF(K2=1860.0), 0.5, 400.0)
    assert est.exponent > 0.2 and est.exponent_half > 0.2
    assert est.label == "chaotic"


def test_estimate_does_not_depend_on_renormalisation_interval():
    """Renormalising every 0.5 s or 1 s gives the same chaotic exponent to 25 %."""
    a = _rk4(TwoDOF(K2=2010.0), 1.0, 400.0, renormalize_every=0.5)
    b = _rk4(TwoDOF(K2=2010.0), 1.0, 400.0, renormalize_every=1.0)
    assert a.exponent == pytest.approx(b.exponent, rel=0.25)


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
    """The RK4 estimate raises ValueError naming the bad argument."""
    args = {"h": 0.5, "duration": 10.0} | kwargs
    with pytest.raises(ValueError, match=rf"^{name}"):
        lyapunov_exponents(TwoDOF(K2=1860.0), method="rk4", **args)


def test_batch_two_trajectory_equals_single_estimates():
    """A batch over K2 and h gives each drop's single-run exponents bit for bit."""
    k2, h = np.array([1860.0, 575.0]), np.array([0.5, 0.2])
    batch = _rk4(THESIS_TWO_DOF, h, 50.0, K2=k2)
    for a, b, k, x in zip(batch.exponent, batch.exponent_half, k2, h, strict=True):
        single = _rk4(TwoDOF(K2=float(k)), float(x), 50.0)
        assert a == single.exponent and b == single.exponent_half


def test_one_dof_batch_equals_single_estimates():
    """A batch of one-DOF heights equals single runs bit for bit."""
    s = OneDOF(M=11.0, K=570.0)
    batch = _rk4(s, [0.2, 0.5], 20.0)
    assert batch.exponent[1] == _rk4(s, 0.5, 20.0).exponent


@pytest.mark.parametrize("per_stage", [False, True])
def test_lockstep_drops_equal_the_single_drop_kernel(per_stage):
    """Drops stepped in lockstep (an odd count, so one group is short) give the
    separation logs of the one-drop kernel bit for bit, chaotic and regular alike."""
    from bouncing.lyapunov._two_trajectory_kernels import two_trajectory_batch, two_trajectory_logs

    systems = [TwoDOF(K2=k) for k in (1860.0, 3080.0, 575.0)]
    params = np.array([s.parameter_vector() for s in systems])
    v0s = np.array([-3.1, -3.1, -1.98])
    logs = np.empty((3, 40))
    two_trajectory_batch(2, params, v0s, 1e-8, 1e-3, 500, per_stage, False, logs)
    for j in range(3):
        y0 = np.array([0.0, 0.0, v0s[j], v0s[j]])
        one = np.empty(40)
        two_trajectory_logs(2, params[j], y0, 1e-8, 1e-3, 500, per_stage, False, one)
        assert np.array_equal(logs[j], one)
    assert logs[0].mean() > 0.05  # the chaotic drop's separation grows


def _kernel_logs(systems, heights, n_chunks, steps, per_stage, no_tension, d0=1e-8):
    """The separation logs of the lockstep kernel, the release speed written out."""
    from bouncing.lyapunov._two_trajectory_kernels import two_trajectory_batch

    params = np.array([s.parameter_vector() for s in systems])
    v0s = np.array([-math.sqrt(2.0 * s.g * h) for s, h in zip(systems, heights, strict=True)])
    logs = np.empty((len(systems), n_chunks))
    two_trajectory_batch(systems[0].dof, params, v0s, d0, 1e-3, steps, per_stage, no_tension, logs)
    return logs


@pytest.mark.parametrize("per_stage", [False, True])
def test_exponents_are_the_kernel_logs_over_the_run_and_its_first_half(per_stage):
    """Over 5 chunks of 0.5 s the exponents are sum(logs)/(5 tau) and the sum of
    the first 2 chunks over 2 tau, the drops falling at -sqrt(2 g h) on Mars's g."""
    from bouncing.lyapunov.two_trajectory import two_trajectory_exponents

    systems = [TwoDOF(K2=1860.0, g=3.71), TwoDOF(K2=3080.0, g=3.71)]
    heights = [0.5, 0.2]
    full, half = two_trajectory_exponents(systems, heights, 2.5, 1e-3, 1e-8, 0.5, per_stage)
    logs = _kernel_logs(systems, heights, 5, 500, per_stage, False)
    np.testing.assert_array_equal(full, logs.sum(axis=1) / 2.5)
    np.testing.assert_array_equal(half, logs[:, :2].sum(axis=1) / 1.0)
    other = _kernel_logs(systems, heights, 5, 500, not per_stage, False)
    assert not np.array_equal(logs, other)  # the mode selection reaches the kernel


def test_no_tension_law_reaches_the_kernel():
    """A damped no-tension drop gives the kernel's no-tension logs, which differ
    from the linear law's (the damper would pull the foot down at lift-off)."""
    from bouncing.lyapunov.two_trajectory import two_trajectory_exponents

    systems = [TwoDOF(K2=1860.0, C2=40.0, contact_law="no-tension")]
    full, _ = two_trajectory_exponents(systems, [0.5], 2.0, 1e-3, 1e-8, 0.5, True)
    clipped = _kernel_logs(systems, [0.5], 4, 500, True, True)
    linear = _kernel_logs(systems, [0.5], 4, 500, True, False)
    assert full[0] == clipped.sum() / 2.0
    assert not np.array_equal(clipped, linear)


def test_heights_must_match_the_systems():
    """Two systems and one height raise ValueError (zip is strict), not a garbage run."""
    from bouncing.lyapunov.two_trajectory import two_trajectory_exponents

    with pytest.raises(ValueError):
        two_trajectory_exponents([TwoDOF(K2=1860.0)] * 2, [0.5], 1.0, 1e-3, 1e-8, 0.5, True)


@pytest.mark.parametrize(
    "duration, tau, n", [(2.0, 1.0, 2), (3.0, 1.0, 3), (1000.0, 2.5 + 1e-9, 400)]
)
def test_chunks_accepts_multiples_of_two_or_more(duration, tau, n):
    """Two chunks are enough; a multiple off by 4e-7 s in 1000 s (under 1e-9 of it) counts."""
    from bouncing.lyapunov.two_trajectory import _chunks

    assert _chunks(duration, tau) == n


@pytest.mark.parametrize("duration, tau", [(1.0, 1.0), (1000.0, 2.5 + 1e-8), (10.0, 3.0)])
def test_chunks_refuses_one_chunk_or_a_non_multiple(duration, tau):
    """One chunk, or a multiple off by 4e-6 s in 1000 s, raise ValueError naming duration."""
    from bouncing.lyapunov.two_trajectory import _chunks

    with pytest.raises(ValueError, match=r"^duration = .* multiple \(>= 2\) of renormalize_every"):
        _chunks(duration, tau)


def test_coinciding_runs_are_refused():
    """A separation below the state's rounding (d0 = 1e-300) makes the runs coincide:
    ValueError asking for a larger d0, not a NaN exponent."""
    from bouncing.lyapunov.two_trajectory import two_trajectory_exponents

    with pytest.raises(ValueError, match=r"^the two runs coincided; increase d0$"):
        two_trajectory_exponents([TwoDOF(K2=1860.0)], [0.5], 1.0, 1e-3, 1e-300, 0.5, True)
