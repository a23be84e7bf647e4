"""The Excel workbook: its live formulas recalculated by LibreOffice equal the library's values.

LibreOffice returns values rounded to 15 significant digits, so values are compared with a
relative tolerance of 1e-9.
"""

import math
import os
import subprocess
from dataclasses import replace
from pathlib import Path

import pytest
from openpyxl import load_workbook

from conftest import needs_program
from leadscrew.case_writer import dump_case
from leadscrew.cases import load_case
from leadscrew.data import data_dir
from leadscrew.errors import InputError
from leadscrew.export import (export_axes, export_case, read_case,
                              read_inputs)
from leadscrew.sizing import size_axis

CASES = Path(data_dir()) / "cases"
RECALC_PROFILE = """<?xml version="1.0" encoding="UTF-8"?>
<oor:items xmlns:oor="http://openoffice.org/2001/registry"
 xmlns:xs="http://www.w3.org/2001/XMLSchema" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
<item oor:path="/org.openoffice.Office.Calc/Formula/Load"><prop oor:name="OOXMLRecalcMode"
 oor:op="fuse"><value>0</value></prop></item>
</oor:items>
"""


ALL_CASES = ["thk_transfer", "article_acme", "vertical_axis", "teaching", "machine_xyz"]


def case(name):
    return load_case(CASES / f"{name}.toml")


def axes_of(c):
    return {n: (a.axis, a.profile, a.screw, a.installation, a.motor, a.requirements)
            for n, a in c.axes.items()}


def recalc(tmp_path, *paths):
    """Recalculate workbooks with LibreOffice (private profile, always recalc); new paths."""
    soffice = needs_program("soffice")
    profile = tmp_path / "lo-profile"
    (profile / "user").mkdir(parents=True, exist_ok=True)
    (profile / "user" / "registrymodifications.xcu").write_text(RECALC_PROFILE)
    out = tmp_path / "recalc"
    out.mkdir(exist_ok=True)
    subprocess.run([soffice, f"-env:UserInstallation=file://{profile}", "--headless",
                    "--convert-to", "xlsx", "--outdir", str(out), *map(str, paths)],
                   check=True, capture_output=True, timeout=180)
    return [out / Path(p).name for p in paths]


def recalc_gnumeric(tmp_path, path):
    """Recalculate a workbook with Gnumeric (``ssconvert --recalc``): the second engine."""
    ssconvert = needs_program("ssconvert")
    out = tmp_path / "gnumeric"
    out.mkdir(exist_ok=True)
    target = out / Path(path).name
    env = dict(os.environ, HOME=str(out))
    subprocess.run([ssconvert, "--recalc", str(path), str(target)], check=True,
                   capture_output=True, timeout=180, env=env)
    return target


class ExampleBooks:
    """Each example case exported once, and recalculated once by each engine when first asked
    (LibreOffice converts every book in one run): the expensive set-up the tests share."""

    def __init__(self, folder):
        self.folder = folder
        self._paths, self._lo, self._gnumeric = {}, None, {}

    def path(self, name):
        """The exported workbook of example ``name`` (not to be edited: copy it first)."""
        if not self._paths:
            for n in ALL_CASES:
                self._paths[n] = export_case(case(n), self.folder / f"{n}.xlsx")
        return self._paths[name]

    def libreoffice(self, name):
        """The workbook as LibreOffice recalculated it."""
        if self._lo is None:
            paths = [self.path(n) for n in ALL_CASES]
            self._lo = dict(zip(ALL_CASES, recalc(self.folder / "lo", *paths)))
        return self._lo[name]

    def gnumeric(self, name):
        """The workbook as Gnumeric recalculated it."""
        if name not in self._gnumeric:
            self._gnumeric[name] = recalc_gnumeric(self.folder, self.path(name))
        return self._gnumeric[name]


@pytest.fixture(scope="module")
def books(tmp_path_factory):
    return ExampleBooks(tmp_path_factory.mktemp("example-books"))


def governing_rows(wb, prefix=""):
    """The rows of a recalculated Checks sheet marked governing."""
    ws = cell_of(wb, prefix + "governing").parent
    return [r[0].value for r in ws.iter_rows(min_row=5) if r[7].value == "governing"]


def cell_of(wb, name):
    (sheet, ref), = wb.defined_names[name].destinations
    return wb[sheet][ref.replace("$", "")]


def compare(wb, reports, prefix=lambda name: "", new_checks=(), new_quantities=()):
    """Every named quantity and check margin of each report against the recalculated book.

    ``new_checks``, ``new_quantities``: checks and quantities that an edit brought in (the
    rows are laid out at export: issue 19)."""
    compared = 0
    for axis_name, rep in reports.items():
        pre = prefix(axis_name)
        for key, (value, kind, text) in rep.quantities.items():
            if key in new_quantities:
                continue
            got = cell_of(wb, pre + key).value
            if isinstance(value, str):
                assert got == value, (pre + key, got, value)
            else:
                assert isinstance(got, (int, float)), (pre + key, got)
                assert math.isclose(got, value, rel_tol=1e-9, abs_tol=1e-300), \
                    (pre + key, got, value)
            compared += 1
        for ck in rep.checks:
            if ck.limit is None or ck.key in new_checks:
                continue
            got = cell_of(wb, f"{pre}margin_{ck.key}").value
            assert math.isclose(got, ck.margin, rel_tol=1e-9, abs_tol=1e-12), (ck.key, got)
            compared += 1
        rated = [ck for ck in rep.checks if ck.limit is not None and ck.key not in new_checks]
        assert cell_of(wb, pre + "governing").value == min(rated, key=lambda k: k.margin).key
        passed = all(ck.passed is not False for ck in rep.checks if ck.key not in new_checks)
        assert cell_of(wb, pre + "passed").value == ("yes" if passed else "NO")
    return compared


def reports_of(axes):
    return {n: size_axis(*objs) for n, objs in axes.items()}


def set_input(wb, name, value):
    """Type ``value`` (display units) into the Inputs cell of input ``name``."""
    cell = cell_of(wb, name)
    assert cell.parent.title.endswith("Inputs"), f"{name} is not an input: {cell.parent.title}"
    cell.parent.cell(cell.row, 3).value = value


def purchase_list(ws):
    """The Purchasing sheet as {field: [value per axis]} (the axis titles under 'axis')."""
    out = {"axis": [c.value for c in ws[5][2:]]}
    for row in ws.iter_rows(min_row=6):
        if row[0].value and ws.cell(row[0].row, 3).value is not None:
            out[str(row[0].value).split("\n")[0]] = [c.value for c in row[2:]]
    return out


@pytest.mark.external
def test_thk_workbook_formulas_equal_the_library(books):
    c = case("thk_transfer")
    wb = load_workbook(books.libreoffice("thk_transfer"), data_only=True)
    assert compare(wb, reports_of(axes_of(c))) >= 40
    # THK's published chain (THK General Catalog, Ball Screw, selection example "High-speed
    # Transfer Equipment"): 15,500 N buckling, 225 N equivalent load
    assert cell_of(wb, "buckling_load").value == pytest.approx(15_500, rel=0.01)
    assert cell_of(wb, "equivalent_load").value == pytest.approx(225, rel=0.01)


@pytest.mark.parametrize("name", ["article_acme", "vertical_axis", "teaching"])
@pytest.mark.external
def test_other_cases_equal_the_library(books, name):
    c = case(name)
    wb = load_workbook(books.libreoffice(name), data_only=True)
    assert compare(wb, reports_of(axes_of(c))) > 20


@pytest.mark.external
def test_changed_inputs_recalculate_like_the_library(tmp_path):
    """Edit inputs as a reviewer would; the recalculated book equals size_axis on them."""
    path = export_case(case("thk_transfer"), tmp_path / "thk.xlsx")
    wb = load_workbook(path)
    set_input(wb, "axis_mass", 120)                      # kg
    set_input(wb, "profile_stroke", 800)                 # mm
    set_input(wb, "axis_guide_resistance", 25)           # N
    set_input(wb, "axis_external_out_run", 150)          # N, a process force
    set_input(wb, "inst_buckling_supports", "fixed-supported")
    set_input(wb, "inst_form", "article")
    set_input(wb, "inst_convention", "article")
    set_input(wb, "screw_efficiency", None)              # from the ball's lead angle
    set_input(wb, "screw_preload", 200)                  # N
    set_input(wb, "req_equivalent_load_method", "all-phase")
    set_input(wb, "req_reliability", 0.95)
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    axes = read_inputs(edited)
    axis, profile, screw, inst, motor, req = axes["THK high-speed transfer axis (WTF2040-2)"] \
        if "THK high-speed transfer axis (WTF2040-2)" in axes else next(iter(axes.values()))
    assert axis.mass == pytest.approx(120) and profile.stroke == pytest.approx(0.8)
    assert inst.form == "article" and screw.efficiency is None
    reports = reports_of(axes)
    out = load_workbook(recalc(tmp_path, edited)[0], data_only=True)
    # the preload's check rows (and the lift-off load) appear only in a workbook exported
    # with a preload
    assert compare(out, reports, new_checks={"preload", "preload_lift_off"},
                   new_quantities={"preload_lost_load"}) >= 40


@pytest.mark.external
def test_machine_workbook_names_and_formulas(books):
    c = case("machine_xyz")
    wb = load_workbook(books.path("machine_xyz"))
    for ax in "XYZ":
        for sheet in ("Inputs", "Calculation", "Checks"):
            assert f"{ax} {sheet}" in wb.sheetnames
        assert f"{ax}_peak_force" in wb.defined_names
        assert f"{ax}_screw_lead" in wb.defined_names
    assert "peak_force" not in wb.defined_names
    assert purchase_list(wb["Purchasing"])["axis"] == ["axis X", "axis Y", "axis Z"]
    rec = load_workbook(books.libreoffice("machine_xyz"), data_only=True)
    compare(rec, reports_of(axes_of(c)), prefix=lambda n: f"{n}_")
    bought = purchase_list(rec["Purchasing"])
    assert bought["designation"] == [a.screw.designation for a in c.axes.values()]
    assert bought["lead"] == pytest.approx([a.screw.lead * 1e3 for a in c.axes.values()])
    assert bought["required Ca"] == pytest.approx(
        [rep.quantities["required_dynamic_rating"][0] for rep in reports_of(axes_of(c)).values()])


def test_candidates_and_purchasing(tmp_path):
    c = case("thk_transfer")
    cands = [{"designation": "=EVIL()", "lead [mm]": 40.0, "margin": 0.5},
             {"designation": "WTF2550", "lead [mm]": 50.0, "margin": 0.7}]
    wb = load_workbook(export_case(c, tmp_path / "c.xlsx", candidates=cands))
    ws = wb["Candidates"]
    values = [cell.value for row in ws.iter_rows() for cell in row]
    assert "=EVIL()" in values and 50.0 in values
    p = wb["Purchasing"]
    bought = purchase_list(p)
    for h in ("designation", "lead", "drive-end journal", "far-end journal", "required Ca",
              "required C0a", "quantity per machine"):
        assert h in bought
    # the case's name, revision and quantity come from the case block (read back by read_case)
    assert "case_meta" in bought["quantity per machine"][0]
    assert '"revision",case_meta' in p["A2"].value
    # one column per axis: it prints one page wide, portrait
    assert p.max_column == 3 and p.page_setup.orientation == "portrait"


@pytest.mark.external
def test_read_case_of_an_edited_workbook_reloads_as_the_recalculated_book(tmp_path):
    """Edit inputs, read_case, dump_case, load_case: the reloaded case's size_axis reports equal
    the edited workbook as LibreOffice recalculates it."""
    c = case("thk_transfer")
    path = export_case(c, tmp_path / "thk.xlsx")
    wb = load_workbook(path)
    set_input(wb, "axis_mass", 95)                             # kg
    set_input(wb, "inst_buckling_supports", "fixed-supported")
    set_input(wb, "inst_speed_supports", "supported-supported")
    set_input(wb, "screw_designation", "WTF2040 (re-quoted)")
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    back = read_case(edited)
    assert (back.name, back.revision, back.date, back.units, back.quantity, back.notes,
            back.machine) == (c.name, c.revision, c.date, c.units, c.quantity, c.notes,
                              c.machine)
    assert back.axis().selection == c.axis().selection
    toml = dump_case(back, tmp_path / "edited.toml")
    text = toml.read_text()
    assert 'mass = "95 kg"' in text and 'speed_supports = "supported-supported"' in text
    again = load_case(toml)
    ax = again.axis()
    assert ax.axis.mass == 95 and ax.installation.buckling_supports == "fixed-supported"
    assert ax.screw.designation == "WTF2040 (re-quoted)"
    reports = {n: again.report(n) for n in again.axes}
    out = load_workbook(recalc(tmp_path, edited)[0], data_only=True)
    assert compare(out, reports) >= 40


def _held_axes():
    """A vertical Acme axis (self-locking, stiff nut and bearings, backlash required) and the
    vertical ball-screw axis with a nut stiffness only."""
    acme, ball = case("article_acme").axis(), case("vertical_axis").axis()
    a = (replace(acme.axis, orientation="vertical-up"), acme.profile,
         replace(acme.screw, nut_stiffness=200e6, backlash=50e-6),
         replace(acme.installation, bearing_stiffness=500e6), acme.motor,
         replace(acme.requirements, backlash=10e-6))
    b = (ball.axis, ball.profile, replace(ball.screw, nut_stiffness=300e6), ball.installation,
         ball.motor, ball.requirements)
    return {"A": a, "B": b}


@pytest.mark.external
def test_holding_locking_backlash_and_stiffness_are_live(tmp_path):
    axes = _held_axes()
    reports = reports_of(axes)
    assert reports["A"].quantities["self_locking"][0] == "yes"
    assert reports["A"].quantities["holding_torque"][0] == 0
    assert reports["B"].quantities["self_locking"][0] == "no"
    assert reports["B"].quantities["holding_torque"][0] > 0
    assert reports["A"].quantities["flank_held"][0] == "positive"
    assert {"axial_stiffness"} <= set(reports["A"].quantities) & set(reports["B"].quantities)
    path = export_axes(tmp_path / "held.xlsx", axes, dict(units="inch", machine=True))
    wb = load_workbook(path)
    for ax in "AB":
        for key in ("flank_held", "self_locking", "holding_torque", "axial_stiffness"):
            assert cell_of(wb, f"{ax}_{key}").data_type == "f", (ax, key)
    out = load_workbook(recalc(tmp_path, path)[0], data_only=True)
    assert compare(out, reports, prefix=lambda n: f"{n}_") > 60
    # edit the Acme axis: little thread friction back-drives it; a hard stop reverses the
    # load on the nut (backlash appears); no bearing stiffness
    set_input(wb, "A_screw_friction", 0.01)
    set_input(wb, "A_profile_acceleration", 600)            # in/s², above g
    set_input(wb, "A_inst_bearing_stiffness", None)
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    back = read_inputs(edited)
    new = reports_of(back)
    assert new["A"].quantities["self_locking"][0] == "no"
    assert new["A"].quantities["holding_torque"][0] > 0
    assert new["A"].quantities["flank_held"][0] == "none"
    assert new["A"].check("backlash").passed is False
    out = load_workbook(recalc(tmp_path, edited)[0], data_only=True)
    assert compare(out, new, prefix=lambda n: f"{n}_") > 60
    assert cell_of(out, "A_margin_backlash").value < 0


@pytest.mark.external
def test_accuracy_budget_is_live_for_every_class_and_band(tmp_path):
    """The lead deviation is looked up on the Tables sheet by standard, grade and travel band:
    edit the class and the stroke (a band's upper edge, the next band, a transport class, an
    alias of the standard, no standard), the recalculated budget equals the library's."""
    z = case("vertical_axis").axis()
    stiff = {"Z": (z.axis, z.profile, replace(z.screw, nut_stiffness=300e6), z.installation,
                   z.motor, z.requirements)}
    base = export_axes(tmp_path / "base.xlsx", stiff, dict(units="metric", machine=True))
    edits = {   # file: (inputs typed, expected ep [um] of the class at that stroke)
        "as_exported": ({}, None),
        "c5_upper_edge": ({"Z_screw_accuracy_grade": "C5", "Z_screw_accuracy_standard":
                           "JIS B1192"}, 25),                        # 400 mm: band 315-400
        "c5_next_band": ({"Z_screw_accuracy_grade": "C5", "Z_screw_accuracy_standard": "jis",
                          "Z_profile_stroke": 450}, 27),             # 450 mm: band 400-500
        "iso5_no_standard": ({"Z_screw_accuracy_grade": "5", "Z_screw_accuracy_standard": None,
                              "Z_profile_stroke": 300, "Z_req_delta_t": -3}, 23),
        "transport_t5": ({"Z_screw_accuracy_grade": "T5", "Z_screw_accuracy_standard":
                          "ISO 3408-3", "Z_inst_bearing_stiffness": 400}, 400 / 300 * 23),
    }
    paths = []
    for name, (inputs, _) in edits.items():
        wb = load_workbook(base)
        for key, value in inputs.items():
            set_input(wb, key, value)
        wb.save(tmp_path / f"{name}.xlsx")
        paths.append(tmp_path / f"{name}.xlsx")
    for (name, (inputs, ep)), out in zip(edits.items(), recalc(tmp_path, *paths)):
        reports = reports_of(read_inputs(tmp_path / f"{name}.xlsx"))
        rep = reports["Z"]
        assert rep.quantities["elastic_deflection"][0] > 0, name
        wb = load_workbook(out, data_only=True)
        assert compare(wb, reports, prefix=lambda n: f"{n}_") >= 45, name
        assert cell_of(wb, "Z_positioning_error").value == pytest.approx(
            rep.check("accuracy").value, rel=1e-9)
        if ep is not None:
            assert cell_of(wb, "Z_lead_deviation").value == pytest.approx(ep * 1e-6, rel=1e-9)
            assert cell_of(wb, "Z_accuracy_class_rows").value == 1


@pytest.mark.external
def test_critical_speed_under_axial_load_is_live(tmp_path):
    """The reader's letter in the book: P_cr of the speed span, N_c under the peak force and
    the critical-speed limit follow the yes/no input, the supports and the span like the
    library; where the library leaves the loaded speed out the book says why."""
    c = case("thk_transfer")
    ax = c.axis()
    on = replace(c, axes={next(iter(c.axes)): replace(ax, installation=replace(
        ax.installation, axial_load_on_whirl=True))})
    path = export_case(on, tmp_path / "on.xlsx")
    assert read_case(path).axis().installation.axial_load_on_whirl is True
    edits = {"on": {}, "off": {"inst_axial_load_on_whirl": "no"},
             "pinned": {"inst_speed_supports": "supported-supported"},     # no THK factor
             "article": {"inst_speed_supports": "supported-supported", "inst_form": "article",
                         "inst_convention": "article"},
             # F >= P_cr; the inertia blank (a solid cylinder of the 30 m screw: the
             # catalogue's 1 m value is refused for it)
             "long": {"inst_speed_span": 30_000, "screw_length": 30_000,
                      "screw_inertia_given": None}}
    paths = []
    for label, values in edits.items():
        wb = load_workbook(path)
        for name, value in values.items():
            set_input(wb, name, value)
        paths.append(tmp_path / f"{label}.xlsx")
        wb.save(paths[-1])
    books = recalc(tmp_path, *paths)
    for label, edited, book in zip(edits, paths, books):
        axes = read_inputs(edited)
        reports = reports_of(axes)
        rep = next(iter(reports.values()))
        out = load_workbook(book, data_only=True)
        assert compare(out, reports) >= 40, label
        limit = rep.check("critical_speed").limit
        assert cell_of(out, "critical_speed_limit").value == pytest.approx(limit, rel=1e-9)
        if label in ("on", "article"):
            assert limit < rep.quantities["allowable_speed"][0]
        else:
            assert limit == rep.quantities["allowable_speed"][0]
        if label == "pinned":
            assert "critical_speed_loaded" not in rep.quantities
            assert "no buckling factor" in cell_of(out, "critical_speed_loaded").value
        if label == "long":
            assert "critical_speed_loaded" not in rep.quantities
            assert "not below P_cr" in cell_of(out, "critical_speed_loaded").value
    wb = load_workbook(path)
    set_input(wb, "inst_axial_load_on_whirl", "maybe")
    wb.save(paths[0])
    with pytest.raises(InputError, match="must be 'yes' or 'no'"):
        read_case(paths[0])


@pytest.mark.external
@pytest.mark.parametrize("name", ["thk_transfer", "article_acme", "vertical_axis", "teaching",
                                  "machine_xyz"])
def test_gnumeric_and_libreoffice_agree_with_the_library(books, name):
    """A second opinion on every number: both spreadsheet engines recalculate the exported book
    and each equals the library on every named quantity, margin, governing check and verdict,
    with exactly one row marked governing."""
    c = case(name)
    reports = reports_of(axes_of(c))
    prefix = (lambda n: f"{n}_") if c.machine else (lambda n: "")
    for book in (books.libreoffice(name), books.gnumeric(name)):
        wb = load_workbook(book, data_only=True)
        assert compare(wb, reports, prefix) > 20, book
        for axis_name, rep in reports.items():
            assert governing_rows(wb, prefix(axis_name)) == [rep.governing.name], book


@pytest.mark.external
def test_a_zero_limit_and_a_zero_margin_agree_everywhere(tmp_path):
    """A required backlash of 0 with a zero-backlash nut passes (margin 0) in the report, the
    notebook's table and the workbook; THK's resolution check sits exactly at its limit."""
    from leadscrew.views import Row
    c = case("thk_transfer")
    ax = c.axis()
    objs = (ax.axis, ax.profile, replace(ax.screw, backlash=0.0), ax.installation, ax.motor,
            replace(ax.requirements, backlash=0.0))
    rep = size_axis(*objs)
    ck = rep.check("backlash")
    assert ck.margin == 0.0 and ck.passed
    assert Row(ck.name, ck.value, ck.kind, ck.limit, ck.sense).ok is True
    assert rep.check("resolution").margin == 0.0
    path = export_axes(tmp_path / "zero.xlsx", {"main": objs}, {"name": "zero"})
    wb = load_workbook(recalc(tmp_path, path)[0], data_only=True)
    compare(wb, {"main": rep})
    assert governing_rows(wb) == [rep.governing.name]


@pytest.mark.external
def test_a_tampered_workbook_is_refused_naming_the_cell_never_read_differently(tmp_path):
    """Each Inputs cell of an exported workbook set to a value it must not hold: read-back
    raises an InputError naming the cell (TRUE is no 1 kg, a date no number, 2.5 no number of
    starts, -5 no mass), or reads exactly what the cell says; never another exception."""
    import datetime as dt
    c = case("vertical_axis")
    path = export_case(c, tmp_path / "v.xlsx")
    wb = load_workbook(path)
    ws = wb["Inputs"]
    rows = [r[0].row for r in ws.iter_rows(min_row=6) if r[6].value and "." in str(r[6].value)]
    outcomes, wrong = {}, []
    hostile = (True, dt.date(2020, 1, 1), "x", -5, 2.5, 1e308)
    by_key = {ws.cell(r, 7).value: r for r in rows}
    # each cell one bad value in turn (the reads cost 0.2 s each), and the known traps
    trials = [(r, hostile[k % len(hostile)]) for k, r in enumerate(rows)]
    trials += [(by_key["axis.mass"], True), (by_key["axis.mass"], -5),
               (by_key["screw.starts"], 2.5), (by_key["screw.lead"], dt.date(2020, 1, 1))]
    for row, bad in trials:
        key = ws.cell(row, 7).value
        old = ws.cell(row, 3).value
        ws.cell(row, 3).value = bad
        target = tmp_path / "t.xlsx"
        wb.save(target)
        ws.cell(row, 3).value = old
        try:
            back = read_case(target)
        except InputError as err:
            outcomes["InputError"] = outcomes.get("InputError", 0) + 1
            if f"C{row}" not in str(err) and "Inputs" not in str(err):
                wrong.append(f"{key}={bad!r}: message names no cell: {err}")
            continue
        except Exception as err:                 # noqa: BLE001 - what the test counts
            wrong.append(f"{key}={bad!r}: {type(err).__name__}: {err}")
            continue
        outcomes["read"] = outcomes.get("read", 0) + 1
        if isinstance(bad, (bool, dt.date)):
            wrong.append(f"{key}={bad!r} was read as a value")
        if key == "screw.starts" and bad == 2.5:
            wrong.append("2.5 starts were read")
        assert back.axis().axis.mass > 0
    print("\ntampered Inputs cells:", outcomes)
    assert not wrong, "\n".join(wrong[:30])


# ---------------------------------------------------------------------------------- stored values


def formula_cells(path):
    """{(sheet, cell): formula} of every formula in a workbook."""
    wb = load_workbook(path)
    return {(ws.title, c.coordinate): c.value for ws in wb for row in ws.iter_rows()
            for c in row if c.data_type == "f"}


def stored_xml_cells(path):
    """{(sheet, cell): (type attribute, stored <v> text or None)} of every formula cell,
    straight from the sheets' XML."""
    import re
    import zipfile
    wb = load_workbook(path)
    out = {}
    with zipfile.ZipFile(path) as z:
        for k, ws in enumerate(wb.worksheets, 1):
            xml = z.read(f"xl/worksheets/sheet{k}.xml").decode()
            for m in re.finditer(r'<c r="([A-Z]+\d+)"([^>]*)><f>.*?</f>(.*?)</c>', xml, re.S):
                t = re.search(r'\bt="(\w+)"', m.group(2))
                v = re.fullmatch(r"<v>(.*)</v>", m.group(3), re.S)
                out[(ws.title, m.group(1))] = (t.group(1) if t else "n",
                                               v.group(1) if v else None)
    return out


def same(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)
    return (a if a is not None else "") == (b if b is not None else "")


@pytest.mark.parametrize("name", ALL_CASES)
def test_every_formula_stores_the_librarys_value(tmp_path, name):
    """A reader that does not recalculate sees the numbers: every formula cell of the book
    carries a stored value (a number or a text, never a bare formula), and the named
    quantities, margins and verdicts stored equal the library's."""
    c = case(name)
    path = export_case(c, tmp_path / f"{name}.xlsx")
    formulas = formula_cells(path)
    stored = stored_xml_cells(path)
    assert set(formulas) == set(stored)
    bare = [cell for cell, (t, v) in stored.items() if v is None or (v == "" and t != "str")]
    assert not bare, bare[:10]
    wb = load_workbook(path, data_only=True)
    prefix = (lambda n: f"{n}_") if c.machine else (lambda n: "")
    assert compare(wb, reports_of(axes_of(c)), prefix) > 20
    # the Purchasing sheet shows what the library gives
    ws = wb["Purchasing"]
    p = purchase_list(ws)
    first = next(iter(c.axes.values()))
    assert p["designation"][0] == first.screw.designation
    assert "workbookProtection" not in __import__("zipfile").ZipFile(path).read(
        "xl/workbook.xml").decode()


@pytest.mark.external
@pytest.mark.parametrize("name", ALL_CASES)
def test_stored_values_equal_the_libreoffice_recalculation(books, name):
    """Every stored value (numbers to 1e-9, texts exactly) is what LibreOffice computes from
    the formula beside it: the stored values and the live formulas tell one story."""
    path = books.path(name)
    cells = formula_cells(path)
    mine = load_workbook(path, data_only=True)
    theirs = load_workbook(books.libreoffice(name), data_only=True)
    wrong = [(sheet, ref, mine[sheet][ref].value, theirs[sheet][ref].value)
             for sheet, ref in cells
             if not same(mine[sheet][ref].value, theirs[sheet][ref].value)]
    assert not wrong, wrong[:10]
    assert len(cells) > 500


# ---------------------------------------------------------------------------------- print
def xml_of(path, part):
    import zipfile
    with zipfile.ZipFile(path) as z:
        return z.read(part).decode()


@pytest.mark.parametrize("name", ["thk_transfer", "machine_xyz"])
def test_one_calculation_and_one_checks_sheet_per_axis(tmp_path, name):
    """Each axis has one Calculation sheet, its sections one below the other (page breaks
    only before a section's heading), and one Checks sheet: the checks from row 5 (the
    Purchasing sheet reads them there), the phase table under them and the two charts side
    by side inside the print area, the data they plot below it."""
    from openpyxl.utils import column_index_from_string
    c = case(name)
    wb = load_workbook(export_case(c, tmp_path / f"{name}.xlsx"))
    prefixes = [f"{n} " for n in c.axes] if c.machine else [""]
    assert [s for s in wb.sheetnames if not s.endswith(("Inputs", "Candidates"))] == \
        ["Purchasing"] + [p + s for p in prefixes for s in ("Calculation", "Checks")] + \
        ["RFQ catalogue", "Tables"]
    for p, rep in zip(prefixes, reports_of(axes_of(c)).values()):
        ws = wb[p + "Calculation"]
        last = int(ws.print_area.split("$")[-1])
        heads = {r: ws.cell(r, 1).value for r in range(5, last + 1)
                 if ws.cell(r, 1).font.size == 12}
        expected = ["Move", "Thrust", "Speed"] + (["Life"] if "life_hours" in rep.quantities
                                                  else []) + \
            (["Accuracy"] if "positioning_error" in rep.quantities else []) + ["Drive"]
        assert list(heads.values()) == expected
        assert {b.id + 1 for b in ws.row_breaks.brk} <= set(heads)
        assert ws.cell(last, 2).value is not None           # the print ends with a quantity
        ws = wb[p + "Checks"]
        assert [ws.cell(5 + k, 2).value for k in range(len(rep.checks))] == \
            [ck.key for ck in rep.checks]
        phases = [r for r in range(5, ws.max_row + 1)
                  if str(ws.cell(r, 1).value).startswith("Phases")]
        assert phases and phases[0] > 5 + len(rep.checks)
        area = ws.print_area.split("!")[-1].replace("$", "")
        last_col = column_index_from_string(area.split(":")[1].rstrip("0123456789"))
        last_row = int(area.split(":")[1].lstrip("ABCDEFGHIJKLMNOPQRSTUVWXYZ"))
        assert len(ws._charts) == 2
        for ch in ws._charts:
            frm, to = ch.anchor._from, ch.anchor.to
            assert frm.row > phases[0] and to.row <= last_row and to.col <= last_col
        data = [r for r in range(1, ws.max_row + 1) if ws.cell(r, 1).value == "Chart data"]
        assert data and data[0] > last_row


def test_opens_anywhere_fills_protection_and_charts(tmp_path):
    """What Excel reads differently from LibreOffice: a conditional format's solid fill is its
    background colour (bgColor), no empty workbookProtection element, chart lines not
    smoothed (a smoothed permissible-speed curve rises above the DN limit) and the x axis at
    the bottom, the y axis at the left."""
    import re
    path = export_case(case("thk_transfer"), tmp_path / "t.xlsx")
    styles = xml_of(path, "xl/styles.xml")
    dxfs = re.findall(r"<dxf>.*?</dxf>", styles, re.S)
    fills = [d for d in dxfs if "<fill>" in d]
    assert fills and all("<bgColor" in d for d in fills), fills
    assert "workbookProtection" not in xml_of(path, "xl/workbook.xml")
    for k in (1, 2):
        chart = xml_of(path, f"xl/charts/chart{k}.xml")
        series = re.findall(r"<ser>.*?</ser>", chart, re.S)
        assert len(series) == 2 and all('<smooth val="0"' in s for s in series)
        assert re.findall(r'<axPos val="(\w)"', chart) == ["b", "l"]


# --- the package leadscrew.excel ---------------------------------------------------------------

def excel_imports():
    """``[(module file, level, imported module, name)]`` of every ``from ... import`` in the
    package leadscrew.excel, those inside functions included."""
    import ast
    import leadscrew.excel
    out = []
    for path in sorted(Path(leadscrew.excel.__file__).parent.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                out += [(path.name, node.level, node.module or "", a.name) for a in node.names]
    return out


def test_excel_modules_import_no_private_name_of_another():
    """No module of leadscrew.excel imports another module's private (_x) name, of excel/ or
    of the engine: what the modules share (the kernels it writes as formulas among them) is
    public in the module that owns it (tests/test_package.py holds the whole package to it)."""
    found = excel_imports()
    assert len({f for f, *_ in found}) >= 10                   # the package, every module
    assert [(f, m, n) for f, level, m, n in found if n.startswith("_")] == []
    assert not [f for f, level, m, n in found if m == "export"]      # not the old name


def test_excel_modules_are_at_most_about_600_lines():
    import leadscrew.excel
    for path in Path(leadscrew.excel.__file__).parent.glob("*.py"):
        assert len(path.read_text(encoding="utf-8").splitlines()) <= 620, path.name


def test_the_old_module_name_gives_every_public_name():
    """leadscrew.export is leadscrew.excel by its old name, kept for outside users (the
    package's own modules import leadscrew.excel: tests/test_layers.py)."""
    import leadscrew.excel
    import leadscrew.export
    for name in leadscrew.export.__all__:
        assert getattr(leadscrew.export, name) is getattr(leadscrew.excel, name), name
    assert {"export_axes", "export_case", "read_inputs", "read_case", "INPUTS",
            "build_workbook", "PURCHASE_FIELDS"} <= set(leadscrew.export.__all__)

