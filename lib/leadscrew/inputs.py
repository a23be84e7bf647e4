"""What a sizing takes: a :class:`Screw` and its nut, its :class:`Installation`, and the
:class:`Requirements` the axis must meet (with the :class:`~leadscrew.motion.Axis`, its
:class:`~leadscrew.motion.MoveProfile` and the :class:`~leadscrew.drive.Motor`, the six parts
of a :class:`leadscrew.sizing.Design`). Each validates itself against the input schema
(:mod:`leadscrew.schema`) on construction. All values are SI.
"""

import math
from dataclasses import dataclass

from . import schema
from .errors import InputError
from .formula import formula
from .life import reliability_factor
from .speed import SPEED_MARGIN, DN_LIMIT
from .supports import DEFAULT_CONVENTION, convention_used
from .threads import (ACME_HALF_ANGLE, BALL_FRICTION, TRAPEZOIDAL_HALF_ANGLE, back_from_forward,
                      ball_screw_efficiency, thread_backward, thread_efficiency)
from .thrust import ALLOWABLE_ROOT_STRESS, MIN_STATIC_SAFETY

__all__ = ["Screw", "Installation", "Requirements", "thread_mean_diameter"]


@formula
def thread_mean_diameter(nominal_diameter, root_diameter):
    """Mean (pitch) diameter of a thread, (nominal + root)/2 [m]."""
    return (nominal_diameter + root_diameter) / 2


@dataclass(frozen=True)
class Screw:
    """A screw and its nut.

    Lengths [m], forces [N]; ratings and limits the catalogue gives. ``efficiency`` None means:
    a ball screw's from its lead angle and ``friction``, a thread's from its flank angle and
    ``friction``.
    """

    kind: str
    designation: str
    nominal_diameter: float
    root_diameter: float
    lead: float
    length: float
    starts: int = 1
    ball_center_diameter: float = None
    dynamic_rating: float = None
    static_rating: float = None
    nut_rating: float = None
    nut_material: str = None
    efficiency: float = None
    back_efficiency: float = None
    friction: float = None
    dn_limit: float = DN_LIMIT
    accuracy_grade: str = None
    accuracy_standard: str = None
    backlash: float = 0.0
    preload: float = 0.0
    preload_method: str = "none"
    nut_stiffness: float = None
    inertia: float = None
    material: str = "steel"
    #: thread pitch diameter d_2 [m] (the thread tables give it); None: (nominal + root)/2
    pitch_diameter: float = None
    #: basis of ``dynamic_rating`` (leadscrew.life.RATING_BASES): '1e6 rev' (ISO 3408-5) or
    #: '1e6 in' (10^6 inches of travel, the inch catalogues)
    rating_basis: str = "1e6 rev"
    #: engaged length of a thread nut [m] (bearing pressure, PV); None: those checks left out
    nut_length: float = None

    def __post_init__(self):
        schema.validate("screw", self)
        if self.root_diameter >= self.nominal_diameter:
            raise InputError("root_diameter", self.root_diameter,
                             f"must be < nominal_diameter {self.nominal_diameter:g} m", "m")
        if self.kind == "ball":
            for name in ("ball_center_diameter", "dynamic_rating", "static_rating"):
                if getattr(self, name) is None:
                    raise InputError(name, None, "must be given for a ball screw")
        if self.efficiency is None and self.kind != "ball" and self.friction is None:
            raise InputError("friction", None, "or efficiency must be given for a thread screw")

    @property
    def thread_half_angle(self):
        return ACME_HALF_ANGLE if self.kind == "acme" else TRAPEZOIDAL_HALF_ANGLE

    @property
    def mean_diameter(self):
        if self.kind == "ball":
            return self.ball_center_diameter
        if self.pitch_diameter is not None:      # the thread's own mean (pitch) diameter
            return self.pitch_diameter
        return thread_mean_diameter(self.nominal_diameter, self.root_diameter)

    @property
    def forward_efficiency(self):
        if self.efficiency is not None:
            return self.efficiency
        if self.kind == "ball":
            return ball_screw_efficiency(self.lead, self.ball_center_diameter,
                                         BALL_FRICTION if self.friction is None
                                         else self.friction)[0]
        return thread_efficiency(self.lead, self.mean_diameter, self.friction,
                                 self.thread_half_angle)

    @property
    def backward_efficiency(self):
        if self.back_efficiency is not None:
            return self.back_efficiency
        if self.kind == "ball":
            mu = BALL_FRICTION if self.friction is None else self.friction
            return ball_screw_efficiency(self.lead, self.ball_center_diameter, mu)[1]
        if self.friction is None:
            return back_from_forward(self.forward_efficiency)
        return thread_backward(self.lead, self.mean_diameter, self.friction,
                               math.cos(self.thread_half_angle))


@dataclass(frozen=True)
class Installation:
    """How the screw is mounted: end supports and spans for buckling and for whirl.

    ``axial_load_on_whirl``: the critical-speed check's limit is the lower of margin·N_c and
    margin·N_c,loaded, the critical speed shifted by the peak force taken as compressive
    (the reader's letter; quantity ``critical_speed_loaded``). Off by default: the published
    examples check the unloaded critical speed.
    """

    buckling_length: float
    speed_span: float
    buckling_supports: str = "fixed-supported"
    speed_supports: str = "fixed-supported"
    convention: str = DEFAULT_CONVENTION
    form: str = "article"
    buckling_safety: float = 2.0
    speed_margin: float = SPEED_MARGIN
    bearing_stiffness: float = None
    bearing_torque: float = 0.0
    axial_load_on_whirl: bool = False

    @property
    def convention_used(self):
        """The end-fixity factor set this installation's form uses
        (:func:`leadscrew.supports.convention_used`)."""
        return convention_used(self.form, self.convention)

    def __post_init__(self):
        schema.validate("installation", self)


@dataclass(frozen=True)
class Requirements:
    """What the axis must achieve; a None leaves that check out."""

    life_hours: float = None
    load_factor: float = 1.2
    reliability: float = 0.90
    static_safety: float = MIN_STATIC_SAFETY["smooth"]
    equivalent_load_method: str = "per-direction"
    allowable_stress: float = ALLOWABLE_ROOT_STRESS
    accuracy: float = None
    delta_t: float = 0.0
    repeatability: float = 0.0
    backlash: float = None
    resolution: float = None
    #: how the drive torque is computed (leadscrew.drive.TORQUE_MODELS): 'physical' follows the
    #: power flow; 'catalogue' is THK's procedure, which reproduces its printed examples
    torque_model: str = "physical"
    #: servo (velocity-loop) bandwidth [Hz]; None: no natural-frequency check
    servo_bandwidth: float = None

    def __post_init__(self):
        schema.validate("requirements", self)
        reliability_factor(self.reliability)           # one of the tabulated reliabilities
