"""Writing the workbook (leadscrew.excel.write): build_workbook lays the sheets out,
export_axes saves to a new file atomically (never half a file, never over another one unless
asked), export_case does it for a case; text from a case is never a formula, and axis names
that would clash in Excel's case-blind sheet and defined names are refused before anything
is written.
"""

import os
from dataclasses import replace
from pathlib import Path

import pytest
from openpyxl import load_workbook

from leadscrew.cases import load_case
from leadscrew.errors import InputError
from leadscrew.excel.write import build_workbook
from leadscrew.export import export_axes, export_case
from test_export import CASES, axes_of, case


def test_one_axis_gets_bare_sheet_names_and_a_machine_one_set_per_axis():
    """The sheets in the order a reader goes through them: Purchasing, Inputs, Calculation,
    Checks, then the hidden catalogue and Tables; a machine's per axis, named 'X Inputs'."""
    book = build_workbook(axes_of(case("thk_transfer")), {"name": "THK"})
    wb = getattr(book, "wb", book)      # documented as the Workbook; it gives its Book
    assert wb.sheetnames == ["Purchasing", "Inputs", "Calculation", "Checks", "RFQ catalogue",
                             "Tables"]
    assert wb["Tables"].sheet_state == "hidden"
    assert wb.active.title == "Inputs" and wb.properties.title == "THK"


def test_build_workbook_refuses_no_axes_and_what_is_no_design():
    with pytest.raises(InputError, match=r"^axes: got 'dict', must be a non-empty dict"):
        build_workbook({})
    with pytest.raises(InputError, match=r"^axes: got 'list', must be a non-empty dict"):
        build_workbook([1])
    with pytest.raises(InputError, match=r"^axes\['A'\]: got 'str', must be a Design or"):
        build_workbook({"A": "a design"})


def test_text_from_a_case_is_never_a_formula(tmp_path):
    c = case("thk_transfer")
    (name, a), = c.axes.items()
    evil = replace(a.screw, designation="=HYPERLINK(\"http://x\",\"y\")")
    axes = {"+cmd|' /C calc'!A0": (a.axis, a.profile, evil, a.installation, a.motor,
                                   a.requirements)}
    meta = dict(name="-2+3", revision="@SUM(A1)", date="=NOW()", units="metric",
                notes="=1+1", machine=True)
    path = export_axes(tmp_path / "evil.xlsx", axes, meta)
    wb = load_workbook(path)
    texts = [cell for ws in wb for row in ws.iter_rows() for cell in row
             if isinstance(cell.value, str) and cell.value in (
                 evil.designation, "-2+3", "@SUM(A1)", "=NOW()", "=1+1",
                 "+cmd|' /C calc'!A0")]
    assert {t.value for t in texts} >= {evil.designation, "-2+3", "@SUM(A1)", "=NOW()",
                                        "=1+1", "+cmd|' /C calc'!A0"}
    for t in texts:
        assert t.data_type == "s", t.coordinate


def test_refuses_to_overwrite_and_writes_atomically(tmp_path):
    c = case("article_acme")
    target = tmp_path / "book.xlsx"
    target.write_text("keep me")
    with pytest.raises(InputError, match="book.xlsx.*already exists"):
        export_case(c, target)
    assert target.read_text() == "keep me"
    export_case(c, target, overwrite=True)
    assert load_workbook(target)["Inputs"]
    # the temporary file's private mode is not kept: the workbook is as readable as any file
    umask = os.umask(0)
    os.umask(umask)
    assert os.stat(target).st_mode & 0o777 == 0o666 & ~umask
    # bad input: an error, no file, no temporary file left behind
    bad = tmp_path / "bad.xlsx"
    (n, a), = c.axes.items()
    with pytest.raises(InputError, match="unit_system.*furlongs"):
        export_axes(bad, axes_of(c), dict(units="furlongs"))
    with pytest.raises(InputError, match="screw"):
        export_axes(bad, {n: (a.axis, a.profile, None, a.installation, a.motor,
                              a.requirements)})
    assert not bad.exists()
    assert sorted(os.listdir(tmp_path)) == ["book.xlsx"]


def test_failure_while_saving_leaves_nothing(tmp_path, monkeypatch):
    from openpyxl.workbook.workbook import Workbook
    def boom(self, filename):
        Path(filename).write_bytes(b"half")
        raise OSError("disk full")
    monkeypatch.setattr(Workbook, "save", boom)
    with pytest.raises(OSError, match="disk full"):
        export_case(case("article_acme"), tmp_path / "x.xlsx")
    assert os.listdir(tmp_path) == []


def test_concurrent_exports_to_one_new_file_one_wins_and_killed_exports_are_cleaned(tmp_path):
    """Two writers race for one new file without --force: exactly one succeeds, the other gets
    an InputError; a temporary file a killed export left behind is removed by the next
    export, one of a live process is not."""
    import threading
    c = case("teaching")
    target = tmp_path / "race.xlsx"
    results = []
    barrier = threading.Barrier(2)

    def write():
        barrier.wait()
        try:
            results.append(export_case(c, target))
        except InputError as err:
            results.append(err)
    threads = [threading.Thread(target=write) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sum(isinstance(r, InputError) for r in results) == 1, results
    assert load_workbook(target)["Inputs"] is not None
    dead = tmp_path / ".leadscrew-999999999-abc.xlsx"       # no such process
    live = tmp_path / f".leadscrew-{os.getpid()}-xyz.xlsx"  # this one is alive
    dead.write_bytes(b"partial")
    live.write_bytes(b"partial")
    export_case(c, tmp_path / "next.xlsx")
    assert not dead.exists() and live.exists()
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.startswith(".leadscrew-")]
    assert leftovers == [live.name]


def test_axis_names_that_differ_only_in_case_are_refused(tmp_path):
    """Sheet and defined names ignore case, so axes 'x' and 'X' would share cells: the case
    file is refused naming the file and both axes, and so is such a dict given to the export."""
    from leadscrew.cases import CaseError
    text = (CASES / "machine_xyz.toml").read_text()
    path = tmp_path / "clash.toml"
    path.write_text(text.replace("[axes.Y.", "[axes.x."))
    with pytest.raises(CaseError) as err:
        load_case(path)
    message = str(err.value)
    assert "clash.toml" in message and "[axes.x]" in message and "[axes.X]" in message
    assert "case" in message
    c = case("machine_xyz")
    design = c.axes["X"].design
    with pytest.raises(InputError, match="twice"):
        export_axes(tmp_path / "clash.xlsx", {"x": design, "X": design})
    assert not (tmp_path / "clash.xlsx").exists()


def test_an_axis_name_fits_its_sheet_names(tmp_path):
    """An axis name of 19 characters gives the sheet 'name Calculation' of 31, Excel's
    longest; one of 20 is refused before anything is written."""
    design = case("machine_xyz").axes["X"].design
    long = "A" * 19
    wb = load_workbook(export_axes(tmp_path / "long.xlsx", {long: design, "B": design}))
    assert f"{long} Calculation" in wb.sheetnames and len(f"{long} Calculation") == 31
    with pytest.raises(InputError, match="19 characters"):
        export_axes(tmp_path / "longer.xlsx", {long + "A": design, "B": design})
    assert not (tmp_path / "longer.xlsx").exists()
