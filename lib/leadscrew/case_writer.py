"""Writing case files: :func:`dumps_case` gives the TOML text of a
:class:`~leadscrew.cases.Case` (a loaded case keeps its file: the fields that changed are
edited in place, comments and ``[defaults]`` kept), :func:`dump_case` writes it to a file, and
:func:`section_dict` / :func:`case_to_dict` give a case's tables as plain values (what the
workbook and the review report store). Reading is :mod:`leadscrew.cases`; both follow the
one input schema (:mod:`leadscrew.schema`).
"""

import dataclasses
import datetime
import math
import re
from dataclasses import fields
from pathlib import Path

from .cases import AXIS_TABLES, REQUIRED, SCHEMA, loads_case, written_tables
from .errors import InputError
from .files import write_into_place
from .quantities import UNITS, format_quantity, parse_quantity, plain_number

__all__ = ["section_dict", "case_to_dict", "dumps_case", "dump_case", "ALWAYS_WRITTEN"]


def _defaults(cls):
    out = {}
    for f in fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out


#: Fields :func:`dump_case` writes even at their default value: how the screw is held decides
#: buckling and whirl, so a reader of the file should not have to know the defaults.
ALWAYS_WRITTEN = {"installation": ("buckling_supports", "speed_supports", "convention", "form")}


def section_dict(obj, name, system, keep_all=False, written=None):
    """The table ``name`` of a case file for ``obj``, its quantities in ``system``'s units
    (what differs from the defaults, or every field with ``keep_all``). ``written``: the
    table as the case file wrote it (:func:`~leadscrew.cases.written_tables`); a value that
    reads back as exactly the field's is given as written ('100 um' stays '100 um')."""
    schema = SCHEMA[name]
    defaults = _defaults(type(obj))
    shown = REQUIRED.get(name, ()) + ALWAYS_WRITTEN.get(name, ())
    out = {}
    for f in fields(obj):
        value = getattr(obj, f.name)
        if f.name not in schema or value is None:
            continue
        if not keep_all and f.name in defaults and defaults[f.name] == value \
                and f.name not in shown:
            continue
        kind = schema[f.name]
        out[f.name] = _as_written(written, f.name, value, kind, system)
    return out


def _reads_as(text, kind, value):
    """Whether the case-file value ``text`` of a field of ``kind`` reads as exactly ``value``
    (a per-phase external force phase by phase)."""
    if kind == "external_force":
        if isinstance(text, dict) or isinstance(value, dict):
            return isinstance(text, dict) and isinstance(value, dict) and \
                text.keys() == value.keys() and \
                all(_reads_as(text[k], "force", value[k]) for k in text)
        kind = "force"
    try:
        read = parse_quantity(text, kind) if kind in UNITS else plain_number(None, "", text)
    except InputError:
        return False
    return not isinstance(value, bool) and isinstance(value, (int, float)) and read == value


def _as_written(written, key, value, kind, system):
    """The value of field ``key`` for the case file: as ``written`` (the field's table as the
    file wrote it) has it where that reads back as exactly ``value``, else in ``system``'s
    units. Only quantities and plain numbers: the other fields are written as they are."""
    if written and key in written and (kind in UNITS or kind in ("external_force", "number")) \
            and _reads_as(written[key], kind, value):
        text = written[key]
        return dict(text) if isinstance(text, dict) else text
    return _dump_value(value, kind, system)


def _dump_value(value, kind, system):
    if kind in UNITS:
        return format_quantity(value, kind, system)
    if kind == "external_force":
        if isinstance(value, dict):
            return {k: format_quantity(v, "force", system) for k, v in value.items()}
        return format_quantity(value, "force", system)
    if kind == "number" and float(value).is_integer() and abs(value) < 1e15:
        return int(value)
    if kind.startswith("list:"):
        if kind == "list:supports_pair":
            return [list(p) if p[0] != p[1] else p[0] for p in value]
        return list(value)
    return value


def case_to_dict(case):
    """The case as a plain dict of TOML values (strings "number unit" in the case's display
    units, exact on reloading), the inverse of :func:`loads_case`. A value the case file wrote
    (``case.text``) and that is unchanged is given as the file writes it: "100 um" stays
    "100 um", not the "0.09999999999999999 mm" of its SI value in millimetres.

    >>> from dataclasses import replace
    >>> case = loads_case('name = "Z"\\nunits = "metric"\\n[axis]\\nmass = "80 kg"\\n[profile]\\n'
    ...                   'stroke = "1 m"\\nspeed = "0.5 m/s"\\nramp_time = "0.1 s"\\n'
    ...                   '[installation]\\nbuckling_length = "1.1 m"\\nspeed_span = "1.2 m"\\n'
    ...                   '[requirements]\\naccuracy = "100 um"\\n')
    >>> case_to_dict(case)["requirements"]["accuracy"]
    '100 um'
    >>> case_to_dict(replace(case, text=None))["requirements"]["accuracy"]
    '0.09999999999999999 mm'
    """
    out = {"name": case.name}
    if case.revision:
        out["revision"] = case.revision
    if case.date is not None:
        out["date"] = case.date
    out["units"] = case.units
    if case.quantity != 1:
        out["quantity"] = case.quantity
    if case.notes:
        out["notes"] = case.notes

    tables = written_tables(case)

    def axis_dict(name, ax):
        d = {}
        written = tables.get(name, {})
        for sec in ("axis", "profile", "installation", "motor", "requirements"):
            obj = getattr(ax, sec)
            if obj is None:
                continue
            d[sec] = section_dict(obj, sec, case.units, written=written.get(sec))
        if ax.screw is not None:
            d["screw"] = section_dict(ax.screw, "screw", case.units, written=written.get("screw"))
            d["screw"]["kind"] = ax.screw.kind
            d["screw"]["designation"] = ax.screw.designation
            for req in ("nominal_diameter", "root_diameter", "lead", "length"):
                d["screw"][req] = _as_written(written.get("screw"), req, getattr(ax.screw, req),
                                              "length", case.units)
        sel = section_dict(ax.selection, "selection", case.units, written=written.get("selection"))
        if sel:
            d["selection"] = sel
        return d

    if case.machine:
        out["axes"] = {n: axis_dict(n, a) for n, a in case.axes.items()}
    else:
        ax = case.axis()                       # the only one
        out.update(axis_dict(next(iter(case.axes)), ax))
    return out


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, (datetime.date, datetime.datetime)):
        return v.isoformat()
    if isinstance(v, str):
        esc = v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
        return f'"{esc}"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {v!r} to TOML")


def _toml_key(k):
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _toml_value(k)


def dumps_case(case):
    """TOML text of a case (see :func:`case_to_dict`).

    A case loaded from a file (``case.text``), changed or not, is written into that file's
    text: each field whose value changed is rewritten on its own line (its comment kept), a
    new one added to its axis' table, and every comment, blank line and ``[defaults]`` value
    stays as it was. The edited text is used only when it loads back to exactly this case;
    otherwise (a change the text cannot take, such as clearing an inherited value) the case is
    written afresh.

    >>> from dataclasses import replace
    >>> case = loads_case('name = "Z"\\n[axis]\\nmass = "80 kg"   # with the gripper\\n'
    ...                   '[profile]\\nstroke = "1 m"\\nspeed = "0.5 m/s"\\nacceleration = "2 m/s^2"\\n'
    ...                   '[installation]\\nbuckling_length = "1.1 m"\\nspeed_span = "1.2 m"\\n')
    >>> ax = case.axis()
    >>> heavier = replace(case, axes={"main": replace(ax, axis=replace(ax.axis, mass=90.0))})
    >>> print(dumps_case(heavier).splitlines()[2])
    mass = "90 kg"   # with the gripper
    """
    if case.text is not None:
        try:
            edited = _edited_text(case)
            same = edited is not None and _same_case(loads_case(edited), case)
        except (InputError, ValueError, TypeError, KeyError):
            same = False
        if same:
            return edited
    d = case_to_dict(case)
    lines = []
    for k, v in d.items():
        if k in AXIS_TABLES or k == "axes":
            continue
        lines.append(f"{k} = {_toml_value(v)}")

    def tables(prefix, axis_tables):
        for sec in AXIS_TABLES:
            if sec not in axis_tables:
                continue
            lines.append("")
            lines.append(f"[{prefix}{sec}]")
            for k, v in axis_tables[sec].items():
                lines.append(f"{k} = {_toml_value(v)}")

    if "axes" in d:
        for name, axis_tables in d["axes"].items():
            tables(f"axes.{_toml_key(name)}.", axis_tables)
    else:
        tables("", d)
    return "\n".join(lines) + "\n"


_DELETE = object()          # a field to take out of its table
_DEFAULT = object()         # a field back at its default: its line goes, else it is written


def _close(a, b):
    """Equal values of a case field: numbers to 1e-9 relative (a value read back from a
    workbook's display units differs from the file's in its last digits), the rest exactly."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k]) for k in a)
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) \
            and not isinstance(a, bool) and not isinstance(b, bool):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-300)
    return a == b


def _same_case(a, b):
    """Two cases with the same fields (numbers to 1e-9): what :func:`dumps_case` checks an
    edited text against before it writes it."""
    if any(getattr(a, k) != getattr(b, k) for k in ("name", "revision", "date", "units",
                                                     "quantity", "notes", "machine")):
        return False
    if set(a.axes) != set(b.axes):
        return False
    for name, ax in a.axes.items():
        for sec in AXIS_TABLES:
            x, y = getattr(ax, sec), getattr(b.axes[name], sec)
            if (x is None) != (y is None):
                return False
            if x is not None and not all(_close(getattr(x, f.name), getattr(y, f.name))
                                         for f in fields(x)):
                return False
    return True


def _header_path(line):
    """The table path of a header line ``[axes."X 1".motor]`` as a tuple, None for a line that
    is no table header ('[[...]]' arrays of tables are not used by case files)."""
    text = line.split("#", 1)[0].strip() if '"' not in line else line.strip()
    if not (text.startswith("[") and not text.startswith("[[")):
        return None
    inner = text[1:text.rindex("]")] if "]" in text else None
    if inner is None:
        return None
    parts, cur, quoted = [], "", False
    for ch in inner:
        if ch == '"':
            quoted = not quoted
        elif ch == "." and not quoted:
            parts.append(cur.strip())
            cur = ""
            continue
        else:
            cur += ch
    parts.append(cur.strip())
    return tuple(parts)


def _comment_of(value_text):
    """The trailing '# ...' of a key line's value part (outside quotes), with its spacing."""
    quoted = False
    for i, ch in enumerate(value_text):
        if ch == '"' and (i == 0 or value_text[i - 1] != "\\"):
            quoted = not quoted
        elif ch == "#" and not quoted:
            j = i
            while j > 0 and value_text[j - 1] in " \t":
                j -= 1
            return value_text[j:]
    return ""


_KEY_LINE = re.compile(r'^(\s*)([A-Za-z0-9_-]+|"[^"]*")\s*=(.*)$')


def _edited_text(case):
    """``case.text`` with the fields that differ from the case it was loaded from rewritten,
    or None when the text's layout cannot take the change."""
    orig = loads_case(case.text, source=case.source or "<case>")
    if set(orig.axes) != set(case.axes) or orig.machine != case.machine:
        return None
    changes = []                                 # (table path, key, value or _DELETE)
    for key in ("name", "revision", "date", "units", "quantity", "notes"):
        if getattr(orig, key) != getattr(case, key):
            changes.append(((), key, getattr(case, key)))
    for name, ax in case.axes.items():
        old = orig.axes[name]
        prefix = ("axes", name) if case.machine else ()
        for sec in AXIS_TABLES:
            new_obj, old_obj = getattr(ax, sec), getattr(old, sec)
            if new_obj is None and old_obj is None:
                continue
            if new_obj is None or old_obj is None:
                return None
            new_d = section_dict(new_obj, sec, case.units, keep_all=True)
            old_d = section_dict(old_obj, sec, case.units, keep_all=True)
            defaults = _defaults(type(new_obj))
            shown = REQUIRED.get(sec, ()) + ALWAYS_WRITTEN.get(sec, ())
            for key in list(new_d) + [k for k in old_d if k not in new_d]:
                value = getattr(new_obj, key)
                if not _close(value, getattr(old_obj, key)):
                    at_default = key in defaults and key not in shown and \
                        _close(value, defaults[key])
                    changes.append((prefix + (sec,), key, (_DEFAULT, new_d[key]) if at_default
                                    else new_d.get(key, _DELETE)))
    lines = case.text.split("\n")
    table, where, last, headers = (), {}, {(): None}, {}
    for i, line in enumerate(lines):
        path = _header_path(line) if line.lstrip().startswith("[") else None
        if path is not None:
            table = path
            headers[table] = i
            last[table] = i
            continue
        m = _KEY_LINE.match(line)
        if m:
            where[(table, m.group(2).strip('"'))] = i
            last[table] = i
    first_header = min(headers.values(), default=len(lines))
    inserts = {}                                 # line index -> lines to add after it
    appended = []
    for path, key, value in changes:
        if isinstance(value, tuple) and value and value[0] is _DEFAULT:
            value = _DELETE if (path, key) in where else value[1]
        if (path, key) in where:
            i = where[(path, key)]
            if value is _DELETE:
                lines[i] = None
                continue
            m = _KEY_LINE.match(lines[i])
            lines[i] = (f"{m.group(1)}{m.group(2)} = {_toml_value(value)}"
                        f"{_comment_of(m.group(3))}")
        elif value is _DELETE:
            return None                          # inherited ([defaults]): cannot take it out
        elif path == ():
            inserts.setdefault(first_header - 1, []).append(f"{key} = {_toml_value(value)}")
        elif path in last and last[path] is not None:
            inserts.setdefault(last[path], []).append(f"{_toml_key(key)} = {_toml_value(value)}")
        else:
            header = "[" + ".".join(_toml_key(p) for p in path) + "]"
            if header not in appended:
                appended += ["", header]
            appended.insert(appended.index(header) + 1, f"{_toml_key(key)} = {_toml_value(value)}")
    out = []
    if -1 in inserts:
        out += inserts[-1]
    for i, line in enumerate(lines):
        if line is not None:
            out.append(line)
        out += inserts.get(i, [])
    while out and out[-1] == "":
        out.pop()
    return "\n".join(out + appended) + "\n"


def dump_case(case, path, overwrite=True):
    """Write ``case`` to ``path`` as a TOML case file that :func:`load_case` reads back equal.

    A case loaded from a file is written into that file's text, its comments and
    ``[defaults]`` kept (:func:`dumps_case`); a case built in Python is written afresh, a
    machine in the expanded form (every axis with all its fields, no ``[defaults]``).

    The text goes to a temporary file in the same folder, renamed into place once it is
    whole: a full disk or a failed write leaves no partial case file (and an existing one as
    it was; one left by a killed writer is removed on the next write). ``overwrite=False`` creates the file only if the name is free (of two writers,
    one gets it and the other gets :class:`FileExistsError`)."""
    target = Path(path)
    text = dumps_case(case)
    write_into_place(target, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"),
                     ".toml", overwrite)
    return target
