import math

import numpy as np
import pytest

from leadscrew.formula import Expr, excel_number, formula, maximum, minimum, sqrt, where


@formula
def _sample(a, b, c):
    return (a - b) / (b - c) ** 2 - a ** (b ** c) + -a * c


def test_excel_number_keeps_full_precision_and_signed_exponent():
    assert excel_number(14.03e6) == "14030000"
    assert excel_number(1.5e-7) == "1.5E-07"
    assert excel_number(1e20) == "1E+20"
    assert float(excel_number(0.1 + 0.2)) == 0.1 + 0.2
    assert excel_number(math.pi) == "PI()"


def test_expression_brackets_follow_excel_precedence():
    text = _sample.excel(a="A", b="B", c="C")
    assert text == "=(A-B)/(B-C)^2-A^(B^C)+(-A)*C"


def test_kernel_evaluates_arrays_and_scalars():
    a = np.array([3.0, 4.0])
    out = _sample(a, 2.0, 1.0)
    expected = (a - 2.0) / 1.0 - a ** 2.0 + -a
    assert np.allclose(out, expected)
    assert isinstance(_sample(3.0, 2.0, 1.0), float)


def test_helpers_dispatch_on_expression():
    x = Expr("x")
    assert sqrt(x).text == "SQRT(x)"
    assert minimum(x, 2).text == "MIN(x,2)"
    assert maximum(1.5, x).text == "MAX(1.5,x)"
    assert where(x > 1, x, 0).text == "IF(x>1,x,0)"
    assert float(sqrt(4.0)) == 2.0


def test_excel_needs_every_parameter():
    with pytest.raises(TypeError, match="needs cells for"):
        _sample.excel(a="A")


def test_equality_writes_excel_comparisons_not_python_identity():
    x = Expr("x")
    assert where(x == 0, 1, x).text == "IF(x=0,1,x)"
    assert where(x != 0, x, 1).text == "IF(x<>0,x,1)"
    with pytest.raises(TypeError):
        bool(x == 0)                     # no silent IF(FALSE, ...) from a Python comparison


def test_non_finite_numbers_are_refused_not_written():
    for bad in (math.inf, -math.inf, math.nan):
        with pytest.raises(ValueError, match="cannot hold"):
            excel_number(bad)
    with pytest.raises(ValueError):
        (Expr("x") + math.inf).text


def test_expressions_compose_without_formula_text():
    inner = _sample.expr(a="A", b="B", c="C")
    assert isinstance(inner, Expr)
    assert ("=" + (2 * inner).text) == "=2*((A-B)/(B-C)^2-A^(B^C)+(-A)*C)"
    assert _sample.excel(a="A", b="B", c="C") == "=" + inner.text
    with pytest.raises(TypeError, match="no parameters"):
        _sample.excel(a="A", b="B", c="C", d="D")


# --- texts, comparisons, errors and lookups: each asserts the formula text and the value -----

from leadscrew.formula import (blank, both, choose, count_if, decimal_text, either, find,
                               iferror, index, is_number, join, left, length, lookup, lower,
                               mid, not_available, number_of, substitute, sumproduct,
                               text_part, trim, vlookup)


def test_join_writes_ampersands_and_joins_the_values_as_excel_writes_numbers():
    kind, n = Expr("kind", value="ball"), Expr("n", value=3.0)
    e = join(kind, " screw, ", n, " starts")
    assert e.text == 'kind&" screw, "&n&" starts"'
    assert e.value == "ball screw, 3 starts"            # 3, not 3.0
    # + binds tighter than & in Excel: no brackets; a joined text inside a join: none either
    e = join("x", n + 1, join(" ", 0.1 + 0.2))
    assert e.text == '"x"&n+1&" "&0.30000000000000004'
    assert e.value == "x4 0.3"                         # 15 significant digits, as Excel
    assert join("say ", 'a "b"').text == '"say "&"a ""b"""'
    assert join("say ", 'a "b"').value == 'say a "b"'


def test_join_refuses_true_and_false_which_excel_writes_as_words():
    x = Expr("x", value=1.0)
    with pytest.raises(TypeError, match="TRUE/FALSE"):
        join("over: ", x > 0)
    with pytest.raises(TypeError, match="TRUE/FALSE"):
        join("flag ", True)
    e = join("over: ", where(x > 0, "yes", "no"))
    assert (e.text, e.value) == ('"over: "&IF(x>0,"yes","no")', "over: yes")


def test_text_comparison_writes_excel_equality_and_ignores_case_like_excel():
    kind = Expr("screw_kind", value="Ball")
    assert (kind == "ball").text == 'screw_kind="ball"'
    assert (kind == "ball").value == 1.0                 # Excel: "Ball"="ball" is TRUE
    assert (kind != "ball").text == 'screw_kind<>"ball"'
    assert (kind != "ball").value == 0.0
    assert (kind == "acme").value == 0.0
    # a number against a text: never equal, and below any text (Python would raise on <)
    n = Expr("n", value=5.0)
    assert (n == "5").value == 0.0
    assert (n < "a").value == 1.0 and (n > "a").value == 0.0
    # an array of texts against one text, element by element
    keys = Expr("keys", value=np.array(["acme", "BALL", "ball"]))
    assert list((keys == "ball").value) == [0.0, 1.0, 1.0]


def test_equality_is_right_or_raises_never_silently_wrong():
    x = Expr("x", value=1.0)
    # Excel holds TRUE apart from 1 (=1=TRUE is FALSE): refused, not written with value 1
    for other in (True, False, np.bool_(True), Expr.wrap(True)):
        with pytest.raises(TypeError, match="TRUE"):
            x == other
    assert (x == np.array(2.0)).text == "x=2"            # a 0-d array is its number
    for other in (None, [1, 2], {"a": 1}, object(), np.array([1.0, 2.0])):
        with pytest.raises(TypeError, match="cannot hold"):
            x == other
    with pytest.raises(TypeError, match="TRUE"):
        x < True                                          # Excel: 1<TRUE is TRUE
    # a comparison of a comparison: Excel reads a>0=b as (a>0)=b, and TRUE is not 1
    with pytest.raises(TypeError, match="another comparison"):
        (x > 0) == 1
    with pytest.raises(TypeError, match="another comparison"):
        (x > 0) != (x < 2)
    with pytest.raises(TypeError):
        x in [Expr("y")]                                  # Python's membership: no truth value
    # arithmetic on a text would join two texts in Python; Excel gives #VALUE!
    with pytest.raises(TypeError, match="arithmetic"):
        Expr("k", value="ball") + Expr("j", value="screw")


def test_non_finite_numbers_are_refused_wherever_they_would_enter_a_formula():
    x = Expr("x", value=1.0)
    for bad in (math.nan, math.inf, -math.inf, np.float64("nan")):
        with pytest.raises(ValueError, match="cannot hold the number"):
            Expr.wrap(bad)
        with pytest.raises(ValueError, match="cannot hold the number"):
            where(x > 0, bad, 0)
        with pytest.raises(ValueError, match="cannot hold the number"):
            join("a", bad)
        with pytest.raises(ValueError, match="cannot hold the number"):
            x == bad


def test_iferror_takes_the_fallback_only_where_its_value_is_an_error():
    na = not_available()
    assert (na.text, math.isnan(na.value)) == ("NA()", True)
    e = iferror(Expr("r", value=math.nan), "none")
    assert (e.text, e.value) == ('IFERROR(r,"none")', "none")
    e = iferror(Expr("r", value=2.5), "none")
    assert e.value == 2.5
    hits = Expr("hits", value=0.0)
    e = iferror(where(hits == 1, Expr("ep", value=3.0), na), "no class")
    assert (e.text, e.value) == ('IFERROR(IF(hits=1,ep,NA()),"no class")', "no class")
    # an error inside a text function stays an error, then IFERROR catches it
    e = iferror(join("row ", index(Expr("t", value=["a"]), Expr("r", value=5.0))), "")
    assert (e.text, e.value) == ('IFERROR("row "&INDEX(t,r),"")', "")


def test_text_functions_write_their_excel_function_and_compute_its_value():
    s = Expr("sup", value="fixed-supported")
    dash = find("-", s)
    assert (dash.text, dash.value) == ('FIND("-",sup)', 6.0)
    assert (left(s, dash - 1).text, left(s, dash - 1).value) == \
        ('LEFT(sup,FIND("-",sup)-1)', "fixed")
    far = mid(s, dash + 1, length(s))
    assert (far.text, far.value) == ('MID(sup,FIND("-",sup)+1,LEN(sup))', "supported")
    assert math.isnan(find("/", s).value)                # #VALUE! where it does not occur
    t = Expr("std", value="  ISO   3408 ")
    assert (trim(t).text, trim(t).value) == ("TRIM(std)", "ISO 3408")
    assert (lower(trim(t)).text, lower(trim(t)).value) == ("LOWER(TRIM(std))", "iso 3408")
    d = Expr("d", value="R25 10\xa0B")
    key = lower(substitute(substitute(d, " ", ""), "\xa0", ""))
    assert key.text == 'LOWER(SUBSTITUTE(SUBSTITUTE(d," ",""),"\xa0",""))'
    assert key.value == "r2510b"
    assert (text_part(Expr("r", value="B")).text, text_part(Expr("r", value="B")).value) == \
        ("T(r)", "B")
    assert text_part(Expr("r", value=2.0)).value == ""
    angle = decimal_text(Expr("a", value=12.345), 1)
    assert (angle.text, angle.value) == ('TEXT(a,"0.0")', "12.3")
    assert (number_of(Expr("q", value="4")).text, number_of(Expr("q", value="4")).value) == \
        ("VALUE(q)", 4.0)
    assert math.isnan(number_of(Expr("q", value="four")).value)


def test_blank_and_is_number_follow_what_the_cell_holds():
    assert blank(Expr("g", value="")).value == 1.0        # an empty text is blank in Excel
    assert blank(Expr("g")).value == 1.0                  # no value: left blank
    assert blank(Expr("g", value="7")).value == 0.0
    assert (is_number(Expr("x", value=2.0)).text, is_number(Expr("x", value=2.0)).value) == \
        ("ISNUMBER(x)", 1.0)
    for v in ("2", math.nan, None):
        assert is_number(Expr("x", value=v)).value == 0.0


def test_where_takes_the_value_of_the_branch_its_condition_takes():
    c = Expr("c", value=1.0)
    e = where(c > 0, Expr("a", value=2.0), Expr("b"))    # b has no value: not needed
    assert (e.text, e.value) == ("IF(c>0,a,b)", 2.0)
    assert where(c < 0, Expr("a", value=2.0), Expr("b")).value is None
    assert where(c < 0, "yes", "no").value == "no"
    assert math.isnan(where(Expr("e", value=math.nan), 1, 2).value)   # IF(#N/A,..) is #N/A
    assert math.isnan(where(Expr("k", value="ball"), 1, 2).value)     # IF("ball",..): #VALUE!


def test_and_or_are_decided_by_one_known_argument():
    known_true, unknown = Expr("t", value=1.0), Expr("u")
    assert (either(known_true, unknown).text, either(known_true, unknown).value) == \
        ("OR(t,u)", 1.0)
    assert either(Expr("f", value=0.0), unknown).value is None
    assert both(Expr("f", value=0.0), unknown).value == 0.0
    assert both(known_true, Expr("t2", value=2.0)).value == 1.0


def test_lookups_write_exact_matches_and_find_their_values():
    aliases = Expr("tab_alias", value=[("iso", "ISO 3408"), ("jis", "JIS B1192")])
    e = vlookup(Expr("s", value="JIS"), aliases, 2)
    assert (e.text, e.value) == ("VLOOKUP(s,tab_alias,2,FALSE)", "JIS B1192")
    assert math.isnan(vlookup(Expr("s", value="din"), aliases, 2).value)     # #N/A
    names = Expr("names", value=["buckling", "speed"])
    keys = Expr("keys", value=["buckle", "whirl"])
    e = lookup(names, Expr("gov", value="WHIRL"), keys)
    assert (e.text, e.value) == ("INDEX(names,MATCH(gov,keys,0))", "speed")
    assert math.isnan(lookup(names, "stiffness", keys).value)
    # a two-way lookup keeps the value it is given
    assert lookup(Expr("t"), "a", Expr("k"), "b", Expr("c"), value=7.0).value == 7.0
    e = index(names, Expr("r", value=2.0))
    assert (e.text, e.value) == ("INDEX(names,r)", "speed")
    e = choose(Expr("i", value=2.0), "a", "b", "c")
    assert (e.text, e.value) == ('CHOOSE(i,"a","b","c")', "b")
    results = Expr("G5:G9", value=["pass", "FAIL", "info", "fail", "pass"])
    e = count_if(results, "FAIL")
    assert (e.text, e.value) == ('COUNTIF(G5:G9,"FAIL")', 2.0)
    with pytest.raises(ValueError, match="equal cells"):
        count_if(results, ">0")


def test_sumproduct_of_one_array_multiplies_its_true_and_false():
    keys = Expr("tab_key", value=np.array(["r25", "tr8"]))
    rows = Expr("tab_row", value=np.array([1.0, 2.0]))
    e = sumproduct((keys == Expr("k", value="TR8")) * rows)
    assert e.text == "SUMPRODUCT((tab_key=k)*tab_row)"
    assert e.value == 2.0
    assert sumproduct(rows, rows).value == 5.0
    assert float(sumproduct(np.array([1.0, 2.0]), np.array([3.0, 4.0]))) == 11.0


def test_a_formula_is_its_text_after_an_equals_sign():
    assert (Expr("a", value=2.0) * 3).formula == "=a*3"


# --- no formula text by hand: the Excel modules build every formula with the algebra ---------

import ast                                   # noqa: E402
import pathlib                               # noqa: E402
import re                                    # noqa: E402

_LIB = pathlib.Path(__file__).resolve().parent.parent / "lib" / "leadscrew"
#: a string constant that looks like formula text: a leading '=', an Excel function call,
#: a text joined with &, a blank test
_FORMULA_TEXT = re.compile(r'^=|\b[A-Z][A-Z0-9.]*[A-Z]\(|"&|&"|=""|<>""')
#: the one module let through: put_text's test of a leading "=" (it writes no formula)
_KNOWN_HAND_WRITTEN = {"excel/book.py"}


def _formula_strings(path):
    """(line, text) of the string constants of a module that look like formula text,
    docstrings left out."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = {id(node.body[0].value) for node in ast.walk(tree)
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef))
            and node.body and isinstance(node.body[0], ast.Expr)
            and isinstance(node.body[0].value, ast.Constant)}
    return [(node.lineno, node.value) for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str)
            and id(node) not in docs and _FORMULA_TEXT.search(node.value)]


def test_the_finder_of_formula_text_finds_it():
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        p = pathlib.Path(tmp) / "m.py"
        p.write_text('"""IF() in a docstring is fine."""\nx = 1\n'
                     "a = f'=IF({x}=\"\",0,1)'\nb = '\"thread nut, \"&'\nc = 'TRIM('\n"
                     "d = 'plain text (see Checks)'\n")
        assert sorted(line for line, _ in _formula_strings(p)) == [3, 3, 4, 5]


def test_no_module_writes_formula_text_by_hand():
    modules = sorted(_LIB.glob("excel/*.py"))
    found = {}
    for path in modules:
        rel = path.relative_to(_LIB).as_posix()
        if rel in _KNOWN_HAND_WRITTEN:
            continue
        hits = _formula_strings(path)
        if hits:
            found[rel] = hits
    assert not found, f"formula text written by hand (use leadscrew.formula): {found}"
    assert {"excel/purchasing.py", "excel/inputs.py", "excel/catalogue.py", "excel/checks.py",
            "excel/calculation.py", "excel/charts.py", "excel/cells.py"} <= \
        {p.relative_to(_LIB).as_posix() for p in modules}


# --- the Purchasing sheet of designs the example cases do not have ---------------------------

def _unusual_purchase(tmp_path):
    """Two workbooks the example cases do not give: a screw in no catalogue with its standard
    spelt otherwise, inclined, no life required, three per machine; a catalogued screw whose
    Inputs' Ca is not the catalogue's, with a JIS class, in inch units, the case with no
    revision and no date."""
    from dataclasses import replace
    from leadscrew.cases import load_case
    from leadscrew.data import data_dir
    from leadscrew.export import export_axes

    def one(name, **changes):
        (key, a), = load_case(pathlib.Path(data_dir()) / "cases" / f"{name}.toml").axes.items()
        parts = dict(axis=a.axis, profile=a.profile, screw=a.screw, installation=a.installation,
                     motor=a.motor, requirements=a.requirements)
        for group, fields in changes.items():
            parts[group] = replace(parts[group], **fields)
        return {key: tuple(parts.values())}, parts
    axes, odd = one("vertical_axis", axis=dict(orientation="inclined", incline=30.0),
                    screw=dict(designation="ACME-BRAND X1", accuracy_standard="din 69051",
                               accuracy_grade="5"),
                    requirements=dict(life_hours=None, accuracy=None, backlash=20e-6))
    first = export_axes(tmp_path / "odd.xlsx", axes, dict(
        name="odd", revision=2, date="2026-02-01", units="metric", quantity=3))
    axes, differs = one("thk_transfer", screw=dict(dynamic_rating=5000.0, accuracy_grade="C5"))
    second = export_axes(tmp_path / "differs.xlsx", axes, dict(name="differs", units="inch"))
    return (first, odd), (second, differs)


def test_the_purchasing_values_of_unusual_designs_come_from_their_formulas(tmp_path):
    from openpyxl import load_workbook
    from leadscrew.accuracy import lead_deviation
    from leadscrew.units import unit_system
    from test_export import purchase_list
    (first, odd), (second, differs) = _unusual_purchase(tmp_path)
    wb = load_workbook(first, data_only=True)
    got = purchase_list(wb["Purchasing"])
    assert wb["Purchasing"]["A2"].value == "case odd, revision 2, date 2026-02-01"
    assert got["orientation"] == ["inclined 30.0°"]
    rows = {str(c.value).split("\n")[0]: c.row for c in wb["Purchasing"]["A"] if c.value}
    for field in ("maker", "nominal size (catalogue)"):                 # '' (read as None)
        assert wb["Purchasing"].cell(rows[field], 3).value in ("", None)
    assert got["catalogue entry"] == [
        "not in the catalogues: the supplier to confirm Ca and C0a"]
    assert got["accuracy class"] == ["din 69051 class 5"]      # as typed; looked up as ISO 3408
    stroke = odd["profile"].stroke
    assert got["ep over the stroke"] == pytest.approx(
        [lead_deviation(stroke, "5", "ISO 3408") * 1e6], rel=1e-12)
    assert got["required life"] == ["not specified"]
    assert got["required positioning accuracy"] == ["not required"]
    assert got["allowed backlash"] == pytest.approx([20.0])
    assert got["quantity per machine"] == [3]
    wb = load_workbook(second, data_only=True)
    got = purchase_list(wb["Purchasing"])
    assert wb["Purchasing"]["A2"].value == "case differs, revision , date "
    assert got["catalogue entry"] == [
        "the Inputs differ from the catalogue (Ca 5400 N, C0a 13600 N): check"]
    assert got["accuracy class"] == ["class C5"]                # no standard: by grade alone
    inch = unit_system("inch").size("small_length")
    assert got["ep over the stroke"] == pytest.approx(
        [lead_deviation(differs["profile"].stroke, "C5") / inch], rel=1e-12)


@pytest.mark.external
def test_the_purchasing_values_of_unusual_designs_are_what_both_engines_compute(tmp_path):
    """The stored value of every formula of the Purchasing, Inputs and RFQ catalogue sheets
    is what LibreOffice and Gnumeric compute from it."""
    from openpyxl import load_workbook
    from test_export import recalc, recalc_gnumeric
    for path, _ in _unusual_purchase(tmp_path):
        formulas, stored = load_workbook(path), load_workbook(path, data_only=True)
        for engine, book in (("libreoffice", recalc(tmp_path, path)[0]),
                             ("gnumeric", recalc_gnumeric(tmp_path, path))):
            computed = load_workbook(book, data_only=True)
            for sheet in ("Purchasing", "Inputs", "RFQ catalogue"):
                for row in formulas[sheet].iter_rows():
                    for cell in row:
                        if not (isinstance(cell.value, str) and cell.value.startswith("=")):
                            continue
                        want = stored[sheet][cell.coordinate].value
                        got = computed[sheet][cell.coordinate].value
                        where_ = (engine, str(path), sheet, cell.coordinate, cell.value)
                        if isinstance(want, float):
                            assert got == pytest.approx(want, rel=1e-9), where_
                        elif want in ("", None):                 # an empty text reads None
                            assert got in ("", None), where_
                        else:
                            assert got == want, where_


@pytest.mark.external
def test_a_blank_quantity_is_one_in_both_engines(tmp_path):
    """The Purchasing quantity of a case whose quantity cell was cleared is 1 in LibreOffice
    and in Gnumeric (a blank looked up is "" in one and 0 in the other)."""
    from openpyxl import load_workbook
    from test_export import recalc, recalc_gnumeric
    from leadscrew.cases import load_case
    from leadscrew.data import data_dir
    from leadscrew.export import export_case
    book = tmp_path / "blank.xlsx"
    export_case(load_case(pathlib.Path(data_dir()) / "cases" / "thk_transfer.toml"), book)
    wb = load_workbook(book)
    [cell] = [row[1] for row in wb["Tables"].iter_rows() if row[0].value == "quantity"]
    cell.value = None
    wb.save(book)
    for done in (recalc(tmp_path, book)[0], recalc_gnumeric(tmp_path, book)):
        ws = load_workbook(done, data_only=True)["Purchasing"]
        [row] = [r for r in ws.iter_rows() if r[0].value == "quantity per machine"]
        assert row[2].value == 1, done
