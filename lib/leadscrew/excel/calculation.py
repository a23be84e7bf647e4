"""The sheet set of one axis (:class:`AxisSheets`) and its Calculation sheet: the move's
kinematics, then the sections that the one declaration of the sizing
(:func:`leadscrew.model.declare`) writes through :class:`leadscrew.excel.cells.Cells` (Thrust,
Speed, Life or Nut, Accuracy, Drive), one below the other; and the phase table of the cycle,
on the Checks sheet under the checks.

Every computed cell is a live formula of the engine's own kernels with the library's value
stored beside it; the Inputs (:mod:`.inputs`), Checks (:mod:`.checks`, with the charts of
:mod:`.charts`) and Purchasing (:mod:`.purchasing`) sheets are written from the same object.
"""

from openpyxl.styles import Alignment, Font
from openpyxl.utils import get_column_letter

from .cells import Cells
from ..formula import Expr, given, is_number, join, lookup, where
from ..model import declare
from ..motion import (cycles_dwell, move_time, peak_speed, phase_force, phase_max_speed,
                      ramp_acceleration, ramp_time, round_trip, run_time)
from ..sizing import size_axis
from ..units import UNIT_SYSTEMS, deg, unit_system
from .book import (HEAD, HEAD_FONT, SECTION_FONT, THIN, UNKNOWN, cell_ref,
                   note_row, put_formula, put_text, write_header, write_title)
from .checks import checks_sheet
from .formats import display_format, sig_format
from .inputs import input_name

__all__ = ["AxisSheets", "CALC_COLUMNS"]

#: the columns of the Calculation sheet (heading, width); the last, the formula text, is not
#: printed
CALC_COLUMNS = (("quantity", 48), ("key", 26), ("SI value", 14), ("SI unit", 9),
                ("value", 14), ("unit", 9), ("formula", 60))


class AxisSheets:
    """The sheet set of one axis: its names, units and the library's values, shared by the
    writers of its sheets.

    ``n(key)`` and ``i("group.field")`` give the defined names of a quantity and an input,
    ``size``/``label`` the Excel expressions of a display unit, ``value_of(key)`` the library's
    SI value of a quantity, ``q`` writes one named quantity row; ``report`` is the design's
    sizing report and ``names`` the defined names written so far. The Inputs and Checks sheets
    and the charts are written by :func:`.inputs.write_inputs`, :func:`.checks.write_checks`
    and :func:`.charts.write_charts` from this object, the Calculation sheet and the phase
    table by :meth:`write_calculation`.

    It is the :class:`leadscrew.excel.cells.Sheets` that the declaration's cells
    (:class:`leadscrew.excel.cells.Cells`, :attr:`cells`) write through: the design and its report,
    ``names``, :meth:`i`, :meth:`qsheet`, :meth:`sub`, :meth:`q` and the phase table
    (``phases_ws``, the :class:`.book.Layout` of its sheet, ``phase_cols``, ``phase_rows``).
    The sheets read back of the cells only their public ``values``, ``checks`` and
    ``phase_values``.
    """

    def __init__(self, book, title, prefix, objs, meta):
        self.book, self.title, self.prefix = book, title, prefix
        # what the sheets' headings call the axis: a single axis goes by its case's name
        self.heading = meta.get("name") or title if not prefix else f"axis {title}"
        self.axis, self.profile, self.screw, self.inst, self.motor, self.req = objs
        self.meta = meta
        self.units = unit_system(meta.get("units", "metric"))
        self.report = size_axis(*objs, name=title)
        self.names = {}          # key -> defined name of the SI cell
        self.ball = self.screw.kind == "ball"
        self._move = None        # the library's values of the move's rows (value_of)
        self.calc_layout = None      # the Calculation sheet's Layout (calculation_sheet)
        self.checks_layout = None    # the Checks sheet's Layout (.checks.checks_sheet)
        # the phase table (_write_phase_table): its sheet's Layout, columns and rows
        self.phases_ws = self.phase_cols = self.phase_rows = None
        self.cells = None            # the Cells that wrote the declaration (write_calculation)

    def n(self, key):
        """The defined name of ``key`` on this axis (prefixed with the axis in a machine)."""
        return f"{self.prefix}_{key}" if self.prefix else key

    def sheet_name(self, title):
        """The name of this axis's sheet ``title`` (prefixed with the axis in a machine)."""
        return f"{self.prefix} {title}" if self.prefix else title

    def sheet(self, title):
        """A new sheet of this axis, named by :meth:`sheet_name`."""
        return self.book.wb.create_sheet(self.sheet_name(title))

    def _unit_entry(self, table, kind, value):
        """The entry of the Tables sheet's unit ``table`` for ``kind`` in the case's units (the
        units cell): a two-way lookup."""
        return lookup(Expr(table), Expr.wrap(kind), Expr("unit_kinds"), Expr(self.n("units")),
                      Expr("unit_systems"), value=value)

    def size_expr(self, kind):
        """The size of one display unit of ``kind`` (an expression, with its value)."""
        return self._unit_entry("unit_sizes", kind, self.unit_size(kind))

    def size(self, kind):
        """Excel expression of the size of one display unit of ``kind`` (its text)."""
        return self.size_expr(kind).text

    def label(self, kind):
        """The display-unit label of ``kind`` (an expression: follows the units cell; joined
        to "" so that a blank label is a text, not 0)."""
        return join("", self._unit_entry("unit_labels", kind, None))

    def unit_size(self, kind):
        """The size of one display unit of ``kind`` as the Tables sheet holds it."""
        return self.units.size(kind)

    def unit_label(self, kind):
        """The display-unit label of ``kind`` that :meth:`label`'s formula gives."""
        return self.units.label(kind)

    def write_label(self, ws, row, col, kind):
        """A live unit label (follows the units cell) with its text stored."""
        return put_formula(self.book, ws.cell(row, col), self.label(kind), self.unit_label(kind))

    def display(self, value, kind):
        """``value`` (SI) in display units as the workbook's ``SI / unit size`` gives it."""
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return value / self.unit_size(kind)
        return value

    def value_of(self, key):
        """The library's SI value of the quantity ``key``: the sizing report's; else the value
        the declaration's cell was written with (:attr:`leadscrew.excel.cells.Cells.values`: the
        end-fixity factors and the buckling and speed constants that the charts plot, each
        worked out once, for its cell); else one of the move's kinematics
        (:meth:`_move_values`)."""
        if key in self.report.quantities:
            return self.report.quantities[key].value
        if self.cells is not None and key in self.cells.values:
            return self.cells.values[key]
        if self._move is None:
            self._move = self._move_values()
        return self._move.get(key, UNKNOWN)

    def _move_values(self):
        """The library's values of the rows of :meth:`_write_move` (the move's kinematics and
        the axis's inclination), whose formulas carry no value of their own: the profile's
        and the axis's, which the sizing itself uses."""
        p = self.profile
        return dict(move_acceleration=p.accel, move_peak_speed=p.peak_speed,
                    move_ramp_time=p.ramp, move_run_time=p.run_time, move_time=p.move_time,
                    move_dwell=p.dwell_time, axis_angle=self.axis.angle)

    def i(self, key):
        """Defined name of an input (``screw.lead`` -> ``screw_lead``)."""
        group, field = key.split(".")
        return self.n(input_name(group, field))

    # -- the Calculation sheet
    def calculation_sheet(self):
        """The :class:`.book.Layout` of the axis's Calculation sheet, made at the first call:
        its title, the column headings in row 4 and the rows that :meth:`qsheet` and
        :meth:`q` write from row 5."""
        if self.calc_layout is None:
            ws = self.sheet("Calculation")
            write_title(ws, f"Calculation: {self.heading}", "Every quantity of the sizing, "
                        "section by section: the SI value (the named cell the formulas use) "
                        "and the value in display units")
            write_header(ws, 4, [t for t, _ in CALC_COLUMNS], [w for _, w in CALC_COLUMNS])
            ws.freeze_panes = "A5"
            self.calc_layout = self.book.layout(ws)
            self.calc_layout.next = 5
        return self.calc_layout

    def qsheet(self, title, sub):
        """Start the section ``title`` of the Calculation sheet (its heading, the line ``sub``
        under it, a blank row above all but the first) and return the sheet's
        :class:`.book.Layout`, for :meth:`q` to write the section's rows. A printed page may
        break before a section, never inside one (``Layout.blocks``,
        :func:`.printing.print_setup`)."""
        lay = self.calculation_sheet()
        ws = lay.ws
        if lay.blocks:
            lay.next += 1
        r = lay.next
        lay.blocks.append(r)
        put_text(ws.cell(r, 1), title).font = SECTION_FONT
        ws.row_dimensions[r].height = 18
        lay.next = r + 1
        if sub:
            note_row(ws, lay.next, sub, len(CALC_COLUMNS) - 1)
            lay.next += 1
        return lay

    def q(self, lay, key, formula_text, kind, text, name=None):
        """Write one computed quantity in the next row of the sheet of the
        :class:`.book.Layout` ``lay``: SI formula (named), display value and unit."""
        ws = lay.ws
        r = lay.next
        lay.next += 1
        name = name or self.n(key)
        put_text(ws.cell(r, 1), text).alignment = Alignment(wrap_text=True, vertical="top")
        put_text(ws.cell(r, 2), key)
        value = UNKNOWN
        if isinstance(formula_text, Expr):
            if formula_text.value is not None:                       # an Expr with its value
                value = formula_text.value
            formula_text = formula_text.formula
        if value is UNKNOWN:
            value = self.value_of(key)
        c = put_formula(self.book, ws.cell(r, 3), formula_text, value)
        c.number_format = display_format(None if value is UNKNOWN else value,
                                         "count" if kind == "count" else None)
        self.book.name(name, cell_ref(ws.title, "C", r))
        self.names[key] = name
        if kind in ("text", None):
            pass
        else:
            put_text(ws.cell(r, 4), UNIT_SYSTEMS["SI"].label(kind))
            si = Expr(f"C{r}")
            d = put_formula(self.book, ws.cell(r, 5),
                            where(is_number(si), si / self.size_expr(kind), si),
                            UNKNOWN if value is UNKNOWN else self.display(value, kind))
            d.number_format = display_format(d.value if value is UNKNOWN else
                                             self.display(value, kind), kind)
            self.write_label(ws, r, 6, kind)
        put_text(ws.cell(r, 7), formula_text if isinstance(formula_text, str) else "")
        ws.cell(r, 7).font = Font(color="777777", size=8)
        for j in range(1, 8):
            ws.cell(r, j).border = THIN
            if j > 1:                # level with the first line of a wrapped description
                ws.cell(r, j).alignment = Alignment(vertical="top")
        return name

    def sub(self, lay, text):
        """A bold sub-heading row in a section of the Calculation sheet (its
        :class:`.book.Layout` ``lay``)."""
        put_text(lay.cell(lay.next, 1), text).font = Font(bold=True)
        lay.next += 1

    def finish(self, lay):
        """The print area of the Calculation sheet (its :class:`.book.Layout` ``lay``): its
        rows so far, the formula-text column left out (the live formulas are in the file; the
        page shows the values)."""
        lay.ws.print_area = f"A1:F{lay.next - 1}"

    # -- the calculation
    def write_calculation(self):
        """The Calculation sheet, one section below the other: the move's kinematics, then
        the sections of the one declaration (:func:`leadscrew.model.declare`, evaluated by
        :class:`leadscrew.excel.cells.Cells`: Thrust, Speed, Life or Nut, Accuracy, Drive); and the
        phase table of the cycle, under the checks on the Checks sheet
        (:func:`.checks.checks_sheet`), where the declaration adds the cycle time."""
        lay = self.qsheet("Move", "The kinematics of one move; the axial force, speed and "
                          "torque of each phase are in the phase table on the sheet "
                          f"{self.sheet_name('Checks')}")
        self._write_move(lay)
        checks = checks_sheet(self)
        self._write_phase_table(checks)
        # the sizing itself: the one declaration (leadscrew.model), evaluated as cells
        self.cells = Cells(self)
        declare(self.cells)
        self.finish(lay)

    def _write_move(self, lay):
        """The kinematics rows of one move: acceleration, top speed, ramp, run and move
        times, dwell and the axis's inclination."""
        i = self.i
        E = lambda key: Expr(self.names[key])    # noqa: E731
        I = lambda key: Expr(i(key))             # noqa: E731
        self.q(lay, "move_acceleration", where(
            given(I("profile.ramp_time")),
            ramp_acceleration.expr(speed=I("profile.speed"), ramp_time=I("profile.ramp_time")),
            I("profile.acceleration")), "acceleration",
            "acceleration used (given, or feed speed / ramp time)")
        self.q(lay, "move_peak_speed", peak_speed.excel(
            speed=i("profile.speed"), acceleration=E("move_acceleration"),
            stroke=i("profile.stroke")), "linear_speed", "top speed of a move")
        self.q(lay, "move_ramp_time", ramp_time.excel(
            peak_speed=E("move_peak_speed"), acceleration=E("move_acceleration")), "time",
            "acceleration (= deceleration) time")
        self.q(lay, "move_run_time", run_time.excel(
            stroke=I("profile.stroke"), peak_speed=E("move_peak_speed"),
            ramp_time=E("move_ramp_time")), "time", "constant-speed time")
        self.q(lay, "move_time", move_time.excel(ramp_time=E("move_ramp_time"),
                                                run_time=E("move_run_time")), "time",
               "time of one move")
        self.q(lay, "move_dwell", where(
            given(I("profile.cycles_per_hour")),
            cycles_dwell.expr(cycles_per_hour=I("profile.cycles_per_hour"),
                              move_time=E("move_time")),
            I("profile.dwell")), "time",
            "dwell used at each end (given, or what the cycles per hour leave)")
        orientation = I("axis.orientation")
        self.q(lay, "axis_angle", where(
            orientation == "inclined", I("axis.incline"),
            lookup(Expr("orientation_deg"), orientation, Expr("orientations")) * deg),
            "angle", "inclination of the outbound direction")

    def _write_phase_table(self, lay):
        """The phase table of the round trip on the sheet of the :class:`.book.Layout` ``lay``
        from its next row: a heading, the column headings and a row per phase (time,
        distance, speeds, acceleration, process and axial force; the declaration fills the
        drive's columns, :data:`leadscrew.excel.cells.PHASE_COLUMNS`) with the defined names
        ``phase_<column>`` of its columns; the sheet's next row is then the second under the
        table."""
        n, i = self.n, self.i
        ws, top = lay.ws, lay.next
        E = lambda key: Expr(self.names[key])    # noqa: E731
        I = lambda key: Expr(i(key))             # noqa: E731
        put_text(ws.cell(top, 1), "Phases: the round trip").font = SECTION_FONT
        ws.row_dimensions[top].height = 18
        note_row(ws, top + 1, "The axial force, speed and torque of each phase (SI units), "
                 f"from the move's kinematics on the sheet {self.calc_layout.title}", 11)
        r0 = top + 2
        cols = ["phase", "direction", "time [s]", "distance [m]", "speed start [m/s]",
                "speed end [m/s]", "acceleration [m/s²]", "process force [N]",
                "axial force [N]", "max speed [m/s]", "mean screw speed [rad/s]"]
        cols += (["motor speed [rad/s]", "motor torque [N·m]", "power [W]"] if self.motor
                 else ["", "", ""]) + ["force on the loaded nut half [N]"] + \
            (["motor work [J]"] if self.motor else [])
        for j, t in enumerate(cols, 1):
            c = put_text(ws.cell(r0, j), t)
            c.fill, c.font = HEAD, HEAD_FONT
            c.alignment = Alignment(wrap_text=True)
        rows = range(r0 + 1, r0 + 9)
        L = {}
        for j, key in enumerate(["name", "direction", "time", "distance", "v0", "v1", "acc",
                                 "ext", "force", "vmax", "w", "wm", "T", "P", "Fb", "E"]):
            col = get_column_letter(j + 1)
            L[key] = (col, Expr(cell_ref(ws.title, col, r0 + 1, col, r0 + 8)))
            if j >= 1:
                self.book.name(n(f"phase_{key}"), cell_ref(ws.title, col, r0 + 1, col, r0 + 8))
        trip = round_trip(E("move_ramp_time"), E("move_run_time"), E("move_dwell"),
                          E("move_peak_speed"), E("move_acceleration"))
        for r, (pname, direction, *kinematics) in zip(rows, trip):
            c = lambda key: Expr(f"{L[key][0]}{r}")   # noqa: E731
            put_text(ws.cell(r, 1), pname)
            ws.cell(r, 2, direction)
            for col, e in enumerate(kinematics, 3):  # time, distance, speeds, acceleration
                if isinstance(e, Expr):
                    put_formula(self.book, ws.cell(r, col), e)
                else:
                    ws.cell(r, col, e)
            put_formula(self.book, ws.cell(r, 8), I(f"axis.external {pname}"))
            ws.cell(r, 9, phase_force.excel(
                mass=I("axis.mass"), acceleration=c("acc"), angle=E("axis_angle"),
                direction=c("direction"), friction=I("axis.friction"),
                guide_resistance=I("axis.guide_resistance"), external_force=c("ext")))
            ws.cell(r, 10, phase_max_speed.excel(speed_start=c("v0"), speed_end=c("v1")))
            for j in range(3, 17):
                ws.cell(r, j).number_format = "0.0000"
        self.phase_cols, self.phase_rows = L, rows
        self.phases_ws = lay
        lay.next = r0 + 10

    def store_phase_values(self):
        """The library's values of the phase table's formulas (the motion's phase table and
        the drive's torque and motor speed per phase), and their number formats."""
        from ..drive import phase_power
        from ..model import phase_screw_speed
        L, rows = self.phase_cols, self.phase_rows
        if L is None or rows is None:       # a calculation laid out otherwise: the stored-
            return                          # values test names the cells left without one
        table, drive = self.report.phase_table, self.report.drive
        lead = self.screw.lead
        ws = self.phases_ws.ws
        # the columns whose values the declaration's cells kept (key -> one value per phase)
        kept = self.cells.phase_values if self.cells is not None else {}
        for k, (r, ph) in enumerate(zip(rows, table.phases)):
            sign = 1 if k < 4 else -1
            values = dict(time=ph.time, distance=ph.distance, v0=ph.speed_start,
                          v1=ph.speed_end, acc=ph.acceleration, force=ph.force,
                          ext=self.axis.external_for(ph.name, sign if ph.direction else 0),
                          vmax=phase_max_speed(ph.speed_start, ph.speed_end),
                          w=phase_screw_speed(ph.distance, ph.time, lead))
            if drive is not None and self.motor is not None:
                values.update(wm=drive.motor_speed[k], T=drive.torque[k],
                              P=phase_power(drive.torque[k], drive.motor_speed[k]))
            for key, (col, _) in L.items():
                cell = ws[f"{col}{r}"]
                if cell.data_type == "f":                 # a formula
                    value = values[key] if key in values else (
                        kept[key][k] if key in kept else UNKNOWN)
                    self.book.put(cell, UNKNOWN if value is UNKNOWN else float(value))
        for key, (col, _) in L.items():          # one format per column, by its largest value
            if key in ("name", "direction"):
                continue
            cells = [ws[f"{col}{r}"] for r in rows]
            shown = [self.book.cache.get((ws.title, c.coordinate), c.value) for c in cells]
            top = max((abs(v) for v in shown if isinstance(v, (int, float))), default=0)
            for c in cells:
                c.number_format = sig_format(top, 4)

