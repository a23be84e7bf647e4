"""The workbook's evaluation of the sizing (leadscrew.excel.cells): every cell a live formula of named
cells that stores the value the report has, the lead-accuracy lookups as formulas, and the one
interface between the cells and the workbook's sheets (:class:`leadscrew.excel.cells.Sheets`, the
public values the sheets read back)."""

import ast
import csv
import inspect

import numpy as np
import pytest

from leadscrew.excel import cells
from leadscrew.accuracy import STANDARD_ALIASES
from leadscrew.cases import example_cases, load_case
from leadscrew.excel.cells import PHASE_COLUMNS, accuracy_columns, accuracy_rows, standard_used
from leadscrew.data import data_dir
from leadscrew import excel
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


def _members(protocol):
    """The members a protocol declares: its annotated attributes and its methods."""
    return set(protocol.__annotations__) | {
        name for name, v in vars(protocol).items() if callable(v) and not name.startswith("_")}


def test_cells_reads_and_calls_nothing_of_its_sheets_but_the_sheets_protocol(vertical):
    """Every ``axis.X`` in leadscrew.excel.cells is a member of :class:`leadscrew.excel.cells.Sheets`, the
    eight callbacks and the design with its report; the sheet set it is given has them all."""
    tree = ast.parse(inspect.getsource(cells.Cells))
    used = {node.attr for node in ast.walk(tree) if isinstance(node, ast.Attribute)
            and (isinstance(node.value, ast.Name) and node.value.id == "axis"
                 or isinstance(node.value, ast.Attribute) and node.value.attr == "axis"
                 and isinstance(node.value.value, ast.Name) and node.value.value.id == "self")}
    members = _members(cells.Sheets)
    assert used == members
    design = {"axis", "profile", "screw", "inst", "motor", "req", "report"}
    assert members - design == {"names", "i", "qsheet", "sub", "q", "phases_ws",
                                "phase_cols", "phase_rows"}
    evaluation, _ = vertical
    assert isinstance(evaluation.axis, cells.Sheets)
    assert isinstance(evaluation.axis, calculation.AxisSheets)


def test_the_excel_package_reads_no_private_attribute_of_the_cells():
    """The sheets read back of Cells only its public values, checks and phase_values: no
    ``cells._x`` and no getattr by a private name anywhere in leadscrew.excel."""
    for name in ("calculation", "checks", "charts", "purchasing", "write"):
        tree = ast.parse(inspect.getsource(getattr(excel, name)))
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
                inner = node.value
                assert not (isinstance(inner, ast.Attribute) and inner.attr == "cells"), \
                    (name, node.attr, node.lineno)
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "getattr":
                assert not any(isinstance(a, ast.Constant) and str(a.value).startswith("_")
                               for a in node.args), (name, node.lineno)


def test_the_phase_values_are_those_stored_with_the_phase_columns(vertical):
    evaluation, book = vertical
    values = evaluation.phase_values
    assert set(values) <= set(PHASE_COLUMNS) and {"w", "Fb"} <= set(values)
    values["w"] = None                                # a copy: the cells keep theirs
    assert evaluation.phase_values["w"] is not None
    ax = evaluation.axis
    for key, column in evaluation.phase_values.items():
        letter = ax.phase_cols[key][0]
        stored = [book.cache[(ax.phases_ws.title, f"{letter}{r}")] for r in ax.phase_rows]
        assert stored == pytest.approx(list(column), rel=1e-12), key


def test_the_sheets_take_the_values_the_cells_were_written_with(vertical):
    """The charts' end-fixity factors and constants are those of their cells, worked out once
    (by the declaration's cells); the move's rows have the profile's values."""
    from leadscrew.excel.book import UNKNOWN
    evaluation, _ = vertical
    ax = evaluation.axis
    for key in ("fixity_buckling", "fixity_critical_speed", "buckling_constant",
                "speed_constant"):
        assert key not in ax.report.quantities
        assert ax.value_of(key) is evaluation.values[key]
    assert ax.value_of("move_time") == ax.profile.move_time
    assert ax.value_of("axis_angle") == ax.axis.angle
    assert ax.value_of("no_such_quantity") is UNKNOWN
