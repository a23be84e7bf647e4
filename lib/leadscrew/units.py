"""Units: the one internal rule, and the conversions at the edges.

**The rule.** Every function of the package takes and returns coherent SI base units: metres,
kilograms, seconds, newtons, pascals, newton-metres, radians and radians per second. Inch-pound
(or millimetre) values are converted at the edges by multiplying with the constants below and
dividing by them on the way out, as in the ``fluids`` library::

    >>> from leadscrew.units import inch, lbf, rpm
    >>> round(1.0 * inch, 4)          # 1 in in metres
    0.0254
    >>> round(100 * lbf, 2)           # 100 lbf in newtons
    444.82
    >>> round(3000 * rpm, 2)          # 3000 rpm in rad/s
    314.16

**The kinds.** :data:`KINDS` is the one table of the kinds of quantity ('length',
'small_length', 'force', 'speed' ...): per kind its SI unit, its display unit in the metric and
the inch system, how a case file writes it (the units accepted and the one written back), and
the least positive input (:class:`UnitKind` says what each column means). Everything else that
knows a unit kind reads this table. A :class:`UnitSystem` is one of its display columns, so
that notebooks, the command line and the Excel export can show the same SI result in
inch-pound or metric units::

    >>> METRIC.label("small_length"), INCH.label("small_length")
    ('µm', 'in')
    >>> KINDS["speed"].case, KINDS["speed"].written
    ('angular_speed', ('rpm', 'rpm'))

References
----------
.. [1] NIST Special Publication 811 (2008), Guide for the Use of the International System of
   Units, appendix B (exact definitions of the inch, pound and pound-force).
"""

import math
from dataclasses import dataclass, field

from .errors import UnknownNameError

__all__ = [
    "m", "mm", "um", "inch", "ft", "N", "kN", "lbf", "kg", "lb", "g", "Pa", "MPa", "GPa", "psi",
    "Nm", "Nmm", "lbf_in", "rad", "deg", "rev", "rpm", "s", "ms", "kg_m2", "kg_cm2", "lb_in2",
    "m_s", "mm_s", "in_s", "kg_m3", "lb_in3", "per_K", "per_degF", "degF", "h",
    "UnitSystem", "SI", "METRIC", "INCH", "unit_system", "UNIT_SYSTEMS",
    "UnitKind", "KINDS", "unit_kind",
]

# Length
m = 1.0
mm = 1e-3
um = 1e-6
inch = 0.0254                      # exact [1]
ft = 12 * inch
# Mass and force
kg = 1.0
lb = 0.45359237                    # exact [1]
g = 9.80665                        # standard gravity [m/s^2], exact [1]
N = 1.0
kN = 1e3
lbf = lb * g                       # 4.4482216152605 N [1]
# Stress
Pa = 1.0
MPa = 1e6
GPa = 1e9
psi = lbf / inch**2
# Torque
Nm = 1.0
Nmm = 1e-3
lbf_in = lbf * inch
# Angle and rotation
rad = 1.0
deg = math.pi / 180
rev = 2 * math.pi
s = 1.0
ms = 1e-3
h = 3600.0
rpm = 2 * math.pi / 60             # rad/s per rev/min
# Inertia, speed, density, thermal
kg_m2 = 1.0
kg_cm2 = 1e-4
lb_in2 = lb * inch**2
m_s = 1.0
mm_s = 1e-3
in_s = inch
kg_m3 = 1.0
lb_in3 = lb / inch**3
per_K = 1.0
per_degF = 1.8                     # a coefficient per degF is 1.8 times smaller per K: x/degF = 1.8*x/K
degF = 1 / 1.8                     # a temperature *difference* of 1 degF in kelvin


@dataclass(frozen=True)
class UnitKind:
    """One kind of quantity and everything the package knows of its units: a row of
    :data:`KINDS`, the one table of unit kinds. The display units (:data:`METRIC`,
    :data:`INCH`, :data:`SI`), the case files' units (:mod:`leadscrew.quantities`), the input
    schema's bounds and message units (:mod:`leadscrew.schema`), the views and the workbook's
    Tables sheet are all read from it.

    Columns
    -------
    name : str
        The kind, as the engine's quantities, the schema's fields, the views' controls and the
        workbook's Tables sheet name it ('length', 'small_length', 'speed' ...)
    si : str
        Label of the unit the engine's values of the kind are in: the :data:`SI` system's label
        ('m', 'rad/s'; '' for a ratio; 'h' for 'hours', 'mm·rpm' for 'dn', which are not SI)
    metric, inch : (str, float)
        The display unit in the metric and in the inch system: its label and the size of one
        display unit in the unit of ``si`` (a value ``x`` is shown as ``x / size``)
    case : str or None
        The kind's name in case files, a key of :data:`leadscrew.quantities.UNITS` (None: a
        case file writes the kind as a plain number, or has no field of it). Kinds of one
        dimension share one: 'small_length' is written as a 'length', 'speed' as an
        'angular_speed'
    spellings : dict or None
        ``{unit text: size of one unit}``: the units a case file may write for its kind
        ``case`` (in the normal form of :func:`leadscrew.quantities.parse_quantity`: ``*``,
        ``^2``, ``u`` for µ), the size in the unit of ``value_unit``, else of ``si``. The first
        unit of size 1 is the one a value is written in when the display unit would not
        round-trip exactly. Given on one row of each case kind, the others share it
    written : (str, str) or None
        The units of ``spellings`` a case value is written back in, metric and inch, where it
        was not written in the file (built in Python, changed, or from a catalogue)
    value_unit : str or None
        Label of the unit a case file's value and the schema's field of the kind are held in
        where that is not ``si``: 'deg' for 'angle' (``Axis.incline`` takes degrees)
    least_positive : float or None
        The smallest value a positive input of the kind may have (in the unit of ``si``): a
        smaller one is a typing error, and one of 1e-300 would underflow or overflow the
        arithmetic (a top speed to 0, a margin to infinity). None: no such bound
    words : str
        The kind in words, for messages ('rotational speed'; default: its case name with
        spaces for underscores)
    """

    name: str
    si: str
    metric: tuple
    inch: tuple
    case: str = None
    spellings: dict = None
    written: tuple = None
    value_unit: str = None
    least_positive: float = None
    words: str = None

    def __post_init__(self):
        if self.words is None:
            object.__setattr__(self, "words", (self.case or self.name).replace("_", " "))

    @property
    def held_in(self):
        """Label of the unit the kind's case-file values and schema fields are held in."""
        return self.si if self.value_unit is None else self.value_unit


def _kinds(*rows):
    """:data:`KINDS` from its rows: ``{name: UnitKind}`` in the rows' order."""
    return {k.name: k for k in rows}


#: The one table of unit kinds: ``{name: UnitKind}``, in the order of the workbook's Tables
#: sheet. See :class:`UnitKind` for what each column means.
KINDS = _kinds(
    UnitKind("ratio", "", ("", 1.0), ("", 1.0)),
    UnitKind("percent", "%", ("%", 0.01), ("%", 0.01)),
    # a time of 1 µs
    UnitKind("time", "s", ("s", 1.0), ("s", 1.0), "time",
             {"s": s, "ms": ms, "min": 60.0, "h": h}, ("s", "s"), least_positive=1e-6),
    # lives are given in hours, not seconds; 36 s of life is the least
    UnitKind("hours", "h", ("h", 1.0), ("h", 1.0), "hours", {"h": 1.0, "min": 1 / 60},
             ("h", "h"), least_positive=1e-2, words="time in hours"),
    UnitKind("revolutions", "rev", ("rev", 1.0), ("rev", 1.0)),
    # a top speed of 1 mrad/s
    UnitKind("speed", "rad/s", ("rpm", rpm), ("rpm", rpm), "angular_speed",
             {"rpm": rpm, "rev/min": rpm, "r/min": rpm, "rad/s": 1.0, "rev/s": 2 * math.pi,
              "rps": 2 * math.pi}, ("rpm", "rpm"), least_positive=1e-3,
             words="rotational speed"),
    UnitKind("angle", "rad", ("deg", deg), ("deg", deg), "angle",
             {"deg": 1.0, "rad": 180 / math.pi}, ("deg", "deg"), value_unit="deg"),
    UnitKind("angle_per_s2", "rad/s²", ("rad/s²", 1.0), ("rad/s²", 1.0)),
    UnitKind("count", "", ("", 1.0), ("", 1.0)),
    UnitKind("temperature_difference", "K", ("K", 1.0), ("°F", degF), "temperature_difference",
             {"K": 1.0, "degC": 1.0, "C": 1.0, "degF": degF, "F": degF}, ("K", "degF")),
    # a quantity whose value is a word ('yes', 'physical')
    UnitKind("text", "", ("", 1.0), ("", 1.0)),
    # cycles per second (a natural frequency, a servo bandwidth), 1 mHz the least
    UnitKind("frequency", "Hz", ("Hz", 1.0), ("Hz", 1.0), "frequency", {"Hz": 1.0, "kHz": 1e3},
             ("Hz", "Hz"), least_positive=1e-3),
    # work per cycle (the energy a drive takes back)
    UnitKind("energy", "J", ("J", 1.0), ("J", 1.0)),
    # 1 µm the least: a length of 1e-300 m is a typing error too
    UnitKind("length", "m", ("mm", mm), ("in", inch), "length",
             {"m": m, "mm": mm, "cm": 1e-2, "um": um, "micron": um, "in": inch, "inch": inch,
              "ft": ft, "mil": 1e-3 * inch}, ("mm", "in"), least_positive=1e-6),
    UnitKind("long_length", "m", ("m", m), ("in", inch)),
    # 1 nm of accuracy or resolution
    UnitKind("small_length", "m", ("µm", um), ("in", inch), "length", least_positive=1e-9),
    # a load rating of 1 N
    UnitKind("force", "N", ("N", N), ("lbf", lbf), "force",
             {"N": N, "kN": kN, "lbf": lbf, "lb": lbf}, ("N", "lbf"), least_positive=1.0),
    # an allowable stress of 1 kPa
    UnitKind("stress", "Pa", ("MPa", MPa), ("psi", psi), "stress",
             {"Pa": Pa, "kPa": 1e3, "MPa": MPa, "GPa": GPa, "N/mm^2": MPa, "psi": psi,
              "ksi": 1e3 * psi}, ("MPa", "psi"), least_positive=1e3),
    UnitKind("modulus", "Pa", ("GPa", GPa), ("psi", psi)),
    # a torque of 1 µN·m
    UnitKind("torque", "N·m", ("N·m", Nm), ("lbf·in", lbf_in), "torque",
             {"N*m": Nm, "Nm": Nm, "N*mm": Nmm, "Nmm": Nmm, "mN*m": 1e-3, "lbf*in": lbf_in,
              "lb*in": lbf_in, "lbf-in": lbf_in, "lb-in": lbf_in, "in*lbf": lbf_in,
              "in-lb": lbf_in, "in-lbf": lbf_in, "lbf*ft": 12 * lbf_in, "oz*in": lbf_in / 16,
              "ozf*in": lbf_in / 16}, ("N*m", "lbf*in"), least_positive=1e-6),
    UnitKind("mass", "kg", ("kg", kg), ("lb", lb), "mass",
             {"kg": kg, "g": 1e-3, "lb": lb, "lbm": lb}, ("kg", "lb")),
    # an inertia of 0.01 g·mm²
    UnitKind("inertia", "kg·m²", ("kg·cm²", kg_cm2), ("lb·in²", lb_in2), "inertia",
             {"kg*m^2": kg_m2, "kg*cm^2": kg_cm2, "kg*mm^2": 1e-6, "g*cm^2": 1e-7,
              "lb*in^2": lb_in2, "oz*in^2": lb_in2 / 16}, ("kg*cm^2", "lb*in^2"),
             least_positive=1e-12),
    # a feed of 1 µm/s
    UnitKind("linear_speed", "m/s", ("mm/s", mm_s), ("in/s", in_s), "linear_speed",
             {"m/s": 1.0, "mm/s": mm_s, "in/s": in_s, "m/min": 1 / 60, "mm/min": mm / 60,
              "in/min": inch / 60, "ft/min": ft / 60}, ("mm/s", "in/s"), least_positive=1e-6),
    # an acceleration of 1 µm/s²
    UnitKind("acceleration", "m/s²", ("m/s²", 1.0), ("in/s²", inch), "acceleration",
             {"m/s^2": 1.0, "mm/s^2": mm, "in/s^2": inch, "ft/s^2": ft},
             ("mm/s^2", "in/s^2"), least_positive=1e-6),
    UnitKind("density", "kg/m³", ("kg/m³", kg_m3), ("lb/in³", lb_in3)),
    # 1 N/m
    UnitKind("stiffness", "N/m", ("N/µm", N / um), ("lbf/in", lbf / inch), "stiffness",
             {"N/m": 1.0, "N/mm": 1e3, "N/um": 1e6, "kN/mm": 1e6, "lbf/in": lbf / inch,
              "lb/in": lbf / inch}, ("N/um", "lbf/in"), least_positive=1.0),
    UnitKind("power", "W", ("W", 1.0), ("W", 1.0)),
    # 6.5e-6 /°F is 11.7e-6 /K: one inch display unit = 1.8 SI
    UnitKind("thermal_expansion", "1/K", ("1/K", per_K), ("1/°F", 1.8)),
    UnitKind("torsional_stiffness", "N·m/rad", ("N·m/rad", 1.0), ("lbf·in/rad", lbf_in)),
    UnitKind("distance", "m", ("km", 1e3), ("in", inch)),
    UnitKind("linear_per_angle", "m/rad", ("mm/deg", mm / deg), ("in/deg", inch / deg)),
    UnitKind("area", "m²", ("mm²", mm**2), ("in²", inch**2)),
    # bearing pressure × sliding velocity; the inch catalogues' PV unit, 35.03 Pa·m/s
    UnitKind("pv", "Pa·m/s", ("MPa·m/s", MPa), ("psi·ft/min", psi * ft / 60)),
    # a ball nut's DN value (screw diameter × speed) in mm·rpm in every system, as catalogues
    # give it; a DN value of 1000 is the least
    UnitKind("dn", "mm·rpm", ("mm·rpm", 1.0), ("mm·rpm", 1.0), least_positive=1e3),
)


def unit_kind(name):
    """The :class:`UnitKind` row ``name`` of :data:`KINDS`.

    >>> unit_kind("small_length").metric
    ('µm', 1e-06)
    """
    try:
        return KINDS[name]
    except (KeyError, TypeError):           # TypeError: a list as the name
        raise UnknownNameError("kind", name, KINDS) from None


@dataclass(frozen=True)
class UnitSystem:
    """Display units for each kind of quantity (a column of :data:`KINDS`).

    ``units[kind]`` is a pair (label, size of one display unit in SI). A value ``x`` in SI is
    shown as ``x / size``; :meth:`to_display` and :meth:`from_display` do the arithmetic.
    """

    name: str
    units: dict = field(default_factory=dict)

    def label(self, kind):
        """The label of the display unit of ``kind``."""
        return self._get(kind)[0]

    def size(self, kind):
        """The size of one display unit of ``kind`` in SI."""
        return self._get(kind)[1]

    def to_display(self, value, kind):
        """An SI value of ``kind`` in display units."""
        return value / self._get(kind)[1]

    def from_display(self, value, kind):
        """A display value of ``kind`` in SI."""
        return value * self._get(kind)[1]

    def kinds(self):
        """The kinds this system shows, in the order of :data:`KINDS`."""
        return tuple(self.units)

    def _get(self, kind):
        try:
            return self.units[kind]
        except KeyError:
            raise UnknownNameError("kind", kind, self.units) from None


METRIC = UnitSystem("metric", {k.name: k.metric for k in KINDS.values()})
INCH = UnitSystem("inch", {k.name: k.inch for k in KINDS.values()})
SI = UnitSystem("SI", {k.name: (k.si, 1.0) for k in KINDS.values()})

UNIT_SYSTEMS = {"metric": METRIC, "inch": INCH, "SI": SI}


def unit_system(name):
    """The :class:`UnitSystem` called ``name`` ('metric', 'inch' or 'SI')."""
    if isinstance(name, UnitSystem):
        return name
    aliases = {"imperial": "inch", "inch-pound": "inch", "us": "inch", "si": "SI"}
    key = aliases.get(str(name).lower(), name)
    try:
        return UNIT_SYSTEMS[key]
    except (KeyError, TypeError):           # TypeError: a list or an array as the name
        raise UnknownNameError("unit_system", name, UNIT_SYSTEMS) from None
