"""Reading an edited workbook back: :func:`read_inputs` into engine objects and
:func:`read_case` into a :class:`leadscrew.cases.Case`, each input checked as the case
loader checks it and a bad one named by its cell."""

import dataclasses
import datetime
import json
import math
import os
import re
import zipfile

from openpyxl import load_workbook

from ..drive import Motor
from ..errors import InputError, Shown
from ..inputs import Installation, Requirements, Screw
from ..motion import PHASE_NAMES, Axis, MoveProfile
from ..schema import field_of as schema_field
from ..sizing import Design
from ..units import SI, deg, unit_system
from .inputs import GROUP_PREFIX, INPUTS, snap

__all__ = ["read_inputs", "read_case", "MAX_WORKBOOK_BYTES"]


def read_inputs(path):
    """The inputs of an (edited) workbook: ``{axis name: (axis, profile, screw, installation,
    motor, requirements)}`` in SI, ready for :func:`leadscrew.sizing.size_axis`.

    Values are read from the yellow cells and converted from the unit system chosen on each
    Inputs sheet; invalid values raise :class:`~leadscrew.errors.InputError`.
    """
    wb = _open(path)
    return {title: objs for title, _, _, objs in _read_axes(wb)}


#: the largest workbook read back [bytes]: an exported one is about 50-150 kB per axis
MAX_WORKBOOK_BYTES = 5_000_000

#: the most its parts may hold unpacked [bytes]: an exported workbook unpacks to about 0.5 MB
#: per axis, and a small file that unpacks to gigabytes (a "zip bomb") is refused unread
MAX_UNPACKED_BYTES = 60_000_000


def _open(path):
    if not os.path.isfile(path):
        raise InputError("path", str(path), "must be an existing workbook file")
    size = os.path.getsize(path)
    if size > MAX_WORKBOOK_BYTES:
        raise InputError("path", str(path), f"is {size:,} bytes; a sizing workbook is at "
                         f"most {MAX_WORKBOOK_BYTES:,} bytes")
    try:
        with zipfile.ZipFile(path) as z:
            unpacked = sum(info.file_size for info in z.infolist())
    except (zipfile.BadZipFile, OSError, ValueError) as e:
        raise InputError("path", str(path), f"must be an .xlsx workbook ({type(e).__name__})") \
            from None
    if unpacked > MAX_UNPACKED_BYTES:
        raise InputError("path", str(path), f"unpacks to {unpacked:,} bytes; a sizing workbook "
                         f"unpacks to at most {MAX_UNPACKED_BYTES:,} bytes")
    try:
        wb = load_workbook(path, read_only=False, data_only=False)
    except Exception as e:      # not a zip, not an xlsx: openpyxl's own exceptions vary
        raise InputError("path", str(path), f"must be an .xlsx workbook ({type(e).__name__})") \
            from None
    if "Tables" not in wb.sheetnames or "axes_list" not in wb.defined_names:
        raise InputError("path", str(path), "is not a leadscrew sizing workbook (no axes list)")
    return wb


_CLASSES = {"axis": Axis, "profile": MoveProfile, "screw": Screw, "installation": Installation,
            "motor": Motor, "requirements": Requirements}


def _clean_si(si, group, field, system):
    """The SI value of a display value read back as the case loader would make it from the
    case file's text: the number in the case file's unit to 15 digits (20 µm is '0.02 mm',
    3000 rpm stays '3000 rpm', not 2999.999999999997), and a field's default exactly when
    the workbook shows the default (a default is not written out as a changed value)."""
    from ..cases import SCHEMA
    from ..quantities import DUMP_UNITS as _DUMP_UNITS, UNITS
    kind = SCHEMA.get(group, {}).get(field)
    unit = _DUMP_UNITS.get(system, {}).get(kind) if isinstance(kind, str) else None
    if unit is not None and unit in UNITS.get(kind, {}):
        size = UNITS[kind][unit]
        si = snap(si / size) * size
    cls = _CLASSES.get(group)
    default = next((f.default for f in dataclasses.fields(cls) if f.name == field), None) \
        if cls is not None else None
    if (isinstance(default, float) and not isinstance(default, bool)
            and math.isclose(si, default, rel_tol=1e-13, abs_tol=0.0)):
        return default
    return si


def _sheet(wb, title, why):
    """Worksheet ``title`` of ``wb``, or an :class:`InputError` naming it (a workbook whose
    sheet was deleted or renamed cannot be read back)."""
    if title not in wb.sheetnames:
        raise InputError("sheet", title, f"is missing from the workbook ({why}); keep the "
                         "sheets the export wrote, or export the case again", unit="")
    return wb[title]


def _axis_prefixes(wb):
    """The sheet prefix of each axis of the axes list ('' for a one-axis book)."""
    (sheet, ref), = wb.defined_names["axes_list"].destinations
    rows = _sheet(wb, sheet, "it holds the list of axes")[ref.replace("$", "")]
    rows = rows if isinstance(rows, tuple) else ((rows,),)
    return [r[1].value or "" if len(r) > 1 else "" for r in rows]


def _read_axes(wb):
    """``[(title, units name, selection text, objs)]`` of every axis of an open workbook."""
    dn = wb.defined_names["axes_list"]
    (sheet, ref), = dn.destinations
    tables = _sheet(wb, sheet, "it holds the list of axes")
    rows = list(tables[ref.replace("$", "")])
    axes = [(r[0].value, r[1].value or "", tables.cell(r[0].row, 3).value) for r in rows]
    kinds = {(g, f): kind for g, f, kind, *_ in INPUTS}
    out = []
    for title, prefix, selection in axes:
        ws = _sheet(wb, f"{prefix} Inputs" if prefix else "Inputs", "it holds the inputs")
        us = unit_system(ws["C3"].value)
        written = str(ws["D3"].value or "")
        if written.startswith("fixed at export") and f" in {us.name} units" not in written:
            raise InputError(f"{ws.title}!C3 (units)", us.name, "must stay the unit system the "
                             "workbook was written in: the numbers are in those units; export "
                             "the case again in the other system instead")
        groups = {g: {} for g in GROUP_PREFIX}
        ext = {}
        seen = {}
        cells = {}
        blank = {}                      # every input's cell, for a required one left blank
        for row in ws.iter_rows(min_row=6, max_col=7):
            key = row[6].value
            if not key or "." not in str(key):
                continue
            group, field = str(key).split(".", 1)
            where = f"{ws.title}!C{row[2].row} ({key})"
            if (group, field) in seen:
                raise InputError(where, key, f"is the key of row {seen[(group, field)]} too: "
                                 "each input has one row")
            seen[(group, field)] = row[2].row
            if (group, field) not in kinds:
                raise InputError(f"{ws.title}!G{row[2].row}", key, "must be an input key of "
                                 "the Inputs sheet (do not edit column G)")
            kind = kinds.get((group, field))
            raw = _cell_value(row[2], where)
            if isinstance(raw, (bool, datetime.date, datetime.time, datetime.timedelta)):
                raise InputError(where, raw, "must be a number or a text as written at "
                                 "export (TRUE, a date or a time is none of them)")
            if _blank(raw) and not _optional(group, field):
                # never the default in place of a blank: the export wrote every required
                # input's value (a blank orientation of a vertical axis was read as
                # horizontal, its peak force 318 -> 74 N; issue 18)
                raise InputError(where, Shown("a blank cell"), "must be given: a required "
                                 "input cannot be blank (the export wrote its value; type it "
                                 "back)")
            if (group, field) == ("installation", "axial_load_on_whirl"):
                text = str(raw).strip().lower()
                if text not in ("yes", "no", "true", "false"):
                    raise InputError(where, raw, "must be 'yes' or 'no'")
                value = text in ("yes", "true")
            elif kind is None:      # text
                value = None if _blank(raw) else str(raw)
            elif _blank(raw):
                value = None
            else:
                if isinstance(raw, str):
                    raw = spreadsheet_number(raw, where)
                # a DN value is kept as typed (it is in mm·rpm in every system, as it was
                # before 'dn' joined the table of unit kinds); the others are read as the
                # case loader reads the case file's text
                value = raw if kind == "dn" else _clean_si(
                    us.from_display(snap(float(raw)), kind), group, field, us.name)
            blank.setdefault(field, where)
            if field.startswith("external "):
                schema_field("axis", "external_force").check(value, where)
                ext[field[len("external "):]] = value
            elif value is not None:
                try:
                    schema_field(group, field).check(value, where)    # as the case loader
                except InputError as err:
                    if kind in (None, "dn") or not isinstance(raw, (int, float)):
                        raise
                    # what was typed, in the sheet's unit, then its SI value that the limits
                    # are written in (not the SI value alone: issue 18, item 8)
                    raise InputError(where, Shown(
                        f"{raw:g} {us.label(kind)} (= {value:.6g} {SI.label(kind)})"),
                        err.allowed) from None
                groups[group][field] = value
                cells[field] = where
        a = groups["axis"]
        a["incline"] = a.get("incline", 0.0) / deg
        a["external_force"] = _external_force({p: f for p, f in ext.items() if f})
        a = {k: v for k, v in a.items()}
        if "starts" in groups["screw"]:           # a whole number (checked above)
            groups["screw"]["starts"] = int(groups["screw"]["starts"])
        try:
            axis = Axis(**a)
            profile = MoveProfile(**groups["profile"])
            inst = Installation(**groups["installation"])
            screw = Screw(**groups["screw"])
            motor = Motor(**groups["motor"]) if groups["motor"] else None
            req = Requirements(**groups["requirements"])
        except InputError as err:               # a rule between inputs: name the cell
            where = cells.get(err.parameter, blank.get(err.parameter, ws.title))
            raise InputError(where, err.value, err.allowed) from None
        except TypeError as err:                # a required input left blank
            missing = re.findall(r"'(\w+)'", str(err))
            where = blank.get(missing[0], ws.title) if missing else ws.title
            raise InputError(where, None, "must be given (a required input cannot be "
                             "blank)") from None
        out.append((title, us.name, selection, Design(axis, profile, screw, inst, motor, req)))
    return out


def _cell_value(cell, where):
    """The value of an input cell, or an :class:`InputError` for a formula or an error value
    (a formula's source was read as the designation: issue 18)."""
    raw = cell.value
    if cell.data_type == "f" or (raw is not None and not isinstance(
            raw, (str, int, float, bool, datetime.date, datetime.time, datetime.timedelta))):
        shown = raw if isinstance(raw, str) else getattr(raw, "text", type(raw).__name__)
        raise InputError(where, shown, "must be a value, not a formula: an input cell holds "
                         "what is typed in it (the import reads no formula's result)")
    if cell.data_type == "e":
        raise InputError(where, raw, "must be a value, not a spreadsheet error value")
    return raw


def _blank(raw):
    return raw is None or (isinstance(raw, str) and not raw.strip())


def _optional(group, field):
    """Whether an Inputs row may be left blank: an optional field of the schema (a blank is
    'no value'); a per-phase external force row may not (the export writes 0)."""
    if field.startswith("external "):
        return False
    return schema_field(group, field).optional


#: a number written as text, as a spreadsheet reads one in arithmetic: a sign, digits with at
#: most one decimal point, an exponent, spaces around; no digit separators ('1_000' is
#: Python's, '1,000' a locale's), no 'nan', 'inf', hex or unit
_NUMBER_TEXT = re.compile(r"\s*[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\s*")


def spreadsheet_number(text, where):
    """The number a text cell holds as a spreadsheet reads it (' 30 ' is 30, '1.5e3' 1500),
    else an :class:`InputError` naming ``where``: Python's float() took '1_000' as 1000 and
    'nan' as a number (issue 18).

    >>> spreadsheet_number(" 1.5e3 ", "Inputs!C7")
    1500.0
    >>> spreadsheet_number("1_000", "Inputs!C7")
    Traceback (most recent call last):
    ...
    leadscrew.errors.InputError: Inputs!C7: got '1_000', must be a number as a spreadsheet reads it: digits with a decimal point and an exponent ('1000', '0.25', '1.5e3'), no digit separators ('1_000', '1,000'), units or words
    """
    if not _NUMBER_TEXT.fullmatch(text):
        raise InputError(where, text, "must be a number as a spreadsheet reads it: digits "
                         "with a decimal point and an exponent ('1000', '0.25', '1.5e3'), no "
                         "digit separators ('1_000', '1,000'), units or words")
    return float(text)


_OUT_MOVING = tuple(p for i, p in enumerate(PHASE_NAMES) if (1, 1, 1, 0, -1, -1, -1, 0)[i] > 0)


def _external_force(forces):
    """The process forces of the phases as the case file writes them: 0 when there are none, a
    number when it is one force on every outbound moving phase (Axis.external_force's short
    form), else ``{phase: force}``."""
    if not forces:
        return 0.0
    values = {forces.get(p) for p in _OUT_MOVING}
    if set(forces) == set(_OUT_MOVING) and len(values) == 1:
        return values.pop()
    return forces


def _meta_of(wb):
    """``{label: (value, cell reference)}`` of the case block (name, revision, date, units,
    quantity, notes, machine); a missing block is an :class:`InputError` (without it the
    revision, the date and the notes were dropped without a word: issue 18)."""
    if "case_meta" not in wb.defined_names:
        raise InputError("Tables", Shown("no defined name 'case_meta'"), "must hold the "
                         "defined name case_meta the export wrote (the case's name, "
                         "revision, date, quantity, notes and machine); keep the workbook's "
                         "names, or export the case again")
    (sheet, ref), = wb.defined_names["case_meta"].destinations
    rows = _sheet(wb, sheet, "it holds the case's name and revision")[ref.replace("$", "")]
    rows = rows if isinstance(rows, tuple) else ((rows,),)
    meta = {}
    for r in rows:
        if len(r) < 2:
            raise InputError(f"{sheet}!{ref}", Shown("one column"), "must be the case block "
                             "the export wrote: a label and a value per row")
        cell = r[1]
        where = f"{sheet}!{cell.coordinate} (case {r[0].value})"
        meta[r[0].value] = (_cell_value(cell, where), where)
    for label in ("name", "quantity", "machine"):
        if label not in meta:
            raise InputError(f"{sheet}!{ref} (case_meta)", Shown(f"no row {label!r}"),
                             "must hold the rows the export wrote: name, revision, date, "
                             "units, quantity, notes, machine")
        value, where = meta[label]
        if _blank(value):
            raise InputError(where, Shown("a blank cell"), f"must be given: the case's "
                             f"{label} cannot be blank (the export wrote it)")
    return meta


def _quantity(value, where):
    """The case quantity of its cell: a whole number >= 1 (2.5 was read as 2: issue 18)."""
    from ..cases import MAX_QUANTITY
    x = value
    if isinstance(value, str):
        x = spreadsheet_number(value, where)
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) \
            or not float(x).is_integer() or not 1 <= x <= MAX_QUANTITY:
        raise InputError(where, value, f"must be a whole number >= 1 and <= {MAX_QUANTITY:,}")
    return int(x)


def read_case(path):
    """An edited workbook as a :class:`leadscrew.cases.Case`, ready for
    :func:`leadscrew.case_writer.dump_case`.

    The axes' inputs come from the Inputs sheets (see :func:`read_inputs`); name, revision,
    date, quantity, notes and whether it is a machine from the case block of the Tables sheet;
    each axis' [selection] (not shown for editing) as exported. The display units are those of
    the (first) Inputs sheet when it shows 'metric' or 'inch', else the case's.
    A profile comes back as its case gave it: the Inputs sheet has an acceleration and a ramp
    time row, the case's own one filled in (the Calculation sheet's ``move_acceleration`` is the
    acceleration used), so a ``ramp_time`` stays a ramp time; both filled in is an error. Likewise
    ``cycles_per_hour`` is an optional input next to the dwell (``move_dwell`` the dwell used),
    so a profile given by its cycle rate comes back as that rate, not as a computed dwell.

    >>> import tempfile, os
    >>> from leadscrew.cases import example_cases, load_case
    >>> from leadscrew.excel import export_case
    >>> case = load_case([p for p in example_cases() if p.name == "vertical_axis.toml"][0])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     back = read_case(export_case(case, os.path.join(folder, "z.xlsx")))
    >>> back.name == case.name and back.axis().screw.lead == case.axis().screw.lead
    True
    """
    from ..cases import AxisCase, Case, Selection, build_section, read_section
    wb = _open(path)
    meta = _meta_of(wb)
    axes = {}
    units = None
    read = _read_axes(wb)
    prefixes = [p for p in _axis_prefixes(wb)]
    machine_text, machine_at = meta["machine"]
    machine = str(machine_text).strip().lower()
    if machine not in ("yes", "no"):
        raise InputError(machine_at, machine_text, "must be 'yes' or 'no'")
    machine = machine == "yes"
    if machine != all(prefixes) or (not machine and len(prefixes) != 1):
        # a machine's axes each have their sheets ('X Inputs'); a one-axis case has one
        # 'Inputs' sheet ('machine = yes' on a one-axis book made it a machine: issue 18)
        raise InputError(machine_at, machine_text, "must be 'yes' for a book of named axes "
                         "(each with its 'X Inputs' sheet) and 'no' for a one-axis book (one "
                         "'Inputs' sheet): this book has " + (
                             "named axes" if all(prefixes) else "one unnamed axis"))
    for title, unit_name, selection, objs in read:
        axis, profile, screw, inst, motor, req = objs
        units = units or unit_name
        sel = Selection()
        if selection:
            try:
                raw = json.loads(selection)
            except ValueError:
                raise InputError(f"Tables: selection of axis {title!r}", selection,
                                 "must be the JSON the export wrote") from None
            values = read_section(str(path), f"{title}.", "selection", raw, required=False)
            sel = build_section(str(path), f"{title}.selection", Selection, values or {}, raw)
        axes[str(title)] = AxisCase(str(title), axis, profile, inst, motor, req, screw, sel)
    meta = {k: v for k, (v, _) in meta.items()} | {"_at": {k: w for k, (_, w) in meta.items()}}
    if units not in ("metric", "inch"):
        units = meta.get("units") if meta.get("units") in ("metric", "inch") else "metric"
    date = meta.get("date")
    if isinstance(date, datetime.datetime):
        date = date.date()
    elif isinstance(date, str):
        try:
            date = datetime.date.fromisoformat(date.strip()) if date.strip() else None
        except ValueError:
            pass                                  # a free-text date stays text
    quantity = _quantity(meta["quantity"], meta["_at"]["quantity"])
    name = meta["name"]
    return Case(name=str(name), axes=axes, revision=str(meta.get("revision") or ""), date=date,
                units=units, quantity=quantity, notes=str(meta.get("notes") or ""),
                machine=machine, source=os.path.basename(str(path)), text=_case_text_of(wb))


def _case_text_of(wb):
    """The case file's text the export kept (None: the workbook was not made from a file, or
    the cells were edited into something that is no text)."""
    if "case_text" not in wb.defined_names:
        return None
    (sheet, ref), = wb.defined_names["case_text"].destinations
    cells = _sheet(wb, sheet, "it holds the case file's text")[ref.replace("$", "")]
    cells = cells if isinstance(cells, tuple) else ((cells,),)
    parts = [row[0].value for row in cells]
    if not all(isinstance(p, str) for p in parts):
        return None
    return "".join(parts)
