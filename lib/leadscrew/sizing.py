"""The sizing report: one axis and one screw through every check, value against limit.

A :class:`Screw` and its :class:`Installation` on an :class:`~leadscrew.motion.Axis` moving to a
:class:`~leadscrew.motion.MoveProfile`, driven by a :class:`~leadscrew.drive.Motor`, against
:class:`Requirements`: :func:`size_axis` returns a :class:`SizingReport` whose checks each give
the value, the limit, the margin and pass or fail, and which names the governing (least-margin)
check. Every number comes from the engine's functions; all values are SI.

What a sizing takes is :mod:`leadscrew.inputs`, what it returns :mod:`leadscrew.results`; this
module runs it (:func:`size_axis`, :class:`Design`) and keeps every name of both importable
from here.
"""

from typing import NamedTuple

import numpy as np

from .drive import Motor
from .errors import InputError
from .evaluations import DesignEvaluation
from .inputs import Installation, Requirements, Screw, thread_mean_diameter  # noqa: F401
from .model import declare
from .motion import Axis, MoveProfile, phases
from .results import Check, Quantity, SizingReport, declared_check  # noqa: F401
# the screw kinds and the forms are the input schema's vocabulary
from .schema import FORMS, SCREW_KINDS  # noqa: F401

__all__ = ["SCREW_KINDS", "FORMS", "Screw", "Installation", "Requirements", "Check",
           "Quantity", "Design", "SizingReport", "size_axis"]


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


def check_spans(stroke, buckling_length, speed_span, nut_length=None, show=None):
    """Refuse spans too short for the stroke the nut travels [m] (scalars): the nut-to-bearing
    length at least the stroke, the span between the bearings at least the stroke plus the
    length of a thread nut (``nut_length``; None: 0). ``show`` writes a length for the message
    (default in metres). A shorter span made the critical speed and the column load of a
    shaft the nut cannot run on: a 1 mm span with a 1,000 mm stroke turned the critical speed
    from FAIL to PASS (issue 18).

    Physically: the nut travels the stroke between the two bearings, so the span between them
    holds the stroke and the nut's own length; the thrust bearing is at one end of that
    travel, so the nut's farthest position is at least a stroke from it (the axial stiffness
    takes the nut over [buckling length − stroke, buckling length]: leadscrew.stiffness)."""
    show = show or (lambda x: f"{x:.6g} m")
    nut = 0.0 if nut_length is None else nut_length
    tol = 1 - 1e-12
    if buckling_length < stroke * tol:
        raise InputError("installation.buckling_length", float(buckling_length),
                         f"must be at least the stroke ({show(stroke)}): the nut travels the "
                         "stroke, so its farthest position is at least that far from the "
                         "thrust bearing", "m")
    need = stroke + nut
    if speed_span < need * tol:
        what = "the stroke plus the nut length" if nut_length is not None else \
            "the stroke (plus the nut's length)"
        raise InputError("installation.speed_span", float(speed_span),
                         f"must be at least {what} ({show(need)}): the nut travels the "
                         "stroke between the bearings", "m")


def check_requirements(motor, requirements):
    """Refuse a requirement a check cannot be made for: a required resolution with a motor
    whose counts per revolution are not given (the resolution check was left out without a
    word, a wrong pass: issue 18). Without a motor no drive check is made (documented)."""
    if motor is not None and requirements is not None and \
            requirements.resolution is not None and motor.counts_per_rev is None:
        raise InputError("motor.counts_per_rev", None, "must be given when "
                         "requirements.resolution is: the resolution per count needs the "
                         "encoder counts (or steps) per revolution")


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
    check_spans(profile.stroke, installation.buckling_length, installation.speed_span,
                screw.nut_length)
    check_requirements(motor, req)
    design = Design(axis, profile, screw, installation, motor, req)
    evaluation = DesignEvaluation(design, phases(axis, profile, screw.lead), declared_check)
    declare(evaluation)
    return SizingReport(name, evaluation.ordered_checks, evaluation.quantities,
                        evaluation.table, evaluation.drive_result)
