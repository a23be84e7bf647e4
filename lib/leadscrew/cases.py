"""Case files: an axis (or a machine of axes) written down in plain, hand-editable TOML.

A case file holds everything :func:`leadscrew.sizing.size_axis` needs. Every dimensional value is
a string ``"number unit"`` (``stroke = "1000 mm"``, ``mass = "80 kg"``, ``rated_torque =
"1.27 N*m"``); dimensionless values are plain numbers (``friction = 0.003``). The units are
converted to the package's SI rule (:mod:`leadscrew.units`) on loading, and each field accepts only
units of its own kind: a length given as ``"80 kg"`` is an error that names the field, the value
and the units allowed.

Layout of a single-axis case::

    name = "THK high-speed transfer"
    revision = "A"
    date = 2026-01-15
    units = "metric"          # display units of reports: "metric" or "inch"
    quantity = 1              # per machine
    notes = "..."

    [axis]          # leadscrew.motion.Axis: mass, orientation, incline, friction, ...
    [profile]       # leadscrew.motion.MoveProfile: stroke, speed, acceleration | ramp_time, ...
    [installation]  # leadscrew.sizing.Installation: buckling_length, speed_span, supports, ...
    [motor]         # leadscrew.drive.Motor (optional)
    [requirements]  # leadscrew.sizing.Requirements (optional)
    [screw]         # optional: designation = "..." from the catalogues (+ overrides),
                    # or a full leadscrew.sizing.Screw with kind = "ball" | "acme" | ...
    [selection]     # optional: what `python -m leadscrew select` screens

A *machine* case has ``[axes.X]``, ``[axes.Y]``, ... each holding those tables
(``[axes.X.axis]``, ``[axes.X.profile]`` ...), under one name, revision and date. What the axes
share can be written once under ``[defaults]``, in the same tables (``[defaults.motor]``,
``[defaults.requirements]`` ...): every axis inherits each field of ``[defaults.<table>]``
unless its own ``[axes.X.<table>]`` sets that field (field by field; a table such as
``[defaults.motor]`` gives every axis a motor). An error in an inherited value names its
place in the file, ``defaults.motor.rated_torque``.

Field names are those of the dataclasses, one to one. Errors raise :class:`CaseError` (an
:class:`~leadscrew.errors.InputError`) whose message names the file, the field path
(``axes.Z.axis.mass``), the value and what is allowed, with a close match for a misspelled name::

    >>> parse_quantity("1000 mm", "length")
    1.0
    >>> round(parse_quantity("1.27 N*m", "torque"), 6)
    1.27
    >>> round(parse_quantity("100 lbf", "force"), 3)
    444.822
"""

import datetime
import difflib
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from . import checks, schema
from .data import data_dir
from .drive import Motor
from .errors import InputError, Shown
from .inputs import Installation, Requirements, Screw
from .motion import PHASE_NAMES, Axis, MoveProfile
from .schema import SCREW_KINDS
from .sizing import Design, check_requirements
from .supports import SUPPORT_CASES, end_supports
from .speed import DN_LIMIT
# the unit parser and the catalogues live in their own modules; a case file's names for them
from .catalogue import (THREAD_FRICTION, CatalogueEntry, catalogue,  # noqa: F401
                        catalogue_screw, catalogue_screws)
from .quantities import (UNITS, CaseError, case_kind, format_quantity,  # noqa: F401
                         parse_quantity, plain_number)

__all__ = ["CaseError", "UNITS", "parse_quantity", "Selection", "AxisCase", "Case",
           "load_case", "loads_case", "CatalogueEntry", "catalogue", "catalogue_screws",
           "catalogue_screw", "example_cases", "THREAD_FRICTION", "written_tables"]


# --- the schema -------------------------------------------------------------------------------

#: a choice field (or a [selection] list of them) -> its list in leadscrew.schema
_CHOICE_LISTS = {f.name: f.choices for f in schema.FIELDS
                 if f.choices is not None and f.choices != "supports"}


def _choices(name):
    """Allowed values of a named choice field."""
    if name == "units":
        return ("metric", "inch")
    return schema.choices(_CHOICE_LISTS[name])


#: whole-number fields a case file reads as plain numbers (8 or 8.0; 2.5 is refused by the
#: schema): the engine holds them as floats (Motor's defaults), so a case written back from
#: the objects may write 8.0
_COUNTS_AS_NUMBERS = {("motor", "counts_per_rev"), ("motor", "microsteps")}


def _case_kind(f):
    """How a case file writes the schema field ``f``: a key of UNITS (a number with a unit),
    'number', 'int', 'text', 'supports', 'bool', 'choice' or 'external_force'."""
    if f.name == "external_force":
        return "external_force"
    if f.choices == "supports":
        return "supports"
    if f.choices is not None:
        return "choice"
    if f.kind in ("text", "bool"):
        return f.kind
    if f.whole and (f.group, f.name) not in _COUNTS_AS_NUMBERS:
        return "int"
    return case_kind(f.kind) or "number"      # 'small_length' is written as a 'length'


# section -> {field: kind}: the sizing inputs from the one input schema (leadscrew.schema), and
# the catalogue screen's [selection]; 'list:<kind>' is a list of such values
SCHEMA = {group: {f.name: _case_kind(f) for f in schema.fields_of(group)}
          for group in schema.GROUPS}
SCHEMA.update({
    "selection": {"kinds": "list:kind", "supports": "list:supports_pair",
                  "nut_materials": "list:nut_material", "friction": "number",
                  "length": "length", "designations": "list:text", "material": "choice",
                  "dn_limit": "number", "top": "int", "min_margin": "number"},
})
_CLASSES = {"axis": Axis, "profile": MoveProfile, "installation": Installation, "motor": Motor,
            "requirements": Requirements}
REQUIRED = {"axis": ("mass",), "profile": ("stroke", "speed"),
            "installation": ("buckling_length", "speed_span"), "motor": ("rotor_inertia",)}
AXIS_TABLES = ("axis", "profile", "installation", "motor", "requirements", "screw", "selection")
_TOP = ("name", "revision", "date", "units", "quantity", "notes", "axes",
        "defaults") + AXIS_TABLES


@dataclass(frozen=True)
class Selection:
    """What the catalogue screen considers for an axis (:mod:`leadscrew.selection`).

    Parameters
    ----------
    kinds : tuple of str
        Screw kinds to consider ('ball', 'acme', 'trapezoidal')
    supports : tuple of (str, str), optional
        End-support choices as (buckling supports, speed supports) pairs; None: the
        installation's own pair
    nut_materials : tuple of str
        Nut materials tried on Acme and trapezoidal threads
    friction : float
        Thread friction of the Acme and trapezoidal nuts [-]
    length : float, optional
        Screw length [m]; None: the longer of the two installation spans
    designations : tuple of str
        Only catalogue screws whose designation contains one of these (all when empty)
    material : str
        Screw material for the catalogue screws
    dn_limit : float
        DN value of catalogue ball nuts [mm·rpm]
    top : int
        How many candidates the command line lists
    min_margin : float
        The least governing margin a candidate must have to pass [-] (0.1: every check with
        at least 10 % of its limit to spare); one that passes every check by less is
        "below the minimum margin", not a pass
    """

    kinds: tuple = SCREW_KINDS
    supports: tuple = None
    nut_materials: tuple = ("bronze", "resin")
    friction: float = 0.15
    length: float = None
    designations: tuple = ()
    material: str = "steel"
    dn_limit: float = DN_LIMIT
    top: int = 10
    min_margin: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "min_margin", checks.non_negative("min_margin",
                                                                   self.min_margin))
        if isinstance(self.top, bool) or not isinstance(self.top, int) or self.top < 1:
            raise InputError("top", self.top, "must be a whole number >= 1 (how many "
                             "candidates to list)")
        # the bounds of a screw's own friction and DN value (a friction of 1e300 or a DN of
        # 5e-324 is refused here, naming the file, not later by the screen)
        schema.field_of("screw", "friction").check(self.friction, "friction")
        schema.field_of("screw", "dn_limit").check(self.dn_limit, "dn_limit")
        if self.length is not None:
            schema.field_of("screw", "length").check(self.length, "length")


@dataclass(frozen=True)
class AxisCase:
    """One axis of a case: the engine's input objects, ready for :func:`size_axis`."""

    name: str
    axis: Axis
    profile: MoveProfile
    installation: Installation
    motor: Motor = None
    requirements: Requirements = field(default_factory=Requirements)
    screw: Screw = None
    selection: Selection = field(default_factory=Selection)

    @property
    def design(self):
        """The :class:`~leadscrew.sizing.Design` of this axis (its screw may be None)."""
        return Design(self.axis, self.profile, self.screw, self.installation, self.motor,
                      self.requirements)

    def report(self, title=None):
        """The :class:`~leadscrew.sizing.SizingReport` of this axis with its [screw]."""
        if self.screw is None:
            raise CaseError(None, f"{self.name}.screw", None,
                            "must be given to size the axis; run `python -m leadscrew select` "
                            "to choose one from the catalogues")
        return self.design.size(title or self.name)


@dataclass(frozen=True)
class Case:
    """A loaded case file: one axis (``machine`` False) or a machine of named axes."""

    name: str
    axes: dict
    revision: str = ""
    date: object = None
    units: str = "metric"
    quantity: int = 1
    notes: str = ""
    machine: bool = False
    source: str = None
    #: the case-file text it was loaded from (None: built in Python):
    #: :func:`leadscrew.case_writer.dumps_case` writes a changed case into this text, its
    #: comments and [defaults] kept
    text: str = field(default=None, compare=False, repr=False)

    def axis(self, axis_name=None):
        """The :class:`AxisCase` called ``axis_name`` (the only one when None)."""
        if axis_name is None:
            if len(self.axes) == 1:
                return next(iter(self.axes.values()))
            raise CaseError(self.source, "axis", None, "must be named for a machine case: one "
                            "of " + ", ".join(repr(a) for a in self.axes))
        if axis_name not in self.axes:
            raise CaseError(self.source, "axis", axis_name,
                            "must be one of " + ", ".join(repr(a) for a in self.axes))
        return self.axes[axis_name]

    def report(self, axis_name=None):
        """The sizing report of one axis (the only one when ``axis_name`` is None)."""
        ax = self.axis(axis_name)
        title = f"{self.name} - {ax.name}" if self.machine else self.name
        try:
            return ax.report(title)
        except CaseError as e:
            raise CaseError(self.source, e.path, e.value, e.allowed) from None

    def reports(self):
        """``{axis name: SizingReport}`` of every axis that has a screw."""
        return {n: self.report(n) for n, a in self.axes.items() if a.screw is not None}


# --- loading ----------------------------------------------------------------------------------

def _unknown(source, path, key, known):
    close = difflib.get_close_matches(key, list(known), n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return CaseError(source, path, Shown(repr(key)),
                     f"is not a known field; {hint}allowed: " + ", ".join(known))


def _choice(source, path, value, choices):
    if value in choices:
        return value
    close = difflib.get_close_matches(str(value), [str(c) for c in choices], n=1, cutoff=0.5)
    hint = f"did you mean {close[0]!r}? " if close else ""
    raise CaseError(source, path, value,
                    f"{hint}must be one of " + ", ".join(repr(c) for c in choices))


def _supports(source, path, value):
    try:
        return end_supports(value)
    except InputError:
        names = SUPPORT_CASES
        close = difflib.get_close_matches(str(value).lower(), names, n=1, cutoff=0.5)
        hint = f"did you mean {close[0]!r}? " if close else ""
        raise CaseError(source, path, value, f"{hint}must be an end-support case: one of "
                        + ", ".join(repr(c) for c in names)) from None


def _convert(source, path, name, kind, value):
    if kind in UNITS:
        return parse_quantity(value, kind, path, source)
    if kind == "number":
        return plain_number(source, path, value)
    if kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise CaseError(source, path, value, "must be a whole number")
        return value
    if kind == "bool":
        if not isinstance(value, bool):
            raise CaseError(source, path, value, "must be true or false")
        return value
    if kind == "text":
        if not isinstance(value, str):
            raise CaseError(source, path, value, "must be a string")
        return value
    if kind == "supports":
        return _supports(source, path, value)
    if kind == "choice":
        return _choice(source, path, value, _choices(name))
    if kind == "external_force":
        if isinstance(value, dict):
            out = {}
            for phase, f in value.items():
                p = f"{path}.{phase}"
                if phase not in PHASE_NAMES:
                    raise _unknown(source, f"{path}", phase, PHASE_NAMES)
                out[phase] = parse_quantity(f, "force", p, source)
            return out
        return parse_quantity(value, "force", path, source)
    if kind.startswith("list:"):
        inner = kind[5:]
        items = value if isinstance(value, list) else [value]
        out = []
        for i, item in enumerate(items):
            p = f"{path}[{i}]"
            if inner == "supports_pair":
                pair = item if isinstance(item, list) else [item, item]
                if len(pair) != 2:
                    raise CaseError(source, p, item, "must be a support case or a pair "
                                    "[buckling supports, speed supports]")
                out.append((_supports(source, p, pair[0]), _supports(source, p, pair[1])))
            elif inner == "text":
                out.append(_convert(source, p, name, "text", item))
            else:
                out.append(_choice(source, p, item, _choices(inner)))
        return tuple(out)
    raise KeyError(kind)


class _Inherited(dict):
    """An axis' table with the machine's [defaults] filled in; ``origin`` maps each inherited
    field to the table it was written in (``defaults.motor``), for the error messages."""

    def __init__(self, values, origin):
        super().__init__(values)
        self.origin = origin


def _origin(raw, key, path):
    """Where field ``key`` of table ``raw`` (path ``path``) was written."""
    return getattr(raw, "origin", {}).get(key, path)


def _check_defaults(source, defaults):
    """The [defaults] table of a machine case: known tables with known fields."""
    if not isinstance(defaults, dict):
        raise CaseError(source, "defaults", defaults, "must be a table [defaults] of axis "
                        "tables ([defaults.motor] ...)")
    for sec, fields_ in defaults.items():
        if sec not in AXIS_TABLES:
            raise _unknown(source, "defaults", sec, AXIS_TABLES)
        if not isinstance(fields_, dict):
            raise CaseError(source, f"defaults.{sec}", fields_, f"must be a table "
                            f"[defaults.{sec}]")
        for key in fields_:
            if key not in SCHEMA[sec]:
                raise _unknown(source, f"defaults.{sec}", key, SCHEMA[sec])
    return defaults


def _with_defaults(defaults, tables):
    """An axis' tables with the fields of [defaults] it does not set itself."""
    out = dict(tables)
    for sec, shared in defaults.items():
        own = tables.get(sec)
        if own is None:
            own = {}
        elif not isinstance(own, dict):
            continue                       # not a table: _section says so
        inherited = {k: v for k, v in shared.items() if k not in own}
        out[sec] = _Inherited({**inherited, **own}, {k: f"defaults.{sec}" for k in inherited})
    return out


def read_section(source, prefix, name, raw, required=True):
    """Field values of table ``name`` converted to SI, checked against the schema."""
    path = f"{prefix}{name}"
    if raw is None:
        if required and REQUIRED.get(name):
            raise CaseError(source, path, Shown("nothing"), f"is a required table [{path}] "
                            f"(with {', '.join(REQUIRED[name])})")
        return None
    if not isinstance(raw, dict):
        raise CaseError(source, path, raw, f"must be a table [{path}]")
    schema = SCHEMA[name]
    out = {}
    for key, value in raw.items():
        if key not in schema:
            raise _unknown(source, _origin(raw, key, path), key, schema)
        out[key] = _convert(source, f"{_origin(raw, key, path)}.{key}", key, schema[key], value)
    for key in REQUIRED.get(name, ()):
        if key not in out:
            raise CaseError(source, f"{path}.{key}", Shown("nothing"),
                            f"is required in [{path}]")
    return out


def build_section(source, path, cls, values, raw):
    """``cls(**values)``, its InputErrors re-raised with the field path and the value as
    written in the file."""
    try:
        return cls(**values)
    except InputError as e:
        param = str(e.parameter).split()[0].split("[")[0]
        if param in values:
            shown = raw.get(param, e.value)
            raise CaseError(source, f"{_origin(raw, param, path)}.{param}", shown,
                            e.allowed) from None
        raise CaseError(source, path, e.value, f"{e.parameter}: {e.allowed}") from None


def _check_spans(source, prefix, tables, profile, inst, screw, units):
    """:func:`leadscrew.sizing.check_spans` on a loaded axis, the span named by its path and
    shown as written, the need in the case's units."""
    from .sizing import check_spans
    from .units import inch, mm
    size, unit = (inch, "in") if units == "inch" else (mm, "mm")
    try:
        check_spans(profile.stroke, inst.buckling_length, inst.speed_span,
                    None if screw is None else screw.nut_length,
                    show=lambda x: f"{x / size:,.6g} {unit}")
    except InputError as e:
        field_ = e.parameter.split(".", 1)[1]
        raw = tables.get("installation") or {}
        path = f"{_origin(raw, field_, prefix + 'installation')}.{field_}"
        raise CaseError(source, path, raw.get(field_, e.value), e.allowed) from None


def _axis_case(source, prefix, name, tables, units="metric"):
    for key in tables:
        if key not in AXIS_TABLES:
            raise _unknown(source, prefix.rstrip(".") or "(top level)", key, AXIS_TABLES)
    built = {}
    for sec in ("axis", "profile", "installation", "motor", "requirements"):
        raw = tables.get(sec)
        values = read_section(source, prefix, sec, raw, required=sec in ("axis", "profile",
                                                                     "installation"))
        if values is None:
            continue
        built[sec] = build_section(source, prefix + sec, _CLASSES[sec], values, raw)
    inst = built["installation"]
    sel_raw = tables.get("selection")
    sel_values = read_section(source, prefix, "selection", sel_raw, required=False)
    selection = build_section(source, prefix + "selection", Selection, sel_values or {},
                              sel_raw or {})
    screw = None
    if tables.get("screw") is not None:
        screw = _screw(source, prefix + "screw", tables["screw"], inst)
    _check_spans(source, prefix, tables, built["profile"], inst, screw, units)
    try:
        check_requirements(built.get("motor"), built.get("requirements"))
    except InputError as e:
        motor = _origin(tables.get("motor") or {}, "counts_per_rev", prefix + "motor")
        raise CaseError(source, f"{motor}.counts_per_rev", Shown("nothing"),
                        e.allowed) from None
    return AxisCase(name, built["axis"], built["profile"], inst, built.get("motor"),
                    built.get("requirements", Requirements()), screw, selection)


def _screw(source, path, raw, inst):
    values = read_section(source, path[:-len("screw")], "screw", raw, required=False)
    default_length = max(inst.buckling_length, inst.speed_span)
    if "kind" in values:
        values.setdefault("length", default_length)
        missing = [k for k in ("designation", "nominal_diameter", "root_diameter", "lead")
                   if k not in values]
        if missing:
            raise CaseError(source, f"{path}.{missing[0]}", Shown("nothing"),
                            f"is required for a full screw spec (kind = {values['kind']!r}); "
                            "or give only a catalogue designation")
        return _known_grade(source, path, build_section(source, path, Screw, values, raw),
                            values, raw)
    if "designation" not in values:
        raise CaseError(source, f"{path}.designation", Shown("nothing"),
                        "is required: a catalogue designation, or a full spec with kind")
    designation = values.pop("designation")
    length = values.pop("length", default_length)
    try:
        base = catalogue_screw(designation, length, nut_material=values.get("nut_material"))
    except InputError as e:
        # the designation's own error, or one of a value given with it (a length of 0 mm)
        param = "designation" if e.parameter == "designation" else str(e.parameter)
        if param == "length" and "length" in raw:
            raise CaseError(source, f"{_origin(raw, 'length', path)}.length", raw["length"],
                            e.allowed) from None
        raise CaseError(source, f"{_origin(raw, 'designation', path)}.designation", designation,
                        e.allowed) from None
    try:
        screw = replace(base, **values)
    except InputError as e:
        param = str(e.parameter).split()[0]
        raise CaseError(source, f"{_origin(raw, param, path)}.{param}", raw.get(param, e.value),
                        e.allowed) from None
    return _known_grade(source, path, screw, values, raw)


def _known_grade(source, path, screw, values, raw):
    """``screw``, if its accuracy class is one the tables hold (else the error, naming the
    field on loading rather than in the report)."""
    if screw.accuracy_grade is not None:
        from .accuracy import accuracy_classes, lead_deviation, standard_name
        try:
            lead_deviation(0.1, screw.accuracy_grade, screw.accuracy_standard)
        except InputError as e:
            std = standard_name(screw.accuracy_standard)
            known = {k[0].lower() for k in accuracy_classes()}
            param = "accuracy_standard" if "accuracy_standard" in values and std is not None \
                and std.lower() not in known else "accuracy_grade"
            raise CaseError(source, f"{_origin(raw, param, path)}.{param}",
                            raw.get(param, e.value), e.allowed) from None
    return screw


def _no_control_characters(source, raw, path=""):
    """Refuse a control character in any text of the document, naming its field."""
    items = raw.items() if isinstance(raw, dict) else enumerate(raw)
    for key, value in items:
        where = f"{path}.{key}" if path and isinstance(raw, dict) else \
            f"{path}[{key}]" if path else str(key)
        if isinstance(value, str):
            try:
                schema.check_text(where, value)
            except InputError as e:
                raise CaseError(source, where, value, e.allowed) from None
        elif isinstance(value, (dict, list)):
            _no_control_characters(source, value, where)


#: the most machines one case orders (a larger quantity is a typing error, and 10**400
#: overflows the workbook's arithmetic)
MAX_QUANTITY = 1_000_000


def loads_case(text, source="<string>"):
    """A :class:`Case` from TOML text (see :func:`load_case`)."""
    try:
        raw = tomllib.loads(text)
        _no_control_characters(source, raw)
    except tomllib.TOMLDecodeError as e:
        raise CaseError(source, "TOML", Shown("a syntax error"), f"{e}") from None
    except RecursionError:           # thousands of nested arrays: tomllib recurses per level
        raise CaseError(source, "TOML", Shown("arrays or tables nested too deep"),
                        "must nest a few levels, as a case file does (a section, a table "
                        "of phases, a list)") from None
    for key in raw:
        if key not in _TOP:
            raise _unknown(source, "(top level)", key, _TOP)
    name = raw.get("name")
    if not isinstance(name, str) or not name.strip():
        raise CaseError(source, "name", name if name is not None else Shown("nothing"),
                        "is required: the case's name as a string")
    units = _choice(source, "units", raw.get("units", "metric"), ("metric", "inch"))
    quantity = raw.get("quantity", 1)
    if isinstance(quantity, bool) or not isinstance(quantity, int) or not \
            1 <= quantity <= MAX_QUANTITY:
        raise CaseError(source, "quantity", quantity, f"must be a whole number >= 1 and <= "
                        f"{MAX_QUANTITY:,}")
    for key in ("revision", "notes"):
        if key in raw and not isinstance(raw[key], (str, int)):
            raise CaseError(source, key, raw[key], "must be a string")
    date = raw.get("date")
    if date is not None and not isinstance(date, (str, datetime.date)):
        raise CaseError(source, "date", date, "must be a date (2026-01-15) or a string")
    if "axes" in raw:
        stray = [k for k in raw if k in AXIS_TABLES]
        if stray:
            raise CaseError(source, stray[0], Shown(f"[{stray[0]}]"), "must sit inside each "
                            "axis of a machine case: [axes.<name>." + stray[0] + "]")
        if not isinstance(raw["axes"], dict) or not raw["axes"]:
            raise CaseError(source, "axes", raw["axes"], "must hold one table per axis, "
                            "[axes.X], [axes.Y] ...")
        defaults = _check_defaults(source, raw.get("defaults", {}))
        axes = {}
        folded = {}
        for ax, tables in raw["axes"].items():
            other = folded.setdefault(str(ax).casefold(), ax)
            if other != ax:
                # spreadsheets ignore case in sheet and cell names: 'x' and 'X' would clash
                raise CaseError(source, f"axes.{ax}", Shown(f"[axes.{ax}]"),
                                f"differs from axis [axes.{other}] only in upper and lower "
                                "case: axis names must differ in more than case (the "
                                "workbook's sheet and cell names ignore case)")
            if not isinstance(tables, dict):
                raise CaseError(source, f"axes.{ax}", tables, "must be a table of an axis")
            axes[ax] = _axis_case(source, f"axes.{ax}.", ax, _with_defaults(defaults, tables),
                                  units)
        machine = True
    else:
        if "defaults" in raw:
            raise CaseError(source, "defaults", Shown("[defaults]"), "is for a machine case "
                            "(with [axes.X] ...): a single-axis case writes its tables directly")
        tables = {k: v for k, v in raw.items() if k in AXIS_TABLES}
        axes = {"main": _axis_case(source, "", "main", tables, units)}
        machine = False
    return Case(name=name, axes=axes, revision=str(raw.get("revision", "")), date=date,
                units=units, quantity=quantity, notes=str(raw.get("notes", "")),
                machine=machine, source=source, text=text)


def written_tables(case):
    """``{axis name: {table: {field: value as written}}}``: the tables of each axis as the case
    file ``case.text`` writes them (a machine's axes with its [defaults] filled in, as
    :func:`loads_case` reads them), so that a value can be shown back as it was written
    ('100 um', not the '0.09999999999999999 mm' its SI value gives); ``{}`` for a case built
    in Python.

    >>> case = loads_case('name = "Z"\\n[axis]\\nmass = "80 kg"\\n[profile]\\nstroke = "1 m"\\n'
    ...                   'speed = "0.5 m/s"\\nramp_time = "100 ms"\\n[installation]\\n'
    ...                   'buckling_length = "1.1 m"\\nspeed_span = "1.2 m"\\n')
    >>> written_tables(case)["main"]["profile"]
    {'stroke': '1 m', 'speed': '0.5 m/s', 'ramp_time': '100 ms'}
    """
    if case.text is None:
        return {}
    try:
        raw = tomllib.loads(case.text)
    except tomllib.TOMLDecodeError:
        return {}
    if "axes" not in raw:
        return {"main": {k: v for k, v in raw.items()
                         if k in AXIS_TABLES and isinstance(v, dict)}}
    defaults = raw.get("defaults", {})
    if not isinstance(defaults, dict) or not isinstance(raw["axes"], dict):
        return {}
    return {name: _with_defaults(defaults, tables) for name, tables in raw["axes"].items()
            if isinstance(tables, dict)}


#: the largest case file read [bytes]: a real case is a few kB
MAX_CASE_BYTES = 1_000_000


def load_case(path):
    """Load and validate a case file.

    Parameters
    ----------
    path : str or Path
        A ``.toml`` case file

    Returns
    -------
    Case

    Raises
    ------
    CaseError
        Naming the file, the field path, the value and what is allowed.
    """
    p = Path(path)
    try:
        if not p.is_file():          # a folder, a FIFO (would hang), /dev/zero (never ends)
            what = "a missing file" if not p.exists() else "not a regular file"
            raise CaseError(str(p), "file", Shown(what), "must be an existing case file "
                            "(.toml)")
        if p.stat().st_size > MAX_CASE_BYTES:
            raise CaseError(str(p), "file", Shown(f"{p.stat().st_size:,} bytes"),
                            f"must be a case file of at most {MAX_CASE_BYTES:,} bytes")
        text = p.read_text(encoding="utf-8")
    except (UnicodeDecodeError, PermissionError, OSError) as e:
        raise CaseError(str(p), "file", Shown(type(e).__name__), "must be a readable UTF-8 "
                        "TOML case file") from None
    return loads_case(text, source=p.name)


def example_cases():
    """Paths of the example case files in ``data/cases``."""
    return tuple(sorted((data_dir() / "cases").glob("*.toml")))
