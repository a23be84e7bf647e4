"""What a lesson's export assumes for the inputs it has no controls for (a slow light move, a
generic thread, a placeholder ball screw), and the controls several lessons share: the
article's starting screw (root diameter, lengths, lead), the end supports, the factor sets."""

from dataclasses import replace

import numpy as np

from .. import supports
from ..catalogue import THREAD_FRICTION, catalogue_screw
from ..inputs import Requirements, Screw
from ..motion import MoveProfile
from ..units import inch, mm
from .controls import ChoiceControl, length_control
from .schematic import SUPPORT_LABELS


#: moving mass of a section's exported axis [kg]: small, so that inertia adds almost nothing
EXPORT_MASS = 1.0
#: rotor inertia of a section's exported motor where the section has none [kg·m²]: a NEMA 23
#: stepper's 300 g·cm² (as the article's axis, data/cases/article_acme.toml). A motor has a
#: rotor: a rotor inertia of 0 is refused (it left the inertia-ratio check out; issue 18)
EXPORT_ROTOR_INERTIA = 300e-7
#: a slow move: 10 mm/s, 0.1 m/s² (inertia 0.1 N on EXPORT_MASS)
SLOW_SPEED, SLOW_ACCELERATION = 10 * mm, 0.1
#: screw used where a section has no screw geometry (04 backlash, 03 accuracy)
EXPORT_SCREW = "HIWIN R20-10K3-FSCDIN"


def slow_move(stroke):
    """A slow round trip over ``stroke`` [m]: thrust and positioning, no dynamics."""
    return MoveProfile(stroke=stroke, speed=SLOW_SPEED, acceleration=SLOW_ACCELERATION)


def move_at(stroke, speed_):
    """A round trip over ``stroke`` that reaches ``speed_``: each ramp takes 5 % of the stroke
    (acceleration v²/(0.1·stroke)), so the top speed is the section's speed."""
    return MoveProfile(stroke=stroke, speed=speed_, acceleration=speed_**2 / (0.1 * stroke))


def thread_screw(root, lead, length, **kw):
    """A generic single-start Acme thread: nominal diameter = root + lead (thread depth half
    the pitch on each side)."""
    kw.setdefault("friction", None if "efficiency" in kw else THREAD_FRICTION)
    return Screw(kind="acme", designation="generic Acme thread (from the view)",
                 nominal_diameter=root + lead, root_diameter=root, lead=lead, length=length,
                 **kw)


def placeholder_ball(root, lead, length, peak, ball_center=None, **kw):
    """A ball screw whose ratings the section does not know: C0a = Ca = the static rating the
    required static safety needs at ``peak`` (so the static check passes at 0 % margin).
    They are placeholders: enter the maker's ratings in the workbook."""
    need = Requirements().static_safety * max(peak, 1.0)
    D = ball_center if ball_center is not None else root + lead
    return Screw(kind="ball", designation="ball screw (ratings are placeholders)",
                 nominal_diameter=D, root_diameter=root, lead=lead, length=length,
                 ball_center_diameter=D, dynamic_rating=need, static_rating=need, **kw)


def export_screw(length, **overrides):
    return replace(catalogue_screw(EXPORT_SCREW, length), **overrides)


def conventions_for(kind):
    return [(f"{c}", c) for c in supports.conventions(kind)]


def convention_choice(kind):
    """The drop-down of the end-fixity factor sets for ``kind`` ('buckling',
    'critical_speed'), starting on the article's."""
    return ChoiceControl("convention", "end-fixity factors", conventions_for(kind), "article")


# --- the controls of the article's starting screw, the same wherever a lesson has them

def root_diameter_control(units):
    """The root diameter d: the article's 0.75 in, from 0.1 to 3 in (01, 02, 06)."""
    return length_control("root_diameter", "root diameter d", 0.75 * inch, 0.1 * inch,
                          3 * inch, (0.01, 0.5), units)


def screw_length_control(name, label, units, value=48 * inch, lo=4 * inch):
    """A length along the screw (its length, the span between bearings, the nut's distance):
    ``value`` to start (48 in), from ``lo`` (4 in) to 200 in, on steps of 0.5 in or 10 mm."""
    return length_control(name, label, value, lo, 200 * inch, (0.5, 10), units)


def lead_control(units, hi=1.0 * inch):
    """The lead l: the article's 0.2 in, from 0.02 in up to ``hi``."""
    return length_control("lead", "lead l", 0.2 * inch, 0.02 * inch, hi, (0.01, 0.5), units)


def support_choice(value="fixed-supported"):
    return ChoiceControl("supports", "end supports",
                         [(SUPPORT_LABELS[c], c) for c in supports.SUPPORT_CASES], value)


def length_grid(lo, hi, n=200):
    return np.linspace(lo, hi, n)
