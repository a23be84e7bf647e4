"""The Purchasing sheet: the request for quotation, one column per axis and one row per
field (:data:`PURCHASE_FIELDS`), every value a live formula of the Inputs, the calculation
sheets and the Checks, with the sizing status of each axis on top.

Every formula is an expression of :mod:`leadscrew.formula` over cells that carry the values
they hold, so the value stored with each formula is the one its expression computes."""

import functools
import operator

from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.formatting.rule import FormulaRule
from openpyxl.utils import get_column_letter

from ..accuracy import class_deviation, class_hits, in_band
from .cells import accuracy_columns, accuracy_rows, standard_used
from ..formula import (Expr, absolute, blank, both, count_if, decimal_text, either, find,
                       iferror, index, join, left, length, lookup, maximum, mid, number_of, pi,
                       smallest, sumproduct, text_part, total, trim, vlookup, where)
from ..life import rating_on_revolutions
from ..units import deg
from .book import (GREEN_DXF, RED_DXF, THIN, UNKNOWN, YELLOW, YELLOW_DXF, cell_ref,
                   put_text, write_header)
from .catalogue import (RFQ_SHEET, catalogue_row_formula, rfq_column, rfq_entry,
                        write_rfq_catalogue)
from .formats import display_format, percent_format
from .inputs import INPUTS, input_values, put_expr, unit_label, unit_size

__all__ = ["PURCHASE_FIELDS", "write_purchasing"]

#: what each end of the shaft carries, by the end word of a support case ('fixed-supported')
_END_TEXT = {"fixed": "fixed bearing (angular-contact pair, locknut)",
             "supported": "support bearing (single radial bearing, free to float axially)",
             "free": "no bearing (free end)"}
_RATING_BASIS = ("ISO 3408-5: basic ratings for 10⁶ revolutions (90 % reliability); "
                 "static: contact stress limit")
#: the text for a rating stated on 10^6 inches of travel (the inch catalogues)
_RATING_BASIS_IN = ("dynamic rating for 10⁶ inches of travel (90 % reliability), as the "
                    "inch catalogue states it; the sizing converts it to 10⁶ revolutions")
_NOT_READY, _READY = "NOT READY", "READY"
_BUYER_HINT = "(yellow: for the buyer or supplier to fill in)"
_RED_FILL, _GREEN_FILL, _YELLOW_FILL = RED_DXF, GREEN_DXF, YELLOW_DXF
_SECTION = PatternFill("solid", fgColor="D9E2F3")
#: the Inputs rows by key: (type 'num' or 'text', optional)
_INPUT_ROWS = {f"{g}.{f}": (typ, optional) for g, f, _, _, typ, optional, _ in INPUTS}


class _Refs:
    """The cells one axis' Purchasing formulas read, each an :class:`Expr` of its defined name
    with the value the cell holds."""

    def __init__(self, ax):
        self.ax = ax
        self._inputs = input_values(ax.axis, ax.profile, ax.screw, ax.inst, ax.motor, ax.req)

    def input(self, key):
        """An input in SI; a text input as its cell's text ('' when blank)."""
        group, field = key.split(".")
        v = self._inputs.get((group, field))
        if _INPUT_ROWS[key][0] == "text":
            v = "" if v is None else str(v)
        return Expr(self.ax.i(key), value=v)

    def quantity(self, key):
        """A computed quantity of the calculation sheets, with the value of its formula
        (else the library's)."""
        v = self.ax.cells.values.get(key, UNKNOWN)
        if v is UNKNOWN:
            v = self.ax.value_of(key)
        return Expr(self.ax.names[key], value=None if v is UNKNOWN else v)

    def size(self, kind):
        """The size of one display unit of ``kind`` (:func:`leadscrew.excel.inputs.unit_size`)."""
        return unit_size(self.ax, kind)

    def checks_column(self, col, values):
        """Column ``col`` of the Checks sheet's check rows, with its values."""
        first = 5
        last = first + len(self.ax.report.checks) - 1
        return Expr(cell_ref(self.ax.checks_sheet, col, first, col, last), value=values)


def _formula(e, fmt=None):
    """A Purchasing field of the formula ``e``: ('f', e, number format)."""
    return ("f", e, fmt)


def _number_format(value):
    return display_format(value) if isinstance(value, (int, float)) else None


def _end_text(end):
    """What the journal of the end word ``end`` (an expression) carries: the end's own word
    where it is none of :data:`_END_TEXT`."""
    out = end
    for word, text in _END_TEXT.items():
        out = where(end == word, text, out)
    return out


def _end_word(supports, which):
    """The drive-end (0) or far-end (1) word of the support case ``supports``
    ('fixed-supported'): the text before or after its '-'."""
    dash = find("-", supports)
    return left(supports, dash - 1) if which == 0 else mid(supports, dash + 1, length(supports))


def _journal(supports, which):
    """The journal of the drive end (``which`` 0) or the far end (1), from the bearing
    arrangement of the speed supports (the span between the bearings); the diameters,
    locknut thread and keyway are the drawing's."""
    return join("per drawing; journal for: ", _end_text(_end_word(supports, which)))


#: Purchasing rows: (section, field, unit kind: a unit kind, '%' a fraction, '#' a count or
#: None for text). Rows that apply to no axis of the workbook (the ball-nut ratings of an Acme
#: screw) are left out.
PURCHASE_FIELDS = (
    ("Sizing status", "sizing status", None),
    ("Sizing status", "governing check", None),
    ("Sizing status", "least margin", "%"),
    ("Screw", "maker", None),
    ("Screw", "designation", None),
    ("Screw", "screw type", None),
    ("Screw", "nominal size (catalogue)", None),
    ("Screw", "shaft outer diameter", "length"),
    ("Screw", "lead", "length"),
    ("Screw", "starts", "#"),
    ("Screw", "hand of thread", None),
    ("Screw", "thread length", "length"),
    ("Screw", "overall length", "length"),
    ("Screw", "material", None),
    ("Screw", "heat treatment", None),
    ("Screw", "surface", None),
    ("Load ratings", "rating basis", None),
    ("Load ratings", "catalogue Ca", "force"),
    ("Load ratings", "required Ca", "force"),
    ("Load ratings", "catalogue C0a", "force"),
    ("Load ratings", "required C0a", "force"),
    ("Load ratings", "nut load rating", "force"),
    ("Load ratings", "catalogue entry", None),
    ("Nut", "nut type", None),
    ("Nut", "nut material", None),
    ("Nut", "thread form and class", None),
    ("Nut", "flange shape and orientation", None),
    ("Nut", "wipers / seals", None),
    ("Nut", "preload class", None),
    ("Nut", "preload", "force"),
    ("Nut", "preload / Ca", "%"),
    ("Nut", "preload torque", "torque"),
    ("Nut", "backlash of the nut", "small_length"),
    ("Nut", "allowed backlash", "small_length"),
    ("Accuracy", "accuracy class", None),
    ("Accuracy", "ep over the stroke", "small_length"),
    ("Accuracy", "v300", "small_length"),
    ("Accuracy", "required positioning accuracy", "small_length"),
    ("Ends and supports", "drive-end journal", None),
    ("Ends and supports", "far-end journal", None),
    ("Ends and supports", "end drawing no.", None),
    ("Ends and supports", "bearing arrangement", None),
    ("Ends and supports", "support units", None),
    ("Ends and supports", "end supports (buckling / speed)", None),
    ("Operating data (for the supplier's check)", "peak axial load", "force"),
    ("Operating data (for the supplier's check)", "mean axial load", "force"),
    ("Operating data (for the supplier's check)", "peak screw speed", "speed"),
    ("Operating data (for the supplier's check)", "mean screw speed", "speed"),
    ("Operating data (for the supplier's check)", "peak linear speed", "linear_speed"),
    ("Operating data (for the supplier's check)", "stroke", "length"),
    ("Operating data (for the supplier's check)", "required life", "hours"),
    ("Operating data (for the supplier's check)", "rating life", "hours"),
    ("Operating data (for the supplier's check)", "orientation", None),
    ("Operating data (for the supplier's check)", "self-locking", None),
    ("Operating data (for the supplier's check)", "brake", None),
    ("Operating data (for the supplier's check)", "holding torque", "torque"),
    ("Lubrication", "lubricant", None),
    ("Lubrication", "relubrication interval", None),
    ("Commercial", "quantity per machine", "#"),
    ("Commercial", "spares", "#"),
    ("Commercial", "required date", None),
    ("Commercial", "RFQ number", None),
    ("Commercial", "buyer contact", None),
    ("Commercial", "engineering approval", None),
)
#: commercial fields that belong to the whole request: one cell across the axes
_RFQ_WIDE = ("RFQ number", "buyer contact", "engineering approval")
#: what a blank field asks for (shown in the item column)
_ASK = {"hand of thread": "right-hand unless stated", "thread length": "per drawing",
        "heat treatment": "e.g. induction hardened, HRC", "surface": "e.g. black oxide",
        "flange shape and orientation": "per maker's code / drawing",
        "wipers / seals": "e.g. both ends", "end drawing no.": "journals, locknut, keyway",
        "support units": "maker and type, drive / far end", "lubricant": "grease or oil",
        "relubrication interval": "", "spares": "", "required date": "",
        "RFQ number": "", "buyer contact": "", "engineering approval": "name, date"}


def _status(ax, cells):
    """The sizing status fields of one axis, from its Checks sheet: a failing axis must not
    look ready to buy."""
    checks = ax.report.checks
    results = cells.checks_column("G", ["info" if c.limit is None else
                                        "pass" if c.passed is not False else "FAIL"
                                        for c in checks])
    fails = count_if(results, "FAIL")
    gov = ax.report.governing
    governing = lookup(cells.checks_column("A", [c.name for c in checks]),
                       Expr(ax.n("governing"), value=gov.key if gov else ""),
                       cells.checks_column("B", [c.key for c in checks]))
    passed = Expr(ax.n("passed"), value="yes" if ax.report.passed else "NO")
    n_checks = sum(1 for c in checks if c.limit is not None)     # an info row is no check
    see = f" (see {ax.checks_sheet})"
    status = iferror(where(
        passed == "yes", f"{_READY}: all {n_checks} checks pass",
        where(fails == 0, f"{_NOT_READY}: a check gives an error{see}",
              join(f"{_NOT_READY}: fails ", governing,
                   where(fails > 1, join(" and ", fails - 1, " more"), ""), see))),
        f"{_NOT_READY}: the checks give an error")
    margins = cells.checks_column("F", [c.margin for c in checks if c.limit is not None])
    least = iferror(smallest(margins), "error")
    return {"sizing status": _formula(status),
            "governing check": _formula(iferror(governing, "error")),
            "least margin": _formula(least, percent_format(least.value if isinstance(
                least.value, float) else 0))}


def _accuracy(cells, small):
    """The accuracy fields: the class, and its ep over the stroke and v300 from the
    lead-accuracy table (the rows of the class as the calculation sheets find them)."""
    grade = cells.input("screw.accuracy_grade")
    std = cells.input("screw.accuracy_standard")
    out = {"accuracy class": _formula(where(blank(grade), "not specified",
                                            trim(join(std, " class ", grade))))}
    rows = accuracy_rows(grade, standard_used(std))
    col = accuracy_columns()
    table = {k: col[k] for k in ("transport", "travel_min", "travel_max")}
    travel = cells.input("profile.stroke")
    hits = class_hits.expr(travel=travel, rows=rows, **table)
    ep = class_deviation.expr(travel=travel, rows=rows, v300=col["v300"], ep=col["ep"], **table)
    tr = table["transport"]
    v300 = sumproduct(rows, (tr + (1 - tr) * in_band.expr(
        travel=travel, travel_min=table["travel_min"], travel_max=table["travel_max"]))
        * col["v300"])
    no_class = where(blank(grade), "no class given", "class not in the table")
    for fld, e in (("ep over the stroke", ep), ("v300", v300)):
        shown = where(hits == 1, e / small, no_class)
        out[fld] = _formula(shown, display_format(shown.value))
    return out


def _optional(cells, key, kind, absent):
    """An optional requirement in display units, the text ``absent`` where it is blank."""
    x = cells.input(key)
    return where(blank(x), absent, x / cells.size(kind))


def _purchase_values(ax, meta, row):
    """{field: (how, value, number format or None)} of one axis: ``how`` is 'f' (a formula,
    an :class:`Expr`, stored with its value), 'buyer' (a blank for the buyer), 'na' (does not
    apply to this screw) or 'num'. ``row`` is the axis' catalogue row
    (an expression); ``meta`` the case's fields (its quantity)."""
    cells = _Refs(ax)
    I, Q, size = cells.input, cells.quantity, cells.size
    book, names = ax.book, ax.names

    def disp(x, kind, optional=False):
        """The SI expression ``x`` in display units ('' where an optional input is blank)."""
        e = x / size(kind)
        if optional:
            e = where(blank(x), "", e)
        return _formula(e, _number_format(e.value) or "#,##0.00")

    def q(key, kind):
        return ("na", "n/a", None) if key not in names else disp(Q(key), kind)

    def inp(key, kind):
        return disp(I(key), kind, optional=_INPUT_ROWS[key][1])

    def rfq(name):
        return rfq_entry(book, row, name)

    ball = ax.ball
    na = ("na", "n/a", None)
    buyer = ("buyer", "", None)
    kind = I("screw.kind")
    out = _status(ax, cells)
    # the screw
    out["maker"] = _formula(rfq("tab_rfq_maker"))
    out["designation"] = _formula(I("screw.designation"))
    out["screw type"] = _formula(join(kind, where(kind == "ball", " screw", " lead screw")))
    out["nominal size (catalogue)"] = _formula(rfq("tab_rfq_nominal"))
    out["shaft outer diameter"] = inp("screw.nominal_diameter", "length")
    out["lead"] = inp("screw.lead", "length")
    out["starts"] = _formula(I("screw.starts"), "0")
    out["overall length"] = inp("screw.length", "length")
    out["material"] = _formula(I("screw.material"))
    for fld in ("hand of thread", "thread length", "heat treatment", "surface"):
        out[fld] = buyer
    # load ratings
    source = index(rfq_column(book, "tab_rfq_source"), row)
    if ball:
        # the basis the catalogue states, and the required Ca on that basis (the sizing
        # works on 10^6 revolutions: leadscrew.life.rating_on_basis converts back)
        out["rating basis"] = _formula(where(I("screw.rating_basis") == "1e6 in",
                                             _RATING_BASIS_IN, _RATING_BASIS))
        out["catalogue Ca"] = inp("screw.dynamic_rating", "force")
        out["catalogue C0a"] = inp("screw.static_rating", "force")
        if "required_dynamic_rating" in names:
            out["required Ca"] = disp(rating_on_revolutions.expr(
                rating=Q("required_dynamic_rating"), lead=Q("rating_basis_travel"),
                basis_travel=I("screw.lead")), "force")
        else:
            out["required Ca"] = ("na", "no life required", None)
        out["required C0a"] = q("required_static_rating", "force")
        out["nut load rating"] = na
        ca, c0a = I("screw.dynamic_rating"), I("screw.static_rating")
        cat_ca = index(rfq_column(book, "tab_rfq_ca"), row)
        cat_c0a = index(rfq_column(book, "tab_rfq_c0a"), row)
        out["catalogue entry"] = _formula(where(
            row == 0, "not in the catalogues: the supplier to confirm Ca and C0a",
            where(both(absolute(cat_ca - ca) <= 0.5, absolute(cat_c0a - c0a) <= 0.5),
                  join("Ca, C0a as catalogued: ", source),
                  join("the Inputs differ from the catalogue (Ca ", cat_ca, " N, C0a ",
                       cat_c0a, " N): check"))))
    else:
        out["rating basis"] = _formula(where(
            kind == "ball", _RATING_BASIS,
            "nut load rating (the nut maker's value to confirm)"))
        for fld in ("catalogue Ca", "catalogue C0a", "required Ca", "required C0a"):
            out[fld] = na
        out["nut load rating"] = inp("screw.nut_rating", "force")
        note = index(rfq_column(book, "tab_rfq_note"), row)
        out["catalogue entry"] = _formula(where(
            row == 0, "not in the catalogues: the supplier to state the nut rating",
            join(source, where(note == "", "", join("; ", note)))))
    # the nut
    if ball:
        out["nut type"] = _formula(where(kind == "ball", rfq("tab_rfq_nut"), "thread nut"))
        out["nut material"] = out["thread form and class"] = na
    else:
        out["nut type"] = _formula(join("thread nut, ", I("screw.nut_material")))
        out["nut material"] = _formula(I("screw.nut_material"))
        cls = rfq("tab_rfq_class")
        out["thread form and class"] = _formula(join(
            where(kind == "acme", "Acme 29° (ASME B1.5)", "trapezoidal 30° (ISO 2904)"),
            where(cls == "", ", class: to state", join(", class ", cls))))
    out["flange shape and orientation"] = buyer
    out["wipers / seals"] = buyer
    if ball:
        pm = I("screw.preload_method")
        out["preload class"] = _formula(where(pm == "none", "no preload (standard backlash)",
                                              pm))
        out["preload"] = inp("screw.preload", "force")
        ca = I("screw.dynamic_rating")
        ratio = where(either(blank(ca), ca == 0), "", I("screw.preload") / ca)
        out["preload / Ca"] = _formula(ratio, percent_format(ratio.value or 0))
        out["preload torque"] = q("preload_torque", "torque")
    else:
        out["preload class"] = out["preload"] = out["preload / Ca"] = na
        out["preload torque"] = na
    out["backlash of the nut"] = inp("screw.backlash", "small_length")
    small = size("small_length")
    allowed = _optional(cells, "requirements.backlash", "small_length", "not required")
    out["allowed backlash"] = _formula(allowed, _number_format(allowed.value))
    out.update(_accuracy(cells, small))
    accuracy = _optional(cells, "requirements.accuracy", "small_length", "not required")
    out["required positioning accuracy"] = _formula(accuracy, _number_format(accuracy.value))
    # ends and supports
    speed = I("installation.speed_supports")
    out["drive-end journal"] = _formula(_journal(speed, 0))
    out["far-end journal"] = _formula(_journal(speed, 1))
    out["bearing arrangement"] = _formula(join(
        "drive end: ", _end_text(_end_word(speed, 0)),
        "; far end: ", _end_text(_end_word(speed, 1))))
    out["end drawing no."] = buyer
    out["support units"] = buyer
    out["end supports (buckling / speed)"] = _formula(join(
        I("installation.buckling_supports"), " / ", speed))
    # operating data
    out["peak axial load"] = q("peak_force", "force")
    out["mean axial load"] = q("equivalent_load" if ball else "rms_force", "force")
    out["peak screw speed"] = q("max_screw_speed", "speed")
    if "mean_screw_speed" in names:
        out["mean screw speed"] = q("mean_screw_speed", "speed")
    else:
        # the time mean of the phases' screw speeds, sum(d)/sum(t)·2π/lead (a phase's speed
        # is its distance over its time): from the phase table's distance and time columns,
        # which every layout of the Phases sheet writes
        phases = ax.report.phase_table
        distance = Expr(ax.n("phase_distance"), value=phases.distances)
        time = Expr(ax.n("phase_time"), value=phases.times)
        out["mean screw speed"] = disp(total(distance) / total(time) * 2 * pi
                                       / I("screw.lead"), "speed")
    out["peak linear speed"] = q("move_peak_speed", "linear_speed")
    out["stroke"] = inp("profile.stroke", "length")
    life = _optional(cells, "requirements.life_hours", "hours", "not specified")
    out["required life"] = _formula(life, "#,##0")
    out["rating life"] = q("life_hours", "hours") if ball else na
    o = I("axis.orientation")
    out["orientation"] = _formula(where(o == "inclined", join(
        "inclined ", decimal_text(I("axis.incline") / deg, 1), "°"), o))
    locks = Q("back_efficiency") <= 0
    out["self-locking"] = _formula(where(locks, "yes (back-driving efficiency <= 0)",
                                         "no (the load back-drives the screw)"))
    out["brake"] = _formula(where(o == "horizontal", "not needed (horizontal axis)",
                                  where(locks, "not needed to hold (self-locking)",
                                        "needed: the load back-drives the screw")))
    out["holding torque"] = q("holding_torque", "torque")
    if out["holding torque"][0] == "na":
        out["holding torque"] = ("na", "n/a (horizontal at export)", None)
    out["lubricant"] = buyer
    out["relubrication interval"] = buyer
    # commercial
    qty = meta.get("quantity", 1)
    if isinstance(qty, dict):
        out["quantity per machine"] = ("num", qty.get(ax.title, 1), "0")
    else:
        # a blank field is 1 in every engine: LibreOffice looks a blank up as "" (VALUE gives
        # #VALUE!), Gnumeric as 0; a case's quantity is at least 1
        out["quantity per machine"] = _formula(maximum(1, iferror(number_of(
            join("", _case_field(meta, "quantity"))), 1)), "0")
    for fld in ("spares", "required date") + _RFQ_WIDE:
        out[fld] = buyer
    return out


def _case_meta(meta):
    """The case block of the Tables sheet (``case_meta``) with the values its cells hold
    (:func:`leadscrew.excel.book.write_meta`)."""
    from .book import META_KEYS
    rows = []
    for key in META_KEYS:
        value = meta.get(key, {"units": "metric", "quantity": 1, "machine": False}.get(key, ""))
        if key == "quantity" and isinstance(value, int) and not isinstance(value, bool):
            rows.append((key, float(value)))
        elif key == "machine":
            rows.append((key, "yes" if value else "no"))
        else:
            rows.append((key, "" if value is None else str(value)))
    return Expr("case_meta", value=rows)


def _case_field(meta, key):
    """A field of the case block (#N/A where the block has no such field)."""
    return vlookup(key, _case_meta(meta), 2)


def write_purchasing(book, axes, meta):
    """The request for quotation: one column per axis, one row per field, every value a live
    formula of the Inputs, the calculation sheets and the Checks (the sizing status of each
    axis on top: a failing axis reads NOT READY), the fields nobody knows yet as yellow blanks
    for the buyer. It prints one page wide (portrait for one or two axes, landscape for more)."""
    write_rfq_catalogue(book)
    cat = book.wb[RFQ_SHEET]
    # the catalogue row of each axis' designation (0: not catalogued)
    put_text(cat["M4"], "axis").font = Font(bold=True)
    put_text(cat["N4"], "catalogue row of its designation").font = Font(bold=True)
    rows = []
    for k, ax in enumerate(axes):
        r = 5 + k
        put_text(cat.cell(r, 13), ax.title)
        found = catalogue_row_formula(book, Expr(ax.i("screw.designation"),
                                                 value=ax.screw.designation))
        put_expr(book, cat.cell(r, 14), found)
        book.name(ax.n("rfq_catalogue_row"), cell_ref(cat.title, "N", r))
        rows.append(Expr(ax.n("rfq_catalogue_row"), value=found.value))

    ws = book.wb.create_sheet("Purchasing")
    nax = len(axes)
    last_col = get_column_letter(2 + nax)
    meta_of = lambda key: iferror(text_part(_case_field(meta, key)), "")  # noqa: E731
    put_text(ws["A1"], "Request for quotation: lead screws" if all(not a.ball for a in axes)
             else "Request for quotation: ball screws" if all(a.ball for a in axes)
             else "Request for quotation: screws").font = Font(bold=True, size=14)
    put_expr(book, ws["A2"], join("case ", meta_of("name"), ", revision ", meta_of("revision"),
                              ", date ", meta_of("date")))
    ws["A2"].font = Font(italic=True, color="555555")
    ws.merge_cells(f"A2:{last_col}2")
    if meta.get("notes"):
        ws.merge_cells(f"A3:{last_col}3")
        put_expr(book, ws["A3"], meta_of("notes"))
        ws["A3"].alignment = Alignment(wrap_text=True, vertical="top")
        ws.row_dimensions[3].height = 15 * max(1, min(4, len(str(meta["notes"])) //
                                                      (36 + 30 * nax) + 1))
    # the verdict of the whole request
    put_expr(book, ws["A4"], _verdict(axes))
    ws["A4"].font = Font(bold=True, size=12)
    ws.merge_cells(f"A4:{last_col}4")
    ws.row_dimensions[4].height = 20
    _colour_by_verdict(ws, "A4", Expr("$A$4"))
    write_header(ws, 5, ["item", "unit"] + [f"axis {ax.title}" if ax.prefix else "value"
                                            for ax in axes],
                 [34, 9] + [34 if nax > 1 else 46] * nax)
    ws.row_dimensions[5].height = 18
    values = [_purchase_values(ax, meta, row) for ax, row in zip(axes, rows)]
    lay = book.layout(ws)
    r = 6
    section = None
    status_rows, field_rows = [], []
    for sec, fld, kind in PURCHASE_FIELDS:
        if all(v.get(fld, ("na",))[0] == "na" for v in values):
            continue                            # applies to no axis of this workbook
        if sec != section:
            section = sec
            lay.blocks.append(r)                 # a page may break here
            c = put_text(ws.cell(r, 1), sec)
            c.font = Font(bold=True, color="1F4E79")
            for j in range(1, 3 + nax):
                ws.cell(r, j).fill = _SECTION
            ws.row_dimensions[r].height = 16
            r += 1
        ask = _ASK.get(fld)
        item = put_text(ws.cell(r, 1), fld)
        item.font = Font(bold=True)
        if ask:
            # the hint in a smaller line under the field's name
            item.value = f"{fld}\n({ask})"
            item.font = Font(bold=True)
        item.alignment = Alignment(vertical="top", wrap_text=True)
        u = ws.cell(r, 2)
        if kind and kind not in ("%", "#"):
            put_expr(book, u, unit_label(axes[0], kind))
        u.alignment = Alignment(vertical="top")
        lines = 2 if ask else 1
        wide = fld in _RFQ_WIDE
        for j, v in enumerate(values):
            how, val, fmt = v.get(fld, ("na", "n/a", None))
            c = ws.cell(r, 3 + j)
            if wide and j > 0:
                continue
            if how == "f":
                put_expr(book, c, val)
            elif how == "num":
                c.value = val
            else:
                put_text(c, val)
            if how == "buyer":
                c.fill = YELLOW
            elif how == "na":
                c.font = Font(color="777777")
            if fmt:
                c.number_format = fmt
            c.alignment = Alignment(wrap_text=True, vertical="top", horizontal="left")
            lines = max(lines, _lines_of(ax=axes[j], fld=fld, how=how, val=val,
                                         width=34 if nax > 1 else 46))
        if wide and nax > 1:
            ws.merge_cells(start_row=r, start_column=3, end_row=r, end_column=2 + nax)
        ws.row_dimensions[r].height = 13.5 * lines + 2   # LibreOffice does not grow the row
        for j in range(1, 3 + nax):
            ws.cell(r, j).border = THIN
        if fld == "sizing status":
            status_rows.append(r)
        field_rows.append(r)
        r += 1
    last = r - 1
    # live colours: the status red or green, and any blank a formula gives yellow
    for sr in status_rows:
        _colour_by_verdict(ws, f"C{sr}:{last_col}{sr}", Expr(f"C{sr}"), Font(bold=True))
    ranges, start = [], field_rows[0]
    for a, b in zip(field_rows, field_rows[1:] + [None]):
        if b != a + 1:                      # a block of field rows ends (a section follows)
            ranges.append(f"C{start}:{last_col}{a}")
            start = b
    ws.conditional_formatting.add(" ".join(ranges), FormulaRule(
        formula=[(length(Expr(f"C{field_rows[0]}")) == 0).text], fill=_YELLOW_FILL))
    r = last + 1
    note = ws.cell(r, 1)
    put_text(note, "Every value is a live formula of the Inputs, the calculation sheets and the "
             "Checks (units in column B); catalogue data from the hidden sheet "
             f"'{RFQ_SHEET}'. {_BUYER_HINT[1:-1].capitalize()}; 'n/a': does not apply to that "
             "screw. The supplier is asked to quote to these data and to state any deviation.")
    note.font = Font(italic=True, color="555555", size=9)
    ws.merge_cells(f"A{r}:{last_col}{r}")
    note.alignment = Alignment(wrap_text=True, vertical="top")
    ws.row_dimensions[r].height = 40
    ws.freeze_panes = "C6"
    ws.print_area = f"A1:{last_col}{r}"
    ws.print_title_rows = "5:5"


def _verdict(axes):
    """The verdict of the whole request: ready to quote when every axis passes its sizing
    checks (an axis whose checks give an error counts as failing)."""
    passed = [Expr(ax.n("passed"), value="yes" if ax.report.passed else "NO") for ax in axes]
    failing = functools.reduce(operator.add, (iferror(where(p != "yes", 1, 0), 1)
                                              for p in passed))
    if len(axes) > 1:
        which = join(*(where(iferror(p == "yes", False), "", f"{ax.title} ")
                       for ax, p in zip(axes, passed)))
        fails = join(f"{_NOT_READY} TO BUY: sizing fails on axis ", trim(which),
                     " (see the sizing status)")
    else:
        fails = f"{_NOT_READY} TO BUY: the sizing checks fail (see the sizing status)"
    return where(failing == 0, f"{_READY} TO QUOTE: every axis passes its sizing checks", fails)


def _colour_by_verdict(ws, cells, first, font=None):
    """Red where the text of the cells (``first``, the top left cell, an expression) begins
    NOT READY, green where it begins READY."""
    for word, fill in ((_NOT_READY, _RED_FILL), (_READY, _GREEN_FILL)):
        ws.conditional_formatting.add(cells, FormulaRule(
            formula=[(left(first, len(word)) == word).text], fill=fill, font=font))


def _lines_of(ax, fld, how, val, width):
    """Lines a value takes in its column (a guess from the values at export): the row height
    LibreOffice does not grow by itself."""
    guess = {"sizing status": 60, "catalogue entry": 90 if ax.ball else 150,
             "drive-end journal": 70, "far-end journal": 70, "bearing arrangement": 110,
             "rating basis": 95 if ax.ball else 50,
             "self-locking": 40, "brake": 45, "thread form and class": 45,
             "designation": len(ax.screw.designation), "nut type": 30}
    n = guess.get(fld, len(str(val)) if how != "f" else 10)
    return max(1, -(-n // int(width * 1.1)))

