"""The Checks sheet (leadscrew.excel.checks): one row per check of the report, in its order,
each a live formula of value against limit; the margin, the verdict, the governing check and
the overall verdict are formulas that compute the rule of leadscrew.margins, evaluated here on
their own with values chosen by the test: (limit − value)/|limit| for a maximum,
(value − limit)/|limit| for a minimum, −100 % for a positive value against a zero limit, pass
at a margin >= 0, the first of equal least margins governing (Excel's MATCH(MIN(r), r, 0)).
"""

import numpy as np
import pytest

from leadscrew.export import export_case
from test_excel_calculation import Book
from test_export import case

FIRST = 5            # the first check's row (the Purchasing sheet reads the checks from there)


@pytest.fixture(scope="module")
def thk(tmp_path_factory):
    c = case("thk_transfer")
    return c, Book(export_case(c, tmp_path_factory.mktemp("checks") / "thk.xlsx"))


def row_of(book, key):
    ws = book.wb["Checks"]
    return next(r for r in range(FIRST, ws.max_row + 1) if ws.cell(r, 2).value == key)


def formula_at(book, col, key):
    return book.wb["Checks"].cell(row_of(book, key), col).value


def test_one_row_per_check_in_the_reports_order_from_row_5(thk):
    c, book = thk
    rep = c.report()
    ws = book.wb["Checks"]
    rows = [(ws.cell(FIRST + k, 1).value, ws.cell(FIRST + k, 2).value)
            for k in range(len(rep.checks))]
    assert rows == [(ck.name, ck.key) for ck in rep.checks]
    assert ws.cell(FIRST + len(rep.checks), 2).value is None       # nothing more
    assert book.cell("governing").parent.title == "Checks"
    assert book.cell("passed").parent.title == "Checks"


def test_each_check_compares_the_quantity_the_report_compares(thk):
    """The value and limit columns (SI) are formulas of the quantities' defined names; the
    values stored beside them are the report's value and limit."""
    c, book = thk
    ws, stored = book.wb["Checks"], book.values["Checks"]
    for ck in c.report().checks:
        r = row_of(book, ck.key)
        assert ws.cell(r, 9).data_type == "f" and ws.cell(r, 10).data_type == "f", ck.key
        assert stored.cell(r, 9).value == pytest.approx(ck.value, rel=1e-12), ck.key
        assert stored.cell(r, 10).value == pytest.approx(ck.limit, rel=1e-12), ck.key
    assert ws.cell(row_of(book, "buckling"), 9).value == "=peak_force"
    assert ws.cell(row_of(book, "buckling"), 10).value == "=buckling_load"


def test_a_maximums_margin_is_the_unused_fraction_of_the_limit(thk):
    """Buckling: 550 N against 15,500 N leaves (15500 − 550)/15500 = 96.45 %; 20,000 N against
    15,500 N is (15500 − 20000)/15500 = −29.03 %."""
    c, book = thk
    f = book.cell("margin_buckling").value
    m = book.evaluate_formula(f, "Checks", i5=550.0, j5=15500.0)
    assert m == pytest.approx((15500 - 550) / 15500, abs=1e-9)
    assert book.evaluate_formula(f, "Checks", i5=20000.0, j5=15500.0) == pytest.approx(
        (15500 - 20000) / 15500, abs=1e-9)
    # a positive value against a zero limit: −100 %; zero against zero: 0 (it passes)
    assert book.evaluate_formula(f, "Checks", i5=3e-6, j5=0.0) == -1.0
    assert book.evaluate_formula(f, "Checks", i5=0.0, j5=0.0) == 0.0


def test_a_minimums_margin_is_the_excess_over_the_limit(thk):
    """Static safety must reach 2: a factor 24.7 is (24.7 − 2)/2 = 1135 % over; 1.5 is −25 %."""
    c, book = thk
    r = row_of(book, "static_safety")
    f = book.wb["Checks"].cell(r, 6).value
    assert book.evaluate_formula(f, "Checks", **{f"i{r}": 24.7, f"j{r}": 2.0}) == \
        pytest.approx((24.7 - 2) / 2, abs=1e-9)
    assert book.evaluate_formula(f, "Checks", **{f"i{r}": 1.5, f"j{r}": 2.0}) == \
        pytest.approx(-0.25, abs=1e-9)


def test_the_margin_is_rounded_to_nine_decimals_so_an_exact_limit_passes(thk):
    """THK's resolution, 40 mm / 2000 counts = 0.02 mm against 0.02 mm: a last-bit difference
    (1e-15 of the limit) rounds to a margin of exactly 0, which passes."""
    c, book = thk
    r = row_of(book, "resolution")
    f = book.wb["Checks"].cell(r, 6).value
    m = book.evaluate_formula(f, "Checks", **{f"i{r}": 0.04 / 2000 * (1 + 1e-15),
                                               f"j{r}": 0.02e-3})
    assert m == 0.0
    verdict = book.wb["Checks"].cell(r, 7).value
    assert book.evaluate_formula(verdict, "Checks", **{f"f{r}": m}) == "pass"
    assert book.evaluate_formula(verdict, "Checks", **{f"f{r}": -1e-9}) == "FAIL"


def test_the_governing_check_is_the_first_of_the_least_margins(thk):
    """Margins 0.5 everywhere but 0.1 at the 3rd and 7th rows: the 3rd governs."""
    c, book = thk
    n = len(c.report().checks)
    margins = np.full((n, 1), 0.5, dtype=object)
    margins[2, 0] = margins[6, 0] = 0.1
    rng = f"f{FIRST}:f{FIRST + n - 1}"
    got = book.evaluate_formula(book.formula("governing"), "Checks", **{rng: margins})
    assert got == c.report().checks[2].key
    mark = book.wb["Checks"].cell(FIRST + 2, 8).value
    assert book.evaluate_formula(mark, "Checks", **{rng: margins}) == "governing"
    assert book.evaluate_formula(book.wb["Checks"].cell(FIRST + 6, 8).value, "Checks",
                                 **{rng: margins}) == ""


def test_the_axis_passes_only_when_every_check_passes_or_informs(thk):
    c, book = thk
    n = len(c.report().checks)
    rng = f"g{FIRST}:g{FIRST + n - 1}"
    results = np.full((n, 1), "pass", dtype=object)
    assert book.evaluate_formula(book.formula("passed"), "Checks", **{rng: results}) == "yes"
    results[n - 1, 0] = "info"
    assert book.evaluate_formula(book.formula("passed"), "Checks", **{rng: results}) == "yes"
    results[0, 0] = "FAIL"
    assert book.evaluate_formula(book.formula("passed"), "Checks", **{rng: results}) == "NO"


def test_pass_is_green_fail_red_and_the_governing_row_marked(thk):
    c, book = thk
    rules = {}
    for cf in book.wb["Checks"].conditional_formatting:
        for rule in cf.rules:
            rules[rule.formula[0]] = (str(cf.sqref), rule.dxf.fill.bgColor.rgb)
    n = len(c.report().checks)
    last = FIRST + n - 1
    assert rules[f'G{FIRST}="pass"'] == (f"G{FIRST}:G{last}", "FFC8F0C8")
    assert rules[f'G{FIRST}="FAIL"'] == (f"G{FIRST}:G{last}", "FFF4C2C2")
    assert rules[f'$H{FIRST}="governing"'][0] == f"A{FIRST}:H{last}"


def test_a_check_without_a_limit_is_information(tmp_path):
    """The vertical axis' brake torque to hold has no limit: its row says 'info', it has no
    margin name, and it does not keep the axis from passing."""
    c = case("vertical_axis")
    rep = c.report()
    assert rep.check("holding").limit is None
    book = Book(export_case(c, tmp_path / "v.xlsx"))
    r = row_of(book, "holding")
    assert book.values["Checks"].cell(r, 7).value == "info"
    assert "margin_holding" not in book.wb.defined_names
    assert book.value("passed") == ("yes" if rep.passed else "NO")
