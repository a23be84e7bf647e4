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
    evaluation = DesignEvaluation(design, phases(axis, profile, screw.lead), declared_check)
    declare(evaluation)
    return SizingReport(name, evaluation.ordered_checks, evaluation.quantities,
                        evaluation.table, evaluation.drive_result)
