"""Periodic orbits of the bouncing systems: the touchdown map with its exact
Jacobian (:func:`~bouncing.orbits.touchdown.touchdown_map`), Newton's
method on its iterates (:func:`~bouncing.orbits.periodic.periodic_orbit`) and
every branch of them over the foot stiffness, with its ends and bifurcations
(:func:`~bouncing.orbits.branches.branches`), and the flip and fold curves
over foot stiffness and height (:func:`~bouncing.orbits.curves.bifurcation_curve`), and the
grazing curves where branches end (:func:`~bouncing.orbits.grazes.grazing_curve`)."""

from .branches import (
    Bifurcation,
    BranchEnd,
    OrbitBranch,
    branches,
    continue_orbit,
    elliptic_cover,
)
from .curves import BifurcationCurve, bifurcation_curve, crossings
from .grazes import GrazingCurve, grazing_curve
from .periodic import PeriodicOrbit, drop_energy, periodic_orbit, stability_of
from .touchdown import TouchdownStep, difference_jacobian, section_coordinates, touchdown_map

__all__ = [
    "touchdown_map",
    "TouchdownStep",
    "section_coordinates",
    "difference_jacobian",
    "periodic_orbit",
    "PeriodicOrbit",
    "drop_energy",
    "stability_of",
    "branches",
    "continue_orbit",
    "elliptic_cover",
    "OrbitBranch",
    "BranchEnd",
    "Bifurcation",
    "bifurcation_curve",
    "crossings",
    "BifurcationCurve",
    "grazing_curve",
    "GrazingCurve",
]
