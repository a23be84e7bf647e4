"""Quantities as a case file writes them: ``"number unit"`` text, parsed to SI and written back.

:data:`UNITS` lists, per unit kind, the units a case file may use and the size of each in SI
(read from the one table of unit kinds, :data:`leadscrew.units.KINDS`);
:func:`parse_quantity` reads ``"1000 mm"`` as 1.0 (a length), refusing a unit of another kind
with a message that names the field; :func:`format_quantity` writes an SI value back in the
display units of a case (or in SI where those would not round-trip exactly).

    >>> parse_quantity("1000 mm", "length")
    1.0
    >>> format_quantity(0.04, "length", "metric")
    '40 mm'
"""

import difflib
import math
import re

from . import checks, units as U
from .errors import InputError, Shown, show_value

__all__ = ["CaseError", "UNITS", "DUMP_UNITS", "SI_UNITS", "NUMBER", "parse_quantity",
           "plain_number", "format_quantity", "case_kind"]


class CaseError(InputError):
    """An error in a case file: names the file, the field path, the value and what is allowed."""

    def __init__(self, source, path, value, allowed):
        self.source = source
        self.path = path
        where = f"{source}: {path}" if source else path
        super().__init__(where, value if isinstance(value, Shown) else _shown(value), allowed)


def _shown(value):
    return Shown(show_value(value))


def _case_kinds():
    """``{case kind: UnitKind}``: the row of :data:`leadscrew.units.KINDS` that holds each case
    kind's units, in the table's order."""
    return {k.case: k for k in U.KINDS.values() if k.spellings is not None}


_CASE_KINDS = _case_kinds()

#: kind -> {unit text: size of one unit in SI}, from :data:`leadscrew.units.KINDS`. Angles are
#: in degrees (Axis.incline is degrees), 'hours' in hours.
UNITS = {case: dict(k.spellings) for case, k in _CASE_KINDS.items()}

#: the unit each kind is written in by :func:`dump_case`, per display system
DUMP_UNITS = {system: {case: k.written[i] for case, k in _CASE_KINDS.items()}
              for i, system in enumerate(("metric", "inch"))}
#: the unit each kind is written in where the display unit would not round-trip: its first
#: unit of size 1
SI_UNITS = {case: next(u for u, size in k.spellings.items() if size == 1.0)
            for case, k in _CASE_KINDS.items()}


def case_kind(kind):
    """The case files' kind (a key of :data:`UNITS`) of the unit kind ``kind`` of
    :data:`leadscrew.units.KINDS`, or None where a case file writes it as a plain number.

    >>> case_kind("small_length"), case_kind("speed"), case_kind("ratio")
    ('length', 'angular_speed', None)
    """
    row = U.KINDS.get(kind) if isinstance(kind, str) else None
    return None if row is None else row.case


def _words(kind):
    """The case kind ``kind`` in words, for the messages ('rotational speed')."""
    return _CASE_KINDS[kind].words


NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def _normalise_unit(text):
    t = text.strip()
    for a, b in (("·", "*"), ("⋅", "*"), ("×", "*"), ("²", "^2"), ("³", "^3"), ("**", "^"),
                 ("µ", "u"), ("μ", "u"), ("°", "deg"), ("degrees", "deg"), ("in.", "in")):
        t = t.replace(a, b)
    t = re.sub(r"\s*([*/^])\s*", r"\1", t)
    t = re.sub(r"(?<=[A-Za-z])\s+(?=[A-Za-z])", "*", t)     # "N m" -> "N*m"
    if t in ("degdegF", "degF", "Fdeg"):
        t = "degF"
    if t in ("degC", "Cdeg"):
        t = "degC"
    return t


def _kinds_of(unit):
    """The case kinds (but 'hours') whose units include ``unit``, a kind that writes it back
    first ('lb' is a mass before it is a force)."""
    kinds = [k for k, table_ in UNITS.items() if unit in table_ and k != "hours"]
    return sorted(kinds, key=lambda k: unit not in _CASE_KINDS[k].written)


def parse_quantity(text, kind, name="value", source=None):
    """The SI value of ``text`` (``"number unit"``), which must be a quantity of ``kind``.

    Parameters
    ----------
    text : str or number
        ``"1000 mm"``, ``"1.27 N*m"``, ``"3000 rpm"`` ...; a plain number only where the kind is
        'hours' or 'angle' (degrees)
    kind : str
        A key of :data:`UNITS`
    name : str
        Field path for the error message
    source : str, optional
        File name for the error message

    Returns
    -------
    float
        Value in SI units (degrees for 'angle', hours for 'hours')
    """
    allowed = ", ".join(checks.lookup("kind", kind, UNITS))
    what = _words(kind)
    if isinstance(text, bool):
        raise CaseError(source, name, text, f"must be a {what}: a string like \"12 "
                        f"{next(iter(UNITS[kind]))}\" with a unit in {allowed}")
    if isinstance(text, (int, float)):
        if kind in ("hours", "angle"):
            return plain_number(source, name, text)
        raise CaseError(source, name, text, f"needs a unit: write it as a string "
                        f"\"{text} {next(iter(UNITS[kind]))}\"; {what} units: {allowed}")
    if not isinstance(text, str):
        raise CaseError(source, name, text, f"must be a {what} string \"number unit\" "
                        f"(units: {allowed})")
    m = NUMBER.match(text)
    if not m:
        raise CaseError(source, name, text, f"must be \"number unit\", a {what} in {allowed}")
    number, unit = float(m.group(1)), _normalise_unit(m.group(2))
    if not unit:
        if kind in ("hours", "angle"):
            return number
        raise CaseError(source, name, text, f"needs a unit; {what} units: {allowed}")
    table_ = UNITS[kind]
    if unit not in table_:
        others = _kinds_of(unit)
        if others:
            hint = f"is a {_words(others[0])}, but "
        else:
            close = difflib.get_close_matches(unit, list(table_), n=1)
            hint = f"has an unknown unit {unit!r}" + (f" (did you mean {close[0]!r}?)"
                                                      if close else "") + "; "
        raise CaseError(source, name, text, f"{hint}must be a {what} in one of {allowed}")
    if not math.isfinite(number):
        raise CaseError(source, name, text, "must be a finite number")
    return number * table_[unit]


def format_quantity(value, kind, system):
    """``"number unit"`` text of an SI value, in the display unit of ``system`` when that
    round-trips exactly, else in SI."""
    checks.lookup("kind", kind, UNITS)
    value = checks.scalar("value", value)
    if kind == "hours":
        return float(value) if not float(value).is_integer() else int(value)
    unit = checks.lookup("kind", kind, checks.lookup("system", system, DUMP_UNITS))
    size = UNITS[kind][unit]
    shown = value / size
    for digits in range(1, 18):
        text = f"{shown:.{digits}g}"
        if float(text) * size == value:
            return f"{_tidy(repr(float(text)))} {unit}"
    si = SI_UNITS[kind]
    return f"{_tidy(repr(float(value / UNITS[kind][si])))} {si}"


def _tidy(text):
    return text[:-2] if text.endswith(".0") else text


def plain_number(source, path, value):
    """A plain number field (no unit; "5 %" is 0.05): finite, else a :class:`CaseError`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        if isinstance(value, str):
            m = NUMBER.match(value)
            if m and m.group(2).strip() == "%":
                return float(m.group(1)) / 100
        raise CaseError(source, path, value, "must be a plain number (no unit)")
    try:
        x = float(value)
    except OverflowError:                   # a whole number such as 10**400
        raise CaseError(source, path, Shown("a whole number too large for a float"),
                        "must be a finite number") from None
    if not math.isfinite(x):
        raise CaseError(source, path, value, "must be a finite number")
    return x


