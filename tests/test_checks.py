"""The shared input checks (leadscrew.checks): what each accepts, and that each refusal names
the parameter, the value (an array's first offender and its index) and what is allowed."""

import math

import numpy as np
import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew import checks


def message(call):
    with pytest.raises(InputError) as e:
        call()
    return str(e.value)


def test_accepted_values_come_back_as_floats_or_float_arrays():
    assert checks.positive("lead", 5) == 5.0 and type(checks.positive("lead", 5)) is float
    assert type(checks.finite("force", np.float32(2.5))) is float
    arr = checks.non_negative("forces", [0, 1, 2])
    assert arr.dtype == float and arr.tolist() == [0.0, 1.0, 2.0]
    assert checks.finite("x", np.array(3.0)) == 3.0          # a 0-d array is a number
    assert checks.fraction("efficiency", 1.0) == 1.0
    assert checks.fraction("share", 0.0, low_open=False) == 0.0
    assert checks.at_least("starts", 1, 1) == 1.0


@pytest.mark.parametrize("call, expected", [
    (lambda: checks.positive("lead", 0.0, "m"), "lead: got 0.0 m, must be a finite number > 0"),
    (lambda: checks.positive("lead", -1, "m"), "lead: got -1.0 m, must be a finite number > 0"),
    (lambda: checks.non_negative("preload", -0.5, "N"),
     "preload: got -0.5 N, must be a finite number >= 0"),
    (lambda: checks.finite("force", math.inf, "N"), "force: got inf N, must be a finite number"),
    (lambda: checks.finite("force", math.nan), "force: got nan, must be a finite number"),
    (lambda: checks.at_least("safety", 0.5, 1.0), "safety: got 0.5, must be a finite number >= 1"),
    (lambda: checks.fraction("efficiency", 0.0), "efficiency: got 0.0, must lie in (0, 1]"),
    (lambda: checks.fraction("efficiency", 1.5), "efficiency: got 1.5, must lie in (0, 1]"),
    (lambda: checks.fraction("share", -0.1, low_open=False), "share: got -0.1, must lie in [0, 1]"),
])
def test_each_check_names_the_parameter_the_value_and_the_rule(call, expected):
    assert message(call) == expected


def test_an_array_is_refused_at_its_first_offender():
    assert message(lambda: checks.positive("lead", [0.01, 0.0, -1.0], "m")) == \
        "lead: got 0.0 at index 1, must be a finite number > 0"
    assert message(lambda: checks.finite("forces", [[1.0, 2.0], [math.nan, 3.0]])) == \
        "forces: got nan at index 2, must be a finite number"
    assert message(lambda: checks.finite("forces", [])) == \
        "forces: got an empty array, must hold at least one number"


@pytest.mark.parametrize("value, expected", [
    (True, "x: got True, must be a number"),
    ("5", "x: got '5', must be a number"),
    (None, "x: got None, must be a number"),
    (10 ** 400, "x: got a whole number too large for a float, must be a finite number"),
    ([1.0, "a"], "x: got [1.0, 'a'], must be a number or an array of numbers"),
])
def test_what_is_not_a_number_is_refused_by_name(value, expected):
    assert message(lambda: checks.finite("x", value)) == expected


def test_choice_lists_the_choices():
    assert checks.choice("method", "per-direction", ("per-direction", "all-phase")) == \
        "per-direction"
    with pytest.raises(UnknownNameError) as e:
        checks.choice("method", "average", ("per-direction", "all-phase"))
    assert str(e.value) == "method: got 'average', must be one of 'per-direction', 'all-phase'"
    assert e.value.choices == ("per-direction", "all-phase")
    with pytest.raises(UnknownNameError):                 # unhashable, not a crash
        checks.choice("method", ["per-direction"], {"per-direction": 1})


def test_check_is_the_rule_the_others_are_written_with():
    assert checks.check("angle", 0.3, lambda a: a < 1.5, "must be < 1.5", "rad") == 0.3
    assert message(lambda: checks.check("angle", 2.0, lambda a: a < 1.5, "must be < 1.5",
                                        "rad")) == "angle: got 2.0 rad, must be < 1.5"
    assert checks.is_array(np.array([1.0])) and not checks.is_array(np.array(1.0))
    assert not checks.is_array([1.0])


def test_guarded_turns_overflow_and_nan_results_into_an_input_error():
    """A result too large for a float (1e200², or a division by an underflowed zero) names the
    function and its inputs instead of returning inf or raising OverflowError."""
    @checks.guarded
    def area(d):
        """π d²/4."""
        return math.pi * d ** 2 / 4

    @checks.guarded
    def pair(x):
        return np.array([1.0, x]) / (x - x), "text"

    assert area(2.0) == pytest.approx(math.pi)
    assert area.__doc__ == "π d²/4." and area.__name__ == "area"
    with pytest.raises(InputError, match=r"^area: got \(1e\+200\), gives a result too large"):
        area(1e200)
    with pytest.raises(InputError, match=r"^pair: got \(x=1.0\)"):
        pair(x=1.0)
