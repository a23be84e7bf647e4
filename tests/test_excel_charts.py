"""The charts at the foot of each Checks sheet (leadscrew.excel.charts): the permissible load
and speed against length, with the operating point.

The charts are read from the .xlsx file's own XML (the chart parts and the drawing that
anchors them to a sheet), not through openpyxl's chart objects; the ranges they plot are
read back from the sheet and compared with numbers worked out here.

THK's selection example "High-speed Transfer Equipment" (data/cases/thk_transfer.toml:
WTF2040-2, root d1 = 17.5 mm, ball-centre diameter 20.75 mm and lead 40 mm from
data/ball_screws.csv; E = 2.06e11 Pa and ρ = 7850 kg/m³ from data/materials.csv, steel-thk)
gives, over lengths L = 0.5 ... 2.0 x 1100 mm:

* the permissible load P = η·π²·E·I/(L²·S), I = π·d1⁴/64, η = 4 fixed-fixed, S = 2 (Euler;
  THK's P1 = η2·d1⁴/La²·10⁴ with η2 = 20 prints 15,500 N at La = 1100 mm);
* the permissible speed, the lower of 0.8·(λ/L)²·(d1/4)·√(E/ρ) with THK's λ1 = 3.927
  (fixed-supported; THK prints 2180 rpm at Lb = 1100 mm) and DN/D = 70000/20.75 rpm (3370);
* the operating point: 550 N peak force (THK) at 1100 mm, and (1 m/s)/(40 mm) = 1500 rpm.
"""

import math
import posixpath
import re
import zipfile
from xml.etree import ElementTree

import pytest

from leadscrew.excel import export_case
from test_excel_calculation import Book
from test_export import case

NS = {"c": "http://schemas.openxmlformats.org/drawingml/2006/chart",
      "a": "http://schemas.openxmlformats.org/drawingml/2006/main",
      "xdr": "http://schemas.openxmlformats.org/drawingml/2006/spreadsheetDrawing",
      "m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main",
      "r": "http://schemas.openxmlformats.org/officeDocument/2006/relationships",
      "rel": "http://schemas.openxmlformats.org/package/2006/relationships"}

#: THK's example, from the case file and the data files (see the module docstring)
LA, D1, DPW, LEAD = 1.100, 17.5e-3, 20.75e-3, 40e-3
E, RHO = 2.06e11, 7850.0
#: the lengths charted, as factors of the axis's own (0.5 to 2.0 in 26 steps)
FACTORS = [0.5 + 1.5 * k / 25 for k in range(26)]


def rpm(omega):
    return omega * 60 / (2 * math.pi)


def _rels(z, part):
    """{relationship id: target part} of the package part ``part``."""
    folder, name = posixpath.split(part)
    path = posixpath.join(folder, "_rels", name + ".rels")
    if path not in z.namelist():
        return {}
    root = ElementTree.fromstring(z.read(path))
    def target(t):                    # absolute from the package's root, or relative
        return t.lstrip("/") if t.startswith("/") else posixpath.normpath(
            posixpath.join(folder, t))
    return {r.get("Id"): target(r.get("Target")) for r in root.findall("rel:Relationship", NS)}


def _text(node):
    return "".join(t.text or "" for t in node.iter(f"{{{NS['a']}}}t")) if node is not None \
        else None


def charts_of(path):
    """{sheet title: [chart]} of the workbook at ``path``, each chart a dict: title, axis
    titles (x, y), series (title, x ref, y ref) and its anchor (from and to: column, row,
    0-based)."""
    out = {}
    with zipfile.ZipFile(path) as z:
        book = ElementTree.fromstring(z.read("xl/workbook.xml"))
        parts = _rels(z, "xl/workbook.xml")
        for sheet in book.find("m:sheets", NS):
            part = parts[sheet.get(f"{{{NS['r']}}}id")]
            root = ElementTree.fromstring(z.read(part))
            charts = []
            for drawing in root.findall("m:drawing", NS):
                dpart = _rels(z, part)[drawing.get(f"{{{NS['r']}}}id")]
                chart_parts = _rels(z, dpart)
                for anchor in ElementTree.fromstring(z.read(dpart)):
                    ref = anchor.find(".//c:chart", NS)
                    if ref is None:
                        continue
                    ends = [(int(anchor.find(f"xdr:{e}/xdr:col", NS).text),
                             int(anchor.find(f"xdr:{e}/xdr:row", NS).text),
                             int(anchor.find(f"xdr:{e}/xdr:colOff", NS).text))
                            for e in ("from", "to")]
                    chart = ElementTree.fromstring(
                        z.read(chart_parts[ref.get(f"{{{NS['r']}}}id")]))
                    axes = {ax.find("c:axPos", NS).get("val"): _text(ax.find("c:title", NS))
                            for ax in chart.iter(f"{{{NS['c']}}}valAx")}
                    series = [(ser.findtext("c:tx/c:v", namespaces=NS),
                               ser.findtext("c:xVal/c:numRef/c:f", namespaces=NS),
                               ser.findtext("c:yVal/c:numRef/c:f", namespaces=NS))
                              for ser in chart.iter(f"{{{NS['c']}}}ser")]
                    charts.append(dict(title=_text(chart.find("c:chart/c:title", NS)),
                                       x_title=axes["b"], y_title=axes["l"], series=series,
                                       anchor=ends,
                                       kind=[k.tag.split("}")[1] for k in
                                             chart.find("c:chart/c:plotArea", NS)
                                             if k.tag.endswith("Chart")]))
            if charts:
                out[sheet.get("name")] = charts
    return out


def read_range(book, ref):
    """The stored values of the range ``ref`` ('Checks'!$A$58:$A$83 or one cell), a list, and
    the sheet, column and rows it covers."""
    m = re.fullmatch(r"'(?P<s>[^']+)'!\$(?P<c>[A-Z]+)\$(?P<r1>\d+)(?::\$(?P=c)\$(?P<r2>\d+))?",
                     ref)
    assert m, ref
    r1, r2 = int(m["r1"]), int(m["r2"] or m["r1"])
    ws = book.values[m["s"]]
    return [ws[f"{m['c']}{r}"].value for r in range(r1, r2 + 1)], (m["s"], m["c"], r1, r2)


@pytest.fixture(scope="module")
def thk(tmp_path_factory):
    return Book(export_case(case("thk_transfer"), tmp_path_factory.mktemp("ch") / "thk.xlsx"))


@pytest.fixture(scope="module")
def teaching(tmp_path_factory):
    return Book(export_case(case("teaching"), tmp_path_factory.mktemp("ch") / "teach.xlsx"))


@pytest.fixture(scope="module")
def machine(tmp_path_factory):
    return Book(export_case(case("machine_xyz"), tmp_path_factory.mktemp("ch") / "xyz.xlsx"))


def plotted(book, sheet="Checks"):
    """{chart title: {series title: (x values, y values)}} of the sheet's charts."""
    return {ch["title"]: {t: (read_range(book, x)[0], read_range(book, y)[0])
                          for t, x, y in ch["series"]}
            for ch in charts_of(book.path)[sheet]}


@pytest.mark.parametrize("name, force, length, speed", [
    ("thk", "N", "mm", "rpm"), ("teaching", "lbf", "in", "rpm")])
def test_each_checks_sheet_has_the_load_and_the_speed_chart(request, name, force, length,
                                                            speed):
    """Two scatter charts on the Checks sheet and none elsewhere, each a curve titled
    'permissible' and an 'operating point', the axes titled in the case's units."""
    book = request.getfixturevalue(name)
    charts = charts_of(book.path)
    assert list(charts) == ["Checks"]
    load, rate = charts["Checks"]
    assert (load["title"], load["x_title"], load["y_title"]) == (
        "Column buckling: permissible load", f"buckling length [{length}]", f"force [{force}]")
    assert (rate["title"], rate["x_title"], rate["y_title"]) == (
        "Permissible screw speed", f"span [{length}]", f"speed [{speed}]")
    for ch in (load, rate):
        assert ch["kind"] == ["scatterChart"]
        assert [s[0] for s in ch["series"]] == ["permissible", "operating point"]


def test_the_charts_stand_side_by_side_in_the_print_area_above_their_data(thk):
    """The load chart on columns A to G, the speed chart on H to P, on the same 18 rows, in
    the printed area; the data they plot under it, not printed."""
    load, rate = charts_of(thk.path)["Checks"]
    (c0, r0, _), (c1, r1, _) = load["anchor"]
    (d0, s0, off), (d1, s1, _) = rate["anchor"]
    assert (c0, c1, d0, d1) == (0, 7, 7, 16) and off > 0       # a gap between the two
    assert r0 == s0 and r1 == s1 == r0 + 18
    area = re.fullmatch(r"'Checks'!\$A\$1:\$P\$(\d+)", thk.wb["Checks"].print_area)
    assert area and int(area[1]) == r1                          # the charts end the print
    rows = {read_range(thk, ref)[1][2] for ch in (load, rate) for _, x, y in ch["series"]
            for ref in (x, y)}
    assert min(rows) > int(area[1])


def test_the_series_plot_the_chart_data_columns_under_their_headings(thk):
    """Each series refers to the Checks sheet's chart data: the curve to 26 rows of a column
    pair (length, then load or speed), the operating point to the first row of the pair
    beside it; the headings two rows above, the units one row above."""
    load, rate = charts_of(thk.path)["Checks"]
    ws = thk.values["Checks"]
    for ch, heads, units in (
            (load, ("buckling length", "permissible load", "operating length", "peak force"),
             ("mm", "N", "mm", "N")),
            (rate, ("span", "permissible speed", "operating span", "max screw speed"),
             ("mm", "rpm", "mm", "rpm"))):
        (_, cx, cy), (_, ox, oy) = ch["series"]
        refs = [read_range(thk, r)[1] for r in (cx, cy, ox, oy)]
        assert {r[0] for r in refs} == {"Checks"}
        first = refs[0][2]
        assert [r[2:] for r in refs] == [(first, first + 25)] * 2 + [(first, first)] * 2
        cols = [r[1] for r in refs]
        assert [ws[f"{c}{first - 2}"].value for c in cols] == list(heads)
        assert [ws[f"{c}{first - 1}"].value for c in cols] == list(units)


def euler_load(length):
    """THK's permissible load [N]: Euler fixed-fixed (η = 4) over the safety factor 2."""
    return 4 * math.pi**2 * E * (math.pi * D1**4 / 64) / length**2 / 2


def thk_speed(length):
    """THK's permissible speed [rpm]: 0.8 of the whirl speed with λ1 = 3.927, or DN/D."""
    whirl = (3.927 / length) ** 2 * (D1 / 4) * math.sqrt(E / RHO)
    return min(rpm(0.8 * whirl), 70000 / (DPW * 1000))


def test_the_load_curve_is_eulers_column_load_and_thks_15500_newtons(thk):
    x, y = plotted(thk)["Column buckling: permissible load"]["permissible"]
    assert x == pytest.approx([1000 * LA * f for f in FACTORS], rel=1e-12)     # mm
    assert y == pytest.approx([euler_load(LA * f) for f in FACTORS], rel=1e-9)
    # the 1/L² law back to THK's printed 15,500 N at La = 1100 mm (η2 = 20 is rounded)
    for xi, yi in zip(x, y):
        assert yi * (xi / 1100) ** 2 == pytest.approx(15500, rel=3e-3)


def test_the_speed_curve_is_80_percent_of_the_whirl_speed_under_the_dn_limit(thk):
    x, y = plotted(thk)["Permissible screw speed"]["permissible"]
    assert x == pytest.approx([1000 * LA * f for f in FACTORS], rel=1e-12)
    assert y == pytest.approx([thk_speed(LA * f) for f in FACTORS], rel=1e-5)
    capped = [yi for yi in y if yi == pytest.approx(3373.49, rel=1e-5)]
    assert 0 < len(capped) < len(y)                             # short spans: the DN limit
    assert capped[0] == pytest.approx(3370, rel=2e-3)           # THK's printed DN limit
    for xi, yi in zip(x, y):
        if yi not in capped:                                    # THK's 2180 rpm by 1/L²
            assert yi * (xi / 1100) ** 2 == pytest.approx(2180, rel=3e-3)


def test_the_operating_point_is_the_peak_force_and_the_top_screw_speed(thk):
    charts = plotted(thk)
    (x,), (y,) = charts["Column buckling: permissible load"]["operating point"]
    assert x == pytest.approx(1100) and y == pytest.approx(550, rel=2e-3)     # THK: 550 N
    (x,), (y,) = charts["Permissible screw speed"]["operating point"]
    assert x == pytest.approx(1100) and y == pytest.approx(rpm(2 * math.pi * 1.0 / LEAD),
                                                           rel=1e-9)
    assert y == pytest.approx(1500, rel=1e-9)


def test_a_lead_screws_speed_curve_has_no_dn_limit_and_falls_as_one_over_l_squared(teaching):
    """The teaching axis (an Acme screw, no DN limit): the permissible speed is 0.8 of the
    critical speed over the whole range, N·L² the same at every span (9 in: 4.5 to 18 in);
    its load curve P·L² likewise (8 in: 4 to 16 in)."""
    charts = plotted(teaching)
    for title, own in (("Permissible screw speed", 9.0),
                       ("Column buckling: permissible load", 8.0)):
        x, y = charts[title]["permissible"]
        assert x == pytest.approx([own * f for f in FACTORS], rel=1e-12)
        products = [yi * xi**2 for xi, yi in zip(x, y)]
        assert products == pytest.approx([products[0]] * len(x), rel=1e-9)


def test_each_axis_of_a_machine_charts_on_its_own_checks_sheet(machine):
    """machine_xyz: each axis's Checks sheet has its two charts, every series referring to
    that sheet, and the lengths its own axis's (the X, Y and Z spans differ)."""
    charts = charts_of(machine.path)
    assert sorted(charts) == ["X Checks", "Y Checks", "Z Checks"]
    spans = {}
    for sheet, (load, rate) in charts.items():
        for ch in (load, rate):
            for _, x, y in ch["series"]:
                assert read_range(machine, x)[1][0] == read_range(machine, y)[1][0] == sheet
        spans[sheet] = read_range(machine, rate["series"][1][1])[0][0]
    assert len(set(spans.values())) == 3, spans


def test_the_chart_data_are_live_formulas_of_the_inputs(thk):
    """Each plotted cell is a formula: the load at the first length, evaluated with the
    buckling length doubled on the Inputs sheet, is a quarter (1/L²); the operating length
    follows the input."""
    load = charts_of(thk.path)["Checks"][0]
    _, (sheet, col, first, _) = read_range(thk, load["series"][0][2])
    cell = thk.wb[sheet][f"{col}{first}"]
    assert str(cell.value).startswith("=")
    doubled = thk.evaluate_formula(cell.value, sheet, inst_buckling_length=2 * LA)
    assert doubled == pytest.approx(euler_load(2 * LA * 0.5), rel=1e-9)
    _, (sheet, col, row, _) = read_range(thk, load["series"][1][1])
    assert thk.evaluate_formula(thk.wb[sheet][f"{col}{row}"].value, sheet,
                                inst_buckling_length=2 * LA) == pytest.approx(2200)
