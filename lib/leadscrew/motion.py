"""An axis and its move profile: the phases of a round trip with their speeds and forces.

Sign convention: the *outbound* direction is positive (up on a vertical-up axis). An axial force
is the force the nut must push on the load with along the axis: positive when it pushes in the
outbound direction. All values in SI units.
"""

import math
from dataclasses import dataclass

import numpy as np

from . import checks, schema
from .errors import InputError, UnknownNameError
from .formula import Expr, absolute, cos, formula, maximum, minimum, peak_abs, sin, sqrt, sumproduct, \
    total
# orientation -> inclination of the outbound direction [deg]: the input schema's vocabulary
from .schema import ORIENTATIONS
from .units import g as GRAVITY

__all__ = ["ORIENTATIONS", "PHASE_NAMES", "Axis", "MoveProfile", "Phase", "PhaseTable", "phases",
           "round_trip"]


@formula
def phase_force(mass, acceleration, angle, direction, friction, guide_resistance,
                external_force):
    """Axial nut force of one phase: inertia + gravity + friction and drag + process [N]."""
    return (mass * acceleration + mass * GRAVITY * sin(angle)
            + direction * (friction * mass * GRAVITY * absolute(cos(angle)) + guide_resistance)
            + external_force)


@formula
def peak_speed(speed, acceleration, stroke):
    """Top speed of a move: the feed speed, or sqrt(a·s) on a triangular move [m/s]."""
    return minimum(speed, sqrt(acceleration * stroke))


@formula
def ramp_acceleration(speed, ramp_time):
    """Acceleration of a profile given by its ramp time, a = v / t_a [m/s²]."""
    return speed / ramp_time


@formula
def cycles_dwell(cycles_per_hour, move_time):
    """Dwell at each end that a number of round trips per hour leaves [s]."""
    return (3600 / cycles_per_hour - 2 * move_time) / 2


@formula
def ramp_time(peak_speed, acceleration):
    """Time of one ramp to the top speed, v/a [s]."""
    return peak_speed / acceleration


@formula
def run_time(stroke, peak_speed, ramp_time):
    """Time at the top speed, (s − v·t_a)/v, 0 on a triangular move [s]."""
    return maximum(0.0, (stroke - peak_speed * ramp_time) / peak_speed)


@formula
def move_time(ramp_time, run_time):
    """Time of one move, two ramps and the run between them [s]."""
    return 2 * ramp_time + run_time


@formula
def ramp_distance(peak_speed, ramp_time):
    """Distance covered by one ramp, v·t_a/2 [m]."""
    return peak_speed * ramp_time / 2


@formula
def run_distance(peak_speed, run_time):
    """Distance covered at the top speed, v·t_run [m]."""
    return peak_speed * run_time


@formula
def signed(sign, value):
    """A speed or acceleration with the sign of its phase (+1 out, −1 back, 0)."""
    return sign * value


@formula
def phase_max_speed(speed_start, speed_end):
    """Highest speed of a phase, the larger of |start| and |end| [m/s]."""
    return maximum(absolute(speed_start), absolute(speed_end))


@formula
def cycle_time(times):
    """Time of one cycle, the sum of its phase times [s]."""
    return total(times)


@formula
def time_rms(values, times):
    """Root-mean-square over a cycle, sqrt(Σ x_i² t_i / Σ t_i)."""
    return sqrt(sumproduct(values**2, times) / total(times))


@dataclass(frozen=True)
class Axis:
    """What the screw moves.

    Parameters
    ----------
    mass : float
        Moving mass (table, work, carriage) m > 0 [kg]
    orientation : str
        'horizontal', 'vertical-up' (outbound is up), 'vertical-down' (outbound is down) or
        'inclined' (give ``incline``)
    incline : float
        Angle of the outbound direction above the horizontal, for 'inclined' [deg]
    friction : float
        Guide friction coefficient μ >= 0 [-] (rolling guides 0.002-0.005)
    guide_resistance : float
        Seal and guide drag independent of load, f >= 0 [N]
    external_force : float or dict
        Process force [N]. A number is a force the nut must overcome on every outbound moving
        phase (pressing, cutting); a dict ``{phase name: force}`` adds each force, in the
        module's sign convention, to the nut force of that phase (see :data:`PHASE_NAMES`).
    """

    mass: float
    orientation: str = "horizontal"
    incline: float = 0.0
    friction: float = 0.0
    guide_resistance: float = 0.0
    external_force: object = 0.0

    def __post_init__(self):
        schema.validate("axis", self)
        if self.orientation == "inclined" and not -90 <= self.incline <= 90:
            raise InputError("incline", self.incline, "must lie in [-90, 90] degrees", "deg")
        if isinstance(self.external_force, dict):
            for name in self.external_force:
                checks.choice("external_force phase", name, PHASE_NAMES)

    @property
    def angle(self):
        """Inclination of the outbound direction [rad]."""
        deg = ORIENTATIONS[self.orientation]
        return math.radians(self.incline if deg is None else deg)

    def force(self, phase, acceleration, direction):
        """Axial nut force in a phase: inertia + gravity + friction + external [N].

        .. math:: F = m a + m g \\sin\\theta + \\operatorname{sgn}(v)(\\mu m g \\cos\\theta + f)
                      + F_{ext}
        """
        return phase_force(self.mass, acceleration, self.angle, direction, self.friction,
                           self.guide_resistance, self.external_for(phase, direction))

    def external_for(self, phase, direction):
        """The process force of a phase [N] (see ``external_force``)."""
        if isinstance(self.external_force, dict):
            return float(self.external_force.get(phase, 0.0))
        return float(self.external_force) if direction > 0 else 0.0


@dataclass(frozen=True)
class MoveProfile:
    """A trapezoidal (or triangular) round trip: out, dwell, back, dwell.

    Parameters
    ----------
    stroke : float
        Travel of one move s > 0 [m]
    speed : float
        Top (feed) speed v > 0 [m/s]
    acceleration : float, optional
        Acceleration and deceleration a > 0 [m/s²]; or give ``ramp_time``
    ramp_time : float, optional
        Acceleration (= deceleration) time t_a > 0 [s]
    dwell : float
        Stop at each end of the stroke [s]
    cycles_per_hour : float, optional
        Round trips per hour; if given, the dwell is what is left of the cycle (and it is an
        error when the moves alone take longer)
    """

    stroke: float
    speed: float
    acceleration: float = None
    ramp_time: float = None
    dwell: float = 0.0
    cycles_per_hour: float = None

    def __post_init__(self):
        schema.validate("profile", self)
        s, v = self.stroke, self.speed
        if (self.acceleration is None) == (self.ramp_time is None):
            raise InputError("acceleration", self.acceleration,
                             "give exactly one of acceleration or ramp_time")
        if self.acceleration is None:
            ta = self.ramp_time
            if v * ta > s:
                raise InputError("ramp_time", ta, f"is too long: accelerating and decelerating "
                                 f"at {v:g} m/s need {v * ta:g} m, more than the stroke "
                                 f"{s:g} m; must be <= {s / v:g} s", unit="s")
        if self.cycles_per_hour is not None:
            cph = float(self.cycles_per_hour)
            moving = 2 * self.move_time
            if moving > 3600 / cph:
                raise InputError("cycles_per_hour", cph, f"leaves no time: the two moves take "
                                 f"{moving:.4g} s, so it must be <= {3600 / moving:.4g}")

    @property
    def accel(self):
        """Acceleration used [m/s²]."""
        if self.acceleration is not None:
            return self.acceleration
        return ramp_acceleration(self.speed, self.ramp_time)

    @property
    def peak_speed(self):
        """Top speed reached: the feed speed, or less on a triangular move [m/s]."""
        return peak_speed(self.speed, self.accel, self.stroke)

    @property
    def ramp(self):
        return ramp_time(self.peak_speed, self.accel)

    @property
    def run_time(self):
        return run_time(self.stroke, self.peak_speed, self.ramp)

    @property
    def move_time(self):
        return move_time(self.ramp, self.run_time)

    @property
    def dwell_time(self):
        if self.cycles_per_hour is not None:
            return cycles_dwell(self.cycles_per_hour, self.move_time)
        return self.dwell

    @property
    def cycle_time(self):
        return 2 * (self.move_time + self.dwell_time)


PHASE_NAMES = ("out accelerate", "out run", "out decelerate", "out dwell",
               "back accelerate", "back run", "back decelerate", "back dwell")


@dataclass(frozen=True)
class Phase:
    """One phase of a round trip (forces in the module's sign convention)."""

    name: str
    direction: int          # +1 outbound, -1 back, 0 dwell
    time: float             # [s]
    distance: float         # travelled, always >= 0 [m]
    speed_start: float      # signed linear speed [m/s]
    speed_end: float        # signed linear speed [m/s]
    acceleration: float     # signed [m/s²]
    force: float            # axial nut force [N]

    @property
    def mean_speed(self):
        """Mean |linear speed| over the phase [m/s]."""
        return self.distance / self.time if self.time > 0 else 0.0

    @property
    def max_speed(self):
        return float(phase_max_speed(self.speed_start, self.speed_end))


@dataclass(frozen=True)
class PhaseTable:
    """The phases of a round trip with totals; ``to_frame()`` for a table."""

    phases: tuple
    lead: float = None

    def __iter__(self):
        return iter(self.phases)

    def __len__(self):
        return len(self.phases)

    def __getitem__(self, name):
        for p in self.phases:
            if p.name == name:
                return p
        raise UnknownNameError("phase", name, [p.name for p in self.phases])

    @property
    def times(self):
        return np.array([p.time for p in self.phases])

    @property
    def distances(self):
        return np.array([p.distance for p in self.phases])

    @property
    def forces(self):
        return np.array([p.force for p in self.phases])

    @property
    def cycle_time(self):
        return float(cycle_time(self.times))

    @property
    def peak_force(self):
        """Largest |axial force| of the cycle [N]."""
        return float(peak_abs(self.forces))

    @property
    def rms_force(self):
        """Root-mean-square axial force over the cycle time (the article's continuous thrust) [N].

        .. math:: F_{rms} = \\sqrt{\\sum F_i^2 t_i / \\sum t_i}
        """
        return float(time_rms(self.forces, self.times))

    @property
    def max_speed(self):
        return max(p.max_speed for p in self.phases)

    def to_frame(self):
        import pandas as pd
        rows = []
        for p in self.phases:
            row = {"phase": p.name, "time [s]": p.time, "distance [m]": p.distance,
                   "mean speed [m/s]": p.mean_speed, "acceleration [m/s²]": p.acceleration,
                   "axial force [N]": p.force}
            if self.lead:
                row["mean screw speed [rpm]"] = p.mean_speed / self.lead * 60
            rows.append(row)
        return pd.DataFrame(rows).set_index("phase")

    def _repr_html_(self):
        return self.to_frame().to_html(float_format=lambda x: f"{x:.4g}")


@checks.guarded
def round_trip(ramp_time, run_time, dwell, peak_speed, acceleration):
    """The eight phases of a round trip, each ``(name, direction, time, distance,
    speed_start, speed_end, acceleration)``, from a move's kinematics.

    The one statement of the duty cycle's phases: :func:`phases` calls it with numbers, the
    workbook's Phases sheet with cell expressions (:class:`leadscrew.formula.Expr`), so each
    cell's formula is the same kernel of the same inputs. Out is +1, back −1; a phase ramps at
    ``acceleration`` to ``peak_speed``, runs, ramps down, and dwells.

    >>> [(n, t, d) for n, _, t, d, *_ in round_trip(0.1, 0.8, 0.5, 1.0, 10.0)][:4]
    [('out accelerate', 0.1, 0.05), ('out run', 0.8, 0.8), ('out decelerate', 0.1, 0.05), \
('out dwell', 0.5, 0.0)]
    """
    for name, x in (("ramp_time", ramp_time), ("run_time", run_time), ("dwell", dwell),
                    ("peak_speed", peak_speed), ("acceleration", acceleration)):
        if not isinstance(x, Expr):                   # a number (a cell expression as is)
            checks.scalar(name, x)
    d_ramp = ramp_distance(peak_speed, ramp_time)
    d_run = run_distance(peak_speed, run_time)
    rows = []
    for sign, prefix in ((1, "out"), (-1, "back")):
        v = signed(sign, peak_speed)
        rows += [(f"{prefix} accelerate", sign, ramp_time, d_ramp, 0.0, v,
                  signed(sign, acceleration)),
                 (f"{prefix} run", sign, run_time, d_run, v, v, 0.0),
                 (f"{prefix} decelerate", sign, ramp_time, d_ramp, v, 0.0,
                  signed(-sign, acceleration)),
                 (f"{prefix} dwell", 0, dwell, 0.0, 0.0, 0.0, 0.0)]
    return rows


def phases(axis, profile, lead=None):
    """The eight phases of a round trip of ``profile`` on ``axis``.

    Parameters
    ----------
    axis : Axis
    profile : MoveProfile
    lead : float, optional
        Screw lead [m], only to add screw speeds to the table

    Returns
    -------
    PhaseTable

    Examples
    --------
    THK's high-speed transfer axis (THK General Catalog, Ball Screw, selection example
    "High-speed Transfer Equipment"): 80 kg, 1 m/s, 0.15 s ramps, μ = 0.003, 15 N guide
    resistance: 550 / 17 / -516 N out:

    >>> t = phases(Axis(80, friction=0.003, guide_resistance=15),
    ...            MoveProfile(1.0, 1.0, ramp_time=0.15, dwell=2.6))
    >>> [round(p.force) for p in t][:3]
    [551, 17, -516]

    References
    ----------
    .. [1] THK General Catalog, Ball Screw, selection example "high-speed transfer equipment"
       (axial loads per phase).
    """
    if not isinstance(axis, Axis):
        raise InputError("axis", type(axis).__name__, "must be an Axis")
    if not isinstance(profile, MoveProfile):
        raise InputError("profile", type(profile).__name__, "must be a MoveProfile")
    out = [Phase(name, direction, t, d, v0, v1, acc, axis.force(name, acc, direction))
           for name, direction, t, d, v0, v1, acc in round_trip(
               profile.ramp, profile.run_time, profile.dwell_time, profile.peak_speed,
               profile.accel)]
    return PhaseTable(tuple(out), lead)
