"""The sizing report: one axis and one screw through every check, value against limit.

A :class:`Screw` and its :class:`Installation` on an :class:`~leadscrew.motion.Axis` moving to a
:class:`~leadscrew.motion.MoveProfile`, driven by a :class:`~leadscrew.drive.Motor`, against
:class:`Requirements`: :func:`size_axis` returns a :class:`SizingReport` whose checks each give
the value, the limit, the margin and pass or fail, and which names the governing (least-margin)
check. Every number comes from the engine's functions; all values are SI.
"""

import functools
import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import schema
from .drive import Motor
from .errors import InputError
from .formula import formula
from .life import reliability_factor
from .margins import governing_index, margin, passes
# the screw kinds and the forms are the input schema's vocabulary
from .schema import FORMS, SCREW_KINDS
from .evaluations import Report
from .model import CHECK_DECLARATIONS, declare
from .motion import Axis, MoveProfile, phases
from .speed import SPEED_MARGIN, DN_LIMIT
from .supports import DEFAULT_CONVENTION, convention_used
from .threads import (ACME_HALF_ANGLE, BALL_FRICTION, TRAPEZOIDAL_HALF_ANGLE, back_from_forward,
                      ball_screw_efficiency, thread_backward, thread_efficiency)
from .thrust import ALLOWABLE_ROOT_STRESS, MIN_STATIC_SAFETY
from .units import SI, unit_system

__all__ = ["SCREW_KINDS", "FORMS", "Screw", "Installation", "Requirements", "Check",
           "Quantity", "Design", "SizingReport", "size_axis"]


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


_DECLARED = {key: (name, sense) for key, name, sense in CHECK_DECLARATIONS}


@dataclass(frozen=True)
class Check:
    """One check: ``value`` against ``limit``; ``sense`` 'max' means value must not exceed the
    limit, 'min' that it must reach it. ``margin`` is the unused fraction of the limit."""

    key: str
    name: str
    value: float
    limit: float
    sense: str
    kind: str
    source: str = ""

    @functools.cached_property          # (a frozen check: worked out once, when first read)
    def margin(self):
        """The unused fraction of the limit (:func:`leadscrew.margins.margin`)."""
        return margin(self.value, self.limit, self.sense)

    @property
    def passed(self):
        return passes(self.margin)


def declared_check(key, value, limit, kind, source=""):
    """The :class:`Check` ``key`` of :data:`CHECK_DECLARATIONS` (its name and sense from
    there) of ``value`` against ``limit``."""
    name, sense = _DECLARED[key]
    return Check(key, name, value, limit, sense, kind, source)


class Quantity(NamedTuple):
    """One computed quantity of a sizing: its value (SI units, or a text such as 'yes'), its
    unit kind (:mod:`leadscrew.units`) and what it is. Its key is the JSON key and the
    workbook's defined name."""

    value: object
    kind: str
    text: str


class Design(NamedTuple):
    """The six things a sizing takes, by name: ``size_axis(*design)`` or ``design.size()``.
    The motor is optional (no drive checks without one), the requirements default to
    :class:`Requirements`'s."""

    axis: Axis
    profile: MoveProfile
    screw: Screw
    installation: Installation
    motor: Motor = None
    requirements: "Requirements" = None

    def size(self, name="axis"):
        """The :class:`SizingReport` of this design."""
        return size_axis(*self, name=name)


@dataclass(frozen=True)
class SizingReport:
    """Every check and every computed quantity of one axis and screw."""

    name: str
    checks: tuple
    quantities: dict = field(default_factory=dict)   # key -> Quantity
    phase_table: object = None
    drive: object = None

    @property
    def passed(self):
        return all(c.passed is not False for c in self.checks)

    @property
    def governing(self):
        """The check with the least margin."""
        k = governing_index([c.margin for c in self.checks])
        return None if k is None else self.checks[k]

    def check(self, key):
        for c in self.checks:
            if c.key == key:
                return c
        raise InputError("key", key, "must be one of " + ", ".join(c.key for c in self.checks))

    def to_frame(self, units="metric"):
        """Table of checks shown in ``units`` ('metric' or 'inch')."""
        import pandas as pd
        us = unit_system(units)
        gov = self.governing
        rows = []
        for c in self.checks:
            rows.append({
                "check": c.name,
                "value": us.to_display(c.value, c.kind),
                "limit": None if c.limit is None else us.to_display(c.limit, c.kind),
                "unit": us.label(c.kind),
                "margin": c.margin,
                "result": "info" if c.passed is None else ("pass" if c.passed else "FAIL"),
                "governing": c is gov,
            })
        return pd.DataFrame(rows).set_index("check")

    def to_dict(self, units=SI):
        """Every input and computed quantity by key, with its unit, for JSON."""
        us = unit_system(units)
        out = {}
        for key, (value, kind, text) in self.quantities.items():
            shown = value if isinstance(value, str) else us.to_display(value, kind)
            out[key] = {"value": shown, "unit": us.label(kind), "description": text}
        out["checks"] = [{"key": c.key, "name": c.name, "value": us.to_display(c.value, c.kind),
                          "limit": None if c.limit is None else us.to_display(c.limit, c.kind),
                          "unit": us.label(c.kind), "margin": c.margin, "passed": c.passed}
                         for c in self.checks]
        g = self.governing
        out["governing"] = g.key if g else None
        return out

    def _repr_html_(self):
        frame = self.to_frame()
        def colour(row):
            r = row["result"]
            c = "#c8f0c8" if r == "pass" else "#f4c2c2" if r == "FAIL" else "#eeeeee"
            return [f"background-color: {c}"] * len(row)
        return frame.style.apply(colour, axis=1).format(precision=4, na_rep="").to_html()


def check_fits(length, stroke, buckling_length, speed_span):
    """Refuse an axis that does not fit on its screw: the stroke, the nut-to-bearing length and
    the span between bearings each at most the screw ``length`` [m] (scalars or arrays). A
    longer stroke would otherwise be sized as if the nut could run off the screw."""
    for name, value in (("profile.stroke", stroke),
                        ("installation.buckling_length", buckling_length),
                        ("installation.speed_span", speed_span)):
        v = np.max(value)
        if v > np.min(length) * (1 + 1e-12):
            raise InputError(name, float(v), f"must not exceed the screw length "
                             f"{float(np.min(length)):.6g} m (the axis must fit on the screw)",
                             "m")


def size_axis(axis, profile, screw, installation, motor=None, requirements=None, name="axis"):
    """Run one axis and one screw through every check of the article and the duty cycle.

    Parameters
    ----------
    axis : Axis
    profile : MoveProfile
    screw : Screw
    installation : Installation
    motor : Motor, optional
        Without a motor the drive checks are left out.
    requirements : Requirements, optional
    name : str
        The axis' name in the report

    Returns
    -------
    SizingReport

    References
    ----------
    .. [1] Machine Design (2009), "Choosing the Best Lead Screw for a Linear Motion Application".
    .. [2] THK General Catalog, Ball Screw, "Selecting a ball screw" (procedure and example).
    .. [3] HIWIN Ball Screws Technical Information, design procedure.
    """
    for arg, cls, label in [(axis, Axis, "axis"), (profile, MoveProfile, "profile"),
                            (screw, Screw, "screw"), (installation, Installation, "installation")]:
        if not isinstance(arg, cls):
            raise InputError(label, type(arg).__name__, f"must be a {cls.__name__}")
    req = requirements or Requirements()
    check_fits(screw.length, profile.stroke, installation.buckling_length,
               installation.speed_span)
    design = Design(axis, profile, screw, installation, motor, req)
    evaluation = Report(design, phases(axis, profile, screw.lead), declared_check)
    declare(evaluation)
    return SizingReport(name, evaluation.ordered_checks, evaluation.quantities,
                        evaluation.table, evaluation.drive_result)
