"""What a sizing takes: a :class:`Screw` and its nut, its :class:`Installation`, and the
:class:`Requirements` the axis must meet (with the :class:`~leadscrew.motion.Axis`, its
:class:`~leadscrew.motion.MoveProfile` and the :class:`~leadscrew.drive.Motor`, the six parts
of a :class:`leadscrew.sizing.Design`). Each validates itself against the input schema
(:mod:`leadscrew.schema`) on construction. All values are SI.
"""

import math
from dataclasses import dataclass

from . import schema
from .data import material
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


def _root_core_inertia(root_diameter, length, density):
    """Inertia of a solid cylinder of the root diameter over the screw's length, π·ρ·d_r⁴·L/32
    [kg·m²]: the least a threaded shaft holds."""
    return math.pi * density * root_diameter ** 4 * length / 32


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
        self._check_geometry()
        if self.back_efficiency is not None and \
                self.back_efficiency > self.forward_efficiency * (1 + 1e-12):
            # Shigley, power screws: raising η1 = tanλ·(cos φn − f·tanλ)/(cos φn·tanλ + f),
            # lowering η2 = (cos φn − f/tanλ)/(cos φn + f·tanλ), and η2 <= η1 for every
            # friction f >= 0 (equal only without friction); a ball screw's
            # η1 = (1 − μ·tanλ)/(1 + μ/tanλ) >= η2 = (1 − μ/tanλ)/(1 + μ·tanλ) likewise (THK
            # General Catalog, "Ball Screw efficiency"). A larger η2 eased the braking and
            # lowering torques (issue 18)
            raise InputError("back_efficiency", self.back_efficiency,
                             f"must be <= the forward efficiency {self.forward_efficiency:.4g} "
                             "(friction loses power both ways: η2 <= η1, Shigley, power "
                             "screws)")
        if self.inertia is not None:
            # the threaded shaft holds a solid core of the root diameter: a journal turned
            # below the root at the ends, or a hollow shaft's bore (hollow ball screws bore
            # about half the root diameter, 1/16 of the core's inertia), remove far less than
            # half of it; a smaller inertia is a typing or unit error, and it eased the
            # inertia-ratio and torque checks (issue 18)
            core = _root_core_inertia(self.root_diameter, self.length,
                                     material(self.material)["density"])
            if self.inertia < 0.5 * core:
                raise InputError("inertia", self.inertia,
                                 f"must be at least half the inertia of a solid cylinder of "
                                 f"the root diameter {self.root_diameter:g} m over the screw "
                                 f"length {self.length:g} m ({0.5 * core:.4g} kg·m² of "
                                 f"{core:.4g} kg·m²; blank: a solid cylinder of the nominal "
                                 "diameter)", "kg·m²")

    def _check_geometry(self):
        """The diameters of a screw lie where its construction puts them."""
        d, d_r = self.nominal_diameter, self.root_diameter
        D = self.ball_center_diameter
        if D is not None and not d_r < D <= 2 * d - d_r:
            # The balls sit in the screw's groove, whose bottom is the root: the ball-centre
            # (pitch circle) diameter lies above the root diameter by at least a ball
            # diameter's share, and the ball centre is at most one groove depth (d − d_r)/2
            # above the shaft's outer diameter, the nut's groove holding the rest of the
            # ball (THK WTF2040: d 20, d_r 17.5, D 20.75 mm; HIWIN gives D as the nominal
            # size). 2 mm on a 17.5 mm root raised the DN speed limit tenfold (issue 18).
            raise InputError("ball_center_diameter", D,
                             f"must lie above the root diameter {d_r:g} m and at most one "
                             f"groove depth above the nominal diameter {d:g} m, i.e. in "
                             f"({d_r:g}, {2 * d - d_r:g}] m (the balls ride in the screw's "
                             "groove)", "m")
        d2 = self.pitch_diameter
        if d2 is not None and not d_r < d2 < d:
            # the pitch cylinder of a thread cuts it where ridge and groove are equally wide,
            # between the root and the crest (ASME B1.5 Acme, ISO 2904 trapezoidal tables);
            # a 1 µm pitch diameter made the lead angle, and the efficiency, absurd
            raise InputError("pitch_diameter", d2,
                             f"must lie between the root diameter {d_r:g} m and the nominal "
                             f"diameter {d:g} m (the pitch cylinder cuts the thread between "
                             "root and crest)", "m")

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
