"""What a lesson's export assumes (leadscrew.views.defaults): the slow move, the generic thread,
the placeholder ball screw, and the shared controls of the article's starting screw."""

import pytest

from leadscrew.motion import Axis, phases
from leadscrew.supports import SUPPORT_CASES, conventions
from leadscrew.units import inch, mm, unit_system
from leadscrew.views.defaults import (EXPORT_MASS, EXPORT_SCREW, SLOW_ACCELERATION, SLOW_SPEED,
                                      convention_choice, export_screw, lead_control, move_at,
                                      placeholder_ball, root_diameter_control,
                                      screw_length_control, slow_move, support_choice,
                                      thread_screw)

INCH = unit_system("inch")


def test_the_slow_move_adds_almost_no_inertia():
    """m·a = 1 kg × 0.1 m/s² = 0.1 N: thrust and positioning without dynamics."""
    p = slow_move(0.5)
    assert (p.stroke, p.speed, p.accel) == (0.5, SLOW_SPEED, SLOW_ACCELERATION) == \
        (0.5, 10 * mm, 0.1)
    t = phases(Axis(EXPORT_MASS), p)
    assert t["out accelerate"].force == pytest.approx(0.1)


def test_a_move_at_a_speed_ramps_over_5_percent_of_the_stroke():
    """a = v²/(0.1·s): a ramp covers v²/(2a) = 0.05·s and reaches the speed asked."""
    p = move_at(1.0, 0.5)
    assert p.peak_speed == pytest.approx(0.5)
    assert phases(Axis(1.0), p)["out accelerate"].distance == pytest.approx(0.05)


def test_the_generic_thread_and_the_placeholder_ball_screw():
    t = thread_screw(0.6 * inch, 0.2 * inch, 1.0)
    assert t.kind == "acme" and t.nominal_diameter == pytest.approx(0.8 * inch)
    assert t.friction == 0.15
    assert thread_screw(0.6 * inch, 0.2 * inch, 1.0, efficiency=0.4).friction is None
    b = placeholder_ball(0.02, 0.01, 1.0, peak=3000.0)
    # the default required static safety (smooth: 2) at 3000 N: C0a = Ca = 6000 N
    assert b.static_rating == b.dynamic_rating == pytest.approx(6000.0)
    assert b.ball_center_diameter == pytest.approx(0.03)
    assert "placeholder" in b.designation
    assert export_screw(0.8).designation == EXPORT_SCREW and export_screw(0.8).length == 0.8


def test_the_shared_controls_start_on_the_articles_screw():
    """The article's screw: 0.75-in root, 0.2-in lead, 48 in long; fixed-supported."""
    assert root_diameter_control(INCH).value == pytest.approx(0.75 * inch)
    assert lead_control(INCH).value == pytest.approx(0.2 * inch)
    length = screw_length_control("length", "screw length", INCH)
    assert length.value == pytest.approx(48 * inch)
    assert (length.lo, length.hi) == pytest.approx((4 * inch, 200 * inch))
    choice = support_choice()
    assert choice.value == "fixed-supported"
    assert [v for _, v in choice.input.options] == list(SUPPORT_CASES)
    factors = convention_choice("critical_speed")
    assert factors.value == "article"
    assert [v for _, v in factors.input.options] == list(conventions("critical_speed"))
