"""Issue 18, items 4 and 5: inputs that made a check vanish or loosen (a wrong pass) and
workbook cells that changed on the way in without a word (a silent change). Each test failed
before its rule."""

import pytest

from leadscrew.cases import example_cases, loads_case
from leadscrew.errors import InputError

TEXTS = {p.name: p.read_text(encoding="utf-8") for p in example_cases()}


def changed(name, old, new):
    """The text of example case ``name`` with ``old`` (which it must hold) replaced by ``new``."""
    text = TEXTS[name]
    assert old in text, old
    return text.replace(old, new, 1)


def refused(text, *words):
    """The message loading ``text`` raises; it must name each of ``words``."""
    with pytest.raises(InputError) as info:
        loads_case(text)
    message = str(info.value)
    for w in words:
        assert w in message, message
    return message


# --- item 4: wrong passes from case files ----------------------------------------------------

def test_the_example_cases_load_and_size():
    for name, text in TEXTS.items():
        case = loads_case(text)
        assert case.reports() or name == "machine_xyz.toml"


def test_a_rotor_inertia_of_zero_is_refused():
    """0 kg·cm² removed the inertia-ratio check: the vertical axis went FAIL -> PASS."""
    text = changed("vertical_axis.toml", 'rotor_inertia = "0.37 kg*cm^2"',
                   'rotor_inertia = "0 kg*cm^2"')
    refused(text, "motor.rotor_inertia", "0 kg*cm^2", "must be")


def test_a_speed_span_shorter_than_the_stroke_is_refused():
    """A 1 mm span with a 1,000 mm stroke turned the critical speed FAIL -> PASS."""
    text = changed("thk_transfer.toml", 'speed_span = "1100 mm"', 'speed_span = "1 mm"')
    message = refused(text, "installation.speed_span", "1 mm", "stroke")
    assert "1,000 mm" in message, message


def test_a_buckling_length_shorter_than_the_stroke_is_refused():
    text = changed("thk_transfer.toml", 'buckling_length = "1100 mm"',
                   'buckling_length = "10 mm"')
    refused(text, "installation.buckling_length", "10 mm", "stroke")


def test_the_speed_span_holds_the_stroke_and_a_thread_nut():
    """article_acme: a 12 in stroke and a 1.5 in nut need a 13.5 in span."""
    text = changed("article_acme.toml", 'speed_span = "20 in"', 'speed_span = "13 in"')
    refused(text, "installation.speed_span", "nut")
    loads_case(changed("article_acme.toml", 'speed_span = "20 in"', 'speed_span = "13.5 in"'))


def test_a_ball_centre_diameter_off_the_groove_is_refused():
    """2 mm on a 17.5 mm root was accepted and raised the DN speed limit tenfold."""
    for dp in ("2 mm", "17.5 mm", "40 mm"):
        text = changed("thk_transfer.toml", 'dn_limit = 70000',
                       f'dn_limit = 70000\nball_center_diameter = "{dp}"')
        refused(text, "screw.ball_center_diameter", dp, "root")
    loads_case(changed("thk_transfer.toml", 'dn_limit = 70000',
                       'dn_limit = 70000\nball_center_diameter = "21 mm"'))


def test_a_pitch_diameter_off_the_thread_is_refused():
    """A thread's pitch diameter of 1 µm made its lead angle, and its efficiency, absurd."""
    for d2 in ("0.001 in", "2 in"):
        text = changed("article_acme.toml", 'efficiency = 0.4', f'pitch_diameter = "{d2}"')
        refused(text, "screw.pitch_diameter", "root")


def test_a_backward_efficiency_above_the_forward_one_is_refused():
    text = changed("thk_transfer.toml", "efficiency = 0.9",
                   "efficiency = 0.9\nback_efficiency = 0.95")
    refused(text, "screw.back_efficiency", "0.95", "forward")
    loads_case(changed("thk_transfer.toml", "efficiency = 0.9",
                       "efficiency = 0.9\nback_efficiency = 0.85"))


def test_a_screw_inertia_far_below_its_shaft_is_refused():
    """A millionth of the shaft's inertia was accepted and loosened the inertia ratio."""
    text = changed("thk_transfer.toml", 'inertia = "1.476 kg*cm^2"',
                   'inertia = "1.476e-6 kg*cm^2"')
    refused(text, "screw.inertia", "root diameter")


@pytest.mark.parametrize("name, old, new", [
    ("teaching.toml", "microsteps = 8", "microsteps = 2.5"),
    ("teaching.toml", "counts_per_rev = 200", "counts_per_rev = 200.5"),
])
def test_counts_must_be_whole_numbers(name, old, new):
    field = new.split(" =")[0]
    refused(changed(name, old, new), f"motor.{field}", "whole number")
    loads_case(changed(name, old, old.split(" = ")[0] + " = " + old.split(" = ")[1] + ".0"))


def test_the_python_api_refuses_the_same():
    from dataclasses import replace
    from leadscrew.drive import Motor
    from leadscrew.sizing import size_axis
    ax = loads_case(TEXTS["thk_transfer.toml"]).axis()
    with pytest.raises(InputError, match="rotor_inertia: got 0.0"):
        Motor(rotor_inertia=0.0)
    with pytest.raises(InputError, match="microsteps: got 2.5"):
        Motor(rotor_inertia=1e-4, microsteps=2.5)
    with pytest.raises(InputError, match="ball_center_diameter"):
        replace(ax.screw, ball_center_diameter=0.002)
    with pytest.raises(InputError, match="installation.speed_span: got 0.001 m"):
        size_axis(ax.axis, ax.profile, ax.screw, replace(ax.installation, speed_span=0.001),
                  ax.motor, ax.requirements)
