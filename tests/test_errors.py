"""The package's errors (leadscrew.errors): one family, ValueError for bad input, and a message
that names the parameter, the value received and what is allowed."""

import pytest

from leadscrew import InputError, LeadScrewError, UnknownNameError
from leadscrew.errors import Shown, show_value


def test_the_error_family():
    assert issubclass(InputError, ValueError) and issubclass(InputError, LeadScrewError)
    assert issubclass(UnknownNameError, InputError)
    assert not issubclass(LeadScrewError, ValueError)


def test_an_input_error_says_parameter_value_unit_and_rule():
    e = InputError("lead", 0.0, "must be a finite number > 0", "m")
    assert str(e) == "lead: got 0.0 m, must be a finite number > 0"
    assert (e.parameter, e.value, e.allowed) == ("lead", 0.0, "must be a finite number > 0")
    assert str(InputError("kind", "nut", "must be 'ball' or 'acme'")) == \
        "kind: got 'nut', must be 'ball' or 'acme'"


def test_an_unknown_name_lists_the_choices():
    e = UnknownNameError("supports", "fixed", ["fixed-free", "fixed-fixed"])
    assert str(e) == "supports: got 'fixed', must be one of 'fixed-free', 'fixed-fixed'"
    assert e.choices == ("fixed-free", "fixed-fixed") and e.parameter == "supports"


def test_values_are_shown_short_and_readable():
    assert show_value(0.1) == "0.1"                    # repr: no digits lost
    assert show_value(1e-300) == "1e-300"
    assert show_value("Tr20x4") == "'Tr20x4'"           # a text is quoted
    assert show_value(Shown("an empty array")) == "an empty array"    # shown as it is
    assert show_value(7) == "7" and show_value(None) == "None"
    long = show_value("x" * 5000)
    assert len(long) < 130 and long.endswith("… (5,002 characters)")


def test_a_huge_value_is_not_echoed_in_full():
    with pytest.raises(InputError) as e:
        raise InputError("notes", "y" * 2_000_000, "must be at most 10,000 characters")
    assert len(str(e.value)) < 250
