"""The input schema (leadscrew.schema): one Field per input of the engine's objects, and what
each field allows, said in words and enforced with a message that names the field."""

import dataclasses

import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew import schema
from leadscrew.schema import (FIELDS, GROUPS, MAX_LENGTH, Field, check_text, choices, field_of,
                              fields_of, validate)
from leadscrew.sizing import Axis, Installation, Motor, MoveProfile, Requirements, Screw

CLASSES = dict(zip(GROUPS, (Axis, MoveProfile, Screw, Installation, Motor, Requirements)))


@pytest.mark.parametrize("group", GROUPS)
def test_the_schema_has_exactly_the_fields_of_each_engine_object(group):
    """No input of an object escapes validation, and the schema names no field it lacks."""
    assert {f.name for f in fields_of(group)} == \
        {f.name for f in dataclasses.fields(CLASSES[group])}


def test_every_field_is_declared_once_with_a_text():
    keys = [(f.group, f.name) for f in FIELDS]
    assert len(keys) == len(set(keys)) and {f.group for f in FIELDS} == set(GROUPS)
    assert all(f.text for f in FIELDS)
    for f in FIELDS:                              # every choice list can be read
        if f.choices:
            assert choices(f.choices), f.name


def test_what_a_field_allows_in_words():
    assert field_of("profile", "stroke").allowed() == \
        f"must be a finite number >= 1e-06 and <= {MAX_LENGTH:g}"
    assert field_of("screw", "starts").allowed() == "must be a whole number >= 1 and <= 12"
    assert field_of("axis", "friction").allowed() == "must be a finite number >= 0 and <= 1"
    assert field_of("requirements", "backlash").allowed() == \
        "must be a finite number >= 0 and <= 0.1 (0, or at least 1e-09)"
    assert field_of("installation", "axial_load_on_whirl").allowed() == "must be True or False"
    assert field_of("screw", "designation").allowed() == "must be a text"
    assert field_of("axis", "orientation").allowed().startswith(
        "must be one of 'horizontal', 'vertical-up'")


@pytest.mark.parametrize("group, name, value, message", [
    ("profile", "stroke", 0.5e-6, "stroke: got 5e-07 m, must be a finite number >= 1e-06"),
    ("profile", "stroke", 31.0, "stroke: got 31.0 m, must be a finite number >= 1e-06 and <= 30"),
    ("screw", "starts", 1.5, "starts: got 1.5, must be a whole number >= 1"),
    ("screw", "lead", "5 mm", "lead: got '5 mm' m, must be a finite number"),
    ("screw", "lead", True, "lead: got True m, must be a finite number"),
    ("screw", "lead", None, "lead: got None, must be given"),
    ("screw", "lead", 10 ** 400, "lead: got 'a number too large for a float', must be"),
    ("requirements", "repeatability", 1e-12,
     "repeatability: got 1e-12 m, must be a finite number >= 0 and <= 0.1 (0, or at least"),
    ("installation", "axial_load_on_whirl", 1, "axial_load_on_whirl: got 1, must be True or"),
    ("screw", "kind", "roller", "kind: got 'roller', must be one of 'ball'"),
    ("installation", "buckling_supports", "free-free",
     "buckling_supports: got 'free-free', must be one of 'fixed-free'"),
    ("screw", "designation", "a\x1bb", "designation: got 'a\\x1bb', must be text without "
     "control characters (found '\\x1b' at position 1)"),
])
def test_a_bad_value_is_refused_naming_the_field(group, name, value, message):
    with pytest.raises(InputError) as e:
        field_of(group, name).check(value)
    assert str(e.value).startswith(message)
    assert e.value.parameter == name


def test_good_values_pass_unchanged():
    assert field_of("profile", "stroke").check(MAX_LENGTH) == MAX_LENGTH     # bound included
    assert field_of("requirements", "repeatability").check(0.0) == 0.0       # 0: none
    assert field_of("screw", "nut_rating").check(None) is None               # optional
    assert field_of("installation", "buckling_supports").check("pinned-fixed") == "pinned-fixed"
    assert check_text("notes", "two\nlines\tand a tab") == "two\nlines\tand a tab"


def test_a_field_of_its_own_states_open_and_closed_bounds():
    f = Field("g", "x", "ratio", "x", low=0.0, high=1.0, low_open=True)
    assert f.allowed() == "must be a finite number > 0 and <= 1"
    with pytest.raises(InputError, match="^x: got 0.0, must be a finite number > 0"):
        f.check(0.0)
    assert f.check(1e-300) == 1e-300
    assert Field("g", "w", "text", "w", optional=True).check(None) is None


def test_validate_checks_what_a_dict_holds_and_each_phase_force():
    validate("axis", {"mass": 10.0})                              # the rest is not asked
    with pytest.raises(InputError, match=r"^external_force\['out run'\]: got 1000000000.0 N, "
                                         r"must be a finite number >= -1e\+08"):
        validate("axis", {"external_force": {"out run": 1e9}})
    with pytest.raises(InputError, match="^mass: got 0.0 kg, must be a finite number >= 0.001"):
        Axis(0.0)                                                  # each object validates


def test_unknown_groups_fields_and_lists_are_named():
    with pytest.raises(UnknownNameError, match="^group: got 'nut', must be one of 'axis'"):
        fields_of("nut")
    with pytest.raises(UnknownNameError, match="^screw field: got 'pitch', must be one of"):
        field_of("screw", "pitch")
    with pytest.raises(UnknownNameError, match="^choice list: got 'colours'"):
        choices("colours")
    with pytest.raises(InputError, match="^notes: got 3, must be a text"):
        check_text("notes", 3)


def test_the_smallest_positive_inputs_are_typing_errors_not_underflows():
    """A positive input whose kind has a least positive value (the table of unit kinds)
    refuses a value below that floor and takes the floor itself."""
    floored = [f for f in FIELDS if f.numeric and schema.least_positive_of(f.kind) is not None
               and f.low == schema.least_positive_of(f.kind)]
    assert len(floored) >= 10
    for f in floored:
        floor = schema.least_positive_of(f.kind)
        assert f.check(floor) == floor
        with pytest.raises(InputError):
            f.check(floor / 10)
