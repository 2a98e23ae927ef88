"""Matplotlib figures of the book. Every function takes arrays or package
result objects (a :class:`~bouncing.trajectory.Trajectory`, a
:class:`~bouncing.sweep.SweepResult`, ...) and returns the figure."""

from .chaos import convergence_figure, exponent_map_figure, sweep_exponent_figure
from .evidence import LEVEL_COLORS, evidence_figure
from .measures import height_map_figure, measure_figure, tradeoff_figure
from .orbits import (
    bifurcation_figure,
    cut_island_figure,
    orbit_diagram_figure,
    section_portrait_figure,
    stability_chart_figure,
)
from .phase import (
    body_phase_planes,
    energy_error_figure,
    equilibrium_circle_figure,
    modes_legend,
    one_dof_figure,
    phase_plane,
    sections_figure,
    separation_figure,
    two_dof_figure,
)
from .schematics import one_dof_schematic, systems_figure, two_dof_schematic
from .spectra import (
    convergence_lines_figure,
    loglog_convergence,
    period_diagram_figure,
    spectra_figure,
    waveform_figure,
)
from .style import FLIGHT_COLOR, GROUND_COLOR, LABEL_COLORS, style

__all__ = [
    "style",
    "evidence_figure",
    "orbit_diagram_figure",
    "bifurcation_figure",
    "section_portrait_figure",
    "cut_island_figure",
    "stability_chart_figure",
    "LEVEL_COLORS",
    "FLIGHT_COLOR",
    "GROUND_COLOR",
    "LABEL_COLORS",
    "phase_plane",
    "one_dof_figure",
    "two_dof_figure",
    "equilibrium_circle_figure",
    "body_phase_planes",
    "modes_legend",
    "sections_figure",
    "separation_figure",
    "energy_error_figure",
    "waveform_figure",
    "spectra_figure",
    "period_diagram_figure",
    "loglog_convergence",
    "convergence_lines_figure",
    "measure_figure",
    "height_map_figure",
    "tradeoff_figure",
    "exponent_map_figure",
    "convergence_figure",
    "sweep_exponent_figure",
    "one_dof_schematic",
    "two_dof_schematic",
    "systems_figure",
]
