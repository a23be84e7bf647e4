"""Taking a case away from the page: the review report, the downloads and the case upload,
headless (the browser side is in test_browser.py).

The report must carry every check of the view with its margin, the governing check marked,
the inputs in the view's units and the sign-off; a download link must hand over exactly the
bytes written; no file name typed can leave the output folder; an uploaded case file is either
the chosen case, showing its own values, or a message, never a traceback.
"""

import datetime
import html as htmllib
import io
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from leadscrew import review, views
from leadscrew.case_writer import dumps_case
from leadscrew.cases import load_case, loads_case
from leadscrew.sizing import size_axis
from leadscrew.units import inch, mm, unit_system

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "data" / "cases"


def example(name):
    return CASES / name


def check_rows(text):
    """(name, value, limit, unit, margin, result, governing) of every check row of a report."""
    out = []
    for m in re.finditer(r"<tr class='check( governing)?'>(.*?)</tr>", text):
        cells = [htmllib.unescape(re.sub(r"<[^>]+>", "", c))
                 for c in re.findall(r"<td[^>]*>(.*?)</td>", m.group(2))]
        out.append(tuple(cells[:6]) + (bool(m.group(1)),))
    return out


def input_rows(text):
    """{label: (value, unit)} of the inputs table of a report."""
    section = text.split("<section class='inputs'>")[1].split("</section>")[0]
    out = {}
    for row in re.findall(r"<tr><td>(.*?)</td><td class='\w+'>(.*?)</td><td class='unit'>"
                          r"(.*?)</td>", section):
        out[htmllib.unescape(row[0])] = (htmllib.unescape(row[1]), htmllib.unescape(row[2]))
    return out


def assert_self_contained(text):
    assert text.startswith("<!DOCTYPE html>")
    assert "<script" not in text.lower() and "widget" not in text.lower()
    assert not re.search(r"(src|href)=['\"](?!data:)", text), "a link to another file"
    assert "@media print" in text and "@page" in text and "break-before: page" in text
    imgs = re.findall(r"<img [^>]*src='data:image/png;base64,([^']+)'", text)
    assert imgs
    import base64
    for b in imgs:
        assert base64.b64decode(b)[:8] == b"\x89PNG\r\n\x1a\n"


def assert_signoff(text):
    section = text.split("<section class='signoff'>")[1].split("</section>")[0]
    for role in review.SIGNOFF:
        assert f"<td class='role'>{role}</td>" in section
    for field in ("name", "date", "signature"):
        assert f">{field}</th>" in section
    assert section.count("<td class='line'></td>") == 3 * len(review.SIGNOFF)


# --- the report -----------------------------------------------------------------------------

def test_sizing_report_has_every_check_its_margin_and_the_governing_one():
    v = views.SizingView(case=example("thk_transfer.toml"))
    rep = v.result["report"]
    text = v.review_report("Checked in the design review of 14 December.")
    assert_self_contained(text)
    assert_signoff(text)
    rows = check_rows(text)
    assert len(rows) == len(rep.checks)
    us = v.units
    for c, (name, value, limit, unit, margin, result, gov) in zip(rep.checks, rows):
        assert name == c.name
        assert value == review.number(us.to_display(c.value, c.kind))
        assert unit == us.label(c.kind)
        if c.limit is not None:
            assert limit.endswith(review.number(us.to_display(c.limit, c.kind)))
            assert margin == review.margin_text(c.margin)
            assert result == ("PASS" if c.passed else "FAIL")
        assert gov == (c is rep.governing)
    assert sum(r[-1] for r in rows) == 1
    case = v.case
    assert f"<h1>Review report: {htmllib.escape(case.name)}</h1>" in text
    assert f"<td>revision</td><td>{case.revision}</td>" in text
    assert f"<td>date</td><td>{case.date.isoformat()}</td>" in text
    assert "Checked in the design review of 14 December." in text and case.notes in text
    # the duty cycle and the report's quantities are there too
    assert "Duty cycle of the chosen screw" in text and "back decelerate" in text
    for key, (value, kind, description) in rep.quantities.items():
        assert htmllib.escape(description) in text, key
    gov = rep.governing
    assert f"governing check: <b>{htmllib.escape(gov.name)}</b>" in text


def test_sizing_report_of_a_failing_candidate_says_which_checks_fail():
    v = views.SizingView(case=example("thk_transfer.toml"))
    v.controls["mass"].value = 2000.0                 # nothing passes: rank 1 fails
    v.controls["speed"].value = 3.0
    rep = v.result["report"]
    assert not rep.passed
    text = v.review_report()
    failed = [c.name for c in rep.checks if c.passed is False]
    assert failed and f"<b>FAIL</b>: {len(failed)} of" in text
    assert [r[0] for r in check_rows(text) if r[5] == "FAIL"] == failed


@pytest.mark.parametrize("cls", list(views.VIEWS.values()), ids=lambda c: c.__name__)
def test_lesson_report_has_every_checked_row_with_its_margin(cls):
    v = cls()
    text = v.review_report()
    assert_self_contained(text)
    assert_signoff(text)
    checked = [r for r in v.table_rows() if r.limit is not None and r.role != "input"]
    rows = check_rows(text)
    assert [r[0] for r in rows] == [r.quantity for r in checked]
    for r, shown in zip(checked, rows):
        assert shown[4] == review.margin_text(r.margin)
        assert shown[5] == ("PASS" if r.ok else "FAIL")
    least = min(checked, key=lambda r: r.margin)
    assert [r[0] for r in rows if r[-1]] == [least.quantity]
    # every control is an input of the report, in the view's units
    inputs = input_rows(text)
    for c in v.controls.values():
        assert c.label in inputs
        if isinstance(c, views.NumberControl):
            assert inputs[c.label][1] == v.units.label(c.kind)
    # the view's plot is embedded
    assert text.count("<figure>") >= 2


@pytest.mark.parametrize("system, value, unit", [("inch", "0.75", "in"),
                                                 ("metric", "19.05", "mm")])
def test_report_inputs_and_checks_are_in_the_chosen_units(system, value, unit):
    v = views.ThrustView(units=system)
    text = v.review_report()
    inputs = input_rows(text)
    assert inputs["root diameter d"] == (value, unit)
    force = unit_system(system).label("force")
    assert {r[3] for r in check_rows(text) if "thrust vs" in r[0]} == {force}
    assert ("inch-pound" if system == "inch" else "metric") in text
    assert ("size: letter" if system == "inch" else "size: A4") in text


def test_sizing_report_inputs_follow_the_unit_toggle():
    v = views.SizingView(case=example("thk_transfer.toml"))
    v.unit_toggle.value = "inch"
    text = v.review_report()
    inputs = input_rows(text)
    assert inputs["profile · stroke"] == (review.exact(round(1000 * mm / inch, 6)), "in") \
        or inputs["profile · stroke"][1] == "in"
    assert float(inputs["profile · stroke"][0].replace(",", "")) == pytest.approx(
        1000 * mm / inch, rel=1e-6)
    assert inputs["candidate sized"][0] == v.result["report"].name
    assert {r[3] for r in check_rows(text) if r[0] == "column buckling"} == {"lbf"}


def test_a_report_of_a_refused_input_is_refused():
    v = views.ThrustView()
    v.controls["root_diameter"].text.value = -1.0
    assert v.error
    assert v.exporter.review() is None
    assert v.exporter.error.startswith("root diameter d: got -1.0 in")
    assert v.exporter.report_link.value == ""


def test_report_numbers_and_margins_text():
    assert review.number(12345.6) == "12,346" and review.number(0.0123456) == "0.01235"
    assert review.number(29e6) == "29.00e6" and review.number(float("inf")) == "∞"
    assert review.margin_text(0.1234) == "+12.3 %" and review.margin_text(-2.0) == "-200.0 %"
    assert review.margin_text(None) == "" and review.exact(13600.0) == "13,600"


def test_cli_writes_the_review_report(tmp_path):
    out = subprocess.run([sys.executable, "-m", "leadscrew", "report",
                          str(example("machine_xyz.toml")), "--format", "html"],
                         capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert_self_contained(out)
    assert_signoff(out)
    case = load_case(example("machine_xyz.toml"))
    for name, rep in case.reports().items():
        assert f"axis {name}: " in out
        for c in rep.checks:
            assert htmllib.escape(c.name) in out
    assert len(check_rows(out)) == sum(len(r.checks) for r in case.reports().values())
    assert sum(r[-1] for r in check_rows(out)) == len(case.reports())


# --- the downloads --------------------------------------------------------------------------

def test_the_download_link_holds_the_workbook_written(tmp_path):
    from openpyxl import load_workbook
    v = views.SizingView(case=example("thk_transfer.toml"))
    v.exporter.folder.value = tmp_path
    path = v.exporter.export()
    assert path is not None and path.parent == tmp_path
    link = v.exporter.workbook_link.value
    assert f"download='{path.name}'" in link
    assert "href='data:application/vnd.openxmlformats-officedocument.spreadsheetml.sheet;" \
           "base64," in link
    data = views.link_bytes(link)
    assert data == path.read_bytes()
    assert "Checks" in load_workbook(io.BytesIO(data)).sheetnames
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]   # no temporary left
    # the link says so when the inputs move on
    v.controls["mass"].value = 100.0
    assert "made from earlier inputs" in v.exporter.workbook_link.value
    assert views.link_bytes(v.exporter.workbook_link.value) == data


def test_the_default_folder_is_the_repositorys_out_and_there_is_no_folder_box():
    v = views.ThrustView()
    assert Path(v.exporter.folder.value) == ROOT / "out"
    texts = [w for w in v.exporter.widget.children[0].children if hasattr(w, "value")
             and isinstance(w.value, str)]
    assert [w.description for w in texts] == ["file"]          # the file name only
    assert not hasattr(v.exporter.folder, "observe")            # not a widget


HOSTILE = ["../../etc/passwd", "/etc/cron.d/evil.xlsx", "..\\..\\windows\\evil.xlsx",
           "a b/c:d*?.xlsx", "....", "", "   ", "CON.xlsx", "x.XLSX", "nul\x00byte.xlsx",
           "é-ü.xlsx", ".hidden.xlsx", "-rf.xlsx", "~/x.xlsx", "x" * 400 + ".xlsx",
           "report.xlsx.exe", "$(rm -rf ~).xlsx"]


@pytest.fixture(scope="module")
def thrust_view():
    """One ThrustView for the file-name tests (each points its exporter elsewhere)."""
    return views.ThrustView()


@pytest.mark.parametrize("name", HOSTILE)
def test_a_hostile_file_name_is_made_safe(name, tmp_path, thrust_view):
    safe = views.safe_filename(name)
    assert re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9._-]*\.xlsx", safe), safe
    assert ".." not in safe and "/" not in safe and "\\" not in safe
    assert len(safe) <= 125 and safe.split(".")[0].upper() not in ("CON", "NUL")
    v = thrust_view
    folder = tmp_path / "out"
    v.exporter.folder.value = folder
    v.exporter.filename.value = name
    path = v.exporter.export()
    assert path is not None, v.exporter.error
    assert path.parent == folder and path.name == safe
    assert [p for p in tmp_path.rglob("*") if p.is_file()] == [path]


def test_safe_file_names_keep_a_good_name():
    assert views.safe_filename("thk_transfer-thk_wtf2040-2.xlsx") == \
        "thk_transfer-thk_wtf2040-2.xlsx"
    assert views.safe_filename("../../etc/passwd") == "etc_passwd.xlsx"
    assert views.safe_filename("my case", ".toml") == "my_case.toml"


def test_a_failed_export_leaves_nothing_on_disk(tmp_path):
    v = views.ThrustView()
    v.exporter.folder.value = tmp_path
    v.controls["root_diameter"].text.value = -1.0
    assert v.exporter.export() is None and v.exporter.workbook_link.value == ""
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("cls", list(views.VIEWS.values()), ids=lambda c: c.__name__)
def test_the_case_file_download_reloads_to_the_exported_case(cls):
    v = cls()
    text = v.exporter.case_file()
    assert text is not None, v.exporter.error
    assert views.link_bytes(v.exporter.case_link.value).decode() == text
    assert f"download='{v.exporter.stem()}.toml'" in v.exporter.case_link.value
    tomllib.loads(text)
    case = loads_case(text, source="download.toml")
    assert case.units == v.units.name
    (objs,) = v.export_spec()[0].values()
    want = size_axis(*objs)
    got = case.report()
    assert [c.name for c in got.checks] == [c.name for c in want.checks]
    for a, b in zip(got.checks, want.checks):
        assert a.value == pytest.approx(b.value, rel=1e-6), a.name
        if b.limit is not None:
            assert a.limit == pytest.approx(b.limit, rel=1e-6), a.name


def test_the_sizing_case_file_is_the_edited_axis_with_the_chosen_screw():
    v = views.SizingView(case=example("thk_transfer.toml"))
    v.controls["mass"].value = 95.0
    v.candidate.value = v.candidate.input.options[2][1]
    text = v.exporter.case_file()
    case = loads_case(text, source="sized.toml")
    ax = case.axis()
    assert ax.axis.mass == pytest.approx(95.0)
    assert ax.screw.designation == v.result["report"].name
    got, want = case.report(), v.result["report"]
    for a, b in zip(got.checks, want.checks):
        assert a.margin == pytest.approx(b.margin, abs=1e-6), a.name


# --- the upload -----------------------------------------------------------------------------

BAD_CASES = {
    "syntax.toml": b"name = 'unclosed\n",
    "unknown.toml": b"name = 'x'\n[axis]\nmass = '3 kg'\nmas = '3 kg'\n",
    "negative.toml": (example("teaching.toml").read_text().replace('stroke = "6 in"',
                                                                   'stroke = "-6 in"')).encode(),
    "latin1.toml": "name = 'Gr\u00f6\u00dfe'\n".encode("latin-1"),
    "noname.toml": b"[axis]\nmass = '3 kg'\n",
    "huge.toml": b"# " + b"x" * (views.SizingView.MAX_UPLOAD + 10),
}


@pytest.mark.parametrize("name", list(BAD_CASES))
def test_an_uploaded_bad_case_gives_a_message_not_a_traceback(name):
    v = views.SizingView(case=example("thk_transfer.toml"))
    before = (v.case_choice.value, list(v.case_choice.input.options), v.table.value)
    upload(v, name, BAD_CASES[name])
    assert v.upload_error and name in v.upload_error
    assert "Traceback" not in v.upload_error and "⚠" in v.upload_status.value
    assert htmllib.escape(v.upload_error) in v.upload_status.value
    assert (v.case_choice.value, list(v.case_choice.input.options), v.table.value) == before
    assert not v.output.outputs                       # nothing printed, no traceback
    if name in ("syntax.toml", "unknown.toml", "negative.toml", "noname.toml"):
        with pytest.raises(Exception) as err:          # the library's own message
            loads_case(BAD_CASES[name].decode(), source=name)
        assert v.upload_error == str(err.value)


def upload(view, name, content):
    """What the browser's FileUpload sends: a tuple with one file's dict."""
    view.upload.value = ({"name": name, "type": "application/toml", "size": len(content),
                          "content": memoryview(content),
                          "last_modified": datetime.datetime(2026, 12, 14)},)


def test_an_uploaded_good_case_becomes_the_chosen_case_and_its_values_show():
    text = example("teaching.toml").read_text()
    text = text.replace('name = "Teaching axis: 1/2-10 Acme, resin nut"',
                        'name = "Uploaded teaching axis"').replace('stroke = "6 in"',
                                                                   'stroke = "7.5 in"')
    v = views.SizingView(case=example("thk_transfer.toml"))
    upload(v, "../my axis.toml", text.encode())
    assert v.upload_error is None and "✔" in v.upload_status.value
    assert v.case_choice.value == "uploaded/my_axis.toml"
    label = next(lab for lab, key in v.case_choice.input.options if key == v.case_choice.value)
    assert "Uploaded teaching axis" in label and "my axis.toml" in label
    assert v.case.name == "Uploaded teaching axis" and v.case.source == "my axis.toml"
    assert v.units.name == "inch"
    assert v.controls["stroke"].value == pytest.approx(7.5 * inch)
    assert v.controls["stroke"].text.value == pytest.approx(7.5)
    assert v.controls["mass"].text.value == pytest.approx(3.0)          # 3 lb
    want = loads_case(text, source="my axis.toml")
    from leadscrew.selection import screen
    sel = screen(want.axis())
    assert v.result["selection"].count == sel.count
    assert f"{sel.count} candidates screened, {sel.passed_count} pass" in \
        v.candidates_table.value
    assert v.exporter.filename.value.startswith("my_axis-")
    # the same name again replaces it (one entry), and the other cases are still there
    upload(v, "../my axis.toml", text.replace("7.5 in", "5 in").encode())
    keys = [key for _, key in v.case_choice.input.options]
    assert keys.count("uploaded/my_axis.toml") == 1
    assert v.controls["stroke"].value == pytest.approx(5 * inch)
    v.case_choice.value = str(example("thk_transfer.toml"))
    assert v.units.name == "metric" and v.controls["stroke"].value == pytest.approx(1.0)
    v.case_choice.value = "uploaded/my_axis.toml"
    assert v.controls["stroke"].value == pytest.approx(5 * inch)


def test_an_uploaded_machine_case_offers_its_axes():
    v = views.SizingView(case=example("teaching.toml"))
    case = v.add_case_text(example("machine_xyz.toml").read_bytes(), "machine_xyz.toml")
    assert case is not None and case.machine
    assert v.axis_choice.widget.layout.display == ""
    assert [k for _, k in v.axis_choice.input.options] == list(case.axes)
    round_trip = loads_case(dumps_case(v.export_case()), source="m.toml")
    assert set(round_trip.axes) == set(case.axes)


# --- hostile text: nothing typed in a case reaches the page or the report as markup or CSS ----

HOSTILE_AXIS = "<img src=x onerror=alert(1)>"


def test_an_uploaded_axis_name_reaches_the_page_as_text_not_markup():
    """An axis name written as an HTML element shows as its text in 07's upload message."""
    text = example("machine_xyz.toml").read_text().replace("[axes.X.", f'[axes."{HOSTILE_AXIS}".')
    v = views.SizingView(case=example("teaching.toml"))
    case = v.add_case_text(text.encode(), "hostile.toml")
    assert case is not None and HOSTILE_AXIS in case.axes, v.upload_error
    status = v.upload_status.value
    assert "<img" not in status
    assert htmllib.escape(HOSTILE_AXIS) in status


def _css_strings(style):
    """Every double-quoted string of a style sheet, decoded as CSS Syntax Level 3 reads it
    (section 4.3.5: a string ends at its unescaped quote; a bare line break makes it a bad
    string), with the sheet left when each string is cut out."""
    strings, rest, i = [], [], 0
    while i < len(style):
        c = style[i]
        if c != '"':
            rest.append(c)
            i += 1
            continue
        i += 1
        out = []
        while True:
            c = style[i]
            assert c not in "\n\r\f", f"a line break ends the string early: {style[i - 20:i]!r}"
            if c == '"':
                i += 1
                break
            if c == "\\":
                m = re.match(r"[0-9a-fA-F]{1,6} ?", style[i + 1:])
                if m:
                    out.append(chr(int(m.group().strip(), 16)))
                    i += 1 + len(m.group())
                else:
                    out.append(style[i + 1])
                    i += 2
                continue
            out.append(c)
            i += 1
        strings.append("".join(out))
        rest.append('""')
    return strings, "".join(rest)


@pytest.mark.parametrize("name", ['x"\r} body { background: url(http://evil.example/) } p{"',
                                  "a\nb\r\nc\\\"</style><script>alert(1)</script>",
                                  "Axe µ² « quoted » ; } @import 'http://evil.example/a.css';"])
def test_a_case_name_stays_inside_the_reports_footer_string(name):
    """A case name with quotes, line breaks, backslashes, braces or ``</style>`` is the
    footer's text and nothing else: the style sheet around it is the one a plain name gets."""
    text = example("thk_transfer.toml").read_text()
    plain = loads_case(text, source="plain.toml")
    hostile = loads_case(re.sub(r'(?m)^name = ".*"$', lambda m: "name = " + json_string(name), text,
                                count=1),
                         source="hostile.toml")
    assert hostile.name == name
    styles = []
    for case in (plain, hostile):
        page = review.sizing_review(case)
        style = page.split("<style>", 1)[1].split("</style>", 1)[0]
        strings, rest = _css_strings(style)
        styles.append(rest)
        footer = [s for s in strings if case.name in s]
        assert footer, f"no CSS string holds the case name in {strings}"
    assert styles[0] == styles[1]


def json_string(text):
    """``text`` as a TOML basic string (JSON's escapes are TOML's)."""
    import json
    return json.dumps(text)
