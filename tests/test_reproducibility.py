"""Reproducibility gates: the same inputs give the same bits, and the key
arrays of every chapter match checksums recorded in tests/checksums.json.

A deliberate change of results updates the record with
``BOUNCING_UPDATE_CHECKSUMS=1 .venv/bin/python -m pytest tests/test_reproducibility.py``;
the diff of checksums.json then shows which chapters changed.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pytest

from bouncing import THESIS_TWO_DOF, OneDOF, TwoDOF, lyapunov_exponents, simulate
from bouncing.book import dominant, thesis
from bouncing.book.sweeps import thesis_sweep, thesis_sweep_settings
from bouncing.damping import critical_damping

RECORD = Path(__file__).with_name("checksums.json")


def _digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a, dtype="<f8").tobytes())
    return h.hexdigest()[:32]


def _thesis_cases():
    """Every drop the thesis shows: Chapter 2's cases and Chapter 3's six."""
    two = [(c["K2"], c["h"]) for c in thesis.two_dof_cases()]
    three = [(t["K2"], t["h"]) for t in dominant.dominant_tables() if t["system"] == "2dof"]
    return sorted(set(two) | set(three))


def _key_arrays() -> dict:
    out = {}
    for k2, h in _thesis_cases():
        tr = simulate(TwoDOF(K2=float(k2)), h, 14.0)
        out[f"chapter2.drop.K2_{k2:g}.h_{h}"] = _digest(tr.x, tr.v)
    for c in thesis.one_dof_cases():
        tr = simulate(OneDOF(M=float(c["M"]), K=float(c["K"])), c["h"], 14.0)
        out[f"chapter2.one_dof.K_{c['K']:g}.h_{c['h']}"] = _digest(tr.x, tr.v)
    for s in thesis_sweep_settings():
        r = thesis_sweep(s["figure"])
        out[f"spring_selection.figure_{s['figure']}"] = _digest(r.sum_std, r.area)
    for table in dominant.dominant_tables():
        f = dominant.book_frequencies(table)
        arrays = [np.asarray(f[m]["top"]) for m in sorted(f)]
        out[f"chapter3.table_{table['table']}.peaks"] = _digest(*arrays)
    for c2 in (10.0, 260.0):
        tr = simulate(TwoDOF(K2=1860.0, C2=c2), 0.5, 14.0)
        out[f"damping_study.C2_{c2:g}"] = _digest(tr.x, tr.v)
    res = critical_damping(TwoDOF(K2=1860.0), 0.5, n_check=2)
    out["damping_study.C_cr.K2_1860"] = _digest([res.value])
    for k2, h in _thesis_cases():
        tr = simulate(TwoDOF(K2=float(k2)), h, 14.0, method="exact")
        out[f"beyond.exact_drop.K2_{k2:g}.h_{h}"] = _digest(tr.x, tr.v, tr.options["events"])
    cases = _thesis_cases()
    k2, hs = [float(k) for k, _ in cases], [h for _, h in cases]
    b = lyapunov_exponents(THESIS_TWO_DOF, hs, 200.0, K2=k2)
    out["beyond.exponents_200s"] = _digest(b.exponent, b.exponent_half)
    return out


@pytest.mark.parametrize("k2, h", _thesis_cases())
def test_simulating_a_thesis_case_twice_is_bit_identical(k2, h):
    """Two runs of a thesis case give bit-identical arrays."""
    a = simulate(TwoDOF(K2=float(k2)), h, 14.0)
    b = simulate(TwoDOF(K2=float(k2)), h, 14.0)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.v, b.v)
    assert np.array_equal(a.contact, b.contact)


def test_key_arrays_match_the_recorded_checksums():
    """Each chapter's key arrays hash to the values recorded in checksums.json."""
    current = _key_arrays()
    if os.environ.get("BOUNCING_UPDATE_CHECKSUMS") == "1":
        RECORD.write_text(json.dumps(current, indent=1, sort_keys=True) + "\n")
    recorded = json.loads(RECORD.read_text())
    changed = sorted(k for k in recorded if current.get(k) != recorded[k])
    missing = sorted(set(current) - set(recorded))
    assert not changed and not missing, f"changed: {changed}; not recorded: {missing}"
