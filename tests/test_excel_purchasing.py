"""The Purchasing sheet (leadscrew.excel.purchasing): a request for quotation, one column per
axis, every value a live formula of the Inputs, the calculation and the Checks.

Its formulas are evaluated here on their own (test_excel_calculation.Book) with inputs chosen
by the test: a peak screw speed of v/l = (1 m/s)/(40 mm) = 25 rev/s = 1500 rpm, the preload as
a fraction of Ca, the journals and the brake that the supports and the back-driving
efficiency call for (η2 <= 0: self-locking, Shigley sec. 8-2).
"""

import math
from dataclasses import replace

import pytest
from openpyxl import load_workbook

from leadscrew.export import export_case
from leadscrew.sizing import size_axis
from test_excel_calculation import Book
from test_export import case, purchase_list, recalc, recalc_gnumeric, reports_of, axes_of, \
    set_input


@pytest.fixture(scope="module")
def thk(tmp_path_factory):
    return Book(export_case(case("thk_transfer"), tmp_path_factory.mktemp("p") / "thk.xlsx"))


def field(book, name, col=3):
    """The formula of field ``name`` of the Purchasing sheet (first axis)."""
    ws = book.wb["Purchasing"]
    return ws.cell(purchase_rows(ws)[name], col).value


def evaluate(book, name, **given):
    return book.evaluate_formula(field(book, name), "Purchasing", **given)


def test_the_peak_screw_speed_is_shown_in_rpm(thk):
    """v/l = 1/0.040 = 25 rev/s = 2π·25 rad/s, shown as 25·60 = 1500 rpm; 0.5 m/s gives 750."""
    assert evaluate(thk, "peak screw speed", max_screw_speed=2 * math.pi * 25) == \
        pytest.approx(1500, rel=1e-12)
    assert evaluate(thk, "peak screw speed", max_screw_speed=2 * math.pi * 12.5) == \
        pytest.approx(750, rel=1e-12)


def test_the_preload_is_asked_as_a_fraction_of_ca(thk):
    """400 N on Ca = 5400 N: 400/5400 = 7.41 %; no dynamic rating, no fraction."""
    assert evaluate(thk, "preload / Ca", screw_preload=400.0, screw_dynamic_rating=5400.0) == \
        pytest.approx(400 / 5400, rel=1e-12)
    assert evaluate(thk, "preload / Ca", screw_preload=400.0, screw_dynamic_rating="") == ""


@pytest.mark.parametrize("supports, drive, far", [
    ("fixed-supported", "fixed bearing", "support bearing"),
    ("fixed-free", "fixed bearing", "no bearing"),
    ("supported-supported", "support bearing", "support bearing"),
])
def test_the_journals_follow_the_speed_supports(thk, supports, drive, far):
    got_drive = evaluate(thk, "drive-end journal", inst_speed_supports=supports)
    got_far = evaluate(thk, "far-end journal", inst_speed_supports=supports)
    assert got_drive.startswith("per drawing; journal for: " + drive), got_drive
    assert got_far.startswith("per drawing; journal for: " + far), got_far


def test_self_locking_and_the_brake_follow_the_back_driving_efficiency(thk):
    """η2 <= 0: self-locking, no brake needed to hold; η2 > 0 on a vertical axis: a brake."""
    assert evaluate(thk, "self-locking", back_efficiency=-0.2).startswith("yes")
    assert evaluate(thk, "self-locking", back_efficiency=0.0).startswith("yes")
    assert evaluate(thk, "self-locking", back_efficiency=0.85).startswith("no")
    assert evaluate(thk, "brake", axis_orientation="horizontal", back_efficiency=0.85) == \
        "not needed (horizontal axis)"
    assert evaluate(thk, "brake", axis_orientation="vertical-up",
                    back_efficiency=-0.2).startswith("not needed to hold")
    held = evaluate(thk, "brake", axis_orientation="vertical-up", back_efficiency=0.85)
    assert not held.startswith("not needed"), held


def test_the_sizing_status_says_ready_only_when_every_check_passes(thk):
    ready = evaluate(thk, "sizing status")
    assert ready == "READY: all 11 checks pass"
    assert evaluate(thk, "sizing status", passed="NO").startswith("NOT READY")


# --- the Purchasing sheet: a request for quotation --------------------------------------------
#: every field a ball-screw RFQ needs, in every workbook with a ball screw
RFQ_FIELDS = (
    "sizing status", "governing check", "least margin", "maker", "designation", "screw type",
    "nominal size (catalogue)", "shaft outer diameter", "lead", "starts", "hand of thread",
    "thread length", "overall length", "material", "heat treatment", "surface",
    "rating basis", "catalogue Ca", "required Ca", "catalogue C0a", "required C0a",
    "catalogue entry", "nut type", "flange shape and orientation", "wipers / seals",
    "preload class", "preload", "preload / Ca", "preload torque", "backlash of the nut",
    "allowed backlash", "accuracy class", "ep over the stroke", "v300",
    "required positioning accuracy", "drive-end journal", "far-end journal", "end drawing no.",
    "bearing arrangement", "support units", "end supports (buckling / speed)",
    "peak axial load", "mean axial load", "peak screw speed", "mean screw speed",
    "peak linear speed", "stroke", "required life", "rating life", "orientation",
    "self-locking", "brake", "holding torque", "lubricant", "relubrication interval",
    "quantity per machine", "spares", "required date", "RFQ number", "buyer contact",
    "engineering approval")
#: what a lead-screw (Acme, trapezoidal) supplier needs instead of the ball-nut ratings
THREAD_FIELDS = ("nut load rating", "nut material", "thread form and class")
BALL_ONLY = ("catalogue Ca", "required Ca", "catalogue C0a", "required C0a", "preload class",
             "preload", "preload / Ca", "preload torque", "rating life")
#: Purchasing fields that follow an input or a computed quantity: (field, a defined name the
#: formula must reference, without the axis prefix)
LIVE = (("designation", "screw_designation"), ("screw type", "screw_kind"),
        ("maker", "rfq_catalogue_row"), ("nominal size (catalogue)", "rfq_catalogue_row"),
        ("shaft outer diameter", "screw_nominal_diameter"), ("lead", "screw_lead"),
        ("starts", "screw_starts"), ("overall length", "screw_length"),
        ("material", "screw_material"), ("catalogue Ca", "screw_dynamic_rating"),
        ("catalogue C0a", "screw_static_rating"), ("required Ca", "required_dynamic_rating"),
        ("required C0a", "required_static_rating"), ("preload class", "screw_preload_method"),
        ("preload", "screw_preload"), ("preload torque", "preload_torque"),
        ("backlash of the nut", "screw_backlash"), ("allowed backlash", "req_backlash"),
        ("accuracy class", "screw_accuracy_grade"), ("ep over the stroke", "profile_stroke"),
        ("v300", "screw_accuracy_grade"), ("required positioning accuracy", "req_accuracy"),
        ("drive-end journal", "inst_speed_supports"), ("far-end journal", "inst_speed_supports"),
        ("bearing arrangement", "inst_speed_supports"),
        ("end supports (buckling / speed)", "inst_buckling_supports"),
        ("peak axial load", "peak_force"), ("mean axial load", ("equivalent_load", "rms_force")),
        ("peak screw speed", "max_screw_speed"), ("mean screw speed", ("mean_screw_speed", "phase_distance")),
        ("peak linear speed", "move_peak_speed"), ("stroke", "profile_stroke"),
        ("required life", "req_life_hours"), ("rating life", "life_hours"),
        ("orientation", "axis_orientation"), ("self-locking", "back_efficiency"),
        ("brake", "axis_orientation"), ("sizing status", "passed"),
        ("governing check", "governing"), ("nut material", "screw_nut_material"),
        ("thread form and class", "screw_kind"), ("nut load rating", "screw_nut_rating"))
BUYER = ("hand of thread", "thread length", "heat treatment", "surface",
         "flange shape and orientation", "wipers / seals", "end drawing no.", "support units",
         "lubricant", "relubrication interval", "spares", "required date", "RFQ number",
         "buyer contact", "engineering approval")


def purchase_rows(ws):
    """{field: row} of the Purchasing sheet (the field's name is the first line of column A)."""
    return {str(r[0].value).split("\n")[0]: r[0].row for r in ws.iter_rows(min_row=6)
            if r[0].value}

def test_purchasing_is_a_request_for_quotation_of_live_formulas(tmp_path):
    """Every RFQ field is there; what comes from an input or a computed quantity is a formula
    of that input's or quantity's defined name (no fixed text that goes stale); the fields
    nobody knows yet are yellow blanks; an Acme screw gets a lead-screw supplier's fields."""
    for name in ("machine_xyz", "vertical_axis", "article_acme"):
        c = case(name)
        wb = load_workbook(export_case(c, tmp_path / f"{name}.xlsx"))
        ws = wb["Purchasing"]
        rows = purchase_rows(ws)
        ball = all(a.screw.kind == "ball" for a in c.axes.values())
        wanted = RFQ_FIELDS if ball else tuple(f for f in RFQ_FIELDS if f not in BALL_ONLY)
        if all(a.axis.orientation == "horizontal" for a in c.axes.values()):
            wanted = tuple(f for f in wanted if f != "holding torque")   # the brake row says so
        missing = [f for f in wanted if f not in rows]
        assert not missing, (name, missing)
        if ball:
            assert not set(THREAD_FIELDS) & set(rows) - {"nut material"}, name
        else:
            assert set(THREAD_FIELDS) <= set(rows) and not set(BALL_ONLY) & set(rows), name
        for j, (title, a) in enumerate(c.axes.items()):
            pre = f"{title}_" if c.machine else ""
            col = 3 + j
            for fld, ref in LIVE:
                if fld not in rows:
                    continue
                cell = ws.cell(rows[fld], col)
                refs = [r for r in ((ref,) if isinstance(ref, str) else ref)
                        if pre + r in wb.defined_names]
                if not refs:
                    # a quantity this axis does not have (no life asked, a thread nut)
                    assert cell.data_type == "s" or "n/a" in str(cell.value), (name, fld)
                    continue
                assert cell.data_type == "f", (name, title, fld, cell.value)
                assert pre + refs[0] in cell.value, (name, title, fld, cell.value)
            for fld in BUYER:
                cell = ws.cell(rows[fld], col if fld not in ("RFQ number", "buyer contact",
                                                             "engineering approval") else 3)
                assert cell.value in (None, ""), (name, fld, cell.value)
                assert cell.fill.fgColor.rgb.endswith("FFF9C4"), (name, fld)
        # the units follow the Inputs' unit system (a formula of it, not fixed text)
        unit = ws.cell(rows["lead"], 2).value
        assert unit.startswith("=") and "units" in unit
        assert ws["A4"].value.startswith("=") and "passed" in ws["A4"].value
        assert "RFQ catalogue" in wb.sheetnames and wb["RFQ catalogue"].sheet_state == "hidden"

def _purchase_after(tmp_path, path, engine):
    book = recalc(tmp_path, path)[0] if engine == "libreoffice" else recalc_gnumeric(tmp_path,
                                                                                      path)
    wb = load_workbook(book, data_only=True)
    return wb, purchase_list(wb["Purchasing"])

@pytest.mark.external
def test_purchasing_follows_edited_inputs_in_both_engines(tmp_path):
    """Edit the designation, the preload and the length on the Inputs sheet: after a
    recalculation in LibreOffice and in Gnumeric the RFQ shows the new order code, its maker
    and catalogue size, the new preload and its drag torque (the library's), the new length,
    and says the ratings of the Inputs are not those the catalogue lists for the new code."""
    c = case("vertical_axis")
    a = c.axis()
    wb = load_workbook(export_case(c, tmp_path / "v.xlsx"))
    set_input(wb, "screw_designation", "HIWIN R32-10K5-FSCDIN")
    set_input(wb, "screw_preload", 400)                      # N
    set_input(wb, "screw_length", 800)                       # mm
    set_input(wb, "screw_accuracy_grade", "5")
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    screw = replace(a.screw, designation="HIWIN R32-10K5-FSCDIN", preload=400.0, length=0.8,
                    accuracy_grade="5")
    rep = size_axis(a.axis, a.profile, screw, a.installation, a.motor, a.requirements)
    from leadscrew.accuracy import lead_deviation
    for engine in ("libreoffice", "gnumeric"):
        book, got = _purchase_after(tmp_path, edited, engine)
        assert got["designation"] == ["HIWIN R32-10K5-FSCDIN"], engine
        assert got["maker"] == ["HIWIN"], engine
        assert got["nominal size (catalogue)"] == ["R32: nominal 32 mm"], engine
        assert "differ from the catalogue" in got["catalogue entry"][0], engine
        assert got["preload"] == pytest.approx([400.0]), engine
        assert got["preload / Ca"] == pytest.approx([400.0 / a.screw.dynamic_rating]), engine
        assert got["preload torque"] == pytest.approx(
            [rep.quantities["preload_torque"][0]], rel=1e-9), engine
        assert got["overall length"] == pytest.approx([800.0]), engine
        assert got["accuracy class"] == ["ISO 3408 class 5"], engine
        assert got["ep over the stroke"] == pytest.approx(
            [lead_deviation(a.profile.stroke, "5", "ISO 3408") * 1e6], rel=1e-9), engine
        assert got["v300"] == pytest.approx([23.0]), engine
        assert got["sizing status"][0].startswith("READY" if rep.passed else "NOT READY")

@pytest.mark.external
def test_a_failing_axis_is_not_ready_to_buy_in_both_engines(tmp_path):
    """Gantry X fails its inertia ratio: its column and the sheet's verdict say NOT READY in
    both engines, the passing axes READY; a single axis made to fail its life likewise."""
    c = case("machine_xyz")
    reports = reports_of(axes_of(c))
    assert not reports["X"].passed and reports["Y"].passed and reports["Z"].passed
    path = export_case(c, tmp_path / "xyz.xlsx")
    v = case("vertical_axis")
    wb = load_workbook(export_case(v, tmp_path / "v.xlsx"))
    set_input(wb, "req_life_hours", 1e9)
    failing = tmp_path / "v_fails.xlsx"
    wb.save(failing)
    for engine in ("libreoffice", "gnumeric"):
        book, got = _purchase_after(tmp_path, path, engine)
        x, y, z = got["sizing status"]
        assert x.startswith("NOT READY: fails inertia ratio"), (engine, x)
        assert y.startswith("READY") and z.startswith("READY"), engine
        verdict = book["Purchasing"]["A4"].value
        assert verdict.startswith("NOT READY TO BUY") and "axis X" in verdict, (engine, verdict)
        assert got["governing check"][0] == "inertia ratio"
        assert got["least margin"][0] == pytest.approx(reports["X"].governing.margin, rel=1e-9)
        book, got = _purchase_after(tmp_path, failing, engine)
        assert got["sizing status"][0].startswith("NOT READY: fails rating life"), engine
        assert book["Purchasing"]["A4"].value.startswith("NOT READY TO BUY"), engine

def test_purchasing_states_the_rating_basis_and_the_required_ca_on_it(tmp_path):
    """A ball screw rated per 10^6 inches of travel: the Purchasing sheet says so, and asks
    for the required Ca on that basis (the sizing's ISO value converted back,
    life.rating_on_basis), in the stored values a viewer sees without recalculating."""
    from leadscrew.life import rating_on_basis
    c = case("thk_transfer")
    name, ax = next(iter(c.axes.items()))
    inch_rated = replace(c, axes={name: replace(ax, screw=replace(ax.screw,
                                                                    rating_basis="1e6 in"))})
    for label, cc in (("rev", c), ("in", inch_rated)):
        wb = load_workbook(export_case(cc, tmp_path / f"{label}.xlsx"), data_only=True)
        bought = purchase_list(wb["Purchasing"])
        a = cc.axis()
        rep = a.design.size()
        need = rating_on_basis(rep.quantities["required_dynamic_rating"].value, a.screw.lead,
                               a.screw.rating_basis)
        assert bought["required Ca"][0] == pytest.approx(need, rel=1e-6)        # N (metric)
        assert ("10⁶ inches" in bought["rating basis"][0]) == (label == "in")
    # the inch basis asks for (lead / 1 in)^(1/3) of the ISO value: 40 mm lead -> 1.166
    assert need / rep.quantities["required_dynamic_rating"].value == pytest.approx(
        (0.040 / 0.0254) ** (1 / 3), rel=1e-12)
