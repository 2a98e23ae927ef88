"""What a map computes at each point: the quantities and their settings.

Each quantity names the variables it stores (with units and a definition for
the store's attributes), the methods and defaults it accepts, an estimate of
its cost per drop (to size the tasks) and the function that computes one chunk
of points with the package's compiled batch kernels. Every point's value comes
from the same scalar code whatever else is in its batch, so a map does not
depend on how it is cut into chunks.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._validation import check_positive
from ..lyapunov import LABELS
from ..solvers import get_solver
from .compute import (
    CIRCLE_TOUCHDOWNS,
    STABILITY,
    bounces_cost,
    bounces_points,
    elliptic_cost,
    elliptic_points,
    lyapunov_cost,
    lyapunov_points,
    measure_cost,
    measure_points,
    orbit_cost,
    orbit_points,
)

__all__ = ["Variable", "Quantity", "QUANTITIES", "MapSettings", "map_settings", "compute_points"]


@dataclass(frozen=True)
class Variable:
    """One stored variable of a quantity.

    Attributes
    ----------
    name, units, long_name : str
        Its name in the Dataset, units and description.
    dtype : str
        Its dtype in the store.
    fill : float
        The store's fill value.
    flags : tuple of str
        The names of the codes of a categorical variable.
    """

    name: str  # its name in the Dataset
    units: str  # CF-style units ("1" for a pure number)
    long_name: str  # what it is, in the thesis's vocabulary
    dtype: str  # numpy dtype of the store
    fill: float  # the store's fill value (never read back as data)
    flags: tuple = ()  # names of the codes 0, 1, ... of a categorical variable


@dataclass(frozen=True)
class Quantity:
    """A quantity a map can compute: one object, so adding one is one entry of
    :data:`QUANTITIES`.

    Attributes
    ----------
    name, definition : str
        Its name and what it is.
    variables : tuple of Variable
        What it stores.
    methods : tuple of str
        The solvers it accepts, the default first.
    duration : float
        Default run length in s (0: not a run).
    undamped_only : bool
        Whether it refuses C2 > 0.
    compute : callable
        ``compute(points, settings, out)`` fills ``out`` (one array per
        variable) at the points.
    cost : callable
        ``cost(settings, damped) -> float``: seconds per drop on one core
        (measured on the 2-core development machine), to size the tasks.
    """

    name: str  # the --quantity name
    definition: str  # stored in the Dataset's attributes
    variables: tuple  # the Variables it stores
    methods: tuple  # solvers it accepts; the first is the default
    duration: float  # default simulated time per drop in s (0: not a run)
    undamped_only: bool  # refuses a grid with C2 > 0
    compute: Callable  # fills the variables at a set of points
    cost: Callable  # seconds per drop, from the settings


@dataclass(frozen=True)
class MapSettings:
    """How every point of a map is computed.

    Attributes
    ----------
    quantity, method : str
        The quantity and its solver.
    duration, dt : float
        Run length and time step in s (0 where not used).
    """

    quantity: str  # a key of QUANTITIES
    method: str  # the solver
    duration: float  # simulated time per drop in s (0 for "orbit")
    dt: float  # step of a fixed-step solver in s (0 where the method has none)

    def to_json(self) -> dict:
        """The settings as plain JSON values.

        Returns
        -------
        dict
        """
        return {"quantity": self.quantity, "method": self.method,
                "duration": self.duration, "dt": self.dt}  # fmt: skip

    def seconds_per_drop(self, damped: bool = False) -> float:
        """Estimated cost of one drop on one core (the quantity's cost model).

        Parameters
        ----------
        damped : bool, optional
            Whether the grid has damping (the exact Lyapunov estimate then takes QR).

        Returns
        -------
        float
            Seconds.
        """
        return QUANTITIES[self.quantity].cost(self, damped)


def map_settings(quantity: str, method=None, duration=None, dt=None) -> MapSettings:
    """Check a quantity's settings and fill in its defaults.

    Parameters
    ----------
    quantity : str
        A key of :data:`QUANTITIES`.
    method : str, optional
        One of the quantity's methods (default its first).
    duration : float, optional
        Simulated time per drop in s (default the quantity's).
    dt : float, optional
        Step of a fixed-step solver in s (``method="rk4"`` only; default the
        solver's, the thesis's 1 ms).

    Returns
    -------
    MapSettings

    Raises
    ------
    ValueError
        Naming the setting, its value and what is allowed.
    """
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {', '.join(QUANTITIES)}; got {quantity!r}")
    q = QUANTITIES[quantity]
    method = q.methods[0] if method is None else method
    if method not in q.methods:
        raise ValueError(
            f"method must be one of {', '.join(q.methods)} for quantity {quantity!r}, "
            f"got {method!r}"
        )
    solver = get_solver(method)
    if q.duration == 0.0:
        if duration is not None:
            raise ValueError(f"duration does not apply to quantity {quantity!r} (no run)")
        duration = 0.0
    else:
        duration = check_positive("duration", q.duration if duration is None else duration)
    if not solver.fixed_step or q.duration == 0.0:
        if dt is not None:
            raise ValueError(
                f"dt applies to a fixed-step method of a run only, got dt={dt!r} with "
                f"{method!r} for quantity {quantity!r}"
            )
        dt = 0.0
    else:
        dt = solver.step(dt)
        if duration / dt > 1e9:
            raise ValueError(f"duration / dt = {duration / dt:.3g} steps is more than 1e9")
    return MapSettings(quantity, method, float(duration), float(dt))


_SUM_STD = (
    "Sum over the velocity grid points of the band +-0.5 sqrt(2 g h) (rounded to 0.05 m/s, "
    "one rule for every height) of the standard deviation of the body displacement x1 at "
    "the crossings of each grid point, flight and ground mode apart (thesis Section 3.2); "
    "grid_points is the number of grid points of the band, for the value per point."
)
_GRID_POINTS = Variable("grid_points", "1", "velocity grid points of the band", "i4", -1)

#: The quantities a map can compute, by name.
QUANTITIES = {
    q.name: q
    for q in (
        Quantity(
            name="lyapunov",
            definition=(
                "Largest Lyapunov exponent of the drop over the run (exponent) and over its "
                "first half (exponent_half); label: chaotic above 0.05 1/s, regular below "
                "0.02 1/s and within 20 % of its T/2 value or falling, undecided otherwise "
                "(bouncing.lyapunov.classify). Exact: one tangent vector on the exact mode "
                "flows; rk4: two trajectories 1e-8 apart with the thesis's RK4, renormalised "
                "every 0.5 s."
            ),
            variables=(
                Variable("exponent", "1/s", "largest Lyapunov exponent over T", "f8", math.nan),
                Variable(
                    "exponent_half", "1/s", "largest Lyapunov exponent over T/2", "f8", math.nan
                ),
                Variable("label", "1", "Lyapunov label", "i1", -1, LABELS),
                Variable(
                    "contact_fraction", "1", "fraction of the run in ground mode", "f8", math.nan
                ),
                Variable("switches", "1", "mode switches in the run", "f8", math.nan),
            ),  # fmt: skip
            methods=("exact", "rk4"),
            duration=1000.0,
            undamped_only=False,
            compute=lyapunov_points,
            cost=lyapunov_cost,
        ),
        Quantity(
            name="sum_std",
            definition=_SUM_STD + " Thesis RK4 run from the drop.",
            variables=(
                Variable("sum_std", "m", "sum of standard deviations", "f8", math.nan),
                _GRID_POINTS,
            ),
            methods=("rk4",),
            duration=14.0,
            undamped_only=True,
            compute=measure_points("sum_std"),
            cost=measure_cost,
        ),
        Quantity(
            name="area",
            definition=(
                "Phase-plane area of the body (x1, v1) over the same band and grid as "
                "sum_std (bouncing.measures), thesis RK4 run from the drop."
            ),
            variables=(Variable("area", "m^2/s", "phase-plane area", "f8", math.nan), _GRID_POINTS),
            methods=("rk4",),
            duration=14.0,
            undamped_only=True,
            compute=measure_points("area"),
            cost=measure_cost,
        ),
        Quantity(
            name="bounces",
            definition=(
                "Number of lift-offs after the first touchdown within the run "
                "(bouncing.damping.count_bounces; the thesis's Section 4.3 count)."
            ),
            variables=(Variable("bounces", "1", "bounce count", "i4", -1),),
            methods=("rk4", "exact"),
            duration=14.0,
            undamped_only=False,
            compute=bounces_points,
            cost=bounces_cost,
        ),
        Quantity(
            name="orbit",
            definition=(
                "The period-1 orbit of the touchdown map at the energy of the drop, found by "
                "Newton from the drop's first touchdown (bouncing.orbits.periodic_orbit, exact "
                "flow): its stability (elliptic: |trace| < 2), the trace of its Jacobian, its "
                "period and its lowest foot point; 'none found' where Newton does not converge."
            ),
            variables=(
                Variable("stability", "1", "period-1 orbit stability", "i1", -1, STABILITY),
                Variable("trace", "1", "trace of the period-1 Jacobian", "f8", math.nan),
                Variable("period", "s", "period of the period-1 orbit", "f8", math.nan),
                Variable("lowest", "m", "lowest foot point of the orbit", "f8", math.nan),
            ),
            methods=("exact",),
            duration=0.0,
            undamped_only=True,
            compute=orbit_points,
            cost=orbit_cost,
        ),
        Quantity(
            name="elliptic",
            definition=(
                "Every period-1 orbit of the touchdown map at the energy of the drop that "
                "Newton finds from 13 starts: the drop's first 4 touchdowns and a 3 x 3 grid "
                "over the section (bouncing.orbits.find_orbits with grid=True, the starts of "
                "bouncing.orbits.branches at one stiffness; exact flow): how many distinct "
                "orbits (found), how many of them elliptic (|trace| < 2), the trace of the "
                "one closest to elliptic (smallest |trace|), and whether the drop's first "
                f"{CIRCLE_TOUCHDOWNS} touchdowns circle an elliptic one (circled; "
                "bouncing.orbits.islands.circles_any: every touchdown, or the returns to "
                "its island)."
            ),
            variables=(
                Variable("found", "1", "period-1 orbits found", "i2", -1),
                Variable("elliptic", "1", "elliptic period-1 orbits found", "i2", -1),
                Variable("trace", "1", "trace of the orbit closest to elliptic", "f8", math.nan),
                Variable(
                    "circled",
                    "1",
                    "the drop circles an elliptic period-1 orbit",
                    "i1",
                    -1,
                    ("no", "yes"),
                ),  # fmt: skip
            ),
            methods=("exact",),
            duration=0.0,
            undamped_only=True,
            compute=elliptic_points,
            cost=elliptic_cost,
        ),
    )
}


def compute_points(points: dict, settings: MapSettings) -> dict:
    """Compute a quantity at a set of points.

    Parameters
    ----------
    points : dict
        Each of C2, K1, M2, M1, h and K2 as a 1-D array, one entry per point.
    settings : MapSettings
        The quantity and how to compute it.

    Returns
    -------
    dict
        One 1-D array per variable of the quantity, in the store's dtypes.
    """
    q = QUANTITIES[settings.quantity]
    n = points["h"].size
    out = {v.name: np.full(n, v.fill, dtype=v.dtype) for v in q.variables}
    q.compute(points, settings, out)
    return out
