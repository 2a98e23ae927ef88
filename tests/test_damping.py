"""Tests of bouncing.damping and the contact laws."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from bouncing import OneDOF, Trajectory, TwoDOF, simulate
from bouncing.damping import (
    bounce_summary,
    count_bounces,
    critical_damping,
    settling_time,
    step_error,
    tradeoff,
    with_damping,
)
from bouncing.modal import static_equilibrium
from bouncing.models import CONTACT_LAWS


def _damped_peak(M, K, C, h, g=9.81):
    """Highest x after the first bottom of the linear damped one-DOF ground mode,
    in closed form: x = -d + exp(-z w t) (A cos(wd t) + B sin(wd t))."""
    w = math.sqrt(K / M)
    z = C / (2.0 * math.sqrt(K * M))
    wd = w * math.sqrt(1.0 - z * z)
    d = M * g / K
    V = math.sqrt(2.0 * g * h)
    A = d
    B = (z * w * d - V) / wd
    t = np.linspace(0.0, 2.0 * math.pi / wd, 200001)
    x = -d + np.exp(-z * w * t) * (A * np.cos(wd * t) + B * np.sin(wd * t))
    bottom = int(np.argmin(x))
    return float(x[bottom:].max())


def test_critical_damping_matches_closed_form_one_dof():
    """For the linear one-DOF case C_cr is where the first rebound peak just reaches x = 0."""
    M, K, h = 10.0, 1000.0, 0.2
    exact = brentq(lambda c: _damped_peak(M, K, c, h), 1.0, 150.0, xtol=1e-6)
    found = critical_damping(OneDOF(M=M, K=K), h, bracket=(0.0, 150.0), tol=0.01, duration=5.0)
    assert found.value == pytest.approx(exact, abs=0.05)
    assert found.monotone and found.contact_law == "linear"


def test_no_tension_force_is_never_negative():
    """Under the no-tension law the ground force inferred from the motion is >= 0."""
    s = TwoDOF(K2=1860.0, C2=100.0, contact_law="no-tension")
    tr = simulate(s, 0.5, 3.0, dt=1e-4)
    x1, x2 = tr.x[:, 0], tr.x[:, 1]
    a2 = np.gradient(tr.v[:, 1], tr.t)
    ground_force = s.M2 * (a2 + s.g) - s.K1 * (x1 - x2)  # M2 a2 = -M2 g + leg + N
    inside = slice(5, -5)
    assert ground_force[inside].min() > -1e-6 * s.M2 * s.g * 1000
    lin = simulate(TwoDOF(K2=1860.0, C2=100.0), 0.5, 3.0, dt=1e-4)
    a2l = np.gradient(lin.v[:, 1], lin.t)
    lin_force = s.M2 * (a2l + s.g) - s.K1 * (lin.x[:, 0] - lin.x[:, 1])
    assert lin_force[inside].min() < -1.0  # the linear law pulls the foot down


def test_contact_laws_agree_without_damping():
    """With C2 = 0 the two laws are the same system, bit for bit."""
    a = simulate(TwoDOF(K2=1860.0), 0.5, 5.0)
    b = simulate(TwoDOF(K2=1860.0, contact_law="no-tension"), 0.5, 5.0)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.contact, b.contact)


def test_no_tension_contact_flag_ends_when_force_vanishes():
    """No-tension contact ends while the foot is still below the ground line."""
    s = TwoDOF(K2=1860.0, C2=260.0, contact_law="no-tension")
    tr = simulate(s, 0.5, 2.0)
    lift = np.flatnonzero(tr.contact[:-1] & ~tr.contact[1:])[0] + 1
    assert tr.x[lift, 1] < 0.0


def _synthetic(contact):
    n = len(contact)
    x = np.where(contact, -0.01, 0.01)
    return Trajectory(
        t=np.arange(n) * 0.1,
        x=x[:, None],
        v=np.zeros((n, 1)),
        contact=np.array(contact),
        system=OneDOF(M=1.0, K=1.0),
        h=None,
        dt=0.1,
    )


def test_count_bounces_on_a_synthetic_trajectory():
    """Three flight phases after the first touchdown count as three bounces."""
    contact = [True, True, False, False, True, False, True, True, False]
    assert count_bounces(_synthetic(contact)) == 3
    assert count_bounces(_synthetic([True] * 5)) == 0


def test_undamped_drop_bounces_every_cycle():
    """An undamped one-DOF drop bounces once per ground-plus-flight period."""
    s = OneDOF(M=11.0, K=570.0)
    tr = simulate(s, 0.2, 10.0)
    period = 0.6038 + 0.4039
    assert count_bounces(tr) == int(10.0 // period) + (10.0 % period > 0.6038)


def test_settling_time():
    """A heavily damped drop settles; an undamped one never does."""
    assert 0.0 < settling_time(simulate(TwoDOF(K2=1860.0, C2=260.0), 0.5, 10.0)) < 5.0
    assert math.isnan(settling_time(simulate(TwoDOF(K2=1860.0), 0.5, 5.0)))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"bracket": (30.0, 1500.0)}, "does not bracket the critical damping: the system already"),
        ({"bracket": (0.0, 5.0)}, "does not bracket the critical damping: the system still"),
        ({"bracket": (10.0, 5.0)}, "bracket must have low < high"),
        ({"bracket": (-1.0, 5.0)}, r"bracket\[0\] must be >= 0"),
        ({"bracket": 5.0}, "bracket must be a pair"),
        ({"tol": 0.0}, "tol must be > 0"),
        ({"h": -0.5}, "h must be > 0"),
    ],
)
def test_critical_damping_rejects_bad_input(kwargs, message):
    """Bad brackets, tolerances and heights raise ValueError with a clear message."""
    args = {"h": 0.5} | kwargs
    with pytest.raises(ValueError, match=message):
        critical_damping(TwoDOF(K2=445.0), **args)


def test_negative_damping_is_rejected():
    """A negative damper is rejected by name, on the system and by with_damping."""
    with pytest.raises(ValueError, match="C2 must be >= 0"):
        TwoDOF(K2=1860.0, C2=-5.0)
    with pytest.raises(ValueError, match="C2 must be >= 0"):
        with_damping(TwoDOF(K2=1860.0), -5.0)
    with pytest.raises(ValueError, match="contact_law must be one of"):
        TwoDOF(K2=1860.0, contact_law="sticky")


def test_critical_damping_insensitive_to_step_and_duration():
    """C_cr of the 570 N/m case moves by < 0.2 N s/m from 1 ms to 0.1 ms and from 14 s to 28 s."""
    base = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2).value
    fine = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2, dt=1e-4).value
    long = critical_damping(TwoDOF(K2=570.0), 0.2, bracket=(0.0, 100.0), n_check=2, duration=28.0)
    assert abs(fine - base) < 0.2 and abs(long.value - base) < 0.2


def test_step_error_falls_with_the_step_and_is_first_order_with_the_mode_per_step():
    """RK4's error with a damper falls as the step shrinks, under both laws (which differ)
    and mode selections; with the mode fixed per step (the touchdown's jump inside a step)
    it is first order."""
    r = step_error([2e-3, 1e-3, 5e-4], duration=1.0, reference=1e-5)
    assert set(r) == {"dt", *((law, sel) for law in CONTACT_LAWS for sel in ("stage", "step"))}
    assert np.array_equal(r["dt"], [2e-3, 1e-3, 5e-4])
    for key, errors in r.items():
        if key != "dt":
            assert errors.shape == (3,) and np.all(errors > 0) and np.all(np.diff(errors) < 0), key
    order = np.log2(r[("linear", "step")][:-1] / r[("linear", "step")][1:])
    assert np.all((order > 0.8) & (order < 1.5)), order
    # the laws are different systems with a damper: each has its own errors
    assert not np.array_equal(r[("linear", "stage")], r[("no-tension", "stage")])


def _excess(traj):
    """Energy above static equilibrium along a run, from the system's own energy."""
    x = static_equilibrium(traj.system)[None, :]
    return traj.energy() - float(traj.system.energy(x, np.zeros_like(x), True)[0])


def test_settling_time_is_the_first_sample_after_the_last_large_excess():
    """From the settling time on, the energy above equilibrium stays within the fraction of
    its start; the sample before it is above; a fraction above 1 is settled at once."""
    run = simulate(TwoDOF(K2=1860.0, C2=260.0), 0.5, 10.0)
    excess, t = _excess(run), settling_time(run, fraction=0.01)
    i = int(np.searchsorted(run.t, t))
    assert run.t[i] == t and np.all(excess[i:] <= 0.01 * excess[0])
    assert excess[i - 1] > 0.01 * excess[0]
    assert settling_time(run, fraction=2.0) == 0.0


def test_run_checks_name_the_type_they_were_given():
    """count_bounces and settling_time refuse a non-Trajectory, naming its type."""
    for func in (count_bounces, settling_time):
        with pytest.raises(ValueError, match="traj must be a bouncing.Trajectory, got int"):
            func(5)


def test_with_damping_sets_the_contact_damper_of_either_system_by_its_name():
    """A one-DOF system's damper is C, a two-DOF system's C2; a negative one is refused by
    that name, and anything else than a system by its repr."""
    assert with_damping(OneDOF(M=11.0, K=570.0), 3.0).C == 3.0
    assert with_damping(TwoDOF(K2=570.0), 3.0).C2 == 3.0
    with pytest.raises(ValueError, match=r"^C must be >= 0"):
        with_damping(OneDOF(M=11.0, K=570.0), -1.0)
    with pytest.raises(
        ValueError, match="system must be a bouncing.OneDOF or bouncing.TwoDOF, got 'x'"
    ):
        with_damping("x", 1.0)


@pytest.fixture(scope="module")
def critical_1860():
    """The critical damping of the 1860 N/m drop from 0.5 m, every default kept."""
    return critical_damping(TwoDOF(K2=1860.0), 0.5)


def test_critical_damping_with_its_defaults(critical_1860):
    """With the defaults (bracket 0-1500 N s/m, tol 0.1, 14 s at 1 ms, 21 checks) the value
    bounces just below and not at all at it, over 14 s; the checks are the bracket's 21
    evenly spaced values and their own bounce counts."""
    r = critical_1860
    assert 0.05 < r.tolerance <= 0.1 and r.monotone and r.contact_law == "linear"
    bounces = [count_bounces(simulate(TwoDOF(K2=1860.0, C2=c), 0.5, 14.0))
               for c in (r.value, r.value - r.tolerance)]  # fmt: skip
    assert bounces[0] == 0 and bounces[1] > 0
    assert np.array_equal(r.checked, np.linspace(0.0, 1500.0, 21))
    sample = [0, 1, 20]
    assert [int(r.bounces[i]) for i in sample] == [
        count_bounces(simulate(TwoDOF(K2=1860.0, C2=float(r.checked[i])), 0.5, 14.0))
        for i in sample
    ]
    again = critical_damping(TwoDOF(K2=1860.0), 0.5, (0.0, 1500.0), 0.1, 14.0, 1e-3, 21)
    assert (again.value, again.tolerance) == (r.value, r.tolerance)
    assert np.array_equal(again.bounces, r.bounces)


def test_critical_damping_refuses_a_high_end_that_bounces_once(critical_1860):
    """A bracket whose high end still bounces, even once, is refused."""
    low_bounces = [c for c, n in zip(critical_1860.checked, critical_1860.bounces, strict=True)
                   if n >= 1]  # fmt: skip
    once = [c for c, n in zip(critical_1860.checked, critical_1860.bounces, strict=True) if n == 1]
    high = float(once[0] if once else low_bounces[-1])
    with pytest.raises(ValueError, match="still bounces at the high end"):
        critical_damping(TwoDOF(K2=1860.0), 0.5, bracket=(0.0, high), n_check=2)


def test_critical_damping_messages_name_the_argument_and_unit():
    """Too few checks are refused by name, a bracket that is not a pair with its unit."""
    with pytest.raises(ValueError, match="n_check must be >= 2, got 1"):
        critical_damping(TwoDOF(K2=445.0), 0.5, n_check=1)
    with pytest.raises(ValueError, match=r"bracket must be a pair \(low, high\) in N s/m"):
        critical_damping(TwoDOF(K2=445.0), 0.5, bracket=5.0)


@pytest.mark.parametrize("c2", [25.0, 0.0])
def test_bounce_summary_counts_each_flight_and_its_clearance(c2):
    """Every lift-off has one clearance, the foot's highest point in that flight (the
    undamped drop's later hops can be higher, so a flight cut at the wrong landing shows);
    visible hops are those clearing the threshold (inclusive); the settling time is
    settling_time's."""
    s = bounce_summary(TwoDOF(K2=1860.0, C2=c2), 0.5, duration=10.0)
    run = s["trajectory"]
    assert s["bounces"] == count_bounces(run) == s["clearances"].size > 2
    # the flights, from the contact flags: runs of False after the first touchdown
    edges = np.flatnonzero(np.diff(run.contact.astype(int)))
    flights = [run.x[a + 1 : b + 1, 1] for a, b in zip(edges[::2], [*edges[1::2], run.n - 1],
                                                       strict=False)]  # fmt: skip
    assert np.array_equal(s["clearances"], [f.max() for f in flights])
    assert np.all(s["clearances"] > 0.0)
    k = int(np.argsort(s["clearances"])[len(flights) // 2])
    at = bounce_summary(TwoDOF(K2=1860.0, C2=c2), 0.5, 10.0, visible_hop=s["clearances"][k])
    assert at["visible"] == int(np.sum(s["clearances"] >= s["clearances"][k]))
    np.testing.assert_equal(s["settling"], settling_time(run))


def test_bounce_summary_clearance_is_the_highest_sample_of_exactly_its_flight(monkeypatch):
    """A run (made by hand) with a flight of one sample, one ground sample between two
    flights, a flight highest at its first sample and one at its last: each clearance is
    the highest foot position over exactly that flight's samples."""
    import dataclasses

    from bouncing import damping

    contact = np.array([True] * 5 + [False, True] + [False] * 3 + [True] * 3 + [False] * 2
                       + [True] * 5)  # fmt: skip
    x2 = np.where(contact, -0.001, 0.0)
    x2[[5, 7, 8, 9, 13, 14]] = [0.002, 0.005, 0.004, 0.001, 0.001, 0.003]
    real = simulate(TwoDOF(K2=1860.0, C2=25.0), 0.5, 0.1)
    run = dataclasses.replace(real, t=real.t[:20], x=np.column_stack([np.zeros(20), x2]),
                              v=real.v[:20], contact=contact)  # fmt: skip
    monkeypatch.setattr(damping, "simulate", lambda system, h, duration: run)
    s = bounce_summary(TwoDOF(K2=1860.0, C2=25.0), 0.5, 0.1)
    assert s["bounces"] == 3 and s["trajectory"] is run
    np.testing.assert_array_equal(s["clearances"], [0.002, 0.005, 0.003])
    assert s["visible"] == 3 and bounce_summary(TwoDOF(K2=1860.0, C2=25.0), 0.5, 0.1,
                                                visible_hop=0.003)["visible"] == 2  # fmt: skip


def test_tradeoff_is_bounce_summary_per_damping():
    """tradeoff gives, per C2, the bounces, visible hops and settling of bounce_summary with
    the stiffness, height, law and duration it is given."""
    values = [10.0, 60.0]
    t = tradeoff(values, K2=2000.0, h=0.4, law="no-tension", duration=8.0)
    assert t["C2"].dtype == float and np.array_equal(t["C2"], values)
    for i, c in enumerate(values):
        s = bounce_summary(TwoDOF(K2=2000.0, C2=c, contact_law="no-tension"), 0.4, 8.0)
        assert t["bounces"][i] == s["bounces"] and t["visible"][i] == s["visible"]
        np.testing.assert_equal(t["settling"][i], s["settling"])
    # the arguments matter here: the defaults (1860 N/m, 0.5 m, linear) give other counts
    linear = tradeoff(values, K2=2000.0, h=0.4, duration=8.0)
    default = tradeoff(values, duration=8.0)
    assert not np.array_equal(linear["visible"], t["visible"]) or not np.array_equal(
        linear["settling"], t["settling"]
    )
    assert not np.array_equal(default["bounces"], linear["bounces"])


def test_a_run_never_above_its_starting_excess_settles_at_once():
    """With fraction 1 the threshold is the starting excess itself, which a damped
    run never exceeds: settled at t = 0 (the test is strict, > not >=)."""
    traj = simulate(TwoDOF(K2=1860.0, C2=25.0), 0.5, 5.0)
    assert settling_time(traj, fraction=1.0) == 0.0


def test_damping_studies_default_to_the_thesis_case():
    """step_error, bounce_summary and tradeoff default to Section 4.3's drop (K2 =
    1860 N/m from 0.5 m, C2 = 25 N s/m for the step study), 30 s runs (3 s against a
    1 us reference for the step study) and a 1 mm visible hop."""
    import inspect

    def defaults(f):
        return {k: p.default for k, p in inspect.signature(f).parameters.items()
                if p.default is not inspect.Parameter.empty}  # fmt: skip

    assert defaults(step_error) == {"K2": 1860.0, "C2": 25.0, "h": 0.5, "duration": 3.0,
                                    "reference": 1e-6}  # fmt: skip
    assert defaults(bounce_summary) == {"duration": 30.0, "visible_hop": 1e-3}
    assert defaults(tradeoff) == {"K2": 1860.0, "h": 0.5, "law": "linear", "duration": 30.0}


def test_tradeoff_damping_column_is_float_from_integers():
    """C2 given as integers comes back as a float column beside the counts."""
    out = tradeoff([0, 25], duration=2.0)
    assert out["C2"].dtype == np.float64 and list(out["C2"]) == [0.0, 25.0]


def test_step_error_and_tradeoff_default_to_the_damping_studys_drop():
    """Both default to the drop of Section 4.3's damping sweep (its K2 and h); step_error
    to 3 s runs of a 25 N s/m foot against a 1 us reference, tradeoff to 30 s runs of the
    linear law."""
    import inspect

    from bouncing.book import thesis

    sweep = thesis.values()["chapter_4_damping_study"]["sweep"]
    for f in (step_error, tradeoff):
        p = inspect.signature(f).parameters
        assert p["K2"].default == float(sweep["K2_N_per_m"])
        assert p["h"].default == float(sweep["h_m"])
    p = inspect.signature(step_error).parameters
    assert (p["C2"].default, p["duration"].default, p["reference"].default) == (25.0, 3.0, 1e-6)
    p = inspect.signature(tradeoff).parameters
    assert (p["law"].default, p["duration"].default) == ("linear", 30.0)


def test_step_error_and_tradeoff_run_their_default_drop():
    """Called with their defaults, both run the damping study's drop: the step errors of a
    2 ms step and the bounces of 1 and 25 N s/m over 30 s (the 1 N s/m foot still
    bounces at the end, once per second)."""
    errors = step_error([2e-3])
    assert errors[("linear", "stage")][0] == pytest.approx(0.0010781398, rel=1e-6)
    assert errors[("no-tension", "step")][0] == pytest.approx(0.0047905580, rel=1e-6)
    t = tradeoff([1.0, 25.0])
    assert t["bounces"].tolist() == [30, 7] and t["visible"].tolist() == [30, 7]
    assert np.isnan(t["settling"][0]) and t["settling"][1] == pytest.approx(14.606)


def test_critical_damping_runs_its_trials_at_the_given_step():
    """Each trial runs at the step given: one too coarse for the fastest mode of the
    3080 N/m system (RK4 is unstable above 0.0441 s) is refused by the solver, naming dt."""
    with pytest.raises(ValueError, match=r"^dt = 0\.05 s is too coarse for the fastest mode"):
        critical_damping(TwoDOF(K2=3080.0), 0.5, dt=0.05)
