"""Issue 18, items 4 and 5: inputs that made a check vanish or loosen (a wrong pass) and
workbook cells that changed on the way in without a word (a silent change). Each test failed
before its rule."""

import functools
from pathlib import Path

import pytest

from leadscrew.cases import example_cases, loads_case
from leadscrew.errors import InputError

TEXTS = {p.name: p.read_text(encoding="utf-8") for p in example_cases()}


def changed(name, old, new):
    """The text of example case ``name`` with ``old`` (which it must hold) replaced by ``new``."""
    text = TEXTS[name]
    assert old in text, old
    return text.replace(old, new, 1)


def refused(text, *words):
    """The message loading ``text`` raises; it must name each of ``words``."""
    with pytest.raises(InputError) as info:
        loads_case(text)
    message = str(info.value)
    for w in words:
        assert w in message, message
    return message


# --- item 4: wrong passes from case files ----------------------------------------------------

def test_the_example_cases_load_and_size():
    for name, text in TEXTS.items():
        case = loads_case(text)
        assert case.reports(), name


def test_a_rotor_inertia_of_zero_is_refused():
    """0 kg·cm² removed the inertia-ratio check: the vertical axis went FAIL -> PASS."""
    text = changed("vertical_axis.toml", 'rotor_inertia = "0.37 kg*cm^2"',
                   'rotor_inertia = "0 kg*cm^2"')
    refused(text, "motor.rotor_inertia", "0 kg*cm^2", "must be")


def test_a_speed_span_shorter_than_the_stroke_is_refused():
    """A 1 mm span with a 1,000 mm stroke turned the critical speed FAIL -> PASS."""
    text = changed("thk_transfer.toml", 'speed_span = "1100 mm"', 'speed_span = "1 mm"')
    message = refused(text, "installation.speed_span", "1 mm", "stroke")
    assert "1,000 mm" in message, message


def test_a_buckling_length_shorter_than_the_stroke_is_refused():
    text = changed("thk_transfer.toml", 'buckling_length = "1100 mm"',
                   'buckling_length = "10 mm"')
    refused(text, "installation.buckling_length", "10 mm", "stroke")


def test_the_speed_span_holds_the_stroke_and_a_thread_nut():
    """article_acme: a 12 in stroke and a 1.5 in nut need a 13.5 in span."""
    text = changed("article_acme.toml", 'speed_span = "20 in"', 'speed_span = "13 in"')
    refused(text, "installation.speed_span", "nut")
    loads_case(changed("article_acme.toml", 'speed_span = "20 in"', 'speed_span = "13.5 in"'))


def test_a_ball_centre_diameter_off_the_groove_is_refused():
    """2 mm on a 17.5 mm root was accepted and raised the DN speed limit tenfold."""
    for dp in ("2 mm", "17.5 mm", "40 mm"):
        text = changed("thk_transfer.toml", 'dn_limit = 70000',
                       f'dn_limit = 70000\nball_center_diameter = "{dp}"')
        refused(text, "screw.ball_center_diameter", dp, "root")
    loads_case(changed("thk_transfer.toml", 'dn_limit = 70000',
                       'dn_limit = 70000\nball_center_diameter = "21 mm"'))


def test_a_pitch_diameter_off_the_thread_is_refused():
    """A thread's pitch diameter of 1 µm made its lead angle, and its efficiency, absurd."""
    for d2 in ("0.001 in", "2 in"):
        text = changed("article_acme.toml", 'efficiency = 0.4', f'pitch_diameter = "{d2}"')
        refused(text, "screw.pitch_diameter", "root")


def test_a_backward_efficiency_above_the_forward_one_is_refused():
    text = changed("thk_transfer.toml", "efficiency = 0.9",
                   "efficiency = 0.9\nback_efficiency = 0.95")
    refused(text, "screw.back_efficiency", "0.95", "forward")
    loads_case(changed("thk_transfer.toml", "efficiency = 0.9",
                       "efficiency = 0.9\nback_efficiency = 0.85"))


def test_a_screw_inertia_far_below_its_shaft_is_refused():
    """A millionth of the shaft's inertia was accepted and loosened the inertia ratio."""
    text = changed("thk_transfer.toml", 'inertia = "1.476 kg*cm^2"',
                   'inertia = "1.476e-6 kg*cm^2"')
    refused(text, "screw.inertia", "root diameter")


@pytest.mark.parametrize("name, old, new", [
    ("teaching.toml", "microsteps = 8", "microsteps = 2.5"),
    ("teaching.toml", "counts_per_rev = 200", "counts_per_rev = 200.5"),
])
def test_counts_must_be_whole_numbers(name, old, new):
    field = new.split(" =")[0]
    refused(changed(name, old, new), f"motor.{field}", "whole number")
    loads_case(changed(name, old, old.split(" = ")[0] + " = " + old.split(" = ")[1] + ".0"))


def test_the_python_api_refuses_the_same():
    from dataclasses import replace
    from leadscrew.drive import Motor
    from leadscrew.sizing import size_axis
    ax = loads_case(TEXTS["thk_transfer.toml"]).axis()
    with pytest.raises(InputError, match="rotor_inertia: got 0.0"):
        Motor(rotor_inertia=0.0)
    with pytest.raises(InputError, match="microsteps: got 2.5"):
        Motor(rotor_inertia=1e-4, microsteps=2.5)
    with pytest.raises(InputError, match="ball_center_diameter"):
        replace(ax.screw, ball_center_diameter=0.002)
    with pytest.raises(InputError, match="installation.speed_span: got 0.001 m"):
        size_axis(ax.axis, ax.profile, ax.screw, replace(ax.installation, speed_span=0.001),
                  ax.motor, ax.requirements)


# --- item 5: silent changes on import -------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _exported(name):
    """The bytes of example case ``name`` exported (once per test run: the tests edit copies)."""
    import tempfile
    from leadscrew.cases import load_case
    from leadscrew.excel import export_case
    with tempfile.TemporaryDirectory() as tmp:
        path = export_case(load_case(next(p for p in example_cases() if p.name == name)),
                           str(Path(tmp) / "book.xlsx"))
        return Path(path).read_bytes()


def _book(tmp_path, name, edit):
    """Example case ``name`` exported, edited by ``edit(workbook)`` with openpyxl and saved:
    the path."""
    import openpyxl
    path = tmp_path / "book.xlsx"
    path.write_bytes(_exported(name))
    wb = openpyxl.load_workbook(path)
    edit(wb)
    wb.save(path)
    return str(path)


def _input_cell(wb, key, sheet="Inputs"):
    ws = wb[sheet]
    for row in ws.iter_rows(min_row=6, max_col=7):
        if row[6].value == key:
            return row[2]
    raise AssertionError(key)


def _set(key, value, sheet="Inputs"):
    def edit(wb):
        _input_cell(wb, key, sheet).value = value
    return edit


def _meta_cell(wb, label):
    (sheet, ref), = wb.defined_names["case_meta"].destinations
    for r in wb[sheet][ref.replace("$", "")]:
        if r[0].value == label:
            return r[1]
    raise AssertionError(label)


def import_refused(path, *words):
    from leadscrew.excel.readback import read_case
    with pytest.raises(InputError) as info:
        read_case(path)
    message = str(info.value)
    for w in words:
        assert w in message, message
    return message


def _where(tmp_path, name, key, sheet="Inputs"):
    """The cell reference 'Inputs!C7' of ``key``."""
    import io
    import openpyxl
    wb = openpyxl.load_workbook(io.BytesIO(_exported(name)))
    return f"{sheet}!{_input_cell(wb, key, sheet).coordinate}"


@pytest.mark.parametrize("name, key", [
    ("vertical_axis.toml", "axis.orientation"),        # became horizontal: 318 -> 74 N
    ("vertical_axis.toml", "axis.friction"),           # became the default 0
    ("vertical_axis.toml", "screw.preload_method"),
    ("vertical_axis.toml", "installation.axial_load_on_whirl"),
    ("vertical_axis.toml", "installation.speed_margin"),
    ("teaching.toml", "motor.microsteps"),
])
def test_a_blank_required_cell_is_refused_not_defaulted(tmp_path, name, key):
    where = _where(tmp_path, name, key)
    import_refused(_book(tmp_path, name, _set(key, None)), where, "blank")


def test_a_blank_optional_cell_stays_no_value(tmp_path):
    from leadscrew.excel.readback import read_case
    back = read_case(_book(tmp_path, "vertical_axis.toml", _set("requirements.accuracy", None)))
    assert back.axis().requirements.accuracy is None


@pytest.mark.parametrize("text", ["1_000", "1,000", "nan", "inf", "0x10", "25 kg", "½"])
def test_text_a_spreadsheet_does_not_read_as_a_number_is_refused(tmp_path, text):
    where = _where(tmp_path, "vertical_axis.toml", "axis.mass")
    import_refused(_book(tmp_path, "vertical_axis.toml", _set("axis.mass", text)), where,
                   "number")


def test_a_number_typed_as_text_is_read_as_the_spreadsheet_reads_it(tmp_path):
    from leadscrew.excel.readback import read_case
    back = read_case(_book(tmp_path, "vertical_axis.toml", _set("axis.mass", " 30 ")))
    assert back.axis().axis.mass == 30.0


@pytest.mark.parametrize("key, value", [("screw.designation", "=A1&\"x\""),
                                        ("axis.mass", "=20+5"),
                                        ("axis.orientation", "=\"vertical-up\"")])
def test_a_formula_in_an_input_cell_is_refused(tmp_path, key, value):
    where = _where(tmp_path, "vertical_axis.toml", key)
    import_refused(_book(tmp_path, "vertical_axis.toml", _set(key, value)), where, "formula")


def test_a_non_integer_count_is_refused(tmp_path):
    where = _where(tmp_path, "teaching.toml", "motor.microsteps")
    import_refused(_book(tmp_path, "teaching.toml", _set("motor.microsteps", 2.5)), where,
                   "whole")


def test_a_non_integer_quantity_is_refused(tmp_path):
    def edit(wb):
        _meta_cell(wb, "quantity").value = 2.5
    message = import_refused(_book(tmp_path, "vertical_axis.toml", edit), "quantity", "2.5",
                             "whole")
    assert "Tables!B" in message, message


@pytest.mark.parametrize("label", ["quantity", "name", "machine"])
def test_a_blank_case_cell_is_refused(tmp_path, label):
    def edit(wb):
        _meta_cell(wb, label).value = None
    import_refused(_book(tmp_path, "vertical_axis.toml", edit), label, "Tables!B")


def test_a_missing_case_meta_name_is_refused(tmp_path):
    """Without it the revision, the date and the notes were dropped without a word."""
    def edit(wb):
        del wb.defined_names["case_meta"]
    import_refused(_book(tmp_path, "vertical_axis.toml", edit), "case_meta")


def test_machine_yes_on_a_one_axis_book_is_refused(tmp_path):
    def edit(wb):
        _meta_cell(wb, "machine").value = "yes"
    import_refused(_book(tmp_path, "vertical_axis.toml", edit), "machine", "Tables!B")


def test_an_error_value_in_a_text_cell_is_refused(tmp_path):
    from openpyxl.cell.cell import TYPE_ERROR

    def edit(wb):
        cell = _input_cell(wb, "screw.designation")
        cell.value = "#N/A"
        cell.data_type = TYPE_ERROR
    where = _where(tmp_path, "vertical_axis.toml", "screw.designation")
    import_refused(_book(tmp_path, "vertical_axis.toml", edit), where)


def test_an_unedited_book_reads_back_as_its_case(tmp_path):
    from leadscrew.cases import load_case
    from leadscrew.excel.readback import read_case
    for p in example_cases():
        case = load_case(p)
        back = read_case(_book(tmp_path, p.name, lambda wb: None))
        assert list(back.axes) == list(case.axes), p.name
        for n, ax in case.axes.items():
            assert back.axes[n].screw.designation == ax.screw.designation
            assert back.axes[n].axis.orientation == ax.axis.orientation
        assert (back.revision, back.date, back.notes, back.machine, back.quantity) == \
            (case.revision, case.date, case.notes, case.machine, case.quantity)


def test_a_required_resolution_needs_the_motor_counts():
    """Without counts per revolution the resolution check was left out without a word."""
    text = changed("teaching.toml", "counts_per_rev = 200\nmicrosteps = 8\n", "")
    refused(text, "motor.counts_per_rev", "resolution")
    loads_case(changed("teaching.toml", 'resolution = "0.001 in"\n', "")
               .replace("counts_per_rev = 200\nmicrosteps = 8\n", ""))
