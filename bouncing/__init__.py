"""bouncing: the models, integrators and analyses behind the bouncing-book.

A reproducible edition of a thesis on chaotic bouncing spring-mass systems.
The public API is re-exported here; see the book for the science.
"""

from . import analytic, events, exact, indicators, lyapunov, plotting, reproduce, thesis
from .events import ModeIntervals, mode_intervals, switch_times
from .integrators import MODE_SELECTIONS, integrate, max_stable_dt, simulate
from .models import OneDOF, TwoDOF, natural_frequencies
from .trajectory import Trajectory

__all__ = [
    "OneDOF",
    "TwoDOF",
    "natural_frequencies",
    "simulate",
    "integrate",
    "max_stable_dt",
    "MODE_SELECTIONS",
    "Trajectory",
    "ModeIntervals",
    "mode_intervals",
    "switch_times",
    "analytic",
    "events",
    "thesis",
    "reproduce",
    "indicators",
    "plotting",
    "exact",
    "lyapunov",
]

__version__ = "0.1.0"
