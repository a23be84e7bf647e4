"""The Calculation sheet (leadscrew.excel.calculation): every quantity of the sizing report is a
named cell holding a live formula, and the formulas compute what the published examples and
the textbook forms give.

A named cell's formula is evaluated here on its own (the ``formulas`` package compiles the one
formula; its inputs are the cells it names, read from the workbook or given by the test), so a
formula is checked without recalculating the book (tests/test_recalc.py does that, and
LibreOffice and Gnumeric in tests/test_export.py). The numbers come from THK's General Catalog,
Ball Screw, selection example "High-speed Transfer Equipment" (WTF2040-2: root d1 = 17.5 mm,
Ca = 5400 N, fw = 1.5): buckling P1 = η2·d1⁴/La²·10⁴ with η2 = 20 (fixed-fixed), permissible
speed N1 = λ2·d1/Lb²·10⁷ with λ2 = 15.1 (fixed-supported), life L = (Ca/(fw·Fm))³·10⁶.
"""

import functools
import re
from dataclasses import replace

import formulas
import numpy as np
import pytest
from openpyxl import load_workbook

from leadscrew.export import export_case
from leadscrew.sizing import size_axis
from leadscrew.units import rpm
from test_export import case, cell_of

_REF = re.compile(r"(?:'?(?P<sheet>[^'!]+)'?!)?(?P<ref>\$?[A-Z]+\$?\d+(?::\$?[A-Z]+\$?\d+)?)")


@functools.lru_cache(maxsize=None)
def _compiled(text):
    """The formula ``text`` compiled (about 0.1-0.3 s each: once per text)."""
    return formulas.Parser().ast(text)[1].compile()


class Book:
    """An exported workbook, its formulas and the values stored beside them; :meth:`evaluate`
    computes one named cell's formula from the cells it refers to (``given`` overrides a
    defined name's value, SI)."""

    def __init__(self, path):
        self.path = path
        self.wb = load_workbook(path)
        self.values = load_workbook(path, data_only=True)
        self.names = {n.upper(): n for n in self.wb.defined_names}
        self.sheets = {ws.title.upper(): ws.title for ws in self.wb}

    def cell(self, name):
        return cell_of(self.wb, name)

    def formula(self, name):
        return self.cell(name).value

    def value(self, name):
        return cell_of(self.values, name).value

    def _read(self, ref, sheet):
        m = _REF.fullmatch(ref)
        if m is None:                                   # a defined name
            (s, r), = self.wb.defined_names[self.names[ref.upper()]].destinations
            return self._read(f"'{s}'!{r}", s)
        ws = self.values[self.sheets[(m["sheet"] or sheet).upper()]]
        cells = ws[m["ref"].replace("$", "")]
        if isinstance(cells, tuple):
            return np.array([[c.value for c in row] for row in cells], dtype=object)
        return cells.value

    def evaluate_formula(self, text, sheet, **given):
        """The value the formula ``text`` of a cell of ``sheet`` computes."""
        func = _compiled(text)
        args = [given[i.lower()] if i.lower() in given else self._read(i, sheet)
                for i in func.inputs]
        out = func(*args)
        return np.ravel(out)[0].item() if hasattr(np.ravel(out)[0], "item") \
            else np.ravel(out)[0]

    def evaluate(self, name, **given):
        """The value the formula of the named cell ``name`` computes."""
        cell = self.cell(name)
        return self.evaluate_formula(cell.value, cell.parent.title, **given)


@pytest.fixture(scope="module")
def thk(tmp_path_factory):
    c = case("thk_transfer")
    return c, Book(export_case(c, tmp_path_factory.mktemp("calc") / "thk.xlsx"))


def test_every_computed_cell_is_a_live_formula(thk):
    """Each quantity of the report has its defined name, and the cell is a formula (none is
    written as a value)."""
    c, book = thk
    rep = c.report()
    assert len(rep.quantities) > 30
    for key in rep.quantities:
        cell = book.cell(key)
        assert cell.data_type == "f" and str(cell.value).startswith("="), key


def test_the_quantities_are_on_the_calculation_sheet_with_their_key_beside_them(thk):
    """A named quantity's row says its key in column B (the reader finds it by key)."""
    c, book = thk
    for key in ("buckling_load", "critical_speed", "life_revolutions", "rms_torque"):
        cell = book.cell(key)
        assert cell.parent.title == "Calculation", key
        assert cell.parent.cell(cell.row, 2).value == key


def test_the_buckling_formula_gives_thks_15500_newtons_and_follows_the_length(thk):
    """THK: P1 = 20·17.5⁴/1100²·10⁴ = 15,502 N (THK prints 15,500 N); with the nut 1,000 mm
    from the bearing (the stroke: the least the case allows) the same formula gives
    20·17.5⁴/1000²·10⁴ = 18,758 N, and that is what the library gives for the edited
    installation."""
    c, book = thk
    assert book.evaluate("buckling_load") == pytest.approx(20 * 17.5**4 / 1100**2 * 1e4,
                                                           rel=0.005)
    edited = book.evaluate("buckling_load", inst_buckling_length=1.0)
    assert edited == pytest.approx(20 * 17.5**4 / 1000**2 * 1e4, rel=0.005)
    a = c.axis()
    rep = size_axis(a.axis, a.profile, a.screw, replace(a.installation, buckling_length=1.0),
                    a.motor, a.requirements)
    assert edited == pytest.approx(rep.quantities["buckling_load"].value, rel=1e-12)


def test_the_permissible_speed_formula_gives_thks_2180_rpm(thk):
    """THK: N1 = 15.1·17.5/1100²·10⁷ = 2184 rpm (THK prints 2180 min⁻¹): the margin times the
    critical speed the critical-speed formula computes."""
    c, book = thk
    Nc = book.evaluate("critical_speed")
    allowed = book.evaluate("allowable_speed", critical_speed=Nc)
    assert allowed / rpm == pytest.approx(15.1 * 17.5 / 1100**2 * 1e7, rel=0.002)
    # a span of 1.5 m: the speed falls as 1/L² (2184·(1.1/1.5)² = 1174 rpm)
    Nc2 = book.evaluate("critical_speed", inst_speed_span=1.5)
    assert Nc2 == pytest.approx(Nc * (1.1 / 1.5) ** 2, rel=1e-12)


def test_the_life_formula_is_isos_cube_law(thk):
    """With THK's Fm = 225 N, fw = 1.5, Ca = 5400 N and a1 = 1 (90 %):
    L = (5400/(1.5·225))³·10⁶ = 16³·10⁶ = 4.096·10⁹ rev (THK: 4.1·10⁹); doubling the load
    divides it by 8."""
    c, book = thk
    L = book.evaluate("life_revolutions", equivalent_load=225.0)
    assert L == pytest.approx(16**3 * 1e6, rel=1e-12)
    assert book.evaluate("life_revolutions", equivalent_load=450.0) == pytest.approx(L / 8,
                                                                                     rel=1e-12)


def test_the_peak_force_is_the_largest_phase_force_in_either_direction(thk):
    """THK's axial loads: 550 N accelerating out, −516 N decelerating; the peak is |550| N
    (Newton on the carriage: 80·(1/0.15) + 0.003·80·9.80665 + 15 = 550.69 N)."""
    c, book = thk
    assert book.evaluate("peak_force") == pytest.approx(80 / 0.15 + 0.003 * 80 * 9.80665 + 15,
                                                        rel=1e-12)


def test_a_thread_screw_gets_a_nut_section_and_no_life_section(tmp_path):
    """The Acme case: its sheet has the Nut section (a nut load rating, no rating life) and no
    life_revolutions cell."""
    c = case("article_acme")
    wb = load_workbook(export_case(c, tmp_path / "acme.xlsx"))
    ws = wb["Calculation"]
    heads = [ws.cell(r, 1).value for r in range(1, ws.max_row + 1)
             if ws.cell(r, 1).font.size == 12]
    assert heads == ["Move", "Thrust", "Speed", "Nut", "Drive"]
    assert "life_revolutions" not in wb.defined_names
    assert "life_revolutions" not in c.report().quantities
