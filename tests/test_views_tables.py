"""The views' number formats and tables (leadscrew.views.tables): the results row's margin and
verdict, its display in either unit system, and the HTML and text tables."""

import math

import pandas as pd
import pytest

from leadscrew.units import lbf, unit_system
from leadscrew.views.tables import (Row, compare, comparison_table, fmt, inline_table_css,
                                    message_html, percent_text, plain_fmt, render_frame,
                                    render_table, round_display, sig4, text_table)

INCH, METRIC = unit_system("inch"), unit_system("metric")


@pytest.mark.parametrize("x, text", [
    (12345.678, "12,346"), (1.23456, "1.235"), (0.5, "0.5"), (29e6, "29.00e6"),
    (1.5e9, "1.500e9"), (0.000012345, "1.234e-05"), (0.0, "0"), (math.nan, "—"),
    (math.inf, "∞"), (-12345.0, "-12,345"), ("yes", "yes"), (None, "")])
def test_numbers_at_four_significant_digits(x, text):
    assert fmt(x) == text


def test_the_other_number_forms():
    assert plain_fmt(3.937e-5) == "0.00003937"             # written out, not 3.937e-05
    assert plain_fmt(12.5) == "12.5"
    assert round_display(0.75000000001) == 0.75
    assert sig4(170285) == "170,300" and sig4(1234.5) == "1,234" and sig4(29e6) == "29.00e6"
    assert sig4(None) == "" and sig4("n/a") == "n/a"
    assert percent_text(0.1234) == "+12.3 %" and percent_text(-0.05) == "-5.0 %"
    assert percent_text(math.nan) == "—"


def test_a_row_judges_its_value_against_its_limit():
    """margin = 1 − value/limit for a maximum, value/limit − 1 for a minimum."""
    peak = Row("peak thrust", 750.0, "force", limit=1000.0, sense="max")
    life = Row("rating life", 15_000.0, "hours", limit=20_000.0, sense="min")
    assert peak.margin == pytest.approx(0.25) and peak.ok is True
    assert life.margin == pytest.approx(-0.25) and life.ok is False
    info = Row("lead", 0.005, "length", role="input")
    assert info.margin is None and info.ok is None


def test_a_row_is_shown_in_the_units_asked_for():
    row = Row("peak thrust", 100 * lbf, "force", limit=400 * lbf)
    assert row.shown(INCH) == ("peak thrust", "100", "lbf", "≤ 400", "+75.0 %", "PASS")
    assert row.shown(METRIC)[1:4] == ("444.8", "N", "≤ 1,779")     # 100 lbf = 444.82 N
    at_least = Row("life", 10.0, "hours", limit=20.0, sense="min")
    assert at_least.shown(METRIC)[3:] == ("≥ 20", "-50.0 %", "FAIL")


def test_the_html_table_marks_sections_verdicts_and_the_governing_row():
    rows = [Row("lead", 0.005, "length", role="input"),
            Row("buckling <load>", 500.0, "force", limit=1000.0),
            Row("critical speed", 90.0, "speed", limit=100.0)]
    html = render_table(rows, METRIC, highlight="critical speed", caption="Checks & more")
    assert html.count("<tr class='section'>") == 2                  # inputs, then results
    assert "<caption>Checks &amp; more</caption>" in html
    assert "buckling &lt;load&gt;" in html                             # escaped
    assert "<tr class='result governing'>" in html and "◀ governing (least margin)" in html
    assert html.count("class='pass'>PASS") == 2
    inline = inline_table_css(html)
    assert "<style>" not in inline and "class=" not in inline
    assert "style='border-collapse:collapse" in inline


def test_the_text_table_lines_up_its_columns():
    rows = [Row("peak thrust", 100 * lbf, "force", limit=400 * lbf),
            Row("rating life", 15_000.0, "hours", limit=20_000.0, sense="min")]
    lines = text_table(rows, INCH).splitlines()
    assert lines[0].split() == ["quantity", "value", "unit", "limit", "margin", "check"]
    assert lines[2].split()[-1] == "FAIL" and lines[1].split()[-1] == "PASS"
    assert len({len(line) for line in lines}) == 1                     # right-aligned


def test_a_frame_as_a_table():
    frame = pd.DataFrame({"margin": [0.25, -0.1], "ok": [True, False], "name": ["a", "b<"],
                          "N": [1234.5, 2.0]}, index=pd.Index(["x", "y"], name="screw"))
    html = render_frame(frame, status=("ok",), percent=("margin",), chosen="y")
    assert "<th>screw</th>" in html and "+25.0 %" in html and "-10.0 %" in html
    assert "class='pass'>PASS" in html and "class='fail'>FAIL" in html
    assert "<tr class='chosen'><td>y</td>" in html and "b&lt;" in html and "1,234" in html
    assert "<th>screw</th>" not in render_frame(frame, index=False)


def test_a_worked_example_against_the_library():
    """difference = library − published, and as a percentage of the published value."""
    assert compare("buckling", 15_500.0, 15_655.0, "N") == \
        "buckling: published 15,500 N, library 15,655 N, difference 155 N (+1.00 %)"
    table = comparison_table([("buckling", 15_500.0, 15_655.0, "N"), ("zero", 0.0, 1.0, "")])
    lines = table.splitlines()
    assert lines[1].split() == ["buckling", "15,500", "15,655", "+1.00", "%", "N"]
    assert lines[2].split() == ["zero", "0", "1"]                     # no percentage of 0


def test_message_boxes():
    assert "class='ls-error'>⚠ bad" in message_html("bad")
    assert "class='ls-ok'>✔ done" in message_html("done", ok=True)
