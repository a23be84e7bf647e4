"""Reading a workbook back (leadscrew.excel.readback): read_inputs into engine objects, in SI
from the display units of the Inputs sheet (1 lb = 0.45359237 kg, 1 in = 25.4 mm exactly,
NIST SP 811), and read_case into a case that writes the case file again; a bad cell is refused
naming the cell, the field and the value, and a file that is no sizing workbook (too big, a
zip bomb, another workbook) is refused unread.
"""

import zipfile
from dataclasses import replace

import pytest
from openpyxl import load_workbook

from leadscrew.case_writer import dump_case
from leadscrew.cases import load_case, loads_case
from leadscrew.errors import InputError
from leadscrew.excel.readback import MAX_WORKBOOK_BYTES
from leadscrew.export import export_case, read_case, read_inputs
from leadscrew.sizing import size_axis
from test_export import ALL_CASES, case, cell_of, compare, recalc, set_input

LB, INCH = 0.45359237, 0.0254


@pytest.fixture(scope="module")
def acme_book(tmp_path_factory):
    """The article's Acme case exported (inch units: 10 lb, 0.2 in lead)."""
    return export_case(case("article_acme"), tmp_path_factory.mktemp("rb") / "acme.xlsx")


def edited(path, tmp_path, **inputs):
    """A copy of the workbook ``path`` with ``inputs`` ({defined name: display value})
    typed into their yellow cells."""
    wb = load_workbook(path)
    for name, value in inputs.items():
        set_input(wb, name, value)
    out = tmp_path / "edited.xlsx"
    wb.save(out)
    return out


def test_typed_inch_values_are_read_back_in_si(acme_book, tmp_path):
    """25 lb is 11.33980925 kg; a lead of 0.25 in is 6.35 mm; the sizing of what is read
    equals that of the case with those two values changed."""
    (name, objs), = read_inputs(edited(acme_book, tmp_path, axis_mass=25,
                                       screw_lead=0.25)).items()
    axis, profile, screw, inst, motor, req = objs
    assert axis.mass == pytest.approx(25 * LB, rel=1e-12)
    assert screw.lead == pytest.approx(0.25 * INCH, rel=1e-12)
    a = case("article_acme").axis()
    want = size_axis(replace(a.axis, mass=25 * LB), a.profile,
                     replace(a.screw, lead=0.25 * INCH), a.installation, a.motor, a.requirements)
    got = size_axis(*objs)
    assert got.check("buckling").margin == pytest.approx(want.check("buckling").margin,
                                                         rel=1e-12)


@pytest.mark.parametrize("name, value, message", [
    ("screw_lead", "abc", r"^Inputs!C\d+ \(screw\.lead\): got 'abc', must be a number"),
    # (what was typed, then its SI value that the limits are in: −5 lb is −5 × 0.45359237
    # = −2.26796 kg)
    ("axis_mass", -5, r"^Inputs!C6 \(axis\.mass\): got -5 lb \(= -2\.26796 kg\), must be "
                      r"a finite number >= 0\.001"),
    ("screw_kind", "roller", r"^Inputs!C\d+ \(screw\.kind\): got 'roller', must be one of"),
])
def test_a_bad_cell_is_refused_naming_the_cell_the_field_and_the_value(acme_book, tmp_path,
                                                                        name, value, message):
    with pytest.raises(InputError, match=message):
        read_inputs(edited(acme_book, tmp_path, **{name: value}))


def test_a_file_too_big_or_a_zip_bomb_is_refused_unread(tmp_path):
    big = tmp_path / "big.xlsx"
    big.write_bytes(b"PK" + b"0" * MAX_WORKBOOK_BYTES)
    with pytest.raises(InputError, match=rf"is {MAX_WORKBOOK_BYTES + 2:,} bytes; a sizing "
                                         rf"workbook is at most {MAX_WORKBOOK_BYTES:,} bytes"):
        read_inputs(big)
    bomb = tmp_path / "bomb.xlsx"               # 61 MB of zeros packs into about 60 kB
    with zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED) as z, z.open("x.xml", "w") as f:
        for _ in range(61):
            f.write(bytes(1_000_000))
    assert bomb.stat().st_size < MAX_WORKBOOK_BYTES
    with pytest.raises(InputError, match=r"unpacks to 61,000,000 bytes"):
        read_inputs(bomb)
    not_zip = tmp_path / "text.xlsx"
    not_zip.write_text("hello")
    with pytest.raises(InputError, match=r"must be an \.xlsx workbook \(BadZipFile\)"):
        read_case(not_zip)


def test_read_back_round_trip(tmp_path):
    for name in ("thk_transfer", "machine_xyz", "vertical_axis"):
        c = case(name)
        path = export_case(c, tmp_path / f"{name}.xlsx")
        back = read_inputs(path)
        assert list(back) == list(c.axes)
        for axis_name, objs in back.items():
            a = c.axes[axis_name]
            new = size_axis(*objs)
            old = size_axis(a.axis, a.profile, a.screw, a.installation, a.motor,
                            a.requirements)
            for key, (value, kind, text) in old.quantities.items():
                if isinstance(value, str):
                    assert new.quantities[key][0] == value
                else:
                    assert new.quantities[key][0] == pytest.approx(value, rel=1e-12), key


def test_read_case_of_a_machine_keeps_every_axis(tmp_path):
    c = case("machine_xyz")
    back = read_case(export_case(c, tmp_path / "xyz.xlsx"))
    assert back.machine and list(back.axes) == list(c.axes)
    again = load_case(dump_case(back, tmp_path / "xyz.toml"))
    for n, a in c.axes.items():
        old, new = a.report(), again.axes[n].report()
        for key, (value, kind, text) in old.quantities.items():
            got = new.quantities[key][0]
            assert got == value if isinstance(value, str) else \
                got == pytest.approx(value, rel=1e-12), (n, key)


def test_read_case_refuses_other_files(tmp_path):
    other = tmp_path / "other.xlsx"
    from openpyxl import Workbook
    Workbook().save(other)
    with pytest.raises(InputError, match="not a leadscrew sizing workbook"):
        read_case(other)
    with pytest.raises(InputError, match="must be an existing workbook"):
        read_case(tmp_path / "none.xlsx")


@pytest.mark.parametrize("name", ALL_CASES)
def test_read_back_gives_clean_numbers_and_keeps_defaults(tmp_path, name):
    """A workbook read back and saved as a case file says what the case said: 3000 rpm (not
    2999.999999999997 rpm), 0.02 mm, no number longer than 15 significant digits; a field at
    its default stays the default (not written out as if changed); name, revision, notes and
    quantity kept."""
    import re
    from leadscrew.case_writer import dumps_case
    c = case(name)
    back = read_case(export_case(c, tmp_path / f"{name}.xlsx"))
    text = dumps_case(back)
    digits = [m for m in re.findall(r'"(-?[0-9.]+(?:e[-+]?\d+)?) ', text)
              if len(m.split("e")[0].replace("-", "").replace(".", "").lstrip("0")) > 15]
    assert not digits, digits
    original = dumps_case(c)
    keys = lambda t: {line.split(" = ")[0] for line in t.splitlines() if " = " in line}  # noqa
    assert keys(text) == keys(original)                  # no default written out as changed
    for line in original.splitlines():
        if "rpm" in line or line.startswith(("stroke", "mass", "lead =")):
            assert line in text.splitlines(), line
    assert (back.name, back.revision, back.notes, back.quantity) == \
        (c.name, c.revision, c.notes, c.quantity)


def test_reading_a_workbook_back_keeps_the_case_files_comments_and_defaults(tmp_path):
    """The export keeps the case file's text (hidden Tables sheet); a workbook read back and
    written as a case file is that file with the edited values on their lines: its comments
    and [defaults] stay, an unedited workbook gives the file byte for byte."""
    from leadscrew.case_writer import dumps_case
    for name in ("thk_transfer", "machine_xyz"):
        c = case(name)
        path = export_case(c, tmp_path / f"{name}.xlsx")
        assert dumps_case(read_case(path)) == c.text
        wb = load_workbook(path)
        ws = [w for w in wb.worksheets if w.title.endswith("Inputs")][0]
        row = next(r for r in ws.iter_rows(min_row=6) if r[6].value == "axis.mass")
        row[2].value = row[2].value * 2
        wb.save(tmp_path / "edited.xlsx")
        back = read_case(tmp_path / "edited.xlsx")
        text = dumps_case(back)
        assert text.count("#") == c.text.count("#") and ("[defaults" in text) == c.machine
        first = next(iter(c.axes))
        assert loads_case(text).axes[first].axis.mass == pytest.approx(
            2 * c.axes[first].axis.mass)
        assert len(text.splitlines()) == len(c.text.splitlines())    # one line changed


@pytest.mark.external
def test_read_case_keeps_a_ramp_time_as_a_ramp_time(tmp_path):
    """The Inputs sheet has the ramp time as an input next to the acceleration: the case's
    own one is filled in, read_case gives it back, and editing it recalculates the book."""
    c = case("thk_transfer")
    given = c.axis().profile
    assert given.ramp_time is not None and given.acceleration is None
    path = export_case(c, tmp_path / "thk.xlsx")
    back = read_case(path)
    assert back.axis().profile == given
    profile_table = dump_case(back, tmp_path / "back.toml").read_text().split("[profile]")[1]
    profile_table = profile_table.split("\n[")[0]
    keys = [line.split("=")[0].strip() for line in profile_table.splitlines() if "=" in line]
    assert 'ramp_time = "0.15 s"' in profile_table and "acceleration" not in keys
    # a case that gives the acceleration keeps the acceleration
    v = case("vertical_axis")
    assert read_case(export_case(v, tmp_path / "v.xlsx")).axis().profile == v.axis().profile
    # edit the ramp time: the book recalculates like the library on the case read back
    wb = load_workbook(path)
    assert cell_of(wb, "profile_acceleration").parent.cell(
        cell_of(wb, "profile_acceleration").row, 3).value is None
    set_input(wb, "profile_ramp_time", 0.2)                   # s
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    again = read_case(edited)
    assert again.axis().profile.ramp_time == pytest.approx(0.2)
    assert again.axis().profile.acceleration is None
    reports = {n: again.report(n) for n in again.axes}
    out = load_workbook(recalc(tmp_path, edited)[0], data_only=True)
    assert compare(out, reports) >= 40
    assert cell_of(out, "move_ramp_time").value == pytest.approx(0.2, rel=1e-9)
    # both given: the read-back says which to drop
    set_input(wb, "profile_acceleration", 5000)               # mm/s²
    wb.save(edited)
    with pytest.raises(InputError, match="give exactly one of acceleration or ramp_time"):
        read_case(edited)


@pytest.mark.external
def test_read_case_keeps_cycles_per_hour(tmp_path):
    """The Inputs sheet has cycles per hour as an optional input next to the dwell: a profile
    given by its cycle rate comes back as that rate (not as the dwell it leaves), and editing
    it recalculates the book like the library."""
    c = case("thk_transfer")
    ax = c.axis()
    given = replace(ax.profile, dwell=0.0, cycles_per_hour=600)
    rated = replace(c, axes={next(iter(c.axes)): replace(ax, profile=given)})
    path = export_case(rated, tmp_path / "rated.xlsx")
    back = read_case(path)
    assert back.axis().profile == given
    profile_table = dump_case(back, tmp_path / "back.toml").read_text().split("[profile]")[1]
    profile_table = profile_table.split("\n[")[0]
    assert "cycles_per_hour = 600" in profile_table and "dwell" not in profile_table
    # a case that gives the dwell keeps the dwell, and no rate
    assert read_case(export_case(c, tmp_path / "thk.xlsx")).axis().profile == ax.profile
    wb = load_workbook(path)
    set_input(wb, "profile_cycles_per_hour", 900)
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    again = read_case(edited)
    assert again.axis().profile.cycles_per_hour == pytest.approx(900)
    reports = {n: again.report(n) for n in again.axes}
    out = load_workbook(recalc(tmp_path, edited)[0], data_only=True)
    assert compare(out, reports) >= 40
    assert cell_of(out, "move_dwell").value == pytest.approx(
        again.axis().profile.dwell_time, rel=1e-9)
    assert cell_of(out, "cycle_time").value == pytest.approx(4.0, rel=1e-9)   # 3600 s / 900
