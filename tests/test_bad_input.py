"""Every public function rejects invalid input with a ValueError naming the
parameter: negative, zero, NaN, inf, wrong types, empty ranges."""

import math

import numpy as np
import pytest

from bouncing import (
    OneDOF,
    TwoDOF,
    analytic,
    damping,
    integrate,
    lyapunov_exponents,
    max_stable_dt,
    measures,
    mode_intervals,
    natural_frequencies,
    simulate,
    spectrum,
    sweep,
    switch_times,
)
from bouncing.book import comparisons, thesis
from bouncing.cli import parse_range

S = TwoDOF(K2=1000.0)
NAN, INF = math.nan, math.inf


def _traj():
    return simulate(S, 0.5, 1.0)


CASES = [
    # (name of the call, callable, parameter the message must name)
    ("OneDOF M negative", lambda: OneDOF(M=-1.0, K=1.0), "M"),
    ("OneDOF K zero", lambda: OneDOF(M=1.0, K=0.0), "K"),
    ("OneDOF C nan", lambda: OneDOF(M=1.0, K=1.0, C=NAN), "C"),
    ("OneDOF g inf", lambda: OneDOF(M=1.0, K=1.0, g=INF), "g"),
    ("OneDOF M string", lambda: OneDOF(M="1", K=1.0), "M"),
    ("OneDOF contact law", lambda: OneDOF(M=1.0, K=1.0, contact_law=3), "contact_law"),
    ("TwoDOF K2 negative", lambda: TwoDOF(K2=-1.0), "K2"),
    ("TwoDOF M2 zero", lambda: TwoDOF(K2=1.0, M2=0.0), "M2"),
    ("TwoDOF K1 inf", lambda: TwoDOF(K2=1.0, K1=INF), "K1"),
    ("TwoDOF C2 negative", lambda: TwoDOF(K2=1.0, C2=-1.0), "C2"),
    ("TwoDOF K2 list", lambda: TwoDOF(K2=[1.0]), "K2"),
    ("simulate h negative", lambda: simulate(S, -0.5, 1.0), "h"),
    ("simulate h zero", lambda: simulate(S, 0.0, 1.0), "h"),
    ("simulate duration nan", lambda: simulate(S, 0.5, NAN), "duration"),
    ("simulate dt inf", lambda: simulate(S, 0.5, 1.0, dt=INF), "dt"),
    ("simulate dt string", lambda: simulate(S, 0.5, 1.0, dt="1e-3"), "dt"),
    ("simulate dt too coarse", lambda: simulate(S, 0.5, 1.0, dt=0.5), "dt"),
    ("simulate system", lambda: simulate("system", 0.5, 1.0), "system"),
    ("simulate save_every", lambda: simulate(S, 0.5, 1.0, save_every=0), "save_every"),
    ("simulate save_every divisor", lambda: simulate(S, 0.5, 1.0, save_every=7), "save_every"),
    ("simulate method", lambda: simulate(S, 0.5, 1.0, method=None), "method"),
    ("integrate x0 short", lambda: integrate(S, [0.0], [0.0, 0.0], 1.0), "x0"),
    ("integrate v0 nan", lambda: integrate(S, [0.0, 0.0], [NAN, 0.0], 1.0), "v0"),
    ("max_stable_dt system", lambda: max_stable_dt(None), "system"),
    ("natural_frequencies system", lambda: natural_frequencies(OneDOF(M=1.0, K=1.0)), "system"),
    ("static_displacement M", lambda: analytic.static_displacement(-1.0, 1.0), "M"),
    ("travel_time h", lambda: analytic.travel_time(0.1, NAN), "h"),
    (
        "corrected_ground_frequency",
        lambda: analytic.corrected_ground_frequency(-1.0, 0.1, 0.2),
        "f_ground",
    ),
    ("flight_period h", lambda: analytic.flight_period(-1.0), "h"),
    ("ground_period system", lambda: analytic.ground_period(S, 0.2), "system"),
    ("one_dof_motion t", lambda: analytic.one_dof_motion(OneDOF(M=1.0, K=1.0), 0.2, "soon"), "t"),
    ("switch_times traj", lambda: switch_times([1, 2, 3]), "traj"),
    ("mode_intervals traj", lambda: mode_intervals(None), "traj"),
    ("measures traj", lambda: measures.phase_plane_measures("x"), "traj"),
    (
        "measures band empty",
        lambda: measures.phase_plane_measures(_traj(), band=(1.0, 1.0)),
        "band",
    ),
    ("measures spacing", lambda: measures.phase_plane_measures(_traj(), spacing=-0.01), "spacing"),
    ("thesis_band h", lambda: measures.thesis_band(0.0), "h"),
    ("sweep K2 empty", lambda: sweep([], 0.5), "K2"),
    ("sweep K2 string", lambda: sweep("stiff", 0.5), "K2"),
    ("sweep K2 inf", lambda: sweep([INF], 0.5), "K2"),
    ("sweep h", lambda: sweep([100.0], -1.0), "h"),
    ("parse_range empty", lambda: parse_range("200:100:5"), "range"),
    ("parse_range text", lambda: parse_range(""), "range"),
    ("count_bounces traj", lambda: damping.count_bounces(None), "traj"),
    ("settling_time traj", lambda: damping.settling_time(None), "traj"),
    ("settling_time fraction", lambda: damping.settling_time(_traj(), fraction=0.0), "fraction"),
    ("with_damping negative", lambda: damping.with_damping(S, -1.0), "C2"),
    (
        "critical_damping bracket",
        lambda: damping.critical_damping(S, 0.5, bracket=(5.0,)),
        "bracket",
    ),
    ("critical_damping tol", lambda: damping.critical_damping(S, 0.5, tol=NAN), "tol"),
    ("separate mode", lambda: spectrum.separate(_traj(), "air"), "mode"),
    ("separate every", lambda: spectrum.separate(_traj(), "flight", every=-1), "every"),
    ("amplitude_spectrum samples", lambda: spectrum.amplitude_spectrum("abc", 0.01), "samples"),
    ("amplitude_spectrum empty", lambda: spectrum.amplitude_spectrum([], 0.01), "samples"),
    ("amplitude_spectrum n_fft", lambda: spectrum.amplitude_spectrum([1.0, 2.0], 0.01, 1), "n_fft"),
    ("peaks amplitude", lambda: spectrum.peaks([[1.0, 2.0, 3.0]]), "amplitude"),
    ("SpectrumSetting n_fft", lambda: spectrum.SpectrumSetting(n_fft=1024.0), "n_fft"),
    ("lyapunov d0", lambda: lyapunov_exponents(S, 0.5, 10.0, "rk4", d0=-1.0), "d0"),
    ("lyapunov system", lambda: lyapunov_exponents(3, 0.5, 10.0), "system"),
    ("thesis table", lambda: thesis.table("0.0"), "number"),
    ("thesis correction", lambda: thesis.correction(None), "correction_id"),
    ("reproduce section", lambda: comparisons.collect("nowhere"), "section"),
]


@pytest.mark.parametrize("name, call, parameter", CASES, ids=[c[0] for c in CASES])
def test_rejects_invalid_input(name, call, parameter):
    """The call raises ValueError whose message starts with the parameter's name."""
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value)
    assert message.split()[0].split("[")[0].rstrip(":") in (parameter, f"{parameter}s"), message
    assert "Traceback" not in message


def test_no_silent_nan_from_a_valid_run():
    """A valid run never contains a NaN."""
    tr = _traj()
    assert np.all(np.isfinite(tr.x)) and np.all(np.isfinite(tr.v))


# Property tests (hypothesis: fixed seed, bounded examples; tests/conftest.py)
from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

#: Values outside (0, inf): zero, negatives, NaN, infinities, and non-numbers.
NOT_POSITIVE = st.one_of(
    st.floats(max_value=0.0, allow_nan=False, allow_infinity=True),
    st.sampled_from([NAN, INF, -INF]),
    st.sampled_from(["1.0", None, True, [1.0]]),
)
#: Values outside [0, inf).
NEGATIVE = st.one_of(
    st.floats(max_value=-1e-300, allow_nan=False, allow_infinity=True),
    st.sampled_from([NAN, INF, "0", None, True]),
)


def _raises_naming(call, name):
    """``call()`` raises ValueError whose message starts with the parameter's name."""
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value).startswith(name), str(info.value)


@given(
    field=st.sampled_from(["K2", "M1", "M2", "K1", "g"]),
    value=NOT_POSITIVE,
)
def test_two_dof_refuses_any_value_outside_its_range(field, value):
    """Every positive field of TwoDOF refuses anything but a finite number > 0, by name."""
    _raises_naming(lambda: TwoDOF(**{"K2": 1000.0, field: value}), field)


@given(field=st.sampled_from(["M", "K", "g"]), value=NOT_POSITIVE)
def test_one_dof_refuses_any_value_outside_its_range(field, value):
    """Every positive field of OneDOF refuses anything but a finite number > 0, by name."""
    _raises_naming(lambda: OneDOF(**{"M": 10.0, "K": 500.0, field: value}), field)


@given(value=NEGATIVE, which=st.sampled_from(["one", "two"]))
def test_dampers_refuse_negative_and_non_finite_values(value, which):
    """C and C2 take any finite value >= 0 and refuse the rest, by name."""
    if which == "one":
        _raises_naming(lambda: OneDOF(M=10.0, K=500.0, C=value), "C")
    else:
        _raises_naming(lambda: TwoDOF(K2=1000.0, C2=value), "C2")


@given(
    param=st.sampled_from(["h", "duration", "dt"]),
    value=NOT_POSITIVE,
    method=st.sampled_from(["rk4", "exact"]),
)
def test_simulate_refuses_any_height_duration_or_step_outside_its_range(param, value, method):
    """simulate's h, duration and dt refuse anything but a finite number > 0, by name."""
    args = {"h": 0.5, "duration": 1.0, "dt": 1e-3}
    args[param] = value
    _raises_naming(lambda: simulate(S, args["h"], args["duration"], dt=args["dt"],
                                    method=method), param)  # fmt: skip


@given(
    param=st.sampled_from(["h", "duration"]),
    value=st.one_of(
        st.floats(max_value=0.0, allow_nan=False, allow_infinity=True),
        st.sampled_from([NAN, INF, -INF, "1.0", None, True]),  # (a list of heights is valid)
    ),
)
def test_lyapunov_refuses_any_height_or_duration_outside_its_range(param, value):
    """lyapunov_exponents' h and duration refuse anything but a finite number > 0."""
    args = {"h": 0.5, "duration": 10.0}
    args[param] = value
    _raises_naming(lambda: lyapunov_exponents(S, args["h"], args["duration"]), param)
