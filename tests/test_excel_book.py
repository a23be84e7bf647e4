"""The workbook object (leadscrew.excel.book): cell writers that never turn text into a
formula, references and defined names, the sheets' layouts (kept beside openpyxl's worksheets,
never on them), and the hidden Tables sheet the formulas look up, whose numbers are checked
here against their definitions."""

import math

import pytest
from openpyxl import Workbook

from leadscrew import InputError
from leadscrew.cases import example_cases, load_case
from leadscrew.excel.book import (UNKNOWN, Book, Layout, cell_ref, put_formula,
                                  put_number_or_text, put_text, write_meta)
from leadscrew.excel.write import build_workbook
from leadscrew.formula import Expr
from leadscrew.motion import ORIENTATIONS


@pytest.fixture(scope="module")
def book():
    return Book()


def named(book, name):
    """The values of the cells of the defined name ``name``, row by row."""
    (sheet, ref), = book.wb.defined_names[name].destinations
    cells = book.wb[sheet][ref.replace("$", "")]
    if not isinstance(cells, tuple):
        return [[cells.value]]
    return [[c.value for c in row] for row in cells]


def column(book, name):
    return [row[0] for row in named(book, name)]


def test_text_is_never_a_formula():
    ws = Workbook().active
    for text in ("=1+1", "+x", "-5 mm", "@SUM"):
        c = put_text(ws["A1"], text)
        assert (c.value, c.data_type, c.quotePrefix) == (text, "s", True)
    assert put_text(ws["A2"], None).value == ""
    assert put_text(ws["A3"], 12).value == "12"
    assert put_number_or_text(ws["B1"], 2).value == 2.0
    assert put_number_or_text(ws["B2"], math.inf).value == "inf"
    assert put_number_or_text(ws["B3"], True).value == "True"
    assert put_number_or_text(ws["B4"], "=A1").quotePrefix


def test_a_formula_is_written_with_the_librarys_value():
    book = Book()
    ws = book.wb.create_sheet("Calc")
    put_formula(book, ws["A1"], Expr("lead*2", value=0.01))
    put_formula(book, ws["A2"], "=A1+1", value=1.01)
    put_formula(book, ws["A3"], "=A2", value=UNKNOWN)
    assert ws["A1"].value == "=lead*2" and book.cache[("Calc", "A1")] == 0.01
    assert book.cache[("Calc", "A2")] == 1.01 and ("Calc", "A3") not in book.cache


def test_references_and_names():
    assert cell_ref("Tables", "A", 5) == "'Tables'!$A$5"
    assert cell_ref("X Inputs", "B", 2, "C", 9) == "'X Inputs'!$B$2:$C$9"
    book = Book()
    book.name("my_name", cell_ref("Tables", "A", 1))
    with pytest.raises(InputError, match="^defined name: got 'my_name', is used twice"):
        book.name("my_name", cell_ref("Tables", "A", 2))


def test_a_sheets_layout_is_kept_by_the_book_beside_its_worksheet():
    book = Book()
    ws = book.wb.create_sheet("Calc")
    lay = book.layout(ws)
    assert isinstance(lay, Layout) and book.layout(ws) is lay and book.layouts == {ws: lay}
    assert (lay.ws, lay.title, lay.next, lay.blocks, lay.flow) == (ws, "Calc", 1, [], False)
    assert not lay.takes_pages
    lay.blocks.append(5)
    assert lay.takes_pages and lay.cell(2, 3, 7.0) is ws["C2"] and ws["C2"].value == 7.0
    assert set(vars(ws)) == set(vars(Workbook().active))


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.stem)
def test_no_worksheet_carries_an_attribute_openpyxl_does_not_set(path):
    """The writers' layout state (next row, page blocks, flow) is in the book's Layouts: an
    exported workbook's objects have only the attributes a fresh openpyxl one has."""
    case = load_case(path)
    book = build_workbook(case.axes, {"name": case.name, "machine": case.machine})
    fresh = Workbook()
    assert set(vars(book.wb)) <= set(vars(fresh))
    for ws in book.wb.worksheets:
        assert set(vars(ws)) <= set(vars(fresh.active)), ws.title
    assert set(book.layouts) <= set(book.wb.worksheets)


def test_the_tables_sheet_is_hidden_and_holds_the_unit_sizes(book):
    """The inch column: 1 lbf = 0.45359237 kg × 9.80665 m/s², 1 in = 0.0254 m (exact)."""
    assert book.tables.sheet_state == "hidden"
    kinds = column(book, "unit_kinds")
    sizes = dict(zip(kinds, named(book, "unit_sizes")))
    labels = dict(zip(kinds, named(book, "unit_labels")))
    assert "length" in kinds and "dn" in kinds
    inch = [i for i, label in enumerate(labels["force"]) if label == "lbf"][0]
    assert sizes["force"][inch] == pytest.approx(0.45359237 * 9.80665, rel=1e-15)
    assert sizes["length"][inch] == pytest.approx(0.0254, rel=1e-15)
    assert sizes["dn"] == [1.0] * len(sizes["dn"]) and labels["dn"][0] == "mm·rpm"


def test_the_orientations_and_reliability_factors(book):
    """a1 of ISO 281:1990 (ball screws: ISO 3408-5) is the Weibull law of slope 3/2,
    a1 = (ln R / ln 0.9)^(2/3): 0.62 at 95 %, 0.21 at 99 % (the table's HIWIN values are
    these to 0.011)."""
    assert column(book, "orientations") == list(ORIENTATIONS)
    assert column(book, "orientation_deg") == [0.0, 90.0, -90.0, "incline"]
    for R, a1 in zip(column(book, "reliabilities"), column(book, "reliability_a1")):
        assert a1 == pytest.approx((math.log(R) / math.log(0.9)) ** (2 / 3), abs=0.012), R


def test_the_materials_table_is_the_data(book):
    from leadscrew.data import materials
    mats = materials()
    assert column(book, "materials") == list(mats)
    assert column(book, "tab_material_modulus") == [m["modulus"] for m in mats.values()]
    assert column(book, "tab_material_density") == [m["density"] for m in mats.values()]


def test_the_case_block_names_each_field_and_keeps_the_case_text():
    book = Book()
    write_meta(book, {"name": "=evil", "quantity": 3, "machine": True,
                      "text": "name = 'x'\n" * 10})
    rows = dict((k, v) for k, v in named(book, "case_meta"))
    assert rows["name"] == "=evil" and rows["quantity"] == 3 and rows["machine"] == "yes"
    assert rows["units"] == "metric"                             # the default
    assert "".join(v for (v,) in named(book, "case_text")) == "name = 'x'\n" * 10
    bare = Book()
    write_meta(bare, {"text": "bell \x07"})                        # a cell cannot hold it
    assert "case_text" not in bare.wb.defined_names
