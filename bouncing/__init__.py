"""bouncing: the models, solvers and analyses behind the bouncing-book.

A reproducible edition of a thesis on chaotic bouncing spring-mass systems.
The layers, from the bottom: the systems (:mod:`.models`, :class:`~bouncing.trajectory.Trajectory`);
the solvers behind one registry (:mod:`.solvers`); the analyses (switch
events, spectra, phase-plane measures, sweeps, damping, Lyapunov exponents,
criteria, periodic orbits, maps); the figures (:mod:`.plotting`). The book's
layer sits on top in :mod:`bouncing.book` (the thesis's values, the
comparisons with them and the pages' analyses); nothing in the library imports it.

``import bouncing`` loads none of them: each name below is imported the first
time it is used, so a script that only simulates never pays for the compiled
kernels of the maps, for matplotlib, or for the book.
"""

from importlib import import_module as _import_module
from importlib import metadata as _metadata

#: Each public name and the submodule it comes from (imported on first use).
_NAMES = {
    # systems
    "OneDOF": "models",
    "TwoDOF": "models",
    "THESIS_TWO_DOF": "models",
    "drop_state": "models",
    "natural_frequencies": "modal",
    "Trajectory": "trajectory",
    # solvers
    "simulate": "solvers",
    "integrate": "solvers",
    "max_stable_dt": "solvers",
    "METHODS": "solvers",
    "MODE_SELECTIONS": "solvers",
    "SOLVERS": "solvers",
    # analyses
    "ModeIntervals": "events",
    "mode_intervals": "events",
    "switch_times": "events",
    "PhasePlaneMeasures": "measures",
    "phase_plane_measures": "measures",
    "SweepResult": "sweep",
    "critical_damping": "damping",
    "lyapunov_exponents": "lyapunov",
    "lyapunov_ensemble": "lyapunov",
    "Ensemble": "lyapunov",
    "LyapunovResult": "lyapunov",
    "classify": "lyapunov",
    "periodic_orbit": "orbits",
    "PeriodicOrbit": "orbits",
    "touchdown_map": "orbits",
}
#: The submodules reachable as attributes (``bouncing.lyapunov``).
_SUBMODULES = (
    "analytic", "book", "criteria", "damping", "diskcache", "events", "lyapunov", "maps",
    "measures", "modal", "models", "orbits", "plotting", "solvers", "spectrum", "sweep",
    "trajectory",
)  # fmt: skip
# (``bouncing.sweep`` is the module and, called, its function: ``bouncing.sweep(K2, h)``)

__all__ = [*_NAMES, *_SUBMODULES]


def __getattr__(name: str):
    if name in _NAMES:
        value = getattr(_import_module(f".{_NAMES[name]}", __name__), name)
    elif name in _SUBMODULES:
        value = _import_module(f".{name}", __name__)
    else:
        raise AttributeError(f"module 'bouncing' has no attribute {name!r}")
    globals()[name] = value  # once: later lookups do not come here
    return value


def __dir__():
    return sorted([*globals(), *__all__])


try:  # the installed distribution's version (pyproject.toml), not a second copy of it
    __version__ = _metadata.version("bouncing")
except _metadata.PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"
