"""Writing case files (leadscrew.case_writer): the text reads back to the very same case; a
loaded case is edited in place, its comments and [defaults] kept; a new one is written whole."""

from dataclasses import replace

import pytest

from leadscrew.case_writer import (ALWAYS_WRITTEN, case_to_dict, dump_case, dumps_case,
                                   section_dict)
from leadscrew.cases import example_cases, load_case, loads_case
from leadscrew.sizing import Installation

TEXT = '''# a comment at the top
name = "Z"
units = "metric"

[axis]
mass = "80 kg"   # with the gripper
friction = 0.003

[profile]
stroke = "1 m"
speed = "0.5 m/s"
acceleration = "2 m/s^2"

[installation]
buckling_length = "1.1 m"   # nut to the fixed end
speed_span = "1.2 m"
'''


def fresh(case):
    """The same case as if built in Python: no file text to edit."""
    return replace(case, text=None)


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.stem)
def test_every_example_reads_back_equal_both_ways(path):
    """Edited in place (unchanged: the very text) and written afresh, the case loads equal."""
    case = load_case(path)
    assert dumps_case(case) == path.read_text(encoding="utf-8")
    assert loads_case(dumps_case(fresh(case)), source=path.name) == case


def test_a_changed_field_is_rewritten_on_its_line_and_the_rest_kept():
    case = loads_case(TEXT)
    ax = case.axis()
    changed = replace(case, axes={"main": replace(
        ax, axis=replace(ax.axis, mass=90.0),
        installation=replace(ax.installation, buckling_safety=3.0))})
    text = dumps_case(changed)
    assert 'mass = "90 kg"   # with the gripper' in text.splitlines()
    assert text.startswith("# a comment at the top\n")
    assert 'buckling_length = "1.1 m"   # nut to the fixed end' in text
    # a field the file did not have goes at the end of its table
    assert text.splitlines()[-1] == "buckling_safety = 3"
    assert loads_case(text) == changed


def test_a_field_back_at_its_default_loses_its_line():
    case = loads_case(TEXT)
    ax = case.axis()
    text = dumps_case(replace(case, axes={"main": replace(ax, axis=replace(ax.axis,
                                                                           friction=0.0))}))
    assert "friction" not in text and 'mass = "80 kg"   # with the gripper' in text


def test_a_fresh_case_writes_what_differs_from_the_defaults_and_how_the_screw_is_held():
    """Defaults are left out, except the supports, convention and form (ALWAYS_WRITTEN): a
    reader should not need to know them to see how the screw is held."""
    d = section_dict(Installation(1.1, 1.2), "installation", "metric")
    assert d == {"buckling_length": "1100 mm", "speed_span": "1200 mm",
                 "buckling_supports": "fixed-supported", "speed_supports": "fixed-supported",
                 "convention": "article", "form": "article"}
    assert set(ALWAYS_WRITTEN["installation"]) <= set(d)
    full = section_dict(Installation(1.1, 1.2), "installation", "inch", keep_all=True)
    number, unit = full["buckling_length"].split()
    assert unit == "in" and float(number) == pytest.approx(1.1 / 0.0254, rel=1e-15)
    assert "buckling_safety" in full


def test_quantities_are_written_in_the_cases_display_units():
    case = loads_case(TEXT)
    assert case_to_dict(case)["axis"] == {"mass": "80 kg", "friction": 0.003}
    # a value the file wrote is written back as written ("1 m"), in either unit system
    assert case_to_dict(replace(case, units="inch"))["profile"]["stroke"] == "1 m"
    inch = case_to_dict(fresh(replace(case, units="inch")))          # no file text to keep
    assert inch["profile"]["stroke"] == "39.37007874015748 in"       # 1 m / 0.0254 m
    number, unit = inch["axis"]["mass"].split()
    assert unit == "lb" and float(number) == pytest.approx(80 / 0.45359237, rel=1e-15)
    text = dumps_case(fresh(replace(case, units="inch")))
    assert loads_case(text).axis().profile.stroke == 1.0               # exact on reloading


def test_text_is_escaped_for_toml():
    case = replace(loads_case(TEXT), notes='two\nlines, a "quote" and a \\ backslash')
    text = dumps_case(fresh(case))
    assert 'notes = "two\\nlines, a \\"quote\\" and a \\\\ backslash"' in text
    assert loads_case(text).notes == case.notes


def test_a_machine_is_written_with_every_axis():
    machine = next(p for p in example_cases() if p.stem == "machine_xyz")
    case = load_case(machine)
    text = dumps_case(fresh(case))
    assert "[defaults" not in text
    assert all(f"[axes.{name}.axis]" in text for name in case.axes)
    assert loads_case(text, source=machine.name) == case


def test_dump_case_writes_a_file_and_refuses_to_overwrite_when_asked(tmp_path):
    case = loads_case(TEXT)
    path = dump_case(case, tmp_path / "z.toml")
    assert load_case(path) == replace(case, source="z.toml", text=path.read_text())
    with pytest.raises(FileExistsError):
        dump_case(case, path, overwrite=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["z.toml"]
