"""The workbook's evaluation of the sizing (leadscrew.cells): every cell a live formula of named
cells that stores the value the report has, and the lead-accuracy lookups as formulas."""

import csv

import numpy as np
import pytest

from leadscrew import cells
from leadscrew.accuracy import STANDARD_ALIASES
from leadscrew.cases import example_cases, load_case
from leadscrew.cells import PHASE_COLUMNS, accuracy_columns, accuracy_rows, standard_used
from leadscrew.data import data_dir
from leadscrew.excel import calculation
from leadscrew.excel.write import build_workbook
from leadscrew.formula import Expr


@pytest.fixture(scope="module")
def vertical():
    """The Cells evaluation of vertical_axis.toml (preload, holding, accuracy, natural
    frequency: the most checks of one example axis) and its workbook."""
    made = []

    class Recording(cells.Cells):
        def __init__(self, axis):
            super().__init__(axis)
            made.append(self)

    case = load_case(next(p for p in example_cases() if p.stem == "vertical_axis"))
    original, calculation.Cells = calculation.Cells, Recording
    try:
        book = build_workbook(case.axes)
    finally:
        calculation.Cells = original
    (evaluation,) = made
    return evaluation, book


def test_every_cell_stores_the_reports_value(vertical):
    evaluation, _ = vertical
    assert evaluation.differences == []
    rep = evaluation.report
    for key, value in evaluation.values.items():
        if key in rep.quantities and not isinstance(value, str):
            assert value == pytest.approx(rep.quantities[key].value, rel=1e-9), key


def test_each_check_is_a_formula_of_named_cells_with_the_reports_value_and_limit(vertical):
    evaluation, book = vertical
    names = set(book.wb.defined_names)
    for c in evaluation.report.checks:
        value, limit = evaluation.checks[c.key]
        assert value.value == pytest.approx(c.value, rel=1e-9), c.key
        assert (limit is None) == (c.limit is None), c.key
        if limit is not None:
            assert limit.value == pytest.approx(c.limit, rel=1e-9), c.key
        assert isinstance(value, Expr) and value.text and not value.text[0].isdigit()
        assert value.text in names or "(" in value.text, c.key
    assert {c.key for c in evaluation.report.checks} == set(evaluation.checks)


def test_a_standard_is_looked_up_in_the_alias_table_as_a_formula():
    """Any spelling of ISO 3408 in the alias table reads as the table's 'ISO 3408'; another
    text is kept; a blank is '' (any standard)."""
    assert STANDARD_ALIASES["din 69051"] == "ISO 3408"
    for text, expected in [(" iso 3408 ", "ISO 3408"), ("DIN 69051", "ISO 3408"),
                           ("JIS B1192", "JIS B1192"), ("  ", "")]:
        used = standard_used(Expr("in_std", value=text))
        assert used.value == expected, text
        assert "VLOOKUP(LOWER(TRIM(in_std)),tab_accuracy_aliases,2" in used.text


def test_the_class_rows_are_those_of_the_grade_and_standard():
    """The mask of the rows of a class, checked against data/lead_accuracy.csv read here."""
    with open(data_dir() / "lead_accuracy.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    for grade, standard in [("7", "ISO 3408"), ("C5", "JIS B1192"), ("5", "")]:
        mask = accuracy_rows(Expr("g", value=grade), Expr("u", value=standard)).value
        expected = [r["grade"] == grade and (not standard or r["standard"] == standard)
                    for r in rows]
        assert list(np.asarray(mask, bool)) == expected, (grade, standard)
        assert any(expected)


def test_the_accuracy_columns_are_the_tables_named_ranges():
    col = accuracy_columns()
    assert col["ep"].text == "tab_accuracy_ep" and col["grade"].text == "tab_accuracy_grade"
    assert len(col["ep"].value) == len(col["grade"].value) > 20
    assert set(PHASE_COLUMNS) == {"w", "wm", "T", "P", "Fb", "E"}
    assert len(set(PHASE_COLUMNS.values())) == len(PHASE_COLUMNS)
