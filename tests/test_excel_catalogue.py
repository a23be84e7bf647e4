"""The hidden RFQ catalogue sheet (leadscrew.excel.catalogue): the catalogues' screws and
threads as the Purchasing sheet looks them up, and the lookup of a designation's row.

The rows are checked against the data files themselves, read here with the csv module
(data/ball_screws.csv, acme_threads.csv, trapezoidal_threads.csv, nut_materials.csv), not
against what the library reads from them; the lookup formula is evaluated on its own (the
``formulas`` package, tests/test_excel_calculation.Book) for designations typed as a user
types them.
"""

import csv
import re
from pathlib import Path

import pytest

from leadscrew.excel import export_case
from test_excel_calculation import Book
from test_export import case

DATA = Path(__file__).resolve().parents[1] / "data"
SHEET = "RFQ catalogue"
#: the sheet's header (row 4), as the Purchasing sheet's fields name its columns
HEADER = ["row", "key", "designation", "maker", "nominal size", "Ca [N]", "C0a [N]",
          "nut type", "thread class", "catalogue", "note"]
#: each defined name and the header of the column it must cover
NAMED = {"tab_rfq_row": "row", "tab_rfq_key": "key", "tab_rfq_maker": "maker",
         "tab_rfq_nominal": "nominal size", "tab_rfq_ca": "Ca [N]", "tab_rfq_c0a": "C0a [N]",
         "tab_rfq_nut": "nut type", "tab_rfq_class": "thread class",
         "tab_rfq_source": "catalogue", "tab_rfq_note": "note"}


def data_rows(name):
    with open(DATA / f"{name}.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    """The THK transfer axis's workbook (a THK ball screw), its formulas and stored values."""
    return Book(export_case(case("thk_transfer"), tmp_path_factory.mktemp("rfq") / "thk.xlsx"))


@pytest.fixture(scope="module")
def rows(book):
    """The catalogue's rows (from row 5, as long as a designation is there), as dicts by the
    header's names, with their sheet row."""
    ws = book.values[SHEET]
    out = []
    for r in range(5, ws.max_row + 1):
        values = [ws.cell(r, j).value for j in range(1, len(HEADER) + 1)]
        if values[2] is None:
            break
        out.append(dict(zip(HEADER, values), sheet_row=r))
    return out


def by_designation(rows):
    found = {}
    for row in rows:
        found.setdefault(row["designation"], []).append(row)
    return found


def test_the_sheet_is_hidden_and_each_name_covers_its_whole_column(book, rows):
    ws = book.wb[SHEET]
    assert ws.sheet_state == "hidden"
    assert [c.value for c in ws[4]][:len(HEADER)] == HEADER
    last = rows[-1]["sheet_row"]
    assert ws.cell(last + 1, 3).value is None and len(rows) == last - 4
    for name, heading in NAMED.items():
        col = "ABCDEFGHIJK"[HEADER.index(heading)]
        (sheet, ref), = book.wb.defined_names[name].destinations
        assert (sheet, ref) == (SHEET, f"${col}$5:${col}${last}"), name
    # the row column numbers the rows 1, 2, 3 ... (what the lookup returns)
    assert [r["row"] for r in rows] == list(range(1, len(rows) + 1))


def test_each_ball_screw_row_is_its_line_of_the_data_file(rows):
    """Maker, Ca, C0a and the nut type are those of data/ball_screws.csv; the catalogue is
    the first part of the row's source. A row without a root diameter or a static rating is
    not listed (the article's two unnamed 1-in screws): nothing could be sized with it."""
    listed = by_designation(rows)
    ball = data_rows("ball_screws")
    usable = [b for b in ball if b["root_mm"].strip() and b["static_N"].strip()]
    assert len(usable) >= 70 and len(ball) - len(usable) == 2
    for b in ball:
        if b not in usable:
            assert b["designation"] not in listed, b["designation"]
            continue
        got = listed[b["designation"]]
        for row in got:
            assert row["maker"] == b["maker"]
            assert row["Ca [N]"] == pytest.approx(float(b["dynamic_N"]), rel=1e-12)
            assert row["C0a [N]"] == pytest.approx(float(b["static_N"]), rel=1e-12)
            assert row["nut type"] == (f"{b['nut_type']} nut" if b["nut_type"] else None)
            assert row["thread class"] is None
            assert row["catalogue"] and b["source"].startswith(row["catalogue"])
        # listed with the maker's name and without it: two keys, the same data
        assert len(got) == 2
        data = [{k: v for k, v in r.items() if k not in ("key", "row", "sheet_row")}
                for r in got]
        assert data[0] == data[1]


def test_each_thread_is_listed_once_per_nut_material(rows):
    """An Acme or trapezoidal thread has no maker: it is listed once per nut material of
    data/nut_materials.csv, with no Ca or C0a; an Acme thread's class is the one its
    designation ends with (ASME B1.5: 2G)."""
    listed = by_designation(rows)
    nuts = [n["material"] for n in data_rows("nut_materials")]
    assert set(nuts) == {"bronze", "resin"}
    for name in ("acme_threads", "trapezoidal_threads"):
        threads = data_rows(name)
        assert threads
        for t in threads:
            for nut in nuts:
                (row,) = listed[f"{t['designation']} ({nut} nut)"]
                assert row["nut type"] == f"{nut} nut"
                assert row["maker"] is None
                assert row["Ca [N]"] is None and row["C0a [N]"] is None
                assert row["thread class"] == ("2G" if name == "acme_threads" else None)
                assert t["source"].startswith(row["catalogue"])
    ball = {b["designation"] for b in data_rows("ball_screws")}
    threads = {f"{t['designation']} ({n} nut)" for name in ("acme_threads",
               "trapezoidal_threads") for t in data_rows(name) for n in nuts}
    assert set(listed) <= ball | threads        # nothing the data files do not hold


@pytest.mark.parametrize("designation, nominal", [
    ("HIWIN R25-10K4-FSCDIN", "R25: nominal 25 mm"),       # HIWIN's size code, not 24.5 mm
    ("THK WTF2040-2", "20 mm nominal"),
    ("1/2-10 ACME-2G (bronze nut)", "1/2 in nominal"),
    ("Tr20x4 (resin nut)", "Tr20: nominal 20 mm")])
def test_the_nominal_size_is_named_as_the_catalogue_names_it(rows, designation, nominal):
    assert {r["nominal size"] for r in by_designation(rows)[designation]} == {nominal}


def test_the_keys_are_the_designation_without_spaces_in_lower_case(rows):
    """Every designation's key; a ball screw's also without its maker's name ('THK
    WTF2040-2' is found as 'wtf2040-2'); no key twice."""
    keys = [r["key"] for r in rows]
    assert len(keys) == len(set(keys))
    for designation, got in by_designation(rows).items():
        full = re.sub(r"\s+", "", designation).lower()
        assert full in {r["key"] for r in got}
    assert {r["key"] for r in by_designation(rows)["THK WTF2040-2"]} == {"thkwtf2040-2",
                                                                         "wtf2040-2"}
    assert {r["key"] for r in by_designation(rows)["Tr20x4 (resin nut)"]} == \
        {"tr20x4(resinnut)"}


def test_the_axis_designation_finds_its_row(book, rows):
    """The stored catalogue row of the axis (THK WTF2040-2) is a row of that designation, and
    the Purchasing sheet shows that row's maker and catalogue size."""
    found = book.values[SHEET]["N5"].value
    assert rows[int(found) - 1]["designation"] == "THK WTF2040-2"
    assert book.value("rfq_catalogue_row") == found
    ws = book.values["Purchasing"]
    shown = {ws.cell(r, 1).value: ws.cell(r, 3).value for r in range(1, ws.max_row + 1)}
    assert shown["maker"] == "THK" and shown["nominal size (catalogue)"] == "20 mm nominal"


@pytest.mark.parametrize("typed, designation", [
    ("HIWIN R25-10K4-FSCDIN", "HIWIN R25-10K4-FSCDIN"),
    ("hiwin  r25-10k4-fscdin", "HIWIN R25-10K4-FSCDIN"),         # case and spaces ignored
    ("R25-10K4-FSCDIN", "HIWIN R25-10K4-FSCDIN"),                # without the maker's name
    ("HIWIN\xa0R16-10K3-FSCDIN", "HIWIN R16-10K3-FSCDIN"),       # a no-break space
    ("tr20x4 (bronze nut)", "Tr20x4 (bronze nut)"),
    ("1/2-10 ACME-2G (resin nut)", "1/2-10 ACME-2G (resin nut)")])
def test_the_lookup_finds_a_typed_designations_row(book, rows, typed, designation):
    """The formula of the axis' catalogue row, evaluated with another designation typed on
    the Inputs sheet, gives the row (column A) of that designation."""
    got = book.evaluate("rfq_catalogue_row", screw_designation=typed)
    assert rows[int(got) - 1]["designation"] == designation


def purchasing_formulas(book):
    ws = book.wb["Purchasing"]
    return {ws.cell(r, 1).value: ws.cell(r, 3).value for r in range(1, ws.max_row + 1)}


def test_the_rfq_reads_the_maker_and_size_of_the_row_found(book, rows):
    """The Purchasing sheet's maker and catalogue size, evaluated for the catalogue row of
    another screw, are that screw's: HIWIN's R25; an Acme thread's inch size. (A thread's
    blank maker is not evaluated here: the evaluator reads an empty cell as None, where a
    spreadsheet joins it as ''.)"""
    field = purchasing_formulas(book)
    hiwin = by_designation(rows)["HIWIN R25-10K4-FSCDIN"][0]["row"]
    acme = by_designation(rows)["1/2-10 ACME-2G (bronze nut)"][0]["row"]
    assert book.evaluate_formula(field["maker"], "Purchasing", rfq_catalogue_row=hiwin) == \
        "HIWIN"
    for row, size in ((hiwin, "R25: nominal 25 mm"), (acme, "1/2 in nominal")):
        assert book.evaluate_formula(field["nominal size (catalogue)"], "Purchasing",
                                     rfq_catalogue_row=row) == size


@pytest.mark.parametrize("typed", ["HIWIN R25-10K4", "my own screw", "R25 10K4 FSCDIN x"])
def test_a_designation_not_catalogued_finds_row_0_and_the_rfq_leaves_its_fields_blank(
        book, typed):
    assert book.evaluate("rfq_catalogue_row", screw_designation=typed) == 0
    field = purchasing_formulas(book)
    for name in ("maker", "nominal size (catalogue)"):
        assert book.evaluate_formula(field[name], "Purchasing", rfq_catalogue_row=0) == ""
