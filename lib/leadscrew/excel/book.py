"""The workbook object and what every sheet shares: the styles, the cell writers, the defined
names, the sheets' layouts and the Tables sheet.

:class:`Book` holds the openpyxl workbook, the library's value of every formula written
(:attr:`Book.cache`, stored in the saved file by :mod:`leadscrew.excel.store`), the
:class:`Layout` of each sheet that keeps one (where its writers go on, where a printed page
may break: never an attribute of openpyxl's worksheet) and the hidden Tables sheet the
formulas look up: unit sizes and labels, the end-fixity factors, the materials,
orientations, reliability factors, the choice lists of the drop-downs, the lead-accuracy
classes and the case block that :func:`leadscrew.excel.read_case` reads back.
"""

import math

from openpyxl.cell.cell import ILLEGAL_CHARACTERS_RE
from openpyxl import Workbook
from openpyxl.styles import Alignment, Border, Font, PatternFill, Side
from openpyxl.utils import get_column_letter, quote_sheetname
from openpyxl.workbook.defined_name import DefinedName

from ..accuracy import STANDARD_ALIASES, accuracy_classes, accuracy_table
from ..backlash import preload_methods
from ..data import materials, table as _table
from ..errors import InputError
from ..formula import Expr
from ..life import EQUIVALENT_LOAD_METHODS
from ..motion import ORIENTATIONS
from ..schema import FORMS, SCREW_KINDS
from ..supports import SUPPORT_CASES, convention_table, conventions
from ..thrust import nut_materials
from ..units import UNIT_SYSTEMS, unit_system

YELLOW = PatternFill("solid", fgColor="FFF9C4")
GREY = PatternFill("solid", fgColor="EEEEEE")
HEAD = PatternFill("solid", fgColor="1F4E79")
# conditional-format fills: a dxf's solid fill is its background colour (bgColor) in Excel
GREEN_DXF = PatternFill("solid", fgColor="FFC8F0C8", bgColor="FFC8F0C8")
RED_DXF = PatternFill("solid", fgColor="FFF4C2C2", bgColor="FFF4C2C2")
GOV_DXF = PatternFill("solid", fgColor="FFFFD966", bgColor="FFFFD966")
YELLOW_DXF = PatternFill("solid", fgColor="FFFFF9C4", bgColor="FFFFF9C4")
HEAD_FONT = Font(bold=True, color="FFFFFF")
SECTION_FONT = Font(bold=True, size=12, color="1F4E79")     # a section's heading on a sheet
THIN = Border(bottom=Side(style="thin", color="BBBBBB"))
SCI = "0.00000E+00"   # a first format some cells get before their value's own


def put_text(cell, value):
    """Write ``value`` as text, never as a formula (a name may start with '=', '+', '-', '@')."""
    cell.value = "" if value is None else str(value)
    cell.data_type = "s"
    if cell.value[:1] in ("=", "+", "-", "@"):
        cell.quotePrefix = True
    return cell


def put_number_or_text(cell, value):
    """Write a number as a number (a non-finite one as its text), anything else as text."""
    if isinstance(value, bool) or value is None:
        return put_text(cell, "" if value is None else value)
    if isinstance(value, (int, float)):
        cell.value = float(value) if math.isfinite(float(value)) else str(value)
        return cell
    return put_text(cell, value)


#: a value the library does not give for a cell (no value is stored with its formula)
UNKNOWN = object()


def put_formula(book, cell, formula, value=UNKNOWN):
    """Write ``formula`` into ``cell`` with the library's ``value`` of it: formula text (or a
    constant), or an expression of the formula algebra (:class:`leadscrew.formula.Expr`,
    written as ``=`` and its text, with its own value unless ``value`` is given)."""
    if isinstance(formula, Expr):
        if value is UNKNOWN and formula.value is not None:
            value = formula.value
        formula = formula.formula
    cell.value = formula
    book.put(cell, value)
    return cell


def cell_ref(sheet, col, row, col2=None, row2=None):
    """An absolute reference ``'Sheet'!$A$1`` (or a range ``...:$B$9``) for a defined name."""
    ref = f"{quote_sheetname(sheet)}!${col}${row}"
    if col2 is not None:
        ref += f":${col2}${row2}"
    return ref


def write_header(ws, row, titles, widths=None):
    """A row of column headings (white on dark blue, wrapped) and, if given, the column widths."""
    for j, t in enumerate(titles, 1):
        c = ws.cell(row, j)
        put_text(c, t)
        c.fill, c.font = HEAD, HEAD_FONT
        c.alignment = Alignment(vertical="center", wrap_text=True)
    if widths:
        for j, w in enumerate(widths, 1):
            ws.column_dimensions[get_column_letter(j)].width = w


def write_title(ws, text, sub=""):
    """A sheet's title in A1 and its subtitle in A2."""
    put_text(ws["A1"], text).font = Font(bold=True, size=14)
    if sub:
        put_text(ws["A2"], sub).font = Font(italic=True, color="555555")


def note_row(ws, row, text, last_col):
    """A line of explanation in italics at ``row``, across columns A to ``last_col`` (merged,
    wrapped: :func:`.printing.print_setup` gives the row the height of its lines)."""
    c = put_text(ws.cell(row, 1), text)
    c.font = Font(italic=True, color="555555")
    c.alignment = Alignment(wrap_text=True, vertical="top")
    ws.merge_cells(start_row=row, start_column=1, end_row=row, end_column=last_col)
    return c


class Layout:
    """The layout state of one sheet while it is written, beside its openpyxl worksheet
    ``ws`` (which carries nothing but what openpyxl itself sets):

    ``next``
        the first row free for the next writer (the Calculation sheet's sections and rows,
        the Checks sheet's phase table, the cycle time and the charts under the checks);
    ``blocks``
        the first row of each block (a section with its heading, a group of fields): a
        printed page may break before a block, never inside one (:mod:`.printing`);
    ``flow``
        a sheet without blocks that still takes as many pages as it needs, one page wide
        (the Inputs sheet), rather than being fitted whole on one page.

    Made by :meth:`Book.layout`, which keeps the layout of each sheet for
    :func:`.printing.print_setup`.
    """

    def __init__(self, ws, next_row=1):
        self.ws = ws
        self.next = next_row
        self.blocks = []
        self.flow = False

    @property
    def title(self):
        """The sheet's title."""
        return self.ws.title

    def cell(self, row, column, value=None):
        """The worksheet's cell at ``row``, ``column`` (``ws.cell``)."""
        return self.ws.cell(row, column, value)

    @property
    def takes_pages(self):
        """Whether the sheet prints on as many pages as it takes (it has blocks, or flows),
        not fitted whole on one."""
        return bool(self.blocks) or self.flow


class Book:
    """The workbook, its defined names, the layouts of its sheets and the shared Tables
    sheet."""

    def __init__(self):
        self.wb = Workbook()
        self.tables = self.wb.active
        self.tables.title = "Tables"
        self.lists = {}
        #: (sheet title, cell) -> the library's value of the formula in that cell, stored with
        #: the formula at save (:func:`.store.store_values`) for readers that do not recalculate
        self.cache = {}
        #: worksheet -> its :class:`Layout` (:meth:`layout`)
        self.layouts = {}
        self._write_tables()

    def layout(self, ws):
        """The :class:`Layout` of the worksheet ``ws``, made (from row 1) at the first call."""
        if ws not in self.layouts:
            self.layouts[ws] = Layout(ws)
        return self.layouts[ws]

    def put(self, cell, value):
        """Record the library's ``value`` of the formula in ``cell`` (a number or a text)."""
        if value is UNKNOWN:
            return
        if hasattr(value, "item"):                  # a numpy scalar
            value = value.item()
        self.cache[(cell.parent.title, cell.coordinate)] = value

    def name(self, name, ref):
        """Define the workbook name ``name`` for ``ref``; a name used twice is refused."""
        if name in self.wb.defined_names:
            raise InputError("defined name", name, "is used twice in the workbook (an axis "
                             "name that repeats a table or quantity name?)")
        self.wb.defined_names[name] = DefinedName(name, attr_text=ref)

    def _write_tables(self):
        ws = self.tables
        write_title(ws, "Tables", "Reference data the formulas look up (from the package's data/)")
        row = 4
        # units: kind x system sizes and labels (the table of unit kinds, units.KINDS)
        systems = list(UNIT_SYSTEMS)
        kinds = list(unit_system("metric").kinds())
        self.kinds = kinds
        write_header(ws, row, ["unit kind"] + [f"size {s}" for s in systems]
                     + [f"label {s}" for s in systems])
        for i, k in enumerate(kinds):
            r = row + 1 + i
            put_text(ws.cell(r, 1), k)
            for j, s in enumerate(systems):
                label, size = UNIT_SYSTEMS[s].label(k), UNIT_SYSTEMS[s].size(k)
                ws.cell(r, 2 + j, size)
                put_text(ws.cell(r, 2 + len(systems) + j), label)
        last = row + len(kinds)
        n = len(systems)
        self.name("unit_kinds", cell_ref("Tables", "A", row + 1, "A", last))
        self.name("unit_sizes", cell_ref("Tables", "B", row + 1, get_column_letter(1 + n), last))
        self.name("unit_labels", cell_ref("Tables", get_column_letter(2 + n), row + 1,
                                          get_column_letter(1 + 2 * n), last))
        # the system names, as a list for validation and MATCH
        row = last + 2
        self._list("unit_systems", "unit systems", systems, row)
        self.unit_row = row
        row = self._matrix(row + 3, "buckling")
        row = self._matrix(row + 1, "critical_speed")
        # materials
        mats = materials()
        cols = ("modulus", "shear_modulus", "density", "expansion")
        write_header(ws, row, ["material", "modulus [Pa]", "shear modulus [Pa]",
                               "density [kg/m³]", "expansion [1/K]"])
        for i, (m, props) in enumerate(mats.items()):
            put_text(ws.cell(row + 1 + i, 1), m)
            for j, c in enumerate(cols):
                ws.cell(row + 1 + i, 2 + j, float(props[c]))
        last = row + len(mats)
        self.name("materials", cell_ref("Tables", "A", row + 1, "A", last))
        for j, c in enumerate(cols):
            self.name(f"tab_material_{c}", cell_ref("Tables", get_column_letter(2 + j), row + 1,
                                                    get_column_letter(2 + j), last))
        self.lists["materials"] = "materials"
        row = last + 2
        # orientations
        write_header(ws, row, ["orientation", "angle [deg]"])
        for i, (o, a) in enumerate(ORIENTATIONS.items()):
            put_text(ws.cell(row + 1 + i, 1), o)
            if a is None:
                put_text(ws.cell(row + 1 + i, 2), "incline")
            else:
                ws.cell(row + 1 + i, 2, a)
        last = row + len(ORIENTATIONS)
        self.name("orientations", cell_ref("Tables", "A", row + 1, "A", last))
        self.name("orientation_deg", cell_ref("Tables", "B", row + 1, "B", last))
        self.lists["orientations"] = "orientations"
        row = last + 2
        # reliability
        rows = _table("reliability_factors")
        write_header(ws, row, ["reliability", "a1"])
        for i, r in enumerate(rows):
            ws.cell(row + 1 + i, 1, float(r["reliability"]))
            ws.cell(row + 1 + i, 2, float(r["a1"]))
        last = row + len(rows)
        self.name("reliabilities", cell_ref("Tables", "A", row + 1, "A", last))
        self.name("reliability_a1", cell_ref("Tables", "B", row + 1, "B", last))
        self.lists["reliabilities"] = "reliabilities"
        row = last + 2
        for name, text, items in (("screw_kinds", "screw kinds", SCREW_KINDS),
                                  ("forms", "forms", FORMS),
                                  ("supports", "end supports", SUPPORT_CASES),
                                  ("conventions", "conventions", conventions()),
                                  ("load_methods", "equivalent load", EQUIVALENT_LOAD_METHODS),
                                  ("preload_methods", "preload methods", preload_methods()),
                                  ("nut_materials", "nut materials", nut_materials()),
                                  ("yes_no", "yes / no", ("no", "yes"))):
            self._list(name, text, list(items), row)
            row += 3
        row = self._accuracy(row + 1)
        ws.column_dimensions["A"].width = 24
        for j in range(2, 10):
            ws.column_dimensions[get_column_letter(j)].width = 16
        ws.sheet_state = "hidden"          # reference data: not printed, unhide to read

    def _list(self, name, text, items, row):
        ws = self.tables
        put_text(ws.cell(row, 1), text).font = Font(bold=True)
        for j, it in enumerate(items):
            put_text(ws.cell(row, 2 + j), it)
        self.name(name, cell_ref("Tables", "B", row, get_column_letter(1 + len(items)), row))
        self.lists[name] = name

    def _accuracy(self, row):
        """The lead-accuracy classes (leadscrew.accuracy.accuracy_table, from
        data/lead_accuracy.csv) and the spellings of their standards; the next free row."""
        ws = self.tables
        tab = accuracy_table()
        put_text(ws.cell(row - 1, 1), "lead-accuracy classes: ep by travel band (min, max], "
                 "transport classes ep = travel / 300 mm x v300").font = Font(bold=True)
        cols = (("standard", "standard", None), ("grade", "grade", None), ("kind", "kind", None),
                ("transport", "transport", "0"), ("min", "travel min [m]", "travel_min"),
                ("max", "travel max [m]", "travel_max"), ("ep", "ep [m]", "ep"),
                ("v300", "v300 [m]", "v300"), ("vu", "vu [m]", "vu"))
        write_header(ws, row, [t for _, t, _ in cols] + ["source"])
        sources = [r["source"] for rs in accuracy_classes().values() for r in rs]
        n = len(tab["grade"])
        for k in range(n):
            r = row + 1 + k
            for j, (key, _, num) in enumerate(cols, 1):
                c = ws.cell(r, j)
                if num is None:
                    put_text(c, tab[key][k])
                elif num == "0":
                    c.value = float(tab["transport"][k])
                else:
                    v = float(tab[num][k])
                    # a value the table does not give stays blank (0 in the formulas' arithmetic)
                    blank = v == 0.0 and num in ("ep", "travel_max") and tab["transport"][k]
                    c.value = None if blank else v
            put_text(ws.cell(r, len(cols) + 1), sources[k])
        last = row + n
        for j, (key, _, _) in enumerate(cols, 1):
            col = get_column_letter(j)
            self.name(f"tab_accuracy_{key}", cell_ref("Tables", col, row + 1, col, last))
        row = last + 2
        put_text(ws.cell(row - 1, 1), "accuracy standards: other spellings (lower case)").font = \
            Font(bold=True)
        write_header(ws, row, ["spelling", "standard"])
        for k, (alias, std) in enumerate(STANDARD_ALIASES.items()):
            put_text(ws.cell(row + 1 + k, 1), alias)
            put_text(ws.cell(row + 1 + k, 2), std)
        last = row + len(STANDARD_ALIASES)
        self.name("tab_accuracy_aliases", cell_ref("Tables", "A", row + 1, "B", last))
        return last + 2

    def _matrix(self, row, kind):
        """End-fixity factors: supports down, conventions across (convention_table)."""
        ws = self.tables
        tab = convention_table(kind)
        convs = list(tab)
        put_text(ws.cell(row - 1, 1), f"end-fixity factor, {kind.replace('_', ' ')}").font = \
            Font(bold=True)
        write_header(ws, row, ["supports"] + convs)
        for i, s in enumerate(SUPPORT_CASES):
            put_text(ws.cell(row + 1 + i, 1), s)
            for j, c in enumerate(convs):
                v = tab[c].get(s)
                cell = ws.cell(row + 1 + i, 2 + j)
                if v is None:
                    put_text(cell, "n/a")
                else:
                    cell.value = v
        last = row + len(SUPPORT_CASES)
        end = get_column_letter(1 + len(convs))
        self.name(f"tab_fixity_{kind}", cell_ref("Tables", "B", row + 1, end, last))
        self.name(f"tab_fixity_{kind}_supports", cell_ref("Tables", "A", row + 1, "A", last))
        self.name(f"tab_fixity_{kind}_conventions", cell_ref("Tables", "B", row, end, row))
        return last + 2


#: The case fields kept on the Tables sheet (defined name ``case_meta``) for
#: :func:`leadscrew.excel.readback.read_case`.
META_KEYS = ("name", "revision", "date", "units", "quantity", "notes", "machine")


def write_meta(book, meta):
    """The case block of the Tables sheet (defined name ``case_meta``): the case fields
    :data:`META_KEYS` that :func:`leadscrew.excel.read_case` reads back."""
    ws = book.tables
    r = ws.max_row + 2
    put_text(ws.cell(r, 1), "case (read back by leadscrew.export.read_case)").font = \
        Font(bold=True)
    for k, key in enumerate(META_KEYS):
        put_text(ws.cell(r + 1 + k, 1), key)
        value = meta.get(key, {"units": "metric", "quantity": 1, "machine": False}.get(key, ""))
        cell = ws.cell(r + 1 + k, 2)
        if key == "quantity" and isinstance(value, int) and not isinstance(value, bool):
            cell.value = value
        elif key == "machine":
            put_text(cell, "yes" if value else "no")
        else:
            put_text(cell, "" if value is None else value)
    book.name("case_meta", cell_ref("Tables", "A", r + 1, "B", r + len(META_KEYS)))
    book.meta_refs = {key: cell_ref("Tables", "B", r + 1 + k) for k, key in enumerate(META_KEYS)}
    # the case file's own text, so that a case read back keeps its comments and [defaults]
    # (leadscrew.case_writer.dumps_case); a cell holds at most 32,767 characters
    text = meta.get("text")
    if text and len(text) <= CASE_TEXT_CELL * CASE_TEXT_CELLS \
            and not ILLEGAL_CHARACTERS_RE.search(text):
        r += len(META_KEYS) + 2
        put_text(ws.cell(r, 1), "case file as loaded (its comments and defaults)").font = \
            Font(bold=True)
        chunks = [text[i:i + CASE_TEXT_CELL] for i in range(0, len(text), CASE_TEXT_CELL)]
        for k, chunk in enumerate(chunks):
            ws.cell(r + 1 + k, 2).value = chunk
            ws.cell(r + 1 + k, 2).data_type = "s"
        book.name("case_text", cell_ref("Tables", "B", r + 1, "B", r + len(chunks)))


#: the case file's text is kept in cells of this many characters, at most this many cells
CASE_TEXT_CELL, CASE_TEXT_CELLS = 30_000, 34


