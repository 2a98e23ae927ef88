"""bouncing: the models, solvers and analyses behind the bouncing-book.

A reproducible edition of a thesis on chaotic bouncing spring-mass systems.
The layers, from the bottom: the systems (:mod:`.models`, :class:`~bouncing.trajectory.Trajectory`);
the solvers behind one registry (:mod:`.solvers`); the analyses (switch
events, spectra, phase-plane measures, sweeps, damping, Lyapunov exponents,
criteria); the comparisons with the thesis (:mod:`.comparisons`), filled by
the book's pages (``chapters``); and the figures (:mod:`.plotting`).
"""

from importlib import metadata as _metadata

from . import (
    analytic,
    chapters,  # noqa: F401  (last: importing the pages fills the registry)
    comparisons,
    criteria,
    damping,
    dominant,
    events,
    held_out,
    lyapunov,
    measures,
    orbits,
    peak_checks,
    relationships,
    solvers,
    spectrum,
    thesis,
)
from .comparisons import Comparison, collect, summary, table
from .damping import critical_damping
from .events import ModeIntervals, mode_intervals, switch_times
from .lyapunov import Ensemble, LyapunovResult, classify, lyapunov_ensemble, lyapunov_exponents
from .measures import PhasePlaneMeasures, phase_plane_measures
from .modal import natural_frequencies
from .models import THESIS_TWO_DOF, OneDOF, TwoDOF, drop_state
from .orbits import PeriodicOrbit, periodic_orbit, touchdown_map
from .solvers import METHODS, MODE_SELECTIONS, SOLVERS, integrate, max_stable_dt, simulate
from .sweep import SweepResult, sweep  # the function: bouncing.sweep(K2, h)
from .trajectory import Trajectory

__all__ = [
    # systems
    "OneDOF",
    "TwoDOF",
    "THESIS_TWO_DOF",
    "natural_frequencies",
    "drop_state",
    "Trajectory",
    # solvers
    "simulate",
    "integrate",
    "max_stable_dt",
    "METHODS",
    "MODE_SELECTIONS",
    "SOLVERS",
    # analyses
    "ModeIntervals",
    "mode_intervals",
    "switch_times",
    "PhasePlaneMeasures",
    "phase_plane_measures",
    "SweepResult",
    "sweep",
    "critical_damping",
    "lyapunov_exponents",
    "lyapunov_ensemble",
    "Ensemble",
    "LyapunovResult",
    "classify",
    "periodic_orbit",
    "PeriodicOrbit",
    "touchdown_map",
    # the registry of comparisons with the thesis
    "Comparison",
    "collect",
    "table",
    "summary",
    # submodules
    "analytic",
    "comparisons",
    "criteria",
    "damping",
    "dominant",
    "events",
    "held_out",
    "measures",
    "orbits",
    "peak_checks",
    "relationships",
    "solvers",
    "lyapunov",
    "spectrum",
    "thesis",
]

try:  # the installed distribution's version (pyproject.toml), not a second copy of it
    __version__ = _metadata.version("bouncing")
except _metadata.PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"
