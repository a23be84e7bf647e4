"""Writing a file so that no half of it is seen (leadscrew.files): the rename into place, the
refusal to overwrite, the clean-up after a failure and after a killed writer."""

import os
import subprocess
import sys

import pytest

from leadscrew.files import (TEMP_PREFIX, process_alive, remove_stale_temporaries,
                             write_into_place)


def dead_pid():
    """The pid of a process that has ended."""
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_a_file_is_written_whole_and_given_the_usual_mode(tmp_path):
    target = tmp_path / "case.toml"
    seen = []

    def write(tmp):
        seen.append(os.path.basename(tmp))
        with open(tmp, "w") as f:
            f.write("name = 'x'\n")

    old = os.umask(0o022)
    try:
        write_into_place(str(target), write, ".toml", overwrite=False)
    finally:
        os.umask(old)
    assert target.read_text() == "name = 'x'\n"
    assert seen[0].startswith(f"{TEMP_PREFIX}{os.getpid()}-") and seen[0].endswith(".toml")
    assert os.stat(target).st_mode & 0o777 == 0o644          # 0666 less the umask, not 0600
    assert sorted(os.listdir(tmp_path)) == ["case.toml"]       # no temporary left


def test_an_existing_file_is_kept_unless_overwrite(tmp_path):
    target = tmp_path / "book.xlsx"
    target.write_text("old")
    new = lambda tmp: open(tmp, "w").write("new")  # noqa: E731
    with pytest.raises(FileExistsError):
        write_into_place(str(target), new, ".xlsx", overwrite=False)
    assert target.read_text() == "old" and os.listdir(tmp_path) == ["book.xlsx"]
    write_into_place(str(target), new, ".xlsx", overwrite=True)
    assert target.read_text() == "new" and os.listdir(tmp_path) == ["book.xlsx"]


def test_a_failing_writer_leaves_nothing_not_even_companion_files(tmp_path):
    def fail(tmp):
        open(tmp, "w").write("half")
        open(tmp[:-len(".xlsx")] + "-lock.xlsx", "w").write("companion")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError, match="disk full"):
        write_into_place(str(tmp_path / "book.xlsx"), fail, ".xlsx", overwrite=True)
    assert os.listdir(tmp_path) == []


def test_a_killed_writers_temporaries_go_and_a_live_writers_stay(tmp_path):
    stale = tmp_path / f"{TEMP_PREFIX}{dead_pid()}-abc.xlsx"
    live = tmp_path / f"{TEMP_PREFIX}{os.getpid()}-def.xlsx"
    other_suffix = tmp_path / f"{TEMP_PREFIX}{dead_pid()}-ghi.toml"
    not_ours = tmp_path / "notes.xlsx"
    for p in (stale, live, other_suffix, not_ours):
        p.write_text("")
    remove_stale_temporaries(str(tmp_path), ".xlsx")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [live.name, other_suffix.name, not_ours.name])
    remove_stale_temporaries(str(tmp_path / "missing"), ".xlsx")     # no folder: nothing to do


def test_process_alive():
    assert process_alive(os.getpid())
    assert not process_alive(dead_pid())
