"""Quantities as a case file writes them (leadscrew.quantities): "number unit" text to SI and
back. Every unit's size is checked against its definition, written out here from the exact
base definitions (1 in = 25.4 mm, 1 lb = 0.45359237 kg, g0 = 9.80665 m/s², NIST SP 811)."""

import math

import pytest

from leadscrew.quantities import (DUMP_UNITS, SI_UNITS, UNITS, CaseError, format_quantity,
                                  parse_quantity, plain_number)

IN, LB, G0 = 0.0254, 0.45359237, 9.80665
LBF = LB * G0                                   # 4.4482216152605 N

#: (text, kind, SI value worked out from the definitions)
BY_DEFINITION = [
    ("1 mil", "length", IN / 1000), ("1 ft", "length", 12 * IN), ("3 micron", "length", 3e-6),
    ("2 cm", "length", 0.02), ("1 lbm", "mass", LB), ("500 g", "mass", 0.5),
    ("1 lb", "force", LBF), ("2 kN", "force", 2000.0),
    ("1.5 min", "time", 90.0), ("2 h", "time", 7200.0), ("90 min", "hours", 1.5),
    ("60 ft/min", "linear_speed", 12 * IN), ("60 m/min", "linear_speed", 1.0),
    ("1 ft/s^2", "acceleration", 12 * IN),
    ("1 lbf*ft", "torque", LBF * 12 * IN), ("16 oz*in", "torque", LBF * IN),
    ("1 in-lb", "torque", LBF * IN), ("1000 N*mm", "torque", 1.0), ("1 mN*m", "torque", 1e-3),
    ("1 lb*in^2", "inertia", LB * IN ** 2), ("1 g*cm^2", "inertia", 1e-3 * 1e-4),
    ("16 oz*in^2", "inertia", LB * IN ** 2),
    ("60 rev/min", "angular_speed", 2 * math.pi), ("1 rps", "angular_speed", 2 * math.pi),
    ("1 psi", "stress", LBF / IN ** 2), ("1 ksi", "stress", 1000 * LBF / IN ** 2),
    ("1 N/mm^2", "stress", 1e6), ("1 GPa", "stress", 1e9),
    ("9 F", "temperature_difference", 5.0), ("3 degC", "temperature_difference", 3.0),
    ("1 lbf/in", "stiffness", LBF / IN), ("1 kN/mm", "stiffness", 1e6),
    ("3.141592653589793 rad", "angle", 180.0), ("2 kHz", "frequency", 2000.0),
]


@pytest.mark.parametrize("text, kind, expected", BY_DEFINITION)
def test_each_unit_is_its_definition(text, kind, expected):
    assert parse_quantity(text, kind) == pytest.approx(expected, rel=1e-12)


def test_the_spellings_of_a_unit():
    """Unicode signs, spaces and products: all one unit."""
    assert parse_quantity("2 N m", "torque") == parse_quantity("2 N·m", "torque") == 2.0
    assert parse_quantity("5 µm", "length") == parse_quantity("5 μm", "length") == \
        pytest.approx(5e-6, rel=1e-15)                # micro sign and Greek mu
    assert parse_quantity("1 kg·cm²", "inertia") == pytest.approx(1e-4)
    assert parse_quantity("1 mm/s**2", "acceleration") == 1e-3
    assert parse_quantity("4 in.", "length") == pytest.approx(4 * IN)
    assert parse_quantity("18 °F", "temperature_difference") == pytest.approx(10.0)
    assert parse_quantity(" +.5e1 mm ", "length") == pytest.approx(0.005)


def test_angles_and_hours_may_be_plain_numbers():
    assert parse_quantity(30, "angle") == 30.0 and parse_quantity("30", "angle") == 30.0
    assert parse_quantity(20000, "hours") == 20000.0


@pytest.mark.parametrize("text, kind, message", [
    ("80 kg", "length", r"^a\.b: got '80 kg', is a mass, but must be a length in one of m, mm"),
    ("3 furlong", "length", r"has an unknown unit 'furlong'; must be a length"),
    ("3 inh", "length", r"has an unknown unit 'inh' \(did you mean 'inch'\?\)"),
    (80, "mass", r"^a\.b: got 80, needs a unit: write it as a string \"80 kg\"; mass units"),
    ("80", "mass", r"got '80', needs a unit; mass units: kg, g, lb, lbm"),
    (True, "force", r"got True, must be a force: a string like \"12 N\""),
    ("fast", "linear_speed", r"got 'fast', must be \"number unit\", a linear speed in m/s"),
    (["1 m"], "length", r"got \['1 m'\], must be a length string \"number unit\""),
])
def test_bad_quantities_name_the_field_the_value_and_the_units(text, kind, message):
    with pytest.raises(CaseError, match=message):
        parse_quantity(text, kind, "a.b")


def test_a_case_error_names_the_file_and_the_path():
    with pytest.raises(CaseError) as e:
        parse_quantity("1 kg", "length", "profile.stroke", "x.toml")
    assert str(e.value).startswith("x.toml: profile.stroke: got '1 kg'")
    assert (e.value.source, e.value.path) == ("x.toml", "profile.stroke")


@pytest.mark.parametrize("system", ["metric", "inch"])
def test_written_quantities_read_back_to_the_same_float(system):
    """format_quantity then parse_quantity gives the very same SI value, in every kind."""
    values = [0.04, 1 / 3, 0.0254, 12.7e-3, 123.456, 1e-7, 9.80665, 2 * math.pi * 50]
    for kind in DUMP_UNITS[system]:
        for v in values:
            text = format_quantity(v, kind, system)
            back = parse_quantity(text, kind) if kind != "hours" else text
            assert back == v, (kind, v, text)


def test_quantities_are_written_in_the_display_units():
    assert format_quantity(0.04, "length", "metric") == "40 mm"
    assert format_quantity(0.0508, "length", "inch") == "2 in"
    assert format_quantity(100 * LBF, "force", "inch") == "100 lbf"
    assert format_quantity(3000 * 2 * math.pi / 60, "angular_speed", "metric") == "3000 rpm"
    assert format_quantity(1e8, "stiffness", "metric") == "100 N/um"
    assert format_quantity(20000.0, "hours", "metric") == 20000
    assert set(DUMP_UNITS["metric"]) == set(DUMP_UNITS["inch"]) == set(SI_UNITS) == set(UNITS)
    for kind, unit in SI_UNITS.items():
        assert UNITS[kind][unit] == 1.0, kind        # the SI unit of each kind has size 1


def test_plain_numbers_and_percentages():
    assert plain_number(None, "requirements.reliability", 0.9) == 0.9
    assert plain_number(None, "screw.efficiency", "90 %") == pytest.approx(0.9)
    for bad, message in [("0.9 m", "must be a plain number"), (True, "must be a plain number"),
                         (math.inf, "must be a finite number"),
                         (10 ** 400, "a whole number too large for a float")]:
        with pytest.raises(CaseError, match=message):
            plain_number("c.toml", "screw.efficiency", bad)
