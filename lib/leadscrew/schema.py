"""The input schema: every field a sizing takes, written once.

One :class:`Field` per input of an axis, a move profile, a screw, an installation, a motor and
the requirements: its group and name, its unit kind (a kind of :mod:`leadscrew.units`, in which
it is shown), what it is, whether it may be left out, and what values are allowed. From this one
declaration

* the engine's objects validate themselves (:func:`validate`, called by each class on
  construction: a bad value raises :class:`~leadscrew.errors.InputError` naming the field);
* the case-file loader takes its sections, fields and units (:mod:`leadscrew.cases`);
* the workbook writes its Inputs sheet, with data validation from the same limits
  (:mod:`leadscrew.excel`).

The fixed vocabularies of the choice fields (orientations, screw kinds, forms, end supports
and their spellings, equivalent-load methods, rating bases, torque models) are written here,
and the modules that compute with them import them from here; the lists a data table holds
(materials, nut materials, preload methods, end-fixity conventions) are read from the table.

Cross-field rules (a root diameter below the nominal diameter, a ramp that fits in the stroke)
stay with the class that owns them.

    >>> field_of("profile", "stroke").allowed()
    'must be a finite number >= 1e-06 and <= 30'
    >>> validate("axis", {"mass": -80.0})
    Traceback (most recent call last):
    ...
    leadscrew.errors.InputError: mass: got -80.0 kg, must be a finite number >= 0.001 and <= 1e+06
"""

import math
import numbers
import re
from dataclasses import dataclass

from . import checks
from .data import materials, table
from .errors import InputError, UnknownNameError
from .units import KINDS, inch

__all__ = ["Field", "FIELDS", "GROUPS", "fields_of", "field_of", "validate", "choices",
           "MAX_LENGTH", "check_text", "ORIENTATIONS", "SCREW_KINDS", "FORMS",
           "SUPPORT_CASES", "end_supports", "EQUIVALENT_LOAD_METHODS", "RATING_BASES",
           "TORQUE_MODELS"]

#: the longest length any input may have [m]: no lead screw or ball screw is made longer
#: (catalogue ball screws end near 10-15 m); a longer value is a typing error
MAX_LENGTH = 30.0

#: characters no text input may hold: the C0 controls but tab, newline and carriage return
#: (a workbook cannot store them, a terminal acts on them)
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")


def check_text(where, value):
    """``value`` if it is a text without control characters, else an
    :class:`~leadscrew.errors.InputError` naming ``where`` and where the character is.

    >>> check_text("notes", "bell\\x07")
    Traceback (most recent call last):
    ...
    leadscrew.errors.InputError: notes: got 'bell\\x07', must be text without control characters (found '\\x07' at position 4)
    """
    if not isinstance(value, str):
        raise InputError(where, value, "must be a text")
    m = _CONTROL.search(value)
    if m:
        raise InputError(where, value, f"must be text without control characters (found "
                         f"{m.group()!r} at position {m.start()})")
    return value


def least_positive_of(kind):
    """The smallest value a positive input of ``kind`` may have, in SI (the table of unit
    kinds, :data:`leadscrew.units.KINDS`), or None.

    >>> least_positive_of("length"), least_positive_of("small_length"), least_positive_of("ratio")
    (1e-06, 1e-09, None)
    """
    row = KINDS.get(kind)
    return None if row is None else row.least_positive


def _message_unit(kind):
    """The unit symbol the messages give a value of ``kind`` in: the unit the field holds it
    in (SI; degrees for an angle; '' for a ratio or a count)."""
    row = KINDS.get(kind)
    return "" if row is None else row.held_in


@dataclass(frozen=True)
class Field:
    """One input: ``low``/``high`` bound a number (``low_open``: the bound itself is not
    allowed); ``whole``: a whole number; ``choices``: the name of its list of allowed values
    (:func:`choices`); ``kind`` 'text' for free text, 'bool' for yes/no."""

    group: str
    name: str
    kind: str
    text: str
    optional: bool = False
    low: float = None
    high: float = None
    low_open: bool = False
    whole: bool = False
    choices: str = None
    #: a value above 0 but below this is refused (0 itself is allowed: "none")
    least_positive: float = None

    @property
    def numeric(self):
        return self.kind not in ("text", "bool") and self.choices is None

    def allowed(self):
        """What the field allows, in words (SI units)."""
        if self.kind == "bool":
            return "must be True or False"
        if self.choices is not None:
            return "must be one of " + ", ".join(repr(c) for c in choices(self.choices))
        if self.kind == "text":
            return "must be a text"
        parts = ["a whole number" if self.whole else "a finite number"]
        if self.low is not None:
            parts.append(f"{'>' if self.low_open else '>='} {self.low:g}")
        if self.high is not None:
            parts.append(f"{'and ' if self.low is not None else ''}<= {self.high:g}")
        if self.least_positive is not None:
            parts.append(f"(0, or at least {self.least_positive:g})")
        return "must be " + " ".join(parts)

    def check(self, value, where=None):
        """``value`` if it is allowed (None for a field that may be left out), else an
        :class:`InputError` naming ``where`` (default the field's name)."""
        where = where or self.name
        if value is None:
            if self.optional:
                return None
            raise InputError(where, None, "must be given")
        if self.kind == "bool":
            if not isinstance(value, bool) and type(value).__name__ != "bool_":
                raise InputError(where, value, self.allowed())
            return value
        if self.choices == "supports":              # any common spelling of a support case
            try:
                end_supports(value)
            except InputError as err:
                raise InputError(where, value, err.allowed) from None
            return value
        if self.choices is not None:
            allowed = choices(self.choices)
            if not isinstance(value, str) or value not in allowed:
                raise UnknownNameError(where, value, allowed)
            return value
        if self.kind == "text":
            if not isinstance(value, str):
                raise InputError(where, value, self.allowed())
            return check_text(where, value)
        unit = _message_unit(self.kind)
        if isinstance(value, (bool, str)) or not isinstance(value, numbers.Real):
            raise InputError(where, value, self.allowed(), unit=unit)
        try:
            x = float(value)
        except OverflowError:                     # an int such as 10**400
            raise InputError(where, "a number too large for a float", self.allowed()) from None
        bad = not math.isfinite(x)
        bad |= self.whole and not x.is_integer()
        if self.low is not None:
            bad |= x <= self.low if self.low_open else x < self.low
        if self.high is not None:
            bad |= x > self.high
        if self.least_positive is not None:
            bad |= 0 < x < self.least_positive
        if bad:
            raise InputError(where, x, self.allowed(), unit=unit)
        return value


def _f(group, name, kind, text, rule="positive", high=None, optional=False, choices=None,
       low=None, least_positive=None):
    given_low = low
    low, low_open, whole = {"positive": (0.0, True, False), "non_negative": (0.0, False, False),
                            "finite": (None, False, False), "fraction": (0.0, True, False),
                            "fraction0": (0.0, False, False), "whole": (1.0, False, True),
                            "at_least_1": (1.0, False, False), "choice": (None, False, False),
                            "text": (None, False, False), "bool": (None, False, False)}[rule]
    if rule in ("fraction", "fraction0"):
        high = 1.0 if high is None else high
    if kind == "length":
        high = MAX_LENGTH if high is None else high
    if rule == "positive" and least_positive_of(kind) is not None:
        low, low_open = least_positive_of(kind), False
    if given_low is not None:             # a bound of its own (a ratio, a signed quantity)
        low, low_open = given_low, False
    return Field(group, name, "text" if rule == "text" else "bool" if rule == "bool" else kind,
                 text, optional, low, high, low_open, whole, choices, least_positive)


#: every input, by group, in the order of the workbook's Inputs sheet
FIELDS = (
    Field("axis", "mass", "mass", "moving mass (1 g to 1000 t)", low=1e-3, high=1e6),
    _f("axis", "orientation", None, "orientation", "choice", choices="orientations"),
    _f("axis", "incline", "angle", "incline of the outbound direction (inclined only)",
       "finite"),
    _f("axis", "friction", "ratio", "guide friction coefficient μ", "non_negative", high=1.0),
    _f("axis", "guide_resistance", "force", "seal and guide drag", "non_negative", high=1e8),
    _f("axis", "external_force", "force", "process force (one value, or one per phase)",
       "finite", low=-1e8, high=1e8),
    _f("profile", "stroke", "length", "stroke"),
    _f("profile", "speed", "linear_speed", "feed speed", high=100.0),
    _f("profile", "acceleration", "acceleration",
       "acceleration and deceleration (or give the ramp time)", optional=True, high=1e4),
    _f("profile", "ramp_time", "time", "acceleration time (or give the acceleration)",
       optional=True, high=3600.0),
    _f("profile", "dwell", "time", "dwell at each end (unused with cycles per hour)",
       "non_negative", high=1e6),
    _f("profile", "cycles_per_hour", "count",
       "round trips per hour (blank: the dwell; given: the dwell is what is left)",
       optional=True, high=1e6, low=1e-3),
    _f("screw", "kind", None, "screw kind", "choice", choices="screw_kinds"),
    _f("screw", "designation", None, "designation", "text"),
    _f("screw", "nominal_diameter", "length", "nominal diameter", high=1.0),
    _f("screw", "root_diameter", "length", "root diameter d_r", high=1.0),
    _f("screw", "pitch_diameter", "length", "pitch diameter d_2 of a thread (blank: "
       "(nominal + root)/2)", optional=True, high=1.0),
    _f("screw", "ball_center_diameter", "length", "ball-centre diameter D", optional=True,
       high=1.0),
    _f("screw", "lead", "length", "lead", high=1.0),
    _f("screw", "starts", "count", "starts", "whole", high=12),
    _f("screw", "length", "length", "overall screw length"),
    _f("screw", "dynamic_rating", "force", "dynamic load rating Ca", optional=True, high=1e8),
    _f("screw", "rating_basis", None, "basis of the dynamic rating ('1e6 rev': ISO 3408-5, "
       "10⁶ revolutions; '1e6 in': 10⁶ inches of travel, inch catalogues)", "choice",
       choices="rating_bases"),
    _f("screw", "static_rating", "force", "static load rating C0a", optional=True, high=1e8),
    _f("screw", "nut_rating", "force", "nut load rating (thread screws)", optional=True,
       high=1e8),
    _f("screw", "efficiency", "ratio", "forward efficiency (blank: from friction)", "fraction",
       optional=True, low=0.01),
    _f("screw", "back_efficiency", "ratio", "backward efficiency (blank: from friction)",
       "fraction0", optional=True),
    _f("screw", "friction", "ratio", "thread or rolling friction coefficient", "non_negative",
       optional=True, high=1.0),
    _f("screw", "dn_limit", "dn", "DN limit of the ball nut", high=1e6),
    _f("screw", "accuracy_grade", None, "accuracy class", "text", optional=True),
    _f("screw", "accuracy_standard", None, "accuracy standard", "text", optional=True),
    _f("screw", "backlash", "small_length", "backlash of the nut", "non_negative", high=0.01),
    # a preload is 0 (none) or at least 1 N: 1e-300 N overflowed the lift-off ratio
    _f("screw", "preload", "force", "nut preload", "non_negative", high=1e7, least_positive=1.0),
    _f("screw", "preload_method", None, "preload method", "choice", choices="preload_methods"),
    _f("screw", "nut_stiffness", "stiffness", "nut stiffness", optional=True, high=1e12),
    _f("screw", "inertia", "inertia", "screw inertia (blank: solid cylinder)", optional=True,
       high=1e3),
    _f("screw", "material", None, "screw material", "choice", choices="materials"),
    _f("screw", "nut_material", None, "nut material", "choice", optional=True,
       choices="nut_materials"),
    _f("screw", "nut_length", "length", "engaged length of a thread nut (blank: no bearing "
       "pressure or PV check)", optional=True, high=1.0),
    _f("installation", "buckling_length", "length", "buckling length (nut to bearing)"),
    _f("installation", "speed_span", "length", "span between bearings (critical speed)"),
    _f("installation", "buckling_supports", None, "end supports for buckling", "choice",
       choices="supports"),
    _f("installation", "speed_supports", None, "end supports for critical speed", "choice",
       choices="supports"),
    _f("installation", "convention", None, "end-fixity convention", "choice",
       choices="conventions"),
    _f("installation", "form", None, "form (article constants or Euler/beam)", "choice",
       choices="forms"),
    _f("installation", "buckling_safety", "ratio", "buckling safety factor", "at_least_1",
       high=100.0),
    _f("installation", "speed_margin", "ratio", "fraction of the critical speed allowed",
       "fraction", low=0.01),
    _f("installation", "bearing_stiffness", "stiffness", "support bearing stiffness",
       optional=True, high=1e12),
    _f("installation", "bearing_torque", "torque", "support bearing drag torque",
       "non_negative", high=1e4),
    _f("installation", "axial_load_on_whirl", None,
       "critical-speed check under the peak axial force (yes/no)", "bool"),
    # a rotor inertia of 0 is not a motor: every rotor has one (the maker's catalogue gives
    # J_m), and 0 left the inertia-ratio check out, a wrong pass (issue 18)
    _f("motor", "rotor_inertia", "inertia", "rotor inertia", high=1e3),
    _f("motor", "rated_torque", "torque", "rated (continuous) torque", optional=True,
       high=1e5),
    _f("motor", "peak_torque", "torque", "peak torque", optional=True, high=1e5),
    _f("motor", "max_speed", "speed", "top speed", optional=True, high=1e5),
    _f("motor", "coupling_inertia", "inertia", "coupling inertia", "non_negative", high=1e3),
    _f("motor", "gear_ratio", "ratio", "gear ratio (motor rev per screw rev)", high=1e4,
       low=1e-3),
    _f("motor", "gear_efficiency", "ratio", "gear efficiency", "fraction", low=0.01),
    # whole numbers: an encoder gives whole counts, a stepper whole steps per revolution, a
    # drive whole microsteps per step (2.5 microsteps is no drive setting; issue 18)
    _f("motor", "counts_per_rev", "count", "encoder counts or steps per rev", "whole",
       optional=True, high=1e9),
    _f("motor", "microsteps", "count", "microsteps per step", "whole", high=1e6),
    _f("motor", "inertia_ratio_limit", "ratio", "largest load/rotor inertia ratio", high=1e6,
       low=0.01),
    _f("requirements", "life_hours", "hours", "required rating life", optional=True, high=1e7),
    _f("requirements", "load_factor", "ratio", "load factor fw", "at_least_1", high=10.0),
    _f("requirements", "reliability", "ratio", "reliability", "fraction", high=0.99),
    _f("requirements", "static_safety", "ratio", "required static safety factor", high=100.0,
       low=0.1),
    _f("requirements", "equivalent_load_method", None, "equivalent load method", "choice",
       choices="load_methods"),
    _f("requirements", "allowable_stress", "stress", "allowable root stress", high=1e10),
    _f("requirements", "torque_model", None, "drive torque model (physical: power flow; "
       "catalogue: THK's procedure)", "choice", choices="torque_models"),
    _f("requirements", "accuracy", "small_length", "required positioning accuracy",
       optional=True, high=0.1),
    _f("requirements", "delta_t", "temperature_difference", "temperature rise ΔT", "finite",
       low=-1000.0, high=1000.0),
    _f("requirements", "repeatability", "small_length", "repeatability", "non_negative",
       high=0.1, least_positive=least_positive_of("small_length")),
    _f("requirements", "backlash", "small_length", "allowed backlash", "non_negative",
       optional=True, high=0.1, least_positive=least_positive_of("small_length")),
    _f("requirements", "resolution", "small_length", "required resolution", optional=True,
       high=0.1),
    _f("requirements", "servo_bandwidth", "frequency", "servo (velocity-loop) bandwidth (blank: "
       "no natural-frequency check)", optional=True, high=1e5),
)
GROUPS = ("axis", "profile", "screw", "installation", "motor", "requirements")
_BY_KEY = {(f.group, f.name): f for f in FIELDS}


def fields_of(group):
    """The fields of ``group``, in order."""
    checks.choice("group", group, GROUPS)
    return tuple(f for f in FIELDS if f.group == group)


def field_of(group, name):
    """The :class:`Field` ``name`` of ``group``."""
    try:
        return _BY_KEY[(fields_of(group)[0].group, name)]
    except (KeyError, TypeError):           # TypeError: a list as the name
        raise UnknownNameError(f"{group} field", name,
                               [f.name for f in fields_of(group)]) from None


def validate(group, values):
    """Check every field of ``group`` that ``values`` (an object or a dict) holds; the first
    bad one raises its :class:`InputError`. A per-phase external force (a dict) is checked
    value by value."""
    get = values.get if isinstance(values, dict) else (lambda n: getattr(values, n))
    have = values if isinstance(values, dict) else None
    for f in fields_of(group):
        if have is not None and f.name not in have:
            continue
        value = get(f.name)
        if f.name == "external_force" and isinstance(value, dict):
            for phase, v in value.items():
                f.check(v, f"external_force[{phase!r}]")
            continue
        f.check(value)


# --- the vocabularies of the choice fields ----------------------------------------------------

#: orientation -> inclination of the outbound direction above the horizontal [deg]
#: (:mod:`leadscrew.motion`)
ORIENTATIONS = {"horizontal": 0.0, "vertical-up": 90.0, "vertical-down": -90.0,
                "inclined": None}

SCREW_KINDS = ("ball", "acme", "trapezoidal")
#: 'article': the article's constants 14.03e6 psi and 4.76e6 rpm·in; 'euler': Euler's column
#: and the beam formula from the material's modulus and density.
FORMS = ("article", "euler")

#: the four end-support cases (:mod:`leadscrew.supports`)
SUPPORT_CASES = ("fixed-free", "supported-supported", "fixed-supported", "fixed-fixed")
_END_ALIASES = {
    "fixed": "fixed", "rigid": "fixed", "clamped": "fixed", "builtin": "fixed",
    "supported": "supported", "simple": "supported", "simplysupported": "supported",
    "pinned": "supported", "hinged": "supported",
    "free": "free",
}


def end_supports(name):
    """The canonical name of an end-support case, from any common spelling.

    Accepts 'fixed-simple', 'pinned-pinned', 'Fixed – Free', 'supported/fixed' and the like; the
    order of the two ends does not matter.

    >>> end_supports("pinned/fixed")
    'fixed-supported'
    """
    if isinstance(name, str):
        text = name.strip().lower()
        for multi in ("simply supported", "simply-supported", "built-in", "built in"):
            text = text.replace(multi, multi.replace(" ", "").replace("-", ""))
        parts = re.split(r"\s*[-–—/_ ]+\s*", text)
        ends = [_END_ALIASES.get(p) for p in parts if p]
        if len(ends) == 2 and None not in ends:
            canon = "-".join(sorted(ends, key=("fixed", "supported", "free").index))
            if canon in SUPPORT_CASES:
                return canon
    raise UnknownNameError("supports", name, SUPPORT_CASES)


#: the equivalent-load methods of a duty cycle (:mod:`leadscrew.life`)
EQUIVALENT_LOAD_METHODS = {
    "per-direction": "THK: each direction of travel on its own, the phases loading the other "
                     "direction counted as zero, each sum divided by the whole distance; the "
                     "larger of the two is used",
    "all-phase": "cube mean of |F| over every phase, weighted by distance",
}

#: The basis a catalogue states its dynamic rating on, by name: the travel the nut makes per
#: unit of the basis's million [m], None for the revolution basis (one lead per revolution).
#: ISO 3408-5 rates at 10^6 revolutions, and so do HIWIN (BS-08-2-EN-1704-K §3.7.1), THK
#: (General Catalog p. A-704) and Nook's metric screws ("Ball Screw Technical Definitions").
#: The inch catalogues (Thomson, Nook, Roton inch screws) rate at 10^6 inches of travel, as
#: issue 10 states; no page of theirs saying so was found to cite here: check the
#: catalogue's own statement when entering one of its ratings.
RATING_BASES = {
    "1e6 rev": None,
    "1e6 in": 1.0 * inch,
}

#: the drive-torque models: power flow with both efficiencies, or THK's catalogue procedure
#: (:mod:`leadscrew.drive`)
TORQUE_MODELS = ("physical", "catalogue")


def choices(name):
    """The allowed values of the choice list ``name``: a vocabulary of this module, or the
    names a data table holds (read when asked)."""
    lists = {
        "orientations": lambda: tuple(ORIENTATIONS),
        "screw_kinds": lambda: SCREW_KINDS,
        "preload_methods": lambda: tuple(r["method"] for r in table("preload_methods")),
        "materials": lambda: tuple(materials()),
        "nut_materials": lambda: tuple(r["material"] for r in table("nut_materials")),
        "supports": lambda: SUPPORT_CASES,
        "conventions": lambda: tuple(dict.fromkeys(r["convention"]
                                                   for r in table("end_fixity"))),
        "forms": lambda: FORMS,
        "load_methods": lambda: tuple(EQUIVALENT_LOAD_METHODS),
        "rating_bases": lambda: tuple(RATING_BASES),
        "torque_models": lambda: TORQUE_MODELS,
    }
    if name not in lists:
        raise UnknownNameError("choice list", name, lists)
    return lists[name]()
