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
from ..errors import InputError
from ..inputs import Installation, Requirements, Screw
from ..motion import PHASE_NAMES, Axis, MoveProfile
from ..schema import field_of as schema_field
from ..sizing import Design
from ..units import deg, unit_system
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
            raw = row[2].value
            if isinstance(raw, (bool, datetime.date, datetime.time, datetime.timedelta)):
                raise InputError(where, raw, "must be a number or a text as written at "
                                 "export (TRUE, a date or a time is none of them)")
            if (group, field) == ("installation", "axial_load_on_whirl"):
                text = "" if raw is None else str(raw).strip().lower()
                if text not in ("", "yes", "no", "true", "false"):
                    raise InputError(f"{ws.title}!C{row[2].row} ({key})", raw,
                                     "must be 'yes' or 'no'")
                value = text in ("yes", "true")
            elif kind is None:      # text
                value = None if raw in (None, "") else str(raw)
            elif raw in (None, ""):
                value = None
            else:
                if isinstance(raw, str):
                    try:
                        raw = float(raw)
                    except ValueError:
                        raise InputError(f"{ws.title}!C{row[2].row} ({key})", raw,
                                         "must be a number") from None
                # a DN value is kept as typed (it is in mm·rpm in every system, as it was
                # before 'dn' joined the table of unit kinds); the others are read as the
                # case loader reads the case file's text
                value = raw if kind == "dn" else _clean_si(
                    us.from_display(snap(float(raw)), kind), group, field, us.name)
            blank.setdefault(field, where)
            if field.startswith("external "):
                schema_field("axis", "external_force").check(value or 0.0, where)
                ext[field[len("external "):]] = value or 0.0
            elif value is not None:
                schema_field(group, field).check(value, where)    # as the case loader does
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
    if "case_meta" not in wb.defined_names:
        return {}
    (sheet, ref), = wb.defined_names["case_meta"].destinations
    return {r[0].value: r[1].value
            for r in _sheet(wb, sheet, "it holds the case's name and revision")[
                ref.replace("$", "")]}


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
    for title, unit_name, selection, objs in _read_axes(wb):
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
    quantity = meta.get("quantity", 1)
    try:
        quantity = int(quantity) if quantity not in (None, "") else 1
    except (TypeError, ValueError):
        raise InputError("Tables: case quantity", quantity, "must be a whole number") from None
    machine = str(meta.get("machine", "")).lower() == "yes" or len(axes) > 1
    name = meta.get("name") or wb.properties.title or os.path.splitext(
        os.path.basename(str(path)))[0]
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
