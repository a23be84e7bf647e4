"""The Candidates sheet (leadscrew.excel.candidates): the selection's table as it gave it, one
block per axis, a text never turned into a formula, a margin shown as a percentage."""

import math

import pandas as pd

from leadscrew.excel.book import Book
from leadscrew.excel.candidates import write_candidates

ROWS = [{"designation": "=EVIL()", "lead [mm]": 40.0, "margin": 0.5},
        {"designation": "WTF2550", "lead [mm]": 50.0, "margin": -0.125}]


def table(ws, first=4):
    """The sheet's rows from ``first`` on, as lists of values (blank rows dropped)."""
    return [[c.value for c in row] for row in ws.iter_rows(min_row=first)
            if any(c.value is not None for c in row)]


def test_a_list_of_rows_is_written_under_its_headings():
    book = Book()
    write_candidates(book, ROWS)
    ws = book.wb["Candidates"]
    assert ws["A1"].value == "Candidate screws"
    assert table(ws) == [["designation", "lead [mm]", "margin"], ["=EVIL()", 40.0, 0.5],
                         ["WTF2550", 50.0, -0.125]]
    assert ws["A5"].data_type == "s"                       # the text, not a formula
    assert "%" in ws["C5"].number_format and "%" not in ws["B5"].number_format


def test_a_data_frame_keeps_its_named_index_as_a_column():
    frame = pd.DataFrame(ROWS).set_index("designation")
    book = Book()
    write_candidates(book, frame)
    assert table(book.wb["Candidates"])[0] == ["designation", "lead [mm]", "margin"]
    assert table(book.wb["Candidates"])[2] == ["WTF2550", 50.0, -0.125]


def test_a_machine_gets_one_block_per_axis():
    book = Book()
    write_candidates(book, {"X": ROWS[:1], "Z": ROWS[1:]})
    rows = table(book.wb["Candidates"])
    assert rows[0] == ["axis X", None, None] and rows[3] == ["axis Z", None, None]
    assert rows[2][0] == "=EVIL()" and rows[5][0] == "WTF2550"


def test_a_value_that_does_not_apply_is_a_blank():
    """nan, inf or None (a thread screw has no rating life) is no number a spreadsheet can
    hold: the cell is left blank; numpy numbers are written as numbers."""
    import numpy as np
    book = Book()
    write_candidates(book, [{"designation": "A", "life [h]": math.inf, "margin": math.nan,
                             "Ca [N]": None, "lead [mm]": np.float64(5.0)}])
    ws = book.wb["Candidates"]
    assert [ws.cell(5, j).value for j in range(1, 6)] == ["A", "", "", "", 5.0]


def test_no_candidates_leave_the_sheet_with_its_title_only():
    book = Book()
    write_candidates(book, None)
    ws = book.wb["Candidates"]
    assert ws["A1"].value == "Candidate screws" and table(ws) == []
