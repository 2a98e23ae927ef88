"""Tests of bouncing.maps: the grid, the quantities, the Zarr store and the Dask engine."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import time_limit

from bouncing import THESIS_TWO_DOF, TwoDOF, lyapunov_exponents, periodic_orbit, simulate
from bouncing.cli import main
from bouncing.damping import count_bounces
from bouncing.maps import QUANTITIES, compute_map, engine, map_grid, open_map, parse_range
from bouncing.maps.store import DIGEST
from bouncing.measures import scaled_band
from bouncing.sweep import sweep

K2 = np.arange(500.0, 2000.0, 100.0)  # 15 springs, chaotic and regular drops among them
H = [0.2, 0.5]


def _run(tmp_path, name="m.zarr", **kw):
    args = {"K2": K2, "h": H, "duration": 200.0, "per_chunk": 6, "workers": 1} | kw
    return compute_map("lyapunov", tmp_path / name, **args)


def _same(a, b):
    """Every variable of two maps equal bit for bit (NaN where NaN)."""
    assert list(a.data_vars) == list(b.data_vars)
    for v in a.data_vars:
        x, y = a[v].values, b[v].values
        assert x.dtype == y.dtype and x.tobytes() == y.tobytes(), v


# the grid -----------------------------------------------------------------


def test_parse_range_includes_stop_and_rounds_to_written_digits():
    """start:stop:step includes stop and gives the values as written (0.1:1.0:0.3 ends at 1.0)."""
    assert parse_range("h", "0.1:1.0:0.3").tolist() == [0.1, 0.4, 0.7, 1.0]
    assert parse_range("K2", "100:4000:5").size == 781
    assert parse_range("h", "0.1:1.5:0.01").size == 141
    assert parse_range("C2", "25").tolist() == [25.0]


@pytest.mark.parametrize(
    "text, match",
    [("100:50:5", "K2 range '100:50:5' is empty"), ("100:4000:-5", "K2 step must be > 0"),
     ("1:2", "K2 must be a number or start:stop:step"), ("a:b:c", "K2 must contain numbers"),
     ("nan", "K2 'nan' must be finite")],
)  # fmt: skip
def test_parse_range_names_the_parameter(text, match):
    """A malformed range is refused with the parameter's name."""
    with pytest.raises(ValueError, match=match):
        parse_range("K2", text)


@pytest.mark.parametrize(
    "text, match",
    [("25", r"^h must be start:stop:step \(e.g. 100:4000:5\), got '25'$"),
     ("1:2", r"^h must be start:stop:step \(e.g. 100:4000:5\), got '1:2'$"),
     ("a:b:c", r"^h must contain three numbers \(start:stop:step\), got 'a:b:c'$"),
     ("0.1:1:0", r"^h step must be > 0, got 0 in '0.1:1:0'$")],
)  # fmt: skip
def test_parse_range_of_a_range_only_parameter(text, match):
    """Where only a range is allowed, one value or two parts are refused with the range's
    form, non-numbers ask for three numbers, and a zero step is refused."""
    with pytest.raises(ValueError, match=match):
        parse_range("h", text, single=False)


def test_parse_range_rounds_to_the_start_and_step_digits():
    """The values keep the decimals written in start and step (0.125 with a 0.5 step stays
    0.125, 0.625), whatever the stop's."""
    assert parse_range("h", "0.125:1:0.5").tolist() == [0.125, 0.625]
    assert parse_range("h", "0.125:1:0.5", single=False).tolist() == [0.125, 0.625]


def test_chunks_take_whole_trailing_dimensions_then_split_evenly():
    """Chunks cover whole K2 rows while they fit, then equal pieces, never a small remainder."""
    g = map_grid(500, K2=np.arange(100.0, 4000.1, 5.0), h=np.arange(10) / 10 + 0.1)
    assert g.dims == ("h", "K2") and g.shape == (10, 781)
    assert g.chunks == (1, 391) and g.chunk_grid == (10, 2)
    g = map_grid(2000, K2=np.arange(100.0, 4000.1, 5.0), h=np.arange(10) / 10 + 0.1)
    assert g.chunks == (2, 781)
    g = map_grid(3, K2=[1.0, 2.0], h=[0.1, 0.2], C2=[0.0, 1.0, 2.0])
    assert g.dims == ("C2", "h", "K2") and g.chunks == (1, 1, 2)


def test_chunk_points_cover_the_grid_once_in_c_order():
    """The chunks' points, put together, are every grid point exactly once."""
    g = map_grid(4, K2=[1.0, 2.0, 3.0], h=[0.1, 0.2, 0.3], M1=12.0)
    seen = []
    for c in g.chunk_ids():
        p = g.points(c)
        assert np.all(p["M1"] == 12.0) and np.all(p["M2"] == 1.0)
        seen += list(zip(p["h"], p["K2"], strict=True))
    assert sorted(seen) == sorted((h, k) for h in (0.1, 0.2, 0.3) for k in (1.0, 2.0, 3.0))


def test_a_chunk_index_of_another_length_than_the_grids_dimensions_is_refused():
    """region and points take one index per dimension: one too few or too many raises."""
    g = map_grid(4, K2=[1.0, 2.0, 3.0], h=[0.1, 0.2, 0.3])
    assert g.region((1, 0)) == (slice(1, 2), slice(0, 3))
    for wrong in ((1,), (1, 0, 0)):
        with pytest.raises(ValueError, match="zip"):
            g.region(wrong)
        with pytest.raises(ValueError, match="zip"):
            g.points(wrong)


# the quantities: each equals the package's own function ---------------------


def test_lyapunov_map_equals_the_direct_batch(tmp_path):
    """The lyapunov map is bit-identical to lyapunov_exponents over the same points."""
    ds = _run(tmp_path).dataset
    k2, h = np.meshgrid(K2, H)
    direct = lyapunov_exponents(THESIS_TWO_DOF, h, 200.0, K2=k2)
    assert ds.exponent.values.tobytes() == direct.exponent.tobytes()
    assert ds.exponent_half.values.tobytes() == direct.exponent_half.tobytes()
    assert set(np.unique(ds.label.values)) <= {0, 1, 2}
    assert ds.contact_fraction.values.tobytes() == direct.contact_fraction.tobytes()
    assert np.array_equal(ds.switches.values, direct.switches)
    rk4 = compute_map("lyapunov", tmp_path / "rk4.zarr", K2=K2[:2], h=H[0], duration=20.0,
                      method="rk4", dt=2e-3, workers=1).dataset  # fmt: skip
    two = lyapunov_exponents(THESIS_TWO_DOF, H[0], 20.0, K2=K2[:2], method="rk4", dt=2e-3)
    assert rk4.exponent.values.tobytes() == two.exponent.tobytes()


def test_measure_maps_equal_sweep_with_the_scaled_band(tmp_path):
    """sum_std and area equal sweep() with one band rule, scaled_band(h), at every height."""
    for q in ("sum_std", "area"):
        ds = compute_map(q, tmp_path / f"{q}.zarr", K2=K2, h=H, workers=1).dataset
        for i, h in enumerate(H):
            direct = sweep(K2, h, band=scaled_band(h))
            assert ds[q].values[i].tobytes() == getattr(direct, q).tobytes()
            points = round((direct.band[1] - direct.band[0]) / direct.spacing)
            assert np.all(ds.grid_points.values[i] == points)


def test_bounce_and_orbit_maps_equal_their_functions(tmp_path):
    """bounces equals count_bounces(simulate(...)), orbit equals periodic_orbit, point by point."""
    b = compute_map("bounces", tmp_path / "b.zarr", K2=[800.0, 1860.0], C2=[0.0, 25.0], workers=1)
    for i, c2 in enumerate([0.0, 25.0]):
        for j, k2 in enumerate([800.0, 1860.0]):
            run = simulate(TwoDOF(K2=k2, C2=c2), 0.5, 14.0)
            assert b.dataset.bounces.values[i, j] == count_bounces(run)
    o = compute_map("orbit", tmp_path / "o.zarr", K2=[570.0, 1500.0], h=0.2, workers=1).dataset
    names = o.stability.attrs["flag_meanings"].split()
    assert o.stability.values[0] == 0 and np.isnan(o.period.values[0])  # Newton fails: none found
    with pytest.raises(ValueError):
        periodic_orbit(TwoDOF(K2=570.0), 0.2)
    orbit = periodic_orbit(TwoDOF(K2=1500.0), 0.2)
    assert o.period.values[1] == orbit.period and names[o.stability.values[1]] == orbit.stability
    assert o.trace.values[1] == float(np.sum(orbit.multipliers).real)
    assert o.lowest.values[1] == orbit.lowest
    r = compute_map("bounces", tmp_path / "r.zarr", K2=[1860.0], C2=[25.0], method="rk4",
                    dt=2e-3, workers=1).dataset  # fmt: skip
    run = simulate(TwoDOF(K2=1860.0, C2=25.0), 0.5, 14.0, dt=2e-3, method="rk4")
    assert r.bounces.values.ravel().tolist() == [count_bounces(run)]


def test_elliptic_map_equals_the_orbit_search_and_the_circling_test(tmp_path):
    """elliptic counts find_orbits(grid=True)'s orbits and elliptic ones, keeps the trace
    closest to elliptic and says whether the drop's 300 touchdowns circle one."""
    from bouncing.maps.compute import CIRCLE_TOUCHDOWNS
    from bouncing.orbits.diagram import touchdown_sequence
    from bouncing.orbits.islands import circles
    from bouncing.orbits.search import find_orbits

    k2 = [3080.0, 1860.0]
    e = compute_map("elliptic", tmp_path / "e.zarr", K2=k2, h=0.5, workers=1).dataset
    for i, k in enumerate(k2):
        s = TwoDOF(K2=k)
        orbits = find_orbits(s, 0.5, (1,), seeds=4, max_steps=15, grid=True)
        stable = [o for o in orbits if o.stability == "elliptic"]
        assert e.found.values[i] == len(orbits) and e.elliptic.values[i] == len(stable)
        traces = [float(np.sum(o.multipliers).real) for o in orbits]
        assert e.trace.values[i] == min(traces, key=abs)
        seq = touchdown_sequence(s, 0.5, CIRCLE_TOUCHDOWNS)
        sec = np.column_stack([seq[:, 0], seq[:, 2]])
        assert e.circled.values[i] == any(circles(sec, (o.x[0], o.v[0])) for o in stable)
    # the thesis's repeated-bouncing spring circles its orbit; its chaotic one does not
    assert e.circled.values.tolist() == [1, 0]
    none = compute_map("elliptic", tmp_path / "n.zarr", K2=[100.0], h=0.2, workers=1).dataset
    assert int(none.found) == 0 and int(none.circled) == 0
    assert np.isnan(float(none.trace))  # no orbit: no trace
    # at 1500 N/m, 1 m a flip-unstable orbit (trace -2.015) and an elliptic one (1.213):
    # the trace kept is the one nearest 0, not the smallest
    two = compute_map("elliptic", tmp_path / "t.zarr", K2=[1500.0], h=1.0, workers=1).dataset
    found = find_orbits(TwoDOF(K2=1500.0), 1.0, (1,), seeds=4, max_steps=15, grid=True)
    traces = [float(np.sum(o.multipliers).real) for o in found]
    assert min(traces) < -2.0 < 0.0 < float(two.trace) == min(traces, key=abs)


def test_bounce_and_elliptic_points_pass_their_settings_and_centres_on(monkeypatch):
    """A bounce count simulates with the settings' method and step (RK4 at 0.5 ms here,
    not the default 1 ms); the circling test gets each elliptic orbit's (x1, v1)."""
    from bouncing.maps import compute
    from bouncing.maps.quantities import MapSettings
    from bouncing.orbits.search import find_orbits

    point = {"C2": np.array([5.0]), "K1": np.array([1000.0]), "M2": np.array([1.0]),
             "M1": np.array([10.0]), "h": np.array([0.5]), "K2": np.array([3080.0])}  # fmt: skip
    calls, real_simulate = [], compute.simulate

    def spy_simulate(*args, **kwargs):
        calls.append(kwargs)
        return real_simulate(*args, **kwargs)

    monkeypatch.setattr(compute, "simulate", spy_simulate)
    out = {"bounces": np.zeros(1, dtype=int)}
    compute.bounces_points(point, MapSettings("bounces", "rk4", 3.0, 5e-4), out)
    assert calls == [{"dt": 5e-4, "method": "rk4"}] and out["bounces"][0] > 0
    centres, real_circles = [], compute.circles_any

    def spy_circles(section, points, strides):
        assert list(strides) == [1]  # a period-1 orbit: every touchdown
        centres.extend(tuple(p) for p in points)
        return real_circles(section, points, strides)

    monkeypatch.setattr(compute, "circles_any", spy_circles)
    point["C2"] = np.array([0.0])
    out = {k: np.zeros(1) for k in ("found", "elliptic", "trace", "circled")}
    compute.elliptic_points(point, MapSettings("elliptic", "exact", 0.0, 0.0), out)
    stable = [o for o in find_orbits(TwoDOF(K2=3080.0), 0.5, (1,), seeds=4, max_steps=15,
                                     grid=True) if o.stability == "elliptic"]  # fmt: skip
    assert centres and set(centres) <= {(o.x[0], o.v[0]) for o in stable}
    assert all(x1 != 0.0 for x1, _ in centres)  # the body's x1, not the foot's x2 = 0


def test_dataset_carries_units_definition_and_provenance(tmp_path):
    """Every variable and coordinate has units; the attributes say what, how and by which code."""
    ds = _run(tmp_path).dataset
    for name in [*ds.data_vars, *ds.coords]:
        assert ds[name].attrs["units"], name
    assert ds.M1.values == 10.0 and ds.M1.attrs["units"] == "kg"
    for key in ("quantity", "definition", "method", "duration_s", "dt_s", "bouncing_version",
                "git_commit", "code_fingerprint"):  # fmt: skip
        assert key in ds.attrs, key
    assert ds.attrs["method"] == "exact" and ds.attrs["duration_s"] == 200.0
    assert DIGEST not in ds


# determinism ------------------------------------------------------------------


def test_chunk_size_and_threads_do_not_change_a_bit(tmp_path):
    """Other chunk sizes and kernel threads give the same map, bit for bit."""
    a = _run(tmp_path, "a.zarr").dataset
    b = _run(tmp_path, "b.zarr", per_chunk=11, threads=2).dataset
    c = _run(tmp_path, "c.zarr", per_chunk=30).dataset
    _same(a, b)
    _same(a, c)


def test_two_worker_cluster_equals_serial(tmp_path):
    """A LocalCluster of 2 worker processes on 127.0.0.1, by its address, gives the serial map."""
    from distributed import LocalCluster

    serial = _run(tmp_path, "serial.zarr").dataset
    with time_limit(180):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None) as cluster:  # fmt: skip
            run = _run(tmp_path, "cluster.zarr", workers=None,
                       scheduler=cluster.scheduler_address)  # fmt: skip
    assert run.workers == 2 and run.computed == 6
    _same(serial, run.dataset)


@pytest.mark.parametrize("workers", [1, 2])
def test_a_maps_own_cluster_starts_without_a_warning_with_port_8787_taken(workers):
    """With port 8787 taken (another cluster's HTTP server, as when two notebooks of a
    parallel build compute maps), a map's own cluster starts with nothing on stderr."""
    import socket

    from bouncing.maps.engine import _client

    with socket.socket() as taken:
        with contextlib.suppress(OSError):  # taken already: the same test
            taken.bind(("127.0.0.1", 8787))
            taken.listen()
        with warnings.catch_warnings(), time_limit(120):
            warnings.simplefilter("error")
            client, cluster = _client(None, workers)
        client.close()
        cluster.close()


# the store ----------------------------------------------------------------


def test_a_store_of_another_map_is_refused_unless_overwrite(tmp_path):
    """Another grid, quantity or duration is refused naming what differs; overwrite replaces it."""
    _run(tmp_path)
    with pytest.raises(ValueError, match="another coords"):
        _run(tmp_path, K2=K2[:5])
    with pytest.raises(ValueError, match=r"another duration \(200\.0, not 100\.0\)"):
        _run(tmp_path, duration=100.0)  # the stored value, then the one asked for
    with pytest.raises(ValueError, match="another quantity"):
        compute_map("sum_std", tmp_path / "m.zarr", K2=K2, h=H, per_chunk=6, workers=1)
    with pytest.raises(ValueError, match="another chunks"):
        _run(tmp_path, per_chunk=15)
    run = _run(tmp_path, K2=K2[:5], overwrite=True)
    assert run.computed == 2 and run.dataset.sizes["K2"] == 5
    (tmp_path / "plain").mkdir()
    with pytest.raises(ValueError, match=r"plain is not a bouncing map store; refusing"):
        _run(tmp_path, "plain")
    assert not any((tmp_path / "plain").iterdir())  # only read: nothing written there
    import zarr

    zarr.open_group(str(tmp_path / "bare.zarr"), mode="w")  # a Zarr group, not a map's
    with pytest.raises(ValueError, match=r"bare\.zarr is not a bouncing map store; refusing"):
        _run(tmp_path, "bare.zarr")


def test_a_resumed_store_computes_nothing_again(tmp_path):
    """The same map asked for twice is read back, with no chunk computed."""
    first = _run(tmp_path)
    again = _run(tmp_path)
    assert (first.computed, first.reused) == (6, 0) and (again.computed, again.reused) == (0, 6)
    _same(first.dataset, again.dataset)


@pytest.mark.parametrize("damage", ["delete", "truncate"])
def test_a_damaged_chunk_is_recomputed_never_read(tmp_path, damage):
    """A deleted or truncated chunk file makes its chunk missing: refused, then recomputed alone."""
    good = _run(tmp_path).dataset
    chunk = tmp_path / "m.zarr" / "exponent" / "c" / "1" / "0"
    if damage == "delete":
        chunk.unlink()
    else:
        chunk.write_bytes(chunk.read_bytes()[:10])
    with pytest.raises(ValueError, match="incomplete"):
        open_map(tmp_path / "m.zarr")
    masked = open_map(tmp_path / "m.zarr", allow_incomplete=True)
    assert masked.attrs["chunks_missing"] == 1 and np.isnan(masked.exponent.values[1, :5]).all()
    assert not np.isnan(masked.exponent.values[1, 5:]).any()
    run = _run(tmp_path)
    assert (run.computed, run.reused) == (1, 5)
    _same(good, run.dataset)


def test_xarray_opens_a_finished_store_without_warning(tmp_path):
    """Consolidated metadata: xr.open_zarr with its defaults warns of nothing, resumed too."""
    import xarray as xr

    def opened_quietly(run):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ds = xr.open_zarr(tmp_path / "m.zarr")
            values = ds.exponent.values
        assert [str(w.message) for w in caught] == []
        assert values.tobytes() == run.dataset.exponent.values.tobytes()

    opened_quietly(_run(tmp_path))
    (tmp_path / "m.zarr" / "exponent" / "c" / "1" / "0").unlink()
    resumed = _run(tmp_path)  # a resume that computes the lost chunk again
    assert (resumed.computed, resumed.reused) == (1, 5)
    opened_quietly(resumed)


def test_kill_and_resume_is_bit_identical(tmp_path):
    """A CLI run killed (SIGKILL) mid-map, started again, ends equal to an uninterrupted run."""
    args = ["--k2", "100:4000:10", "--h", "0.2:0.5:0.3", "--quantity", "lyapunov",
            "--duration", "250", "--chunk", "20", "--workers", "1", "--quiet",
            "--out", str(tmp_path / "k.zarr")]  # fmt: skip
    command = [sys.executable, "-m", "bouncing", "map", *args]
    digests = tmp_path / "k.zarr" / DIGEST / "c"
    with time_limit(240):
        proc = subprocess.Popen(command, start_new_session=True, stdout=subprocess.PIPE)
        while len([p for p in digests.rglob("*") if p.is_file() and p.suffix != ".partial"]) < 3:
            assert proc.poll() is None, "the map finished before it could be killed"
            time.sleep(0.02)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        with pytest.raises(ValueError, match="incomplete"):
            open_map(tmp_path / "k.zarr")
        resumed = subprocess.run(command, capture_output=True, text=True, check=True)
    computed, reused = (int(s) for s in _counts(resumed.stdout))
    assert reused >= 3 and computed + reused == 40 and computed < 40
    whole = compute_map("lyapunov", tmp_path / "whole.zarr", K2=parse_range("K2", "100:4000:10"),
                        h=[0.2, 0.5], duration=250.0, per_chunk=20, workers=1)  # fmt: skip
    _same(whole.dataset, open_map(tmp_path / "k.zarr"))


def _counts(summary: str):
    import re

    m = re.search(r"(\d+) chunks computed, (\d+) reused", summary)
    assert m, summary
    return m.groups()


# bad input ------------------------------------------------------------------


@pytest.mark.parametrize(
    "extra, match",
    [
        (["--k2", "100:50:5"], "K2 range '100:50:5' is empty"),
        (["--k2", "100:4000:-5"], "K2 step must be > 0"),
        (
            ["--k2", "-5:100:5"],
            "K2 (foot stiffness) must be finite and > 0 N/m (allowed range (0, inf)), got -5",
        ),
        (["--m1", "0"], "M1 (body mass) must be finite and > 0 kg"),
        (["--c2", "-1"], "C2 (foot damping) must be finite and >= 0 N s/m"),
        (["--quantity", "speed"], "quantity must be one of lyapunov"),
        (["--method", "rk5"], "method must be one of exact, rk4"),
        (["--duration", "-1"], "duration must be > 0"),
        (["--workers", "0"], "workers must be > 0"),
        (["--out", "/proc/map.zarr"], "out: cannot write /proc/map.zarr"),
        (["--quantity", "orbit", "--c2", "5"], "C2 must be 0 for quantity 'orbit'"),
    ],
)
def test_bad_map_input_exits_nonzero_naming_the_parameter(tmp_path, capsys, extra, match):
    """Bad grids and settings exit 2 with one line naming the parameter, before any work."""
    out = tmp_path / "bad.zarr"
    base = ["map", "--k2", "100:200:50", "--h", "0.5", "--quantity", "lyapunov", "--out", str(out)]
    assert main(base + extra) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("error: ") and match in err, err
    assert not out.exists()


def test_a_maps_output_path_is_checked_where_the_store_would_be_made(tmp_path, monkeypatch):
    """A file is refused unless overwrite; under a file, or where no directory can be made,
    the refusal names the path and why; a bare name is checked in the working directory."""
    from bouncing.maps.engine import _check_out

    file = tmp_path / "file"
    file.write_text("x")
    with pytest.raises(ValueError) as refused:
        _check_out(file, False)
    assert str(refused.value) == (
        f"out: {file} is a file, not a map store (give --overwrite to replace it)")  # fmt: skip
    assert _check_out(file, True) == file
    under = file / "a" / "m.zarr"
    with pytest.raises(ValueError) as refused:
        _check_out(under, True)
    assert str(refused.value) == f"out: cannot write {under} ({file} is not a directory)"
    monkeypatch.chdir(tmp_path)
    assert _check_out("m.zarr", False) == Path("m.zarr")
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".bouncing-write-test")]


class _Planned(Exception):
    """Raised in place of the cluster's work: compute_map got that far."""


@pytest.fixture
def planned(monkeypatch):
    """compute_map up to the cluster: ``plan(quantity, out, **kw)`` returns what the cluster
    and the gathering were given; no cluster starts and no chunk is computed."""
    from bouncing.maps import engine as E

    seen = {}

    class Client:
        def close(self):
            seen["closed"] = True

    def client(scheduler, workers):
        seen.update(scheduler=scheduler, workers=workers)
        return Client(), None

    def gather(client, spec, todo, threads, *rest):
        seen.update(spec=spec, todo=todo, threads=threads)
        raise _Planned

    monkeypatch.setattr(E, "_client", client)
    monkeypatch.setattr(E, "_gather", gather)

    def plan(quantity, out, **kw):
        seen.clear()
        with pytest.raises(_Planned):
            E.compute_map(quantity, out, **kw)
        return dict(seen)

    return plan


def test_a_maps_chunks_hold_about_a_task_of_work_by_its_cost_damped_or_not(tmp_path, planned):
    """Without per_chunk a chunk holds TASK_SECONDS of drops by the quantity's cost model,
    the damped cost when any C2 > 0 (fixed or swept), and at least one drop."""
    from bouncing.maps import engine as E
    from bouncing.maps.quantities import map_settings

    k2 = np.linspace(600.0, 4000.0, 500)

    def chunks(damped, duration=None, **values):
        cost = map_settings("lyapunov", duration=duration).seconds_per_drop(damped)
        return map_grid(max(1, round(E.TASK_SECONDS / cost)), K2=k2, **values).chunks

    assert chunks(False)[-1] > 100 and chunks(True)[-1] == 2  # 227 and 2.5 drops a task
    for damped, values in [(False, {}), (False, {"C2": 0.0}), (True, {"C2": 0.5}),
                           (True, {"C2": [0.0, 5.0]})]:  # fmt: skip
        seen = planned("lyapunov", tmp_path / f"m{values}.zarr", K2=k2, **values)
        assert tuple(seen["spec"]["grid"]["chunks"]) == chunks(damped, **values), values
    long = planned("lyapunov", tmp_path / "long.zarr", K2=k2, C2=5.0, duration=5000.0)
    assert tuple(long["spec"]["grid"]["chunks"]) == (1,) == chunks(True, 5000.0, C2=5.0)[-1:]


def test_a_map_hands_the_cluster_its_workers_threads_and_a_spec_of_its_format(
    tmp_path, planned, monkeypatch
):
    """By default a worker per core (one if the count is unknown) and one kernel thread a
    task; the spec names the store format; overwrite replaces a file at out."""
    from bouncing.maps import engine as E
    from bouncing.maps.store import FORMAT

    monkeypatch.setattr(E.os, "cpu_count", lambda: 3)
    seen = planned("bounces", tmp_path / "a.zarr", K2=[600.0, 700.0], h=0.5)
    assert (seen["scheduler"], seen["workers"], seen["threads"]) == (None, 3, 1)
    assert seen["spec"]["format"] == FORMAT and seen["closed"]
    assert seen["todo"] == [(0,)]
    monkeypatch.setattr(E.os, "cpu_count", lambda: None)
    (tmp_path / "file").write_text("x")
    seen = planned("bounces", tmp_path / "file", K2=[600.0], h=0.5, overwrite=True, threads=2)
    assert (seen["workers"], seen["threads"]) == (1, 2) and (tmp_path / "file").is_dir()


def test_a_maps_refusals_before_any_work_name_what_is_wrong(tmp_path, planned):
    """threads is named when not positive; workers with a scheduler is refused; the
    undamped-only quantities refuse C2 > 0 fixed and any swept C2."""
    from bouncing.maps import engine as E

    def refused(quantity="bounces", **kw):
        with pytest.raises(ValueError) as error:
            E.compute_map(quantity, tmp_path / "r.zarr", **{"K2": [600.0], "h": 0.5} | kw)
        assert not (tmp_path / "r.zarr").exists()
        return str(error.value)

    assert refused(threads=0) == "threads must be > 0 (allowed range (0, inf)), got 0.0"
    assert refused(scheduler="tcp://127.0.0.1:1", workers=2) == (
        "workers applies to the local cluster only, not with a scheduler")  # fmt: skip
    for quantity in ("orbit", "elliptic"):
        for c2 in (0.5, [0.0, 5.0]):
            assert refused(quantity, C2=c2) == (
                f"C2 must be 0 for quantity {quantity!r} (it needs undamped drops)")  # fmt: skip
    assert planned("orbit", tmp_path / "o.zarr", K2=[600.0], h=0.5, C2=0.0)["todo"] == [()]


class _Done:
    """A stand-in for a Dask future whose task has already finished."""

    def __init__(self, value):
        self.value = value

    def result(self):
        return self.value

    def release(self):
        pass


@pytest.fixture
def in_process(monkeypatch):
    """compute_map with its chunks computed at once in this process by a stand-in client
    (a scheduler that reports three workers); returns what the client was asked."""
    import distributed

    from bouncing.maps import engine as E

    asked = {"submitted": [], "clusters": []}

    class Client:
        def submit(self, fn, *args, key, pure):
            asked["submitted"].append((key, pure))
            return _Done(fn(*args))

        def scheduler_info(self, n_workers):
            return {"workers": {f"w{i}": {} for i in range(3)}} if n_workers == -1 else {}

        def close(self):
            pass

    def client(scheduler, workers):
        asked["clusters"].append((scheduler, workers))
        return Client(), None

    monkeypatch.setattr(E, "_client", client)
    monkeypatch.setattr(distributed, "as_completed", iter)
    return asked


def test_a_maps_run_reports_its_chunks_progress_workers_and_times(tmp_path, in_process):
    """progress gets (0, total) first, then the drops done as each chunk arrives; the run
    counts the computed and reused chunks, the workers used (the scheduler's own count),
    the tasks' time and the simulated time; a resumed run computes and spends nothing."""
    from bouncing.maps import engine as E

    calls = []
    kw = {
        "K2": [600.0, 700.0, 800.0],
        "h": 0.5,
        "per_chunk": 2,
        "progress": lambda *a: calls.append(a),
    }
    run = E.compute_map("bounces", tmp_path / "b.zarr", scheduler="tcp://127.0.0.1:1", **kw)
    assert calls == [(0, 3), (2, 3), (3, 3)]
    assert [s for s, _ in in_process["clusters"]] == ["tcp://127.0.0.1:1"]
    assert (run.computed, run.reused, run.workers) == (2, 0, 3)
    assert 0.0 < run.task_seconds and 0.0 <= run.seconds < 120.0
    assert run.trajectory_seconds == 14.0 * 3
    assert [pure for _, pure in in_process["submitted"]] == [False, False]
    calls.clear()
    again = E.compute_map("bounces", tmp_path / "b.zarr", workers=2, **kw)
    assert calls == [(3, 3)] and (again.computed, again.reused, again.workers) == (0, 2, 2)
    assert (again.task_seconds, again.trajectory_seconds) == (0.0, 0.0)
    assert 0.0 <= again.seconds < 120.0 and len(in_process["clusters"]) == 1  # none needed


def test_a_local_cluster_has_a_thread_for_one_worker_and_processes_on_loopback_for_more(
    monkeypatch,
):
    """One worker runs in this process; more run as processes on 127.0.0.1, a thread each,
    without a dashboard and with quiet logs; a scheduler is reached with a 20 s limit, and
    one that cannot be reached is a ValueError naming it."""
    import logging

    import distributed

    from bouncing.maps import engine as E

    made = []

    class Cluster:
        def __init__(self, **kw):
            made.append(kw)

    class Client:
        def __init__(self, *args, **kw):
            if args and args[0] == "tcp://nowhere:1":
                raise OSError("no route")
            made.append((args, kw))

    monkeypatch.setattr(distributed, "LocalCluster", Cluster)
    monkeypatch.setattr(distributed, "Client", Client)
    base = {"threads_per_worker": 1, "dashboard_address": None,
            "scheduler_kwargs": {"dashboard_address": "127.0.0.1:0"},
            "silence_logs": logging.CRITICAL}  # fmt: skip
    for workers, where in [
        (1, {"processes": False}),
        (2, {"processes": True, "host": "127.0.0.1"}),
    ]:
        made.clear()
        client, cluster = E._client(None, workers)
        assert made[0] == {"n_workers": workers} | base | where and isinstance(cluster, Cluster)
        assert made[1] == ((cluster,), {})
    made.clear()
    assert E._client("tcp://there:8786", 4)[1] is None
    assert made == [(("tcp://there:8786",), {"timeout": "20s"})]
    with pytest.raises(ValueError) as refused:
        E._client("tcp://nowhere:1", None)
    assert str(refused.value) == "scheduler: cannot reach 'tcp://nowhere:1' (no route)"


def test_a_point_is_the_system_of_its_own_parameters_and_its_values_the_stores_dtypes():
    """A point's system takes each of its parameters, none left at the thesis's value, and
    compute_points gives each variable in its store dtype (a bounce count as i4, a label i1)."""
    from bouncing.maps import compute as C
    from bouncing.maps.quantities import compute_points, map_settings

    points = {"K2": np.array([650.0, 700.0]), "M1": np.array([9.0, 12.0]),
              "M2": np.array([1.0, 2.0]), "K1": np.array([1000.0, 1500.0]),
              "C2": np.array([0.0, 0.3]), "h": np.array([0.5, 0.4])}  # fmt: skip
    assert C._system(points, 1) == TwoDOF(K2=700.0, M1=12.0, M2=2.0, K1=1500.0, C2=0.3)
    for quantity in ("bounces", "lyapunov"):
        out = compute_points(points, map_settings(quantity, duration=5.0))
        assert {k: v.dtype for k, v in out.items()} == {
            v.name: np.dtype(v.dtype) for v in QUANTITIES[quantity].variables
        }


def test_a_grids_and_a_quantitys_settings_refusals_in_full():
    """map_grid and map_settings refuse, each in one message naming the parameter and what
    is allowed: unknown parameters (the first in name order), repeated values, per_chunk
    < 1, an unknown quantity, a duration or dt where none applies, more than 1e9 steps; a
    quantity with no run has duration and dt 0."""
    from bouncing.maps.quantities import MapSettings, map_settings

    for call, message in [
        (lambda: map_grid(2, Q=1.0, A=2.0),
         "unknown map parameter 'A'; allowed: C2, K1, M2, M1, h, K2"),
        (lambda: map_grid(2, K2=[600.0, 600.0]),
         "K2 (foot stiffness) values must be distinct, got 1 repeats"),
        (lambda: map_grid(0, K2=[600.0, 700.0]),
         "per_chunk must be > 0 (allowed range (0, inf)), got 0.0"),
        (lambda: map_settings("speed"),
         "quantity must be one of lyapunov, sum_std, area, bounces, orbit, elliptic; "
         "got 'speed'"),
        (lambda: map_settings("orbit", duration=5.0),
         "duration does not apply to quantity 'orbit' (no run)"),
        (lambda: map_settings("orbit", dt=0.001),
         "dt applies to a fixed-step method of a run only, got dt=0.001 with 'exact' for "
         "quantity 'orbit'"),
        (lambda: map_settings("bounces", duration=2e6),
         "duration / dt = 2e+09 steps is more than 1e9"),
    ]:  # fmt: skip
        with pytest.raises(ValueError) as refused:
            call()
        assert str(refused.value) == message
    assert map_settings("orbit") == MapSettings("orbit", "exact", 0.0, 0.0)
    assert map_settings("bounces", duration=1e6).duration == 1e6  # 1e9 steps: allowed
    with pytest.raises(ValueError, match="more than 1e9"):
        map_settings("bounces", duration=1e6 + 0.0005)  # half a step more


def test_every_quantity_has_units_and_a_definition():
    """Each quantity's variables name their units and its definition says what is computed."""
    for q in QUANTITIES.values():
        assert len(q.definition) > 60
        assert all(v.units and v.long_name for v in q.variables)


# Property tests (hypothesis: fixed seed, bounded examples; tests/conftest.py)
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from bouncing.maps.quantities import compute_points, map_settings  # noqa: E402


def _points(k2, h):
    n = len(k2)
    return {"K2": np.array(k2), "h": np.array(h), "M1": np.full(n, 10.0),
            "M2": np.full(n, 1.0), "K1": np.full(n, 1000.0), "C2": np.zeros(n)}  # fmt: skip


@settings(max_examples=8)
@given(
    drops=st.lists(st.tuples(st.floats(100.0, 4000.0), st.floats(0.1, 1.5)), min_size=2,
                   max_size=6),
    cut=st.integers(1, 5),
    quantity=st.sampled_from(["lyapunov", "bounces", "orbit", "elliptic"]),
)  # fmt: skip
def test_a_points_values_do_not_depend_on_its_chunk(drops, cut, quantity):
    """Computed in two chunks or in one, every point gets the same bits."""
    k2, h = zip(*drops, strict=True)
    settings_ = map_settings(
        quantity, duration=20.0 if quantity in ("lyapunov", "bounces") else None
    )
    whole = compute_points(_points(k2, h), settings_)
    cut = min(cut, len(k2) - 1)
    parts = [compute_points(_points(k2[s], h[s]), settings_)
             for s in (slice(0, cut), slice(cut, None))]  # fmt: skip
    for name, values in whole.items():
        joined = np.concatenate([p[name] for p in parts])
        assert np.array_equal(values, joined, equal_nan=True), name


@given(
    start=st.integers(-5000, 5000),
    step=st.integers(1, 500),
    count=st.integers(1, 60),
    digits=st.integers(0, 4),
)
def test_parse_range_round_trips(start, step, count, digits):
    """Writing start:stop:step with d decimals and parsing it gives the values
    start + i step to d decimals, stop included, and writing those back parses
    to the same array."""
    scale = 10.0**-digits
    a, s = start * scale, step * scale
    b = (start + step * (count - 1)) * scale
    text = f"{a:.{digits}f}:{b:.{digits}f}:{s:.{digits}f}"
    values = parse_range("K2", text)
    assert values.size == count
    assert np.allclose(values, a + s * np.arange(count), atol=0.5 * scale)
    assert values[-1] == round(b, digits)
    again = f"{values[0]:.{digits}f}:{values[-1]:.{digits}f}:{s:.{digits}f}"
    assert np.array_equal(parse_range("K2", again), values)
    assert np.array_equal(parse_range("h", repr(float(values[0]))), values[:1])


def test_map_run_summary_says_what_was_written_reused_and_how_fast():
    """The summary line names the quantity, the drops and the grid, the store, the chunks
    computed and reused, the time on the workers (singular for one), the simulated rate
    when there is one, and the share of each label of a coded variable."""
    import xarray as xr

    from bouncing.maps.engine import MapRun

    labels = xr.DataArray(np.array([[0, 1], [1, 2]], dtype=np.int8), dims=("K2", "h"))
    ds = xr.Dataset({"exponent": labels * 0.1, "label": labels},
                    attrs={"quantity": "lyapunov", "grid": "K2 2 x h 2"})  # fmt: skip
    run = MapRun(Path("m.zarr"), ds, computed=3, reused=1, seconds=2.0, task_seconds=3.5,
                 workers=2, trajectory_seconds=50.0)  # fmt: skip
    assert run.summary() == (
        "lyapunov: 4 drops (K2 2 x h 2) in m.zarr; 3 chunks computed, 1 reused, in 2.0 s on "
        "2 workers (25 trajectory-s/s); chaotic 25%, regular 50%, undecided 25%"
    )
    one = MapRun(Path("b.zarr"), xr.Dataset({"bounces": labels}, attrs={
        "quantity": "bounces", "grid": "g"}), 1, 0, 0.0, 0.0, 1, 0.0)  # fmt: skip
    assert one.summary() == (
        "bounces: 4 drops (g) in b.zarr; 1 chunks computed, 0 reused, in 0.0 s on 1 worker"
    )
    fast = MapRun(Path("m.zarr"), ds, 1, 0, 0.5, 0.5, 1, 1.0)  # under a second: still a rate
    assert "in 0.5 s on 1 worker (2 trajectory-s/s);" in fast.summary()
    instant = MapRun(Path("m.zarr"), ds, 1, 0, 0.0, 0.0, 1, 1.0)  # no time measured: rate 0
    assert "in 0.0 s on 1 worker (0 trajectory-s/s);" in instant.summary()


def test_cached_map_is_one_store_per_code_version_and_name(tmp_path, monkeypatch):
    """cached_map keeps its store at $BOUNCING_MAP_CACHE/<code fingerprint>/<name>.zarr,
    equal to compute_map's; asked again it computes no chunk."""
    from bouncing.diskcache import code_fingerprint
    from bouncing.maps.engine import cached_map

    monkeypatch.setenv("BOUNCING_MAP_CACHE", str(tmp_path / "maps"))
    first = cached_map("small", "bounces", K2=[800.0, 1860.0], C2=[25.0], workers=1)
    assert first.path == tmp_path / "maps" / code_fingerprint() / "small.zarr"
    assert first.computed >= 1 and first.reused == 0
    direct = compute_map("bounces", tmp_path / "d.zarr", K2=[800.0, 1860.0], C2=[25.0],
                         workers=1).dataset  # fmt: skip
    np.testing.assert_array_equal(first.dataset["bounces"].values, direct["bounces"].values)
    again = cached_map("small", "bounces", K2=[800.0, 1860.0], C2=[25.0], workers=1)
    assert again.computed == 0 and again.reused == first.computed
    for unset in (monkeypatch.delenv, lambda name: monkeypatch.setenv(name, "")):
        unset("BOUNCING_MAP_CACHE")  # unset or empty: bouncing-maps in the temporary directory
        monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
        default = cached_map("small", "bounces", K2=[800.0], C2=[25.0], workers=1)
        where = tmp_path / "tmp" / "bouncing-maps" / code_fingerprint()
        assert default.path == where / "small.zarr"


@pytest.mark.parametrize(
    "quantity, method, duration, dt, damped, seconds",
    [("lyapunov", "exact", 1000.0, None, False, 4.4e-3),  # tangent dynamics, closed form
     ("lyapunov", "exact", 1000.0, None, True, 0.4),  # with damping: QR at every switch
     ("lyapunov", "rk4", 100.0, 1e-3, False, 7.4e-3),  # two trajectories, per RK4 step
     ("sum_std", "rk4", 14.0, 1e-3, False, 5.74e-4), ("area", "rk4", 14.0, 2e-3, True, 2.87e-4),
     ("bounces", "exact", 20.0, None, True, 1e-3 + 5.4e-3),
     ("bounces", "rk4", 20.0, 1e-3, True, 1e-3 + 2.6e-3),
     ("orbit", None, None, None, False, 3e-3), ("elliptic", None, None, None, False, 0.12)],
)  # fmt: skip
def test_each_quantity_carries_its_cost_model(quantity, method, duration, dt, damped, seconds):
    """seconds_per_drop is the quantity's own cost model: per simulated second on the exact
    flow, per step of RK4, a fixed cost per Newton solve."""
    from bouncing.maps.quantities import map_settings

    s = map_settings(quantity, method, duration, dt)
    assert s.seconds_per_drop(damped) == pytest.approx(seconds, rel=1e-12)
    if not damped:  # undamped is the default
        assert s.seconds_per_drop() == s.seconds_per_drop(False)


def test_a_mismatch_message_shortens_long_values_to_80_characters():
    """A stored value and the one asked for are written as JSON, cut to 77 characters and
    "..." when longer than 80; a value of 80 characters is kept whole."""
    from bouncing.maps.store import _short

    assert _short("a" * 78) == '"' + "a" * 78 + '"'  # 80 characters with the quotes
    assert _short("a" * 79) == '"' + "a" * 76 + "..."
    assert _short([1, 2]) == "[1, 2]" and _short(None) == "null"


def test_decimals_as_written_with_either_exponent_letter():
    """Digits after the point as written, less the exponent, never below 0."""
    from bouncing.maps.grid import _decimals

    assert [_decimals(t) for t in ("2.5e-3", "2.5E-3", " 1.25 ", "100", "1e2", "2.5e1")] == [
        4, 4, 2, 0, 0, 0]  # fmt: skip


def test_the_maps_package_lists_its_public_names():
    """dir(bouncing.maps) holds every name of its __all__, sorted, before any is loaded."""
    import bouncing.maps as maps

    names = dir(maps)
    assert names == sorted(names) and set(maps.__all__) <= set(names)


def test_the_maps_package_loads_each_public_name_from_its_module_on_first_use():
    """bouncing.maps gives each public name from its own module (kept once loaded), and an
    unknown name is an AttributeError naming it."""
    import importlib

    import bouncing.maps as maps

    for name, module in maps._NAMES.items():
        value = maps.__getattr__(name)
        assert value is getattr(importlib.import_module(f"bouncing.maps.{module}"), name)
        assert vars(maps)[name] is value
    assert set(maps._NAMES) == set(maps.__all__)
    with pytest.raises(AttributeError) as refused:
        maps.__getattr__("speed")
    assert str(refused.value) == "module 'bouncing.maps' has no attribute 'speed'"


@pytest.mark.parametrize(
    "drop, words",
    [
        ("code", r"another code \(\{\}, not "),
        ("settings", r"another quantity \(null, not \"lyapunov\"\)"),
    ],
)
def test_a_store_missing_part_of_its_description_is_refused_naming_it(tmp_path, drop, words):
    """A store whose description lacks a part (an older or edited store) is refused,
    naming the part with the stored value as missing."""
    import zarr

    from bouncing.maps.store import _consolidate

    _run(tmp_path)
    path = tmp_path / "m.zarr"
    group = zarr.open_group(str(path), mode="r+")
    spec = dict(group.attrs["bouncing_map"])
    del spec[drop]
    group.attrs["bouncing_map"] = spec
    _consolidate(path)  # as the store writes it
    with pytest.raises(ValueError, match=words):
        _run(tmp_path)


def test_a_grid_describes_itself_and_reads_back_float_coordinates():
    """describe() names each dimension's size in order ("1 point" with none); from_json
    reads coordinates as floats, whatever JSON wrote; to_json and from_json round-trip."""
    from bouncing.maps.grid import MapGrid

    g = MapGrid.from_json({"dims": ["h", "K2"], "coords": {"h": [1, 2, 3], "K2": [100, 200]},
                           "fixed": {"M1": 10.0}, "chunks": [1, 2]})  # fmt: skip
    assert g.describe() == "3 h x 2 K2"
    assert g.coords["h"].dtype == np.float64 and g.coords["K2"].tolist() == [100.0, 200.0]
    assert MapGrid.from_json(g.to_json()).to_json() == g.to_json()
    none = MapGrid.from_json({"dims": [], "coords": {}, "fixed": {"K2": 1.0}, "chunks": []})
    assert none.describe() == "1 point"


def test_a_step_is_passed_on_only_where_the_method_has_one_and_provenance_names_the_version():
    """A positive dt is the call's step, 0 means none (the exact flow); the provenance
    carries the installed package's version."""
    from importlib import metadata

    from bouncing.maps.compute import _step
    from bouncing.maps.engine import provenance
    from bouncing.maps.quantities import map_settings

    assert _step(map_settings("bounces", "rk4", 20.0, 2e-3)) == 2e-3
    assert _step(map_settings("bounces", "exact", 20.0)) is None
    assert provenance()["bouncing_version"] == metadata.version("bouncing")


def test_provenance_asks_git_briefly_and_falls_back_to_unknown_and_none(monkeypatch):
    """The commit is git's HEAD, marked "(modified)" when the package's files differ from
    it; git is asked quietly (output captured) and at most 10 s a call, a failed git call
    or none installed gives "none", and a package not installed the version "unknown"."""
    import subprocess

    from bouncing.maps import engine as E

    asked, answers = [], []

    def run(args, **kw):  # subprocess.run as it behaves: check=True raises on failure
        asked.append((args, kw))
        code, out = answers.pop(0)
        if isinstance(code, type):
            raise code(args[0])
        if kw.get("check") and code:
            raise subprocess.CalledProcessError(code, args)
        return subprocess.CompletedProcess(args, code, out if kw.get("text") else out.encode())

    monkeypatch.setattr(E.subprocess, "run", run)
    real = E.metadata.version  # the fingerprint reads the other packages' versions
    ours = "bouncing"  # importlib matches a distribution's name in any case
    monkeypatch.setattr(E.metadata, "version", lambda n: "9.9" if n.lower() == ours else real(n))
    answers[:] = [(0, "abc123\n"), (1, "")]
    assert E.provenance() == {"bouncing_version": "9.9", "git_commit": "abc123 (modified)",
                              "code_fingerprint": E.code_fingerprint()}  # fmt: skip
    here = str(E._PACKAGE)
    assert asked == [
        (["git", "-C", here, "rev-parse", "HEAD"],
         {"capture_output": True, "text": True, "timeout": 10, "check": True}),
        (["git", "-C", here, "diff", "--quiet", "HEAD", "--", "."],
         {"capture_output": True, "timeout": 10}),
    ]  # fmt: skip
    answers[:] = [(0, "abc123\n"), (0, "")]
    assert E.provenance()["git_commit"] == "abc123"

    def missing(name):
        if name.lower() == ours:
            raise E.metadata.PackageNotFoundError(name)
        return real(name)

    monkeypatch.setattr(E.metadata, "version", missing)
    for failure in ((128, ""), (FileNotFoundError, "")):  # not a checkout; no git at all
        answers[:] = [failure]
        got = E.provenance()
        assert (got["bouncing_version"], got["git_commit"]) == ("unknown", "none")


def test_measure_maps_pass_on_their_duration_step_and_fixed_parameters(tmp_path):
    """A measure map of one K2 at two heights (a group of one point per height), with a
    heavier body, 5 s drops and a 2 ms step, equals sweep() with the same settings."""
    ds = compute_map("sum_std", tmp_path / "s.zarr", K2=[3080.0], h=[0.2, 0.5], M1=[12.0],
                     duration=5.0, dt=2e-3, workers=1).dataset  # fmt: skip
    for i, h in enumerate([0.2, 0.5]):
        direct = sweep([3080.0], h, duration=5.0, dt=2e-3, band=scaled_band(h),
                       system=TwoDOF(K2=3080.0, M1=12.0))  # fmt: skip
        assert ds.sum_std.values.ravel()[i] == direct.sum_std[0]


def test_a_measures_compute_function_is_sweep_measure_for_its_name():
    """measure_points(name) is sweep_measure with the measure's name bound, and it is what
    the sum_std and area quantities compute with."""
    from bouncing.maps.compute import measure_points, sweep_measure
    from bouncing.maps.quantities import QUANTITIES

    for name in ("sum_std", "area"):
        f = measure_points(name)
        assert f.func is sweep_measure and f.args == (name,) and not f.keywords
        assert QUANTITIES[name].compute.args == (name,)


# the engine's tasks, by hand -----------------------------------------------------


def test_gather_names_each_task_by_map_and_chunk_and_counts_what_arrives(monkeypatch):
    """With a client and futures made by hand: each chunk is one task named
    bouncing-map-<8 hex digits of the spec's hash>-<chunk id>; each arriving chunk is
    written under its id, progress counts the drops done (from those done before), the
    tasks' own times are summed; a chunk from a worker running other code is refused,
    naming both fingerprints."""
    import hashlib
    import re

    import distributed

    monkeypatch.setattr(distributed, "as_completed", iter)  # the futures in submission order

    class Client:
        def __init__(self, fingerprint):
            self.keys, self.fingerprint = [], fingerprint

        def submit(self, fn, spec, chunk, threads, *, key, pure=True):  # as dask's
            assert fn is engine._task and threads == 3
            self.keys.append(key)
            seconds = 0.25 * len(self.keys)
            return _Done((list(chunk), f"values {chunk}", self.fingerprint, seconds))

    class Store(list):
        def write(self, chunk, values):
            self.append((chunk, values))

    sizes, seen = {(0, 0): 4, (0, 1): 3, (1, 0): 2}, []
    for spec in ({"code": "abc", "grid": "g"}, {"code": "abc", "grid": "h"}):
        tag = hashlib.sha256(repr(spec).encode()).hexdigest()[:8]
        client, store = Client("abc"), Store()
        seen.clear()
        busy = engine._gather(client, spec, [(0, 1), (1, 0)], 3, store, sizes, 4,
                              lambda done, total: seen.append((done, total)), 9)  # fmt: skip
        assert client.keys == [f"bouncing-map-{tag}-0.1", f"bouncing-map-{tag}-1.0"]
        assert store == [((0, 1), "values (0, 1)"), ((1, 0), "values (1, 0)")]
        assert seen == [(7, 9), (9, 9)] and busy == 0.75
    message = "a worker runs other bouncing code (fingerprint xyz, here abc): install this "
    with pytest.raises(RuntimeError, match="^" + re.escape(message + "checkout on every worker")):
        engine._gather(Client("xyz"), spec, [(0, 1)], 3, Store(), sizes, 4, None, 9)


def test_a_task_computes_its_chunk_on_the_threads_asked_and_times_itself():
    """A task gives its chunk's values as compute_points does, with numba set to the
    one thread asked, this code's fingerprint and its own time (within the call's)."""
    import numba

    from bouncing.diskcache import code_fingerprint
    from bouncing.maps.quantities import compute_points, map_settings

    settings = map_settings("bounces", None, 5.0, None)
    grid = map_grid(2, K2=np.array([600.0, 700.0, 800.0]), h=0.5)
    spec = {"settings": settings.to_json(), "grid": grid.to_json()}
    threads = numba.get_num_threads()
    try:
        start = time.perf_counter()
        chunk, values, fingerprint, seconds = engine._task(spec, (1,), 1)
        wall = time.perf_counter() - start
        assert numba.get_num_threads() == 1
    finally:
        numba.set_num_threads(threads)
    assert chunk == (1,) and fingerprint == code_fingerprint() and 0.0 < seconds <= wall
    expected = compute_points(grid.points((1,)), settings)
    assert values.keys() == expected.keys()
    assert all(np.array_equal(values[k], expected[k]) for k in values)


def test_a_stores_attributes_name_its_grid():
    """The title says the quantity over the grid's sizes; dims, fixed values and chunk
    shape are attributes too."""
    ds = _run(Path(tempfile.mkdtemp())).dataset
    assert ds.attrs["title"] == "lyapunov over 2 h x 15 K2"
    assert ds.attrs["dims"] == ["h", "K2"] and ds.attrs["chunks"] == [1, 5]
    assert ds.attrs["fixed"] == {"M1": 10.0, "M2": 1.0, "K1": 1000.0, "C2": 0.0}


def test_a_chunks_digest_is_of_its_index_and_data_in_a_fixed_format():
    """The digest is the first 8 bytes, little-endian, of the SHA-256 of the chunk index
    (JSON) and each array's dtype and bytes: stores written before verify after; the same
    data under another index is another digest."""
    import hashlib

    from bouncing.maps.store import _digest

    arrays = {"x": np.arange(3.0), "y": np.array([1, 2], dtype="i8")}
    h = hashlib.sha256(b"[0, 1]" + b"<f8" + arrays["x"].tobytes())
    h.update(b"<i8" + arrays["y"].tobytes())
    assert _digest((0, 1), arrays, ["x", "y"]) == int.from_bytes(h.digest()[:8], "little")
    assert _digest((0, 1), arrays, ["x", "y"]) == 0x08D88B5C80C7D47D  # as stores hold it
    assert _digest((0, 2), arrays, ["x", "y"]) != _digest((0, 1), arrays, ["x", "y"])


def test_a_store_is_refused_by_default_made_in_new_directories_and_replaces_a_file(tmp_path):
    """MapStore.prepare refuses another map's directory unless told, in one message; it
    makes the directories above a new store, and with overwrite replaces a plain file."""
    from bouncing.maps.quantities import map_settings
    from bouncing.maps.store import FORMAT, MapStore

    grid = map_grid(2, K2=np.array([600.0, 700.0]), h=0.5)
    spec = {"format": FORMAT, "settings": map_settings("bounces").to_json(),
            "grid": grid.to_json(), "code": "abc"}  # fmt: skip
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "notes.txt").write_text("mine")
    message = (f"out: {tmp_path / 'plain'} is not a bouncing map store; refusing to touch it "
               "(give --overwrite, or overwrite=True, to replace it)")  # fmt: skip
    with pytest.raises(ValueError) as refused:
        MapStore(tmp_path / "plain", spec, grid).prepare()
    assert str(refused.value) == message
    MapStore(tmp_path / "a" / "b" / "m.zarr", spec, grid).prepare()
    assert (tmp_path / "a" / "b" / "m.zarr" / "zarr.json").is_file()
    (tmp_path / "file.zarr").write_text("not a store")
    MapStore(tmp_path / "file.zarr", spec, grid).prepare(overwrite=True)
    assert (tmp_path / "file.zarr").is_dir()


def _unbuilt_store(path, quantity):
    """A store of a quantity over 2 h x 3 K2 points in 4 chunks, not yet built."""
    from bouncing.maps import store as S
    from bouncing.maps.quantities import map_settings

    grid = map_grid(2, K2=np.array([600.0, 700.0, 800.0]), h=np.array([0.2, 0.5]))
    spec = {"format": S.FORMAT, "settings": map_settings(quantity).to_json(),
            "grid": grid.to_json(), "code": "abc"}  # fmt: skip
    return S.MapStore(path, spec, grid)


def test_a_new_store_is_built_beside_its_place_with_coordinates_fills_and_zero_digests(
    tmp_path, monkeypatch
):
    """A store is built in a hidden temporary directory beside it (one filesystem: the
    move into place is atomic); new, it holds the grid's coordinates, every variable at
    its fill value, and a digest of 0 ("not done") per chunk, each digest its own Zarr
    chunk, named as such."""
    import zarr

    from bouncing.maps import store as S
    from bouncing.maps.quantities import QUANTITIES

    made, mkdtemp = [], S.tempfile.mkdtemp
    monkeypatch.setattr(S.tempfile, "mkdtemp", lambda **kw: made.append(kw) or mkdtemp(**kw))
    store = _unbuilt_store(tmp_path / "m.zarr", "bounces")
    grid = store.grid
    store.prepare()
    assert made == [{"prefix": ".m.zarr.", "dir": tmp_path}]
    assert [p.name for p in tmp_path.iterdir()] == ["m.zarr"]  # the temporary one is gone
    root = zarr.open_group(str(tmp_path / "m.zarr"), mode="r")
    assert root[DIGEST].chunks == (1,) * len(grid.dims)
    assert root[DIGEST].attrs["long_name"] == "digest of each complete chunk"
    assert not np.any(root[DIGEST][...])
    for d in grid.dims:
        assert np.array_equal(root[d][...], grid.coords[d])
    for v in QUANTITIES["bounces"].variables:
        assert np.array_equal(root[v.name][...], np.full(grid.shape, v.fill), equal_nan=True)
        assert (root[v.name].attrs["units"], root[v.name].attrs["long_name"]) == (
            v.units,
            v.long_name,
        )


def test_a_store_that_fails_half_built_leaves_nothing_and_consolidating_warns_nothing(
    tmp_path, monkeypatch
):
    """A store whose building fails leaves neither itself nor its temporary directory, and
    its metadata is consolidated without zarr's warning that format 3 has no spec for it."""
    import warnings

    import zarr

    from bouncing.maps import store as S

    def fail(path):
        raise OSError("disk full")

    monkeypatch.setattr(S, "_consolidate", fail)
    with pytest.raises(OSError, match="disk full"):
        _unbuilt_store(tmp_path / "m.zarr", "bounces").prepare()
    assert list(tmp_path.iterdir()) == []
    root = zarr.open_group(str(tmp_path / "plain"), mode="w", zarr_format=3)
    root.create_array("a", shape=(2,), dtype="f8")
    monkeypatch.undo()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        S._consolidate(tmp_path / "plain")
    assert "consolidated_metadata" in (tmp_path / "plain" / "zarr.json").read_text()


def _orbit_store(path):
    """A new store of the orbit quantity (an i1 code, three f8) over 2 x 3 points in 4 chunks."""
    store = _unbuilt_store(path, "orbit")
    store.prepare()
    return store


def test_a_stores_parameters_and_codes_carry_their_units_names_and_cf_flags(tmp_path):
    """Each swept and fixed parameter has its units and name; a code variable has CF flags:
    values 0..n-1 and its meanings with spaces as underscores ("none found" -> none_found)."""
    import zarr

    _orbit_store(tmp_path / "o.zarr")
    root = zarr.open_group(str(tmp_path / "o.zarr"), mode="r")
    assert dict(root["K2"].attrs) == {"units": "N/m", "long_name": "foot stiffness"}
    assert dict(root["M1"].attrs) == {"units": "kg", "long_name": "body mass"}
    flags = root["stability"].attrs
    assert flags["flag_values"] == [0, 1, 2, 3]
    assert flags["flag_meanings"] == "none_found elliptic hyperbolic flip"
    assert "flag_values" not in root["trace"].attrs


def test_a_chunk_given_plain_values_is_stored_in_its_variables_dtypes_and_verifies(tmp_path):
    """write casts each variable to its dtype before the digest, so a chunk given Python
    lists (int64, float64) verifies when read back; its digest cell alone is marked."""
    import zarr

    store = _orbit_store(tmp_path / "m.zarr")
    flat = {"stability": [1, 0], "trace": [1.5, -2.5], "period": [0.25, 0.5], "lowest": [0, 0]}
    store.write((0, 0), flat)
    assert store.done() == {(0, 0)}
    store.write((1, 1), {"stability": [2], "trace": [3.0], "period": [1.0], "lowest": [-0.1]})
    assert store.done() == {(0, 0), (1, 1)}
    root = zarr.open_group(str(tmp_path / "m.zarr"), mode="r")
    assert root["stability"].dtype == np.int8 and root["stability"][0, :2].tolist() == [1, 0]
    marked = np.asarray(root[DIGEST][...]) != 0
    assert marked.tolist() == [[True, False], [False, True]]


def test_open_map_refuses_a_missing_or_plain_path_and_an_incomplete_store_in_full(tmp_path):
    """open_map only reads: a missing path or plain directory is refused by name and left
    as it was; an incomplete store is refused with the count and both ways on."""
    for path in (tmp_path / "none.zarr", tmp_path / "plain"):
        if path.name == "plain":
            path.mkdir()
        with pytest.raises(ValueError) as refused:
            open_map(path)
        assert str(refused.value) == f"path: {path} is not a bouncing map store"
    assert not (tmp_path / "none.zarr").exists() and not any((tmp_path / "plain").iterdir())
    store = _orbit_store(tmp_path / "m.zarr")
    store.write((0, 1), {"stability": [1], "trace": [1.0], "period": [0.5], "lowest": [0.0]})
    with pytest.raises(ValueError) as refused:
        open_map(tmp_path / "m.zarr")
    assert str(refused.value) == (
        f"path: {tmp_path / 'm.zarr'} is incomplete (3 of 4 chunks missing); run the same "
        "map again to finish it, or pass allow_incomplete=True"
    )
    masked = open_map(tmp_path / "m.zarr", allow_incomplete=True)
    assert masked.attrs["chunks_missing"] == 3 and masked.stability.values.tolist() == [
        [-1, -1, 1], [-1, -1, -1]]  # fmt: skip
    assert masked.stability.dtype == np.int8 and masked.trace.dtype == np.float64


def test_open_map_reads_the_arrays_own_metadata_not_the_consolidated_copy(tmp_path):
    """A store without consolidated metadata (written before it was kept, or with the copy
    removed) opens as it is, with no warning: open_map reads each array's own metadata."""
    import json

    store = _orbit_store(tmp_path / "m.zarr")
    for c in store.grid.chunk_ids():
        n = store.grid.region(c)[1].stop - store.grid.region(c)[1].start
        store.write(c, {"stability": [1] * n, "trace": [1.0] * n, "period": [0.5] * n,
                        "lowest": [0.0] * n})  # fmt: skip
    top = tmp_path / "m.zarr" / "zarr.json"
    meta = json.loads(top.read_text())
    assert meta.pop("consolidated_metadata")  # there, and now gone
    top.write_text(json.dumps(meta))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ds = open_map(tmp_path / "m.zarr")
    assert list(ds.data_vars) == ["stability", "trace", "period", "lowest"]
    assert (ds.stability.values == 1).all() and ds.attrs["chunks_missing"] == 0
