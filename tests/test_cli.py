"""The command line, run as a user runs it on the example cases: in ``make check`` each
command is a subprocess (``python -m leadscrew ...``: the exit status and the two streams as
a shell sees them), in ``make test`` the same command through ``cli.main`` in this process
(the same streams and status, without a Python start-up per command)."""

import contextlib
import io
import json
import re
import subprocess
import sys

import pytest

from conftest import FULL
from leadscrew.cases import example_cases
from leadscrew.data import data_dir

CASES = data_dir() / "cases"


def run(*args):
    """``python -m leadscrew *args``: a CompletedProcess with returncode, stdout, stderr."""
    argv = [str(a) for a in args]
    if FULL:
        return subprocess.run([sys.executable, "-m", "leadscrew", *argv],
                              capture_output=True, text=True, timeout=120)
    from leadscrew.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(argv)
        except SystemExit as e:          # argparse's usage errors
            status = e.code
    return subprocess.CompletedProcess(["leadscrew", *argv], status or 0, out.getvalue(),
                                       err.getvalue())


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_report_text_every_example(path):
    r = run("report", path)
    assert r.returncode == 0, r.stderr
    assert "governing:" in r.stdout
    assert "column buckling" in r.stdout


def test_report_json_keys_and_units():
    r = run("report", CASES / "thk_transfer.toml", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["case"].startswith("THK")
    axis = doc["axes"]["main"]
    for key in ("peak_force", "rms_force", "buckling_load", "critical_speed", "dn_speed",
                "equivalent_load", "life_hours", "rms_torque", "inertia_ratio", "checks",
                "governing", "inputs", "passed"):
        assert key in axis
    assert axis["buckling_load"]["unit"] == "N"
    assert axis["critical_speed"]["unit"] == "rpm"
    assert axis["inputs"]["axis"]["mass"] == "80 kg"
    assert {c["key"] for c in axis["checks"]} >= {"buckling", "critical_speed", "life"}


def test_report_json_in_inch_units():
    r = run("report", CASES / "machine_xyz.toml", "--axis", "Z", "--units", "inch",
            "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert list(doc["axes"]) == ["Z"]
    assert doc["axes"]["Z"]["peak_force"]["unit"] == "lbf"


def test_report_machine_lists_every_axis():
    r = run("report", CASES / "machine_xyz.toml")
    assert r.returncode == 0, r.stderr
    for axis in ("axis X", "axis Y", "axis Z"):
        assert axis in r.stdout


def test_bad_file_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((CASES / "thk_transfer.toml").read_text().replace('"80 kg"', '"80 mm"'))
    r = run("report", bad)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0
    assert "bad.toml: axis.mass: got '80 mm', is a length, but must be a mass" in r.stderr


def test_missing_file_exits_2(tmp_path):
    r = run("report", tmp_path / "none.toml")
    assert r.returncode == 2
    assert "none.toml: file: got a missing file" in r.stderr


def test_unknown_axis_exits_2():
    r = run("report", CASES / "machine_xyz.toml", "--axis", "W")
    assert r.returncode == 2
    assert "axis: got 'W', must be one of 'X', 'Y', 'Z'" in r.stderr


def test_export_writes_the_workbook(tmp_path):
    out = tmp_path / "case.xlsx"
    r = run("export", CASES / "thk_transfer.toml", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.exists()


def test_select_lists_top_candidates():
    r = run("select", CASES / "thk_transfer.toml", "--top", "3")
    assert r.returncode == 0, r.stderr
    assert "candidates screened" in r.stdout
    assert "THK WTF2040-2" in r.stdout
    ranks = [line.split()[0] for line in r.stdout.splitlines() if line[:1].isdigit()]
    assert ranks == ["1", "2", "3"]


def test_select_machine_axis_inch():
    r = run("select", CASES / "machine_xyz.toml", "--axis", "Z", "--top", "2", "--units", "inch")
    assert r.returncode == 0, r.stderr
    assert "axis Z" in r.stdout and "lead [in]" in r.stdout


def test_select_bad_top_exits_2():
    r = run("select", CASES / "thk_transfer.toml", "--top", "0")
    assert r.returncode == 2
    assert "--top: got 0, must be a whole number >= 1" in r.stderr


def test_export_refuses_to_overwrite_without_force(tmp_path):
    out = tmp_path / "sub" / "case.xlsx"          # the folder is made, as `make sheet` needs
    assert run("export", CASES / "thk_transfer.toml", "-o", out).returncode == 0
    r = run("export", CASES / "thk_transfer.toml", "-o", out)
    assert r.returncode == 2
    assert "--force" in r.stderr and "Traceback" not in r.stderr
    assert run("export", CASES / "thk_transfer.toml", "-o", out, "--force").returncode == 0


def test_import_writes_a_case_that_reports_like_the_original(tmp_path):
    book, toml = tmp_path / "x.xlsx", tmp_path / "cases" / "x.toml"
    assert run("export", CASES / "machine_xyz.toml", "-o", book).returncode == 0
    r = run("import", book, "-o", toml)
    assert r.returncode == 0, r.stderr
    assert "3 axes" in r.stdout and toml.exists()
    before = json.loads(run("report", CASES / "machine_xyz.toml", "--format", "json").stdout)
    after = json.loads(run("report", toml, "--format", "json").stdout)
    for axis, d in before["axes"].items():
        assert [c["key"] for c in after["axes"][axis]["checks"]] == [c["key"] for c in d["checks"]]
        for c, c2 in zip(d["checks"], after["axes"][axis]["checks"]):
            assert c2["value"] == pytest.approx(c["value"], rel=1e-9, abs=1e-12)
            if c["margin"] is not None:
                assert c2["margin"] == pytest.approx(c["margin"], rel=1e-9, abs=1e-12)
    r = run("import", book, "-o", toml)
    assert r.returncode == 2 and "--force" in r.stderr and "Traceback" not in r.stderr
    assert run("import", book, "-o", toml, "--force").returncode == 0
    r = run("import", tmp_path / "none.xlsx", "-o", tmp_path / "n.toml")
    assert r.returncode == 2 and "must be an existing workbook" in r.stderr


def test_export_writes_the_candidates_select_lists(tmp_path):
    from openpyxl import load_workbook
    out = tmp_path / "xyz.xlsx"
    r = run("export", CASES / "machine_xyz.toml", "-o", out)
    assert r.returncode == 0, r.stderr
    assert "with candidates for 3 axes" in r.stdout
    ws = load_workbook(out)["Candidates"]
    rows = [[c.value for c in row] for row in ws.iter_rows(min_row=4)]
    assert ["axis X"] == [v for v in rows[0] if v is not None]
    header = rows[1]
    assert header[:3] == ["rank", "designation", "kind"] and "passed" not in header
    z = next(i for i, row in enumerate(rows) if row[0] == "axis Z")
    listed = [row[1] for row in rows[z + 2:] if row[0] is not None]
    shown = run("select", CASES / "machine_xyz.toml", "--axis", "Z")
    for designation in listed:
        assert designation in shown.stdout
    single = tmp_path / "thk.xlsx"
    assert run("export", CASES / "thk_transfer.toml", "-o", single).returncode == 0
    first = [c.value for c in load_workbook(single)["Candidates"][5]]
    assert first[:2] == [1, "THK WTF2040-2"]
    bare = tmp_path / "bare.xlsx"
    assert run("export", CASES / "thk_transfer.toml", "-o", bare, "--no-candidates"
               ).returncode == 0
    assert "Candidates" not in load_workbook(bare).sheetnames


def test_broken_pipe_folder_and_unwritable_targets_give_one_line_not_a_traceback(tmp_path):
    """`report ... | head -1`, a folder as -o, a folder that cannot be made: one line on
    stderr, a non-zero exit, no traceback."""
    import subprocess
    import sys
    case = str(CASES / "teaching.toml")
    p = subprocess.Popen([sys.executable, "-m", "leadscrew", "select", case, "--all"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()                     # the reader goes away before the first line is written
    err = p.stderr.read().decode()
    assert p.wait(60) != 0 and "Traceback" not in err
    folder = tmp_path / "book.xlsx"
    folder.mkdir()
    for target, named in ((folder, str(folder)), ("/proc/no/such/book.xlsx", "/proc/no")):
        r = subprocess.run([sys.executable, "-m", "leadscrew", "export", case, "-o",
                            str(target), "--force"], capture_output=True, text=True)
        assert r.returncode != 0 and "Traceback" not in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1 and named in r.stderr


def _ranked(stdout):
    """(rank, designation) of the rows a `select` table prints."""
    rows = (re.match(r"(\d+)\s+(.+?)\s+(ball|acme|trapezoidal)\s", line)
            for line in stdout.splitlines())
    return [(int(m.group(1)), m.group(2)) for m in rows if m]


def test_select_lists_each_screw_once_and_all_lists_every_mounting():
    r = run("select", CASES / "thk_transfer.toml", "--top", "30")
    assert r.returncode == 0, r.stderr
    rows = _ranked(r.stdout)
    names = [d for _, d in rows]
    assert len(names) == len(set(names)) == 11          # the 11 screws that pass
    assert "each ranked once on its best mounting" in r.stdout
    assert "ball nut DN limit" in r.stdout and "dn_limit" not in r.stdout
    every = run("select", CASES / "thk_transfer.toml", "--all", "--top", "500")
    designations = [d for _, d in _ranked(every.stdout)]
    assert len(designations) == 144 and designations[:2] == ["THK WTF2040-2"] * 2


def test_select_min_margin():
    plain = run("select", CASES / "thk_transfer.toml", "--top", "1")
    assert _ranked(plain.stdout) == [(1, "THK WTF2040-2")]
    for given in ("0.1", "10%"):
        r = run("select", CASES / "thk_transfer.toml", "--min-margin", given, "--top", "30")
        assert r.returncode == 0, r.stderr
        assert "12 pass with a margin of at least +10.0 %" in r.stdout
        assert "10 below the minimum margin" in r.stdout
        rows = _ranked(r.stdout)
        assert rows[0] == (1, "HIWIN R25-25K2-FSCDIN") and len(rows) == 6
        margins = [float(m) for m in re.findall(r"\+(\d+\.\d) %", r.stdout.split("\n", 1)[1])]
        assert margins and min(margins) >= 10.0
    every = run("select", CASES / "thk_transfer.toml", "--min-margin", "0.1", "--all",
                "--top", "500")
    assert "below the minimum margin" in every.stdout
    none = run("select", CASES / "thk_transfer.toml", "--min-margin", "900%")
    assert none.returncode == 0
    assert "no candidate passes every check with the minimum margin" in none.stdout
    assert "below the minimum margin" in none.stdout
    for bad, says in (("-0.1", "must be a margin >= 0"), ("lots", "must be a fraction"),
                      ("5", "write a margin above 100 % with a % sign")):
        r = run("select", CASES / "thk_transfer.toml", "--min-margin", bad)
        assert r.returncode == 2 and says in r.stderr and "Traceback" not in r.stderr


# --- a full disk: one line, a non-zero exit, no partial file (in process, the write faked)
import errno  # noqa: E402
import os  # noqa: E402
import pathlib  # noqa: E402
import zipfile  # noqa: E402

from leadscrew.cli import main  # noqa: E402


def _disk_fills_after_the_first_part(monkeypatch):
    """Every zip writer (openpyxl's writestr, XlsxWriter's write) gets one part onto the
    disk, then the disk is full: the file on disk is a partial workbook."""
    calls = []
    for method in ("writestr", "write"):
        real = getattr(zipfile.ZipFile, method)

        def full(self, *args, _real=real, **kwargs):
            calls.append(1)
            if len(calls) == 1:
                return _real(self, *args, **kwargs)
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        monkeypatch.setattr(zipfile.ZipFile, method, full)
    return calls


def _one_error_line(capsys, *names):
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for name in names:
        assert name in lines[0], lines[0]
    return lines[0]


def test_export_on_a_full_disk_says_so_in_one_line_and_leaves_no_file(tmp_path, monkeypatch,
                                                                       capsys):
    out = tmp_path / "book.xlsx"
    calls = _disk_fills_after_the_first_part(monkeypatch)
    status = main(["export", str(CASES / "thk_transfer.toml"), "-o", str(out)])
    assert len(calls) > 1                     # the write was under way when the disk filled
    assert status == 1
    line = _one_error_line(capsys, "leadscrew export:", str(out), "No space left on device")
    assert ".leadscrew-" not in line          # the target is named, not the temporary file
    assert list(tmp_path.iterdir()) == []     # no workbook, no temporary file
    # over an existing workbook (--force): the old one stays whole
    monkeypatch.undo()
    assert main(["export", str(CASES / "thk_transfer.toml"), "-o", str(out)]) == 0
    before = out.read_bytes()
    capsys.readouterr()
    _disk_fills_after_the_first_part(monkeypatch)
    assert main(["export", str(CASES / "thk_transfer.toml"), "-o", str(out), "--force"]) == 1
    _one_error_line(capsys, str(out), "No space left on device")
    assert out.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["book.xlsx"]


def test_case_file_save_on_a_full_disk_leaves_no_partial_file(tmp_path, monkeypatch, capsys):
    book, toml = tmp_path / "book.xlsx", tmp_path / "cases" / "case.toml"
    assert main(["export", str(CASES / "machine_xyz.toml"), "-o", str(book)]) == 0
    real = pathlib.Path.write_text

    def full(self, data, *args, **kwargs):      # half the text reaches the disk
        real(self, data[:len(data) // 2], *args, **kwargs)
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(pathlib.Path, "write_text", full)
    capsys.readouterr()
    assert main(["import", str(book), "-o", str(toml)]) == 1
    _one_error_line(capsys, "leadscrew import:", str(toml), "No space left on device",
                    "nothing was written")
    assert list(toml.parent.iterdir()) == []
    monkeypatch.undo()
    assert main(["import", str(book), "-o", str(toml)]) == 0
    before = toml.read_text()
    monkeypatch.setattr(pathlib.Path, "write_text", full)
    capsys.readouterr()
    assert main(["import", str(book), "-o", str(toml), "--force"]) == 1
    _one_error_line(capsys, str(toml), "No space left on device")
    assert toml.read_text() == before            # the old case file as it was
    assert [p.name for p in toml.parent.iterdir()] == ["case.toml"]


def test_a_killed_case_file_save_is_cleaned_up_on_the_next_one(tmp_path):
    """A temporary case file whose writer is gone (a killed import) is removed by the next
    save into that folder; one of a live writer stays."""
    from leadscrew.case_writer import dump_case
    from leadscrew.cases import load_case
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    stale = tmp_path / f".leadscrew-{dead}-abc.toml"
    stale.write_text("name = 'half")
    live = tmp_path / f".leadscrew-{os.getpid()}-def.toml"
    live.write_text("")
    dump_case(load_case(CASES / "teaching.toml"), tmp_path / "t.toml")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([live.name, "t.toml"])


def test_the_script_and_python_m_both_run_cli_main():
    """``python -m leadscrew`` (``__main__``) and the ``leadscrew`` script of pyproject.toml
    both run :func:`leadscrew.cli.main`, where the command line is."""
    import tomllib
    from pathlib import Path

    import leadscrew.__main__
    import leadscrew.cli
    pyproject = Path(__file__).resolve().parents[1] / "pyproject.toml"
    scripts = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]["scripts"]
    assert scripts == {"leadscrew": "leadscrew.cli:main"}
    assert leadscrew.__main__.main is leadscrew.cli.main


@pytest.mark.parametrize("sheet", ["Inputs", "X Inputs"])
def test_import_of_a_workbook_without_its_inputs_sheet_is_one_line(tmp_path, sheet):
    """A buyer who deleted the Inputs sheet (of a one-axis book, or one axis's of a machine)
    gets one line naming the sheet, not a KeyError traceback, and no case file."""
    from openpyxl import load_workbook
    name = "machine_xyz.toml" if sheet.startswith("X ") else "thk_transfer.toml"
    book, edited, out = tmp_path / "b.xlsx", tmp_path / "e.xlsx", tmp_path / "c.toml"
    assert run("export", str(data_dir() / "cases" / name), "-o", str(book)).returncode == 0
    wb = load_workbook(book)
    del wb[sheet]
    wb.save(edited)
    r = run("import", str(edited), "-o", str(out))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.count("\n") == 1 and f"'{sheet}', is missing from the workbook" in r.stderr
    assert not out.exists()


def test_ctrl_c_in_select_ends_with_one_line(monkeypatch, capsys):
    """Ctrl-C while the catalogue is screened: one line and the status 130 of SIGINT, not a
    KeyboardInterrupt traceback."""
    import leadscrew.cli as cli

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(cli, "_select", interrupted)
    assert main(["select", str(CASES / "thk_transfer.toml")]) == 130
    err = capsys.readouterr().err
    assert err == "leadscrew select: interrupted\n"


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_an_output_below_a_regular_file_does_not_ask_for_force(tmp_path, force):
    """-o below a file that is not a folder: the line says so, and never 'use --force'
    (which cannot help, with or without it)."""
    blocker = tmp_path / "regular"
    blocker.write_text("")
    r = run("export", CASES / "thk_transfer.toml", "-o", blocker / "x.xlsx", *force)
    assert r.returncode == 2 and "--force" not in r.stderr
    assert r.stderr == f"leadscrew export: {blocker}: is a file, not a folder, so " \
        f"{blocker / 'x.xlsx'} cannot be written in it\n"
