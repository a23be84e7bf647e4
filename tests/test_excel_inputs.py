"""The Inputs sheet (leadscrew.excel.inputs): one row per field of the input schema, the yellow
cell in display units and beside it a named SI cell whose formula converts it; each cell
validated by the schema's limits in display units, each choice a drop-down of its list.

The SI formulas are evaluated here on their own (test_excel_calculation.Book) and checked
against the exact definitions of the units: 1 lb = 0.45359237 kg, 1 in = 25.4 mm,
1 lbf = 4.4482216152605 N (NIST SP 811).
"""

import pytest
from openpyxl import load_workbook

from leadscrew import InputError, schema
from leadscrew.excel.inputs import GROUP_PREFIX, INPUTS, input_name, input_values, snap
from leadscrew.export import export_case, read_inputs
from leadscrew.motion import ORIENTATIONS, PHASE_NAMES
from test_excel_calculation import Book
from test_export import case, cell_of

LB, INCH, LBF = 0.45359237, 0.0254, 4.4482216152605


@pytest.fixture(scope="module")
def acme(tmp_path_factory):
    """The article's 1-in Acme case, in inch units (10 lb moving, 0.2 in lead, 100 lbf)."""
    c = case("article_acme")
    return c, Book(export_case(c, tmp_path_factory.mktemp("inputs") / "acme.xlsx"))


def row_of(ws, key):
    return next(r[0].row for r in ws.iter_rows(min_row=6) if r[6].value == key)


def test_every_schema_field_has_a_row_and_the_process_force_one_per_phase():
    keys = [(g, f) for g, f, *_ in INPUTS]
    fields = [(f.group, f.name) for f in schema.FIELDS if f.name != "external_force"]
    assert [k for k in keys if not k[1].startswith("external ")] == fields
    assert [f for g, f, *_ in INPUTS if f.startswith("external ")] == \
        [f"external {p}" for p in PHASE_NAMES]
    assert len(set(keys)) == len(keys)


def test_the_defined_name_of_an_input_is_its_groups_prefix_and_its_field():
    assert input_name("screw", "lead") == "screw_lead"
    assert input_name("installation", "speed_span") == "inst_speed_span"
    assert input_name("requirements", "backlash") == "req_backlash"
    assert input_name("axis", "external out run") == "axis_external_out_run"
    # the given inertia is not the computed quantity 'screw_inertia'
    assert input_name("screw", "inertia") == "screw_inertia_given"
    assert set(GROUP_PREFIX) == set(schema.GROUPS)


def test_input_values_are_the_designs_si_values():
    a = case("thk_transfer").axis()
    v = input_values(a.axis, a.profile, a.screw, a.installation, a.motor, a.requirements)
    assert v[("screw", "lead")] == a.screw.lead == pytest.approx(0.040)
    assert v[("axis", "mass")] == 80 and v[("profile", "stroke")] == pytest.approx(1.0)
    assert v[("installation", "axial_load_on_whirl")] == "no"
    assert v[("installation", "buckling_supports")] == "fixed-fixed"


def test_snap_keeps_15_significant_digits():
    """3000 rpm in rad/s and back is 2999.999999999997; 15 digits give 3000 again."""
    import math
    back = (3000 * 2 * math.pi / 60) / (2 * math.pi / 60)
    assert back != 3000 and snap(back) == 3000.0
    assert snap(0.1 + 0.2) == 0.3 and snap(math.inf) == math.inf


def test_each_row_shows_the_display_value_and_its_si_cell_converts_it(acme):
    """10 lb = 4.5359237 kg; 0.2 in = 5.08 mm; 100 lbf = 444.822 N; typing 25 lb gives
    11.33980925 kg."""
    c, book = acme
    ws = book.wb["Inputs"]
    assert ws.cell(row_of(ws, "axis.mass"), 3).value == 10
    assert book.evaluate("axis_mass") == pytest.approx(10 * LB, rel=1e-12)
    assert book.evaluate("screw_lead") == pytest.approx(0.2 * INCH, rel=1e-12)
    assert book.evaluate("axis_external_out_accelerate") == pytest.approx(100 * LBF, rel=1e-12)
    r = row_of(ws, "axis.mass")
    assert book.evaluate("axis_mass", **{f"c{r}": 25}) == pytest.approx(25 * LB, rel=1e-12)
    assert book.values["Inputs"].cell(r, 4).value == "lb"


def test_a_choice_is_a_drop_down_of_its_list(acme):
    c, book = acme
    ws = book.wb["Inputs"]
    lists = {str(dv.sqref): dv.formula1 for dv in ws.data_validations.dataValidation
             if dv.type == "list"}
    assert lists[f"C{row_of(ws, 'axis.orientation')}"] == "=orientations"
    assert lists[f"C{row_of(ws, 'screw.kind')}"] == "=screw_kinds"
    # the list on the Tables sheet is the engine's vocabulary
    (sheet, ref), = book.wb.defined_names["orientations"].destinations
    cells = book.wb[sheet][ref.replace("$", "")]
    assert [r[0].value for r in cells] == list(ORIENTATIONS)


def test_numeric_inputs_carry_their_schema_limits(tmp_path):
    """A mass of -80 kg, a text in a number cell: refused by the cell's validation, whose
    limits are the schema's in display units."""
    c = case("thk_transfer")
    wb = load_workbook(export_case(c, tmp_path / "thk.xlsx"))
    ws = wb["Inputs"]
    rules = {}
    for dv in ws.data_validations.dataValidation:
        for rng in dv.sqref.ranges:
            rules[rng.coord] = dv
    row = next(r[0].row for r in ws.iter_rows(min_row=6) if r[6].value == "axis.mass")
    dv = rules[f"C{row}"]
    assert dv.type == "decimal" and dv.showErrorMessage and dv.errorStyle == "stop"
    assert float(dv.formula1) > 0 and float(dv.formula2) == pytest.approx(1e6)
    row = next(r[0].row for r in ws.iter_rows(min_row=6) if r[6].value == "screw.starts")
    assert rules[f"C{row}"].type == "whole"
    row = next(r[0].row for r in ws.iter_rows(min_row=6) if r[6].value == "profile.stroke")
    assert float(rules[f"C{row}"].formula2) == pytest.approx(30_000)      # 30 m in mm


def test_inch_limits_are_the_schemas_in_inches(acme):
    """The stroke's 30 m at most is 30/0.0254 = 1181.1 in; a lead of 1 m at most 39.37 in."""
    c, book = acme
    ws = book.wb["Inputs"]
    rules = {rng.coord: dv for dv in ws.data_validations.dataValidation
             for rng in dv.sqref.ranges}
    assert float(rules[f"C{row_of(ws, 'profile.stroke')}"].formula2) == \
        pytest.approx(30 / INCH, rel=1e-9)
    assert float(rules[f"C{row_of(ws, 'screw.lead')}"].formula2) == \
        pytest.approx(1 / INCH, rel=1e-9)
    assert "must be a finite number" in rules[f"C{row_of(ws, 'screw.lead')}"].error


@pytest.mark.external
def test_the_unit_system_is_fixed_not_silently_reinterpreted(tmp_path):
    """Changing the units cell would read every number in the other system (80 kg as 80 lb):
    the cell allows only the system written, with a message, and read-back refuses an edit."""
    c = case("article_acme")
    path = export_case(c, tmp_path / "acme.xlsx")
    wb = load_workbook(path)
    cell = cell_of(wb, "units")
    rules = [dv for dv in cell.parent.data_validations.dataValidation
             if cell.coordinate in dv.sqref]
    assert len(rules) == 1 and rules[0].formula1 == f'"{c.units}"'
    assert rules[0].showErrorMessage and "Export the case again" in rules[0].error
    cell.value = "metric" if c.units == "inch" else "inch"
    edited = tmp_path / "other-units.xlsx"
    wb.save(edited)
    with pytest.raises(InputError, match=r"Inputs!C3 \(units\).*must stay the unit system"):
        read_inputs(edited)
