"""What a view hands over (leadscrew.views.downloads): file names that cannot leave their
folder, download links that carry the bytes, and the export row that writes only there."""

import base64

import pytest
from openpyxl import load_workbook

from leadscrew.cases import example_cases, load_case, loads_case
from leadscrew.views.downloads import (XLSX_MIME, ExportControl, Setting, case_from_spec,
                                       download_link, link_bytes, safe_filename, slug)


@pytest.mark.parametrize("name, safe", [
    ("../../etc/passwd", "etc_passwd.xlsx"), ("axis X.xlsx", "axis_X.xlsx"),
    ("a..b", "a.b.xlsx"), ("", "workbook.xlsx"), (None, "workbook.xlsx"), ("///", "workbook.xlsx"),
    ("CON", "_CON.xlsx"), ("lpt1.data", "_lpt1.data.xlsx"), ("x" * 300, "x" * 120 + ".xlsx"),
    ("C:\\temp\\z:y", "C_temp_z_y.xlsx"), ("nul\x00byte", "nul_byte.xlsx")])
def test_a_safe_file_name_stays_in_its_folder(name, safe):
    assert safe_filename(name) == safe


def test_the_suffix_is_always_there_and_never_doubled():
    assert safe_filename("case.TOML", ".toml") == "case.toml"
    assert safe_filename("report", ".html", default="review") == "report.html"
    assert safe_filename("..", ".toml", default="case") == "case.toml"


def test_slug():
    assert slug("THK WTF2040-2") == "thk_wtf2040-2"
    assert slug("  1/2-10 ACME (resin nut) ") == "1_2-10_acme_resin_nut"
    assert slug("///") == "case"


def test_a_download_link_carries_the_bytes_and_says_their_size():
    data = bytes(range(256)) * 8                     # 2048 bytes: 2 kB
    link = download_link(data, "a'b.xlsx", XLSX_MIME, note="exported")
    assert link_bytes(link) == data
    assert f"href='data:{XLSX_MIME};base64,{base64.b64encode(data).decode()}'" in link
    assert "download='a&#x27;b.xlsx'" in link                # the name is escaped
    assert "2 kB; exported" in link
    text = download_link("é", "c.toml", "application/toml")
    assert link_bytes(text) == "é".encode("utf-8") and "2 bytes" in text
    assert link_bytes("<a href='x'>") is None


@pytest.fixture()
def spec():
    case = load_case(next(p for p in example_cases() if p.stem == "thk_transfer"))
    ax = case.axis()
    axes = {"main": (ax.axis, ax.profile, ax.screw, ax.installation, ax.motor,
                     ax.requirements)}
    return case, axes, {"name": case.name, "units": case.units}


def test_the_export_writes_only_into_its_folder_and_refuses_to_overwrite(tmp_path, spec):
    case, axes, meta = spec
    control = ExportControl(lambda: (axes, meta, None), "../outside/my book", folder=tmp_path,
                            case=lambda: case)
    assert isinstance(control.folder, Setting)
    path = control.export()
    assert path == tmp_path / "outside_my_book.xlsx" and control.error is None
    assert load_workbook(path).sheetnames
    assert link_bytes(control.workbook_link.value) == path.read_bytes()
    assert "made safe" in control.status.value
    assert control.export() is None                          # no overwrite ticked
    assert "already exists; tick 'overwrite'" in control.error
    control.overwrite.value = True
    assert control.export() == path
    assert sorted(p.name for p in tmp_path.iterdir()) == ["outside_my_book.xlsx"]


def test_the_case_file_is_offered_not_written_and_links_age_with_the_inputs(tmp_path, spec):
    case, axes, meta = spec

    class Watched:                                           # a widget's observe()
        def observe(self, fn, names):
            self.fn = fn

    watch = Watched()
    control = ExportControl(lambda: (axes, meta, None), "b", folder=tmp_path,
                            case=lambda: case, watch=watch)
    text = control.case_file()
    assert loads_case(text).axis().screw == case.axis().screw
    assert link_bytes(control.case_link.value) == text.encode("utf-8")
    assert list(tmp_path.iterdir()) == []                    # nothing on the server
    watch.fn()
    assert "made from earlier inputs" in control.case_link.value
    assert control.report_button.disabled                   # no report callable given


def test_a_case_from_what_the_export_takes(spec):
    case, axes, meta = spec
    again = case_from_spec(axes, {**meta, "date": "2026-01-15", "revision": "B"})
    assert again.axis().screw == case.axis().screw and again.revision == "B"
    assert str(again.date) == "2026-01-15" and not again.machine
    two = case_from_spec({"X": axes["main"], "Y": axes["main"]}, {})
    assert two.machine and set(two.axes) == {"X", "Y"} and two.name == "case"


@pytest.mark.parametrize("trouble", ["folder is a file", "file exists"])
def test_a_failed_export_names_no_server_folder(tmp_path, spec, trouble):
    """What a failed export says on the page holds no path of the server: a system error
    gives its reason and the file name, an existing file its name only."""
    case, axes, meta = spec
    blocker = tmp_path / "server-secret-folder"
    if trouble == "folder is a file":
        blocker.write_text("a file where the output folder should be")
        folder = blocker / "out"
    else:
        folder = blocker
        folder.mkdir()
        (folder / "book.xlsx").write_bytes(b"")
    control = ExportControl(lambda: (axes, meta, None), "book", folder=folder,
                            case=lambda: case)
    assert control.export() is None
    assert control.error and "book.xlsx" in control.error
    for shown in (control.error, control.status.value):
        assert str(tmp_path) not in shown and "server-secret-folder" not in shown
    if trouble == "folder is a file":
        assert "could not be written (Not a directory)" in control.error
