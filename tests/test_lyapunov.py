"""Tests of bouncing.lyapunov: the one entry, tangent vectors on the exact
flow (QR spectrum and compiled kernel), the result type and the verdict rule."""

import math

import numpy as np
import pytest

from bouncing import THESIS_TWO_DOF, OneDOF, TwoDOF, lyapunov_exponents
from bouncing.lyapunov import LABELS, classify, labels


def _spectrum(system, h, duration):
    return lyapunov_exponents(system, h, duration, spectrum=True)


def _batch(k2, h, duration, **kwargs):
    return lyapunov_exponents(THESIS_TWO_DOF, h, duration, K2=np.atleast_1d(k2), **kwargs)


def test_undamped_spectrum_pairs_and_sums_to_zero():
    """Undamped (volume preserving): exponents come in +- pairs and sum to ~0."""
    s = _spectrum(TwoDOF(K2=1860.0), 0.5, 200.0).spectrum
    assert abs(s.sum()) < 1e-9
    assert s[0] == pytest.approx(-s[-1], abs=0.02)


def test_damped_sum_is_the_contact_trace():
    """With a foot damper the exponents sum to -(C2 / M2) times the contact fraction."""
    r = _spectrum(TwoDOF(K2=1860.0, C2=25.0), 0.5, 20.0)
    assert r.spectrum.sum() == pytest.approx(-25.0 / 1.0 * r.contact_fraction, rel=1e-9)


@pytest.mark.parametrize(
    "law, c2, g",
    [
        ("linear", 0.0, 9.81),
        ("linear", 25.0, 9.81),
        ("no-tension", 25.0, 9.81),
        ("linear", 25.0, 5.0),
    ],
)
def test_the_qr_spectrum_is_that_of_the_finite_difference_flow(law, c2, g):
    """Over 1.5 s (a lift-off and a touchdown), the QR spectrum equals the one of the exact
    flow's Jacobian by finite differences, to 1e-3 1/s: the tangent flow and its saltations
    at both switches, for both contact laws (the no-tension touchdown had the lift-off's
    switching gradient: 0.19 1/s off), and under another gravity (the drop's speed is
    the system's)."""
    from bouncing.lyapunov.tangent import fastest_rate
    from bouncing.models import drop_state
    from bouncing.solvers.exact import simulate_exact

    system, h, duration, eps = TwoDOF(K2=1860.0, C2=c2, contact_law=law, g=g), 0.5, 1.5, 1e-7
    y0 = drop_state(system, h)
    assert len(simulate_exact(system, y0, duration, 1e-3).events) == 2

    def end(y):
        return simulate_exact(system, y, duration, 1e-3).states[-1]

    jac = np.empty((4, 4))
    for j, e in enumerate(np.eye(4) * eps):
        # the foot starts on the ground: its position is nudged into it only
        one_sided = (end(y0) - end(y0 - e)) / eps
        jac[:, j] = one_sided if j == 1 else (end(y0 + e) - end(y0 - e)) / (2 * eps)
    scale = np.array([fastest_rate(system)] * 2 + [1.0, 1.0])  # the tangent norm
    r = np.linalg.qr(jac * scale[:, None] / scale[None, :])[1]
    expected = np.sort(np.log(np.abs(np.diag(r))) / duration)[::-1]
    assert _spectrum(system, h, duration).spectrum == pytest.approx(expected, abs=1e-3)


@pytest.mark.parametrize(
    "system",
    [
        TwoDOF(K2=1860.0),
        TwoDOF(K2=1860.0, C2=25.0),
        TwoDOF(K2=1860.0, C2=25.0, contact_law="no-tension"),
    ],
)
def test_the_half_time_spectrum_is_the_spectrum_of_the_first_half(system):
    """Over [0, T/2] the QR spectrum of a run of T is that of a run of T/2 (to 1e-9), for
    both contact laws: the half is a renormalisation of its own, not the step past it."""
    full, half = _spectrum(system, 0.5, 20.0), _spectrum(system, 0.5, 10.0)
    assert full.spectrum_half == pytest.approx(half.spectrum, rel=1e-9, abs=1e-12)
    assert full.exponent_half == pytest.approx(half.exponent, rel=1e-9)
    assert not np.allclose(full.spectrum, half.spectrum, rtol=1e-3)


def test_tangent_and_two_trajectory_estimates_agree_on_a_chaotic_case():
    """K2 = 1860 N/m, h = 0.5 m: tangent (exact flow) and two-trajectory (RK4) agree to 25 %."""
    tangent = _spectrum(TwoDOF(K2=1860.0), 0.5, 400.0).exponent
    two = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, 400.0, "rk4").exponent
    assert tangent > 0.2 and tangent == pytest.approx(two, rel=0.25)


T = 1000.0


def _regular_bound(T):
    """Twice ln(T)/T: a regular orbit's finite-time exponent is ln(c T)/T
    with c of order one in the scaled norm (ln c measured 0.3 to 2.9)."""
    return 2.0 * math.log(T) / T


@pytest.mark.parametrize("k, h", [(570.0, 0.2), (1860.0, 0.5), (2010.0, 1.0)])
def test_integrable_one_dof_exponent_is_within_ln_T_over_T(k, h):
    """One-DOF bouncing (integrable): over [T/2, T] within ln(T)/T of 0; over T below 2 ln(T)/T."""
    s = lyapunov_exponents(OneDOF(M=11.0, K=k), h, T)
    assert abs(s.exponent_late) < math.log(T) / T
    assert 0.0 <= s.exponent < _regular_bound(T)


@pytest.mark.parametrize("k2, h", [(575.0, 0.2), (3080.0, 0.5), (430.0, 1.0)])
def test_regular_two_dof_orbit_exponent_is_within_ln_T_over_T(k2, h):
    """Regular two-DOF bouncing (thesis's repeated cases): same bounds as the one-DOF system."""
    b = lyapunov_exponents(TwoDOF(K2=k2), h, T)
    assert abs(b.exponent_late) < math.log(T) / T
    assert 0.0 <= b.exponent < _regular_bound(T)
    assert b.label == "regular"


def test_late_exponent_keeps_chaos():
    """Over [T/2, T] a chaotic case keeps its positive exponent (within 30 % of the whole run)."""
    b = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, T)
    assert b.exponent_late == pytest.approx(b.exponent, rel=0.3) and b.exponent_late > 0.2


def test_fast_kernel_follows_the_spectrum_code_event_for_event():
    """On a regular orbit the compiled kernel and the QR code see the same switches."""
    b = lyapunov_exponents(TwoDOF(K2=575.0), 0.2, 400.0)
    s = _spectrum(TwoDOF(K2=575.0), 0.2, 400.0)
    assert b.switches == s.switches
    assert b.contact_fraction == pytest.approx(s.contact_fraction, abs=1e-9)
    assert b.exponent == pytest.approx(s.exponent, abs=0.01)


@pytest.mark.parametrize("k2, h", [(1860.0, 0.5), (2010.0, 1.0), (3670.0, 0.2)])
def test_fast_kernel_and_two_trajectory_agree_on_chaotic_cases(k2, h):
    """Chaotic: exact-flow tangent, QR spectrum and RK4 two-trajectory agree to 30 % at 400 s."""
    fast = _batch(k2, h, 400.0).exponent[0]
    two = _batch(k2, h, 400.0, method="rk4").exponent[0]
    qr = _spectrum(TwoDOF(K2=k2), h, 400.0).exponent
    assert fast > 0.2
    assert fast == pytest.approx(qr, rel=0.3) and fast == pytest.approx(two, rel=0.3)


def test_batch_equals_single_runs_and_repeats_bit_for_bit():
    """A batch gives each pair exactly its single-run value, run after run."""
    k2 = [445.0, 1860.0, 575.0]
    h = [0.5, 0.5, 0.2]
    batch = _batch(k2, h, 100.0)
    again = _batch(k2, h, 100.0)
    single = [
        lyapunov_exponents(TwoDOF(K2=k), x, 100.0).exponent for k, x in zip(k2, h, strict=True)
    ]
    assert np.array_equal(batch.exponent, again.exponent)
    assert np.array_equal(batch.exponent, single)


def test_batch_keeps_the_shape_of_its_grid():
    """A (K2, h) grid gives arrays of the grid's shape, row-major as the inputs."""
    k2, h = np.meshgrid([500.0, 1860.0], [0.2, 0.4, 0.5])
    b = lyapunov_exponents(THESIS_TWO_DOF, h, 20.0, K2=k2)
    assert b.exponent.shape == (3, 2) and b.label.shape == (3, 2)
    assert b.exponent[2, 1] == lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, 20.0).exponent


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"K2": -5.0, "h": 0.2}, "K2 must be finite and > 0"),
        ({"K2": 500.0, "h": float("nan")}, "h must be finite and > 0 m"),
        ({"K2": [500.0, 600.0], "h": [0.2, 0.3, 0.4]}, "K2 and h must be"),
        ({"K2": 500.0, "h": 0.2, "method": "euler"}, "method must be one of"),
        ({"K2": 500.0, "h": 0.2, "duration": 0.0}, "duration must be > 0"),
        ({"K2": 500.0, "h": 0.2, "duration": 10.0, "method": "rk4", "dt": 0.5},
         "too coarse"),
        ({"K2": 500.0, "h": 0.2, "dt": 1e-3},
         r"dt applies to a fixed-step method \('rk4'\) only"),
        ({"K2": 500.0, "h": 0.2, "method": "rk4", "spectrum": True},
         r"spectrum=True \(tangent vectors, QR\) needs method 'exact'"),
    ],
)  # fmt: skip
def test_rejects_bad_input(kwargs, match):
    """Bad stiffnesses, heights, methods, durations and steps raise ValueError naming them."""
    with pytest.raises(ValueError, match=match):
        lyapunov_exponents(THESIS_TWO_DOF, **kwargs)


def test_rejects_a_bad_system_and_k2_for_one_dof():
    """A non-system and a K2 batch of a one-DOF system raise ValueError."""
    with pytest.raises(ValueError, match="system must be"):
        lyapunov_exponents("x", 0.5)
    with pytest.raises(ValueError, match="K2 applies to a TwoDOF"):
        lyapunov_exponents(OneDOF(M=11.0, K=570.0), 0.5, 10.0, K2=[500.0])


def test_chunks_do_not_change_results_and_report_progress():
    """Chunked batches give the same bits as one batch and report each chunk."""
    k2 = [445.0, 1860.0, 575.0, 2010.0, 3080.0]
    seen = []
    whole = _batch(k2, 0.5, 50.0)
    parts = _batch(k2, 0.5, 50.0, chunk=2, progress=lambda d, t: seen.append((d, t)))
    assert np.array_equal(whole.exponent, parts.exponent)
    assert seen == [(2, 5), (4, 5), (5, 5)]


def test_verdict_bands():
    """Labels follow the fixed thresholds, with an undecided band."""
    assert classify(0.3, 0.3) == "chaotic"
    assert classify(0.3, 0.01) == "undecided"
    assert classify(0.01, 0.02) == "regular"
    assert classify(0.04, 0.04) == "undecided"
    assert list(labels([0.3, 0.01], [0.3, 0.02])) == ["chaotic", "regular"]
    assert set(LABELS) == {"chaotic", "regular", "undecided"}


def test_verdict_thresholds_are_strict_at_equality():
    """Exactly at a threshold a drop is undecided: chaotic needs both exponents above
    CHAOTIC_ABOVE, regular an exponent below REGULAR_BELOW; labels keep the grid's shape
    and refuse exponent and half-time arrays of different sizes."""
    from bouncing.lyapunov import CHAOTIC_ABOVE, REGULAR_BELOW

    assert classify(CHAOTIC_ABOVE, 1.0) == classify(1.0, CHAOTIC_ABOVE) == "undecided"
    assert classify(np.nextafter(CHAOTIC_ABOVE, 1.0), np.nextafter(CHAOTIC_ABOVE, 1.0)) == (
        "chaotic")  # fmt: skip
    assert classify(REGULAR_BELOW, 0.0) == "undecided"
    assert classify(np.nextafter(REGULAR_BELOW, 0.0), 1.0) == "regular"
    grid = labels(np.full((2, 3), 0.3), np.full((2, 3), 0.3))
    assert grid.shape == (2, 3) and grid.dtype.kind == "U"
    with pytest.raises(ValueError):
        labels([0.3, 0.01], [0.3])


def test_labels_of_no_drops_missing_exponents_and_a_longer_half_run():
    """No drops give an empty array of str; a missing exponent (None, as JSON
    writes NaN) is undecided; a half-time array longer than the exponents is refused."""
    empty = labels([], [])
    assert empty.shape == (0,) and empty.dtype.kind == "U"
    assert list(labels([None, 0.01], [None, 0.01])) == ["undecided", "regular"]
    with pytest.raises(ValueError):
        labels([0.3], [0.3, 0.01])


def test_ensemble_members_are_the_single_drops():
    """Each ensemble member equals the single drop from its nudged height (bit for bit), and
    the ensemble's medians and extremes are those of its members."""
    from bouncing import TwoDOF, lyapunov_ensemble, lyapunov_exponents

    (ens,) = lyapunov_ensemble(TwoDOF(K2=1860.0), 0.5, 50.0, nudges=(0.0, 1e-9, 1e-6))
    for d, lam, half in zip((0.0, 1e-9, 1e-6), ens.exponents, ens.halves, strict=True):
        single = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5 + d, 50.0)
        assert lam == single.exponent and half == single.exponent_half
    assert ens.median == float(np.median(ens.exponents))
    assert ens.median_half == float(np.median(ens.halves))
    assert (ens.low, ens.high) == (ens.exponents.min(), ens.exponents.max())


@pytest.mark.parametrize("by_k2", [False, True])
def test_an_ensemble_passes_its_method_and_step_and_names_its_case(by_k2):
    """With RK4 at 0.5 ms, each member and its half-time exponent are that single drop's,
    and the ensemble carries its case (K2, h) and method, with K2 given or the system's."""
    from bouncing import THESIS_TWO_DOF, TwoDOF, lyapunov_ensemble, lyapunov_exponents

    nudges = (0.0, 1e-6)
    system, kw = (THESIS_TWO_DOF, {"K2": [1860.0]}) if by_k2 else (TwoDOF(K2=1860.0), {})
    (ens,) = lyapunov_ensemble(system, [0.5], 20.0, "rk4", nudges=nudges, dt=5e-4, **kw)
    assert (ens.K2, ens.h, ens.method) == (1860.0, 0.5, "rk4")
    for d, lam, half in zip(nudges, ens.exponents, ens.halves, strict=True):
        one = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5 + d, 20.0, "rk4", dt=5e-4)
        assert (lam, half) == (one.exponent, one.exponent_half)
    assert ens.exponents[0] != lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, 20.0, "rk4").exponent


def test_a_one_dof_ensemble_has_no_foot_stiffness():
    """A one-DOF system has no K2: its ensemble says so with NaN, not a number or None."""
    from bouncing import lyapunov_ensemble

    (ens,) = lyapunov_ensemble(OneDOF(M=11.0, K=570.0), 0.5, 10.0, nudges=(0.0, 1e-6))
    assert isinstance(ens.K2, float) and math.isnan(ens.K2) and ens.exponents.size == 2


def test_ensemble_verdicts():
    """A chaotic drop's ensemble is chaotic with a spread; a regular one is regular and tight."""
    from bouncing import THESIS_TWO_DOF, lyapunov_ensemble

    chaotic, regular = lyapunov_ensemble(THESIS_TWO_DOF, [0.5, 0.5], K2=[1860.0, 3080.0])
    assert chaotic.label == "chaotic" and chaotic.high > chaotic.low
    assert regular.label == "regular" and regular.agree == regular.exponents.size
    assert chaotic.exponents.size == 9


def test_ensemble_rejects_bad_nudges():
    """Negative or too few nudges are refused by name."""
    import pytest

    from bouncing import TwoDOF, lyapunov_ensemble

    with pytest.raises(ValueError, match="nudges"):
        lyapunov_ensemble(TwoDOF(K2=1860.0), 0.5, 10.0, nudges=(0.0, -1e-9))
    with pytest.raises(ValueError, match=r"^nudges must be finite and >= 0 m \(allowed range"):
        lyapunov_ensemble(TwoDOF(K2=1860.0), 0.5, 10.0, nudges=(0.0, -1e-9))
    with pytest.raises(ValueError, match="nudges"):
        lyapunov_ensemble(TwoDOF(K2=1860.0), 0.5, 10.0, nudges=(0.0,))
    (two,) = lyapunov_ensemble(TwoDOF(K2=1860.0), 0.5, 10.0, nudges=(0.0, 1e-9))
    assert two.exponents.size == 2


def test_a_result_names_its_size_duration_and_method():
    """The repr says how many drops, over how long and by which method."""
    r = _batch([1860.0, 3080.0], 0.5, 5.0)
    assert repr(r) == "LyapunovResult(n=2, duration=5.0 s, method='exact')"


def test_the_rk4_half_run_exponent_is_a_rate_over_the_first_half():
    """The two-trajectory estimate's exponent over the first half of the run is a rate
    (log growth over the half's time) like the whole run's: for the chaotic drop at
    1860 N/m, 0.5 m over 400 s both lie in the chaotic sea's 0.2-0.5 1/s and within 30 %
    of each other."""
    r = lyapunov_exponents(TwoDOF(K2=1860.0), 0.5, 400.0, method="rk4")
    assert 0.2 < r.exponent < 0.5 and 0.2 < r.exponent_half < 0.5
    assert abs(r.exponent_half - r.exponent) < 0.3 * r.exponent


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"renormalize_every": 0.0},
         "renormalize_every must be > 0 (allowed range (0, inf)), got 0.0"),
        ({"chunk": 0}, "chunk must be > 0 (allowed range (0, inf)), got 0.0"),
        ({"dt": 1e-3},
         "dt applies to a fixed-step method ('rk4') only; method='exact' has no time step"),
        ({"K2": [-1.0]}, "K2 must be finite and > 0 N/m (allowed range (0, inf)), got -1"),
    ],
)  # fmt: skip
def test_lyapunov_refusals_in_full(kwargs, message):
    """Each refusal of lyapunov_exponents is its whole message (name, unit and range)."""
    with pytest.raises(ValueError) as refused:
        lyapunov_exponents(THESIS_TWO_DOF, 0.5, 10.0, **kwargs)
    assert str(refused.value) == message


def test_an_estimate_needs_a_solver_that_can_give_one_and_k2_a_two_dof_system(monkeypatch):
    """A solver with neither tangent dynamics nor two-trajectory runs is refused, naming the
    solvers that can; K2 with a one-DOF system is refused naming the system's type."""
    import types

    from bouncing.lyapunov import estimate as E

    monkeypatch.setattr(E, "get_solver", lambda method: types.SimpleNamespace(
        name=method, can=lambda capability: False))  # fmt: skip
    with pytest.raises(ValueError) as refused:
        E._estimate("plain")
    assert (
        str(refused.value) == "a Lyapunov estimate needs method 'exact', 'rk4', got method='plain'"
    )
    monkeypatch.undo()
    with pytest.raises(ValueError) as refused:
        lyapunov_exponents(OneDOF(M=11.0, K=570.0), 0.5, 10.0, K2=[500.0])
    assert str(refused.value) == "K2 applies to a TwoDOF system, got OneDOF"


def test_a_result_gives_floats_for_one_drop_its_grid_and_no_spectrum_unless_asked():
    """One drop: floats for K2 (NaN for one DOF), h, the exponents and switches; a batch:
    its K2 and h as given; the QR path's spectrum only with spectrum=True."""
    one = lyapunov_exponents(OneDOF(M=11.0, K=570.0), 0.5, 10.0)
    assert all(type(v) is float for v in (one.K2, one.h, one.exponent, one.switches))
    assert np.isnan(one.K2) and one.h == 0.5 and one.switches == 16.0 and one.spectrum is None
    batch = lyapunov_exponents(THESIS_TWO_DOF, [0.5, 0.2], 10.0, K2=[1860.0, 575.0])
    assert np.array_equal(batch.K2, [1860.0, 575.0]) and np.array_equal(batch.h, [0.5, 0.2])
    assert batch.switches.shape == (2,) and np.all(batch.switches > 0)


def test_the_rk4_estimate_selects_the_mode_per_stage_by_default():
    """The two-trajectory estimate passes the RK4 mode selection on: "stage" (the default)
    and "step" give different exponents on a chaotic drop, each its own kernel's."""
    from bouncing.lyapunov.two_trajectory import two_trajectory_exponents

    system = TwoDOF(K2=1860.0)
    stage = lyapunov_exponents(system, 0.5, 20.0, "rk4").exponent
    step = lyapunov_exponents(system, 0.5, 20.0, "rk4", mode_selection="step").exponent
    h = np.array([0.5])
    direct = [two_trajectory_exponents([system], h, 20.0, 1e-3, 1e-8, 0.5, per)[0][0]
              for per in (True, False)]  # fmt: skip
    assert [stage, step] == direct and stage != step
