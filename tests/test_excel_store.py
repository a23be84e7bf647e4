"""The library's values stored beside their formulas (leadscrew.excel.store): a reader that
does not recalculate sees the numbers; the formulas and every other cell are kept."""

import zipfile

from openpyxl import Workbook, load_workbook

from leadscrew.excel.store import store_values


def book(tmp_path):
    wb = Workbook()
    ws = wb.active
    ws.title = "Calc & <Checks>"
    ws["A1"], ws["A2"], ws["A3"], ws["A4"], ws["A5"] = 2.0, "=A1*3", "=A1>1", '="a"&"<b>"', "=1/0"
    ws["B1"] = "plain text"
    other = wb.create_sheet("Other")
    other["A1"] = "=Calc_x+1"
    path = str(tmp_path / "b.xlsx")
    wb.save(path)
    return path


def test_each_formula_gets_its_value_of_its_kind(tmp_path):
    path = book(tmp_path)
    sheet = "Calc & <Checks>"
    store_values(path, {(sheet, "A2"): 6.0, (sheet, "A3"): True, (sheet, "A4"): "a<b>",
                        (sheet, "A5"): float("inf"), ("Other", "A1"): 7.5})
    values = load_workbook(path, data_only=True)
    ws = values[sheet]
    assert (ws["A1"].value, ws["A2"].value, ws["A3"].value, ws["A4"].value) == \
        (2.0, 6.0, True, "a<b>")
    assert ws["A5"].value is None                    # no value for a non-finite number
    assert ws["B1"].value == "plain text" and values["Other"]["A1"].value == 7.5
    formulas = load_workbook(path)
    assert formulas[sheet]["A2"].value == "=A1*3" and formulas[sheet]["A4"].value == '="a"&"<b>"'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.xlsx"]      # no temporary left


def test_a_formula_without_a_value_in_the_cache_is_left_as_it_was(tmp_path):
    path = book(tmp_path)
    store_values(path, {("Calc & <Checks>", "A2"): 6.0})
    ws = load_workbook(path, data_only=True)["Calc & <Checks>"]
    assert ws["A2"].value == 6.0 and ws["A3"].value is None
    assert load_workbook(path)["Calc & <Checks>"]["A3"].value == "=A1>1"


def test_the_empty_protection_element_is_dropped(tmp_path):
    path = book(tmp_path)
    with zipfile.ZipFile(path) as z:
        before = z.read("xl/workbook.xml")
    store_values(path, {})
    with zipfile.ZipFile(path) as z:
        after = z.read("xl/workbook.xml")
    assert b"<workbookProtection />" in before            # as openpyxl writes it
    assert b"workbookProtection" not in after
    assert after == before.replace(b"<workbookProtection />", b"")
