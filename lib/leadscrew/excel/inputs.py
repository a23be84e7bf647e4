"""The Inputs sheet: the input rows (:data:`INPUTS`, from the one input schema
:mod:`leadscrew.schema`), their defined names, the values of a design and the sheet itself,
each yellow cell with the data validation of its schema limits."""

import math

from openpyxl.styles import Alignment, Font
from openpyxl.worksheet.datavalidation import DataValidation

from .. import schema
from ..formula import Expr, blank, excel_number, join, lookup, where
from ..motion import PHASE_NAMES
from ..schema import field_of as schema_field
from ..supports import end_supports
from ..units import UNIT_SYSTEMS, deg
from .book import (GREY, THIN, UNKNOWN, YELLOW, cell_ref, put_formula, put_text,
                   write_header, write_title)
from .formats import display_format, input_format

__all__ = ["INPUTS", "GROUP_PREFIX", "input_name", "input_values", "snap", "write_inputs",
           "unit_size", "unit_label", "put_expr"]


def _inputs():
    """The Inputs sheet's rows, from the one input schema (:mod:`leadscrew.schema`): the
    process force one row per phase; a choice as a drop-down of its list on Tables."""
    rows = []
    for f in schema.FIELDS:
        if f.name == "external_force":
            rows += [(f.group, f"external {p}", "force", f"process force, {p}", "num", False,
                      None) for p in PHASE_NAMES]
        elif f.numeric:
            rows.append((f.group, f.name, f.kind, f.text, "num", f.optional, None))
        else:
            choices = "yes_no" if f.kind == "bool" else f.choices
            rows.append((f.group, f.name, None, f.text, "text", f.optional, choices))
    return tuple(rows)


#: (group, field, kind, description, type, optional, choices list name)
INPUTS = _inputs()
GROUP_PREFIX = {"axis": "axis", "profile": "profile", "screw": "screw",
                "installation": "inst", "motor": "motor", "requirements": "req"}


def input_name(group, field):
    """The defined name of the input ``group.field`` (``screw.lead`` -> ``screw_lead``)."""
    if (group, field) == ("screw", "inertia"):
        return "screw_inertia_given"      # 'screw_inertia' is the computed quantity
    return f"{GROUP_PREFIX[group]}_{field.replace(' ', '_')}"


def input_values(axis, profile, screw, inst, motor, req):
    """{(group, field): value in SI (angles of Axis.incline in rad)} for every input."""
    vals = {}
    for group, obj in (("axis", axis), ("screw", screw), ("installation", inst),
                       ("motor", motor), ("requirements", req)):
        if obj is None:
            continue
        for g, f, *_ in INPUTS:
            if g == group and " " not in f:
                vals[(g, f)] = getattr(obj, f)
    vals[("axis", "incline")] = axis.incline * deg
    for i, p in enumerate(PHASE_NAMES):
        vals[("axis", f"external {p}")] = axis.external_for(p, (1, 1, 1, 0, -1, -1, -1, 0)[i])
    vals[("profile", "stroke")] = profile.stroke
    vals[("profile", "speed")] = profile.speed
    vals[("profile", "acceleration")] = profile.acceleration     # the one the case gave
    vals[("profile", "ramp_time")] = profile.ramp_time
    vals[("profile", "dwell")] = profile.dwell                   # the one the case gave
    vals[("profile", "cycles_per_hour")] = profile.cycles_per_hour
    for key in ("buckling_supports", "speed_supports"):
        vals[("installation", key)] = end_supports(getattr(inst, key))
    vals[("installation", "axial_load_on_whirl")] = "yes" if inst.axial_load_on_whirl else "no"
    return vals


def snap(x):
    """``x`` to 15 significant digits: the display value 3000 rpm, not the 2999.999999999997
    that SI / unit size gives back, so that the Inputs show what was typed. Below
    LibreOffice's own 15-digit rounding of results. A display value read back is snapped and
    then converted exactly as the case loader converts '3000 rpm', so a case file written
    from the workbook says 3000 rpm again."""
    return float(f"{x:.15g}") if math.isfinite(x) else x


def put_expr(book, cell, e):
    """Write the formula of the expression ``e`` into ``cell`` with its value (none stored
    where the expression has none: a spreadsheet computes it on load)."""
    return put_formula(book, cell, e.formula, UNKNOWN if e.value is None else e.value)


def unit_size(ax, kind):
    """The size of one display unit of ``kind`` in the axis' unit system, looked up on the
    Tables sheet (an expression with its value)."""
    return lookup(Expr("unit_sizes"), kind, Expr("unit_kinds"), Expr(ax.n("units")),
                  Expr("unit_systems"), value=ax.unit_size(kind))


def unit_label(ax, kind):
    """The label of the display unit of ``kind`` in the axis' unit system, looked up on the
    Tables sheet as a text (an expression with its value)."""
    return join("", lookup(Expr("unit_labels"), kind, Expr("unit_kinds"), Expr(ax.n("units")),
                           Expr("unit_systems"), value=ax.unit_label(kind)))


def write_inputs(ax):
    """The Inputs sheet of the axis ``ax`` (:class:`leadscrew.excel.calculation.AxisSheets`):
    one row per :data:`INPUTS` row, the yellow cell in display units and its SI cell named."""
    ws = ax.sheet("Inputs")
    ax.inputs_sheet = ws.title
    write_title(ws, f"Inputs: {ax.heading}", "Edit the yellow cells (display units); the SI "
                "column feeds the calculation. Blank optional cells are left out.")
    put_text(ws["A3"], "units")
    c = ws["C3"]
    put_text(c, ax.units.name)
    c.fill = YELLOW
    ax.book.name(ax.n("units"), cell_ref(ws.title, "C", 3))
    # the numbers below are in these units: changing the cell is refused (it would read
    # every number in the other system); the unit system written is kept in D3 for read-back
    put_text(ws["D3"], f"fixed at export: every number below is in {ax.units.name} units; "
             "export the case again to work in the other system")
    ws["D3"].font = Font(color="777777", size=8)
    ws["D3"].alignment = Alignment(wrap_text=True, vertical="top")
    ws.merge_cells("D3:F3")                   # within the printed columns, not past them
    ws.row_dimensions[3].height = 24
    dv = DataValidation(type="list", formula1=Expr.wrap(ax.units.name).text, allow_blank=False,
                        showErrorMessage=True, errorStyle="stop",
                        errorTitle="unit system fixed",
                        error=f"The numbers of this sheet are in {ax.units.name} units. "
                              "Export the case again in the other unit system instead.")
    ws.add_data_validation(dv)
    dv.add("C3")
    dvs = {}
    write_header(ws, 5, ["group", "input", "value", "unit", "SI value", "SI unit", "key"],
                 [11, 38, 12, 10, 12, 10, 32])
    vals = input_values(ax.axis, ax.profile, ax.screw, ax.inst, ax.motor,
                        ax.req)
    row = 6
    for group, field, kind, text, typ, optional, choices in INPUTS:
        if group == "motor" and ax.motor is None:
            continue
        value = vals.get((group, field))
        name = ax.n(input_name(group, field))
        put_text(ws.cell(row, 1), group)
        put_text(ws.cell(row, 2), text).alignment = Alignment(wrap_text=True,
                                                              vertical="top")
        put_text(ws.cell(row, 7), f"{group}.{field}")
        v = ws.cell(row, 3)
        v.fill = YELLOW
        if typ == "text":
            put_text(v, value)
            ax.book.name(name, cell_ref(ws.title, "C", row))
            if choices:
                if choices not in dvs:
                    dvs[choices] = DataValidation(
                        type="list", formula1=Expr(choices).formula, allow_blank=optional,
                        showErrorMessage=True, errorStyle="stop", errorTitle=text[:32],
                        error="Choose one of the list (Tables sheet).")
                    ws.add_data_validation(dvs[choices])
                dvs[choices].add(v.coordinate)
        else:
            if value is not None:
                v.value = snap(float(ax.units.to_display(value, kind)))
            v.number_format = input_format(v.value)
            validate_number(ax, ws, v, schema_field(
                group, "external_force" if field.startswith("external ") else field),
                kind, optional)
            label = unit_label(ax, kind)
            put_expr(ax.book, ws.cell(row, 4), label)
            shown = Expr(v.coordinate, value=v.value)
            si_value = shown * unit_size(ax, kind)
            if optional:
                si_value = where(blank(shown), "", si_value)
            si = put_expr(ax.book, ws.cell(row, 5), si_value)
            si.number_format = display_format(ax.book.cache.get(
                (ws.title, si.coordinate)))
            si.fill = GREY
            put_text(ws.cell(row, 6), UNIT_SYSTEMS["SI"].label(kind))
            ax.book.name(name, cell_ref(ws.title, "E", row))
        for j in range(1, 8):
            ws.cell(row, j).border = THIN
            if j != 2:                        # level with a wrapped description
                ws.cell(row, j).alignment = Alignment(vertical="top")
        row += 1
    ws.freeze_panes = "A6"
    ws.print_title_rows = "5:5"
    ws.print_area = f"A1:F{row - 1}"     # the key column is for read-back, not print
    ax.book.layout(ws).flow = True    # pages as many as it takes, one wide (no headings)

def validate_number(ax, ws, cell, field, kind, optional):
    """Data validation of a numeric input from its schema limits, in display units: a
    negative mass, text or a date is refused with a message naming what is allowed."""
    size = ax.units.size(kind)
    lo = -1e300 if field.low is None else field.low / size
    hi = 1e300 if field.high is None else field.high / size
    if field.low_open and lo == 0:        # 'greater than 0': from the smallest positive
        lo = 1e-300
    dv = DataValidation(type="whole" if field.whole else "decimal", operator="between",
                        formula1=excel_number(lo), formula2=excel_number(hi),
                        allow_blank=optional, showErrorMessage=True, errorStyle="stop",
                        errorTitle=field.name[:32],
                        error=f"{field.text}: {field.allowed()} (SI units)"[:255])
    ws.add_data_validation(dv)
    dv.add(cell.coordinate)
