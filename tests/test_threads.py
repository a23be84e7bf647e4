"""Acme and trapezoidal thread geometry and power-screw mechanics (leadscrew.threads).

The geometry is checked against the standards' own formulas, recomputed here for every row of
the tables; the torques against Shigley's Example 8-1 and against the work balance of a
frictionless screw; the efficiencies against the classical tan λ / tan(λ + ρ) form.
"""

import math

import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew.threads import (ACME_HALF_ANGLE, TRAPEZOIDAL_HALF_ANGLE, acme_thread,
                               ball_screw_efficiency, holding_torque, lead_angle, lower_torque,
                               raise_torque, self_locking, thread_designations,
                               thread_efficiency, trapezoidal_thread)
from leadscrew.units import deg, inch, mm


def test_the_half_angles_are_the_standards():
    """ASME B1.5 Acme: 29° included; ISO 2904 trapezoidal: 30° included."""
    assert ACME_HALF_ANGLE == pytest.approx(math.radians(29 / 2), rel=1e-15)
    assert TRAPEZOIDAL_HALF_ANGLE == pytest.approx(math.radians(30 / 2), rel=1e-15)


@pytest.mark.parametrize("designation", thread_designations("acme"))
def test_every_acme_thread_follows_asme_b1_5(designation):
    """ASME B1.5 class 2G, external thread: pitch P = 1/tpi, basic pitch diameter D − P/2,
    minor (root) diameter max D − 2·h_s with h_s = P/2 + 0.010 in for 10 tpi and coarser,
    P/2 + 0.005 in for finer (rounded to 4 places by the table)."""
    t = acme_thread(designation.rsplit(" ", 1)[0])
    D, tpi = t.major / inch, round(inch / t.pitch)
    P = 1 / tpi
    h_s = P / 2 + (0.010 if tpi <= 10 else 0.005)
    assert t.designation == designation
    assert t.pitch_diameter / inch == pytest.approx(D - P / 2, abs=1e-12)
    assert t.minor / inch == pytest.approx(D - 2 * h_s, abs=0.5e-4)
    assert t.half_angle == ACME_HALF_ANGLE and t.starts == 1 and t.lead == t.pitch


def test_one_inch_five_tpi_acme_by_hand():
    """1-5 Acme: P = 0.2 in, d_m = 1 − 0.1 = 0.9 in, root = 1 − 2·(0.1 + 0.010) = 0.78 in."""
    t = acme_thread("1-5")
    assert (t.major / inch, t.pitch / inch) == pytest.approx((1.0, 0.2))
    assert t.pitch_diameter / inch == pytest.approx(0.9)
    assert t.minor / inch == pytest.approx(0.78)


@pytest.mark.parametrize("designation", thread_designations("trapezoidal"))
def test_every_trapezoidal_thread_follows_iso_2904(designation):
    """ISO 2904 basic dimensions: d2 = d − P/2, d3 = d − 2·h3, h3 = P/2 + a_c with the crest
    clearance a_c = 0.15 mm (P = 1.5), 0.25 mm (P 2-5), 0.5 mm (P 6-12), 1 mm (P 14-44)."""
    t = trapezoidal_thread(designation)
    d, P = t.major / mm, t.pitch / mm
    a_c = 0.15 if P == 1.5 else 0.25 if P <= 5 else 0.5 if P <= 12 else 1.0
    assert designation == f"Tr{d:g}x{P:g}"
    assert t.pitch_diameter / mm == pytest.approx(d - P / 2, abs=1e-9)
    assert t.minor / mm == pytest.approx(d - 2 * (P / 2 + a_c), abs=1e-9)
    assert t.half_angle == TRAPEZOIDAL_HALF_ANGLE


def test_a_multi_start_thread_multiplies_the_lead_not_the_pitch():
    t = trapezoidal_thread("Tr20x4", starts=2)
    assert (t.pitch, t.lead, t.starts) == pytest.approx((4 * mm, 8 * mm, 2))
    assert acme_thread("1-5", starts=3).lead == pytest.approx(0.6 * inch)


def test_designations_are_found_loosely_and_refused_with_the_list():
    assert acme_thread("1 - 5").designation == acme_thread("1-5 ACME-2G").designation
    assert trapezoidal_thread("tr20X4").major == pytest.approx(20 * mm)
    with pytest.raises(UnknownNameError) as e:
        trapezoidal_thread("Tr21x4")
    assert e.value.parameter == "designation" and "'Tr20x4'" in str(e.value)
    with pytest.raises(InputError, match=r"^starts: got 0\.0, must be a finite number >= 1"):
        acme_thread("1-5", starts=0)
    with pytest.raises(UnknownNameError, match="^kind: got 'square'"):
        thread_designations("square")


def test_lead_angle_is_the_helix_of_the_unrolled_thread():
    """tan λ = l / (π d_m): a lead equal to the circumference is 45°."""
    assert lead_angle(math.pi * 0.02, 0.02) == pytest.approx(math.pi / 4)
    assert lead_angle(0.2 * inch, 0.9 * inch) == pytest.approx(math.atan(0.2 / (0.9 * math.pi)))
    with pytest.raises(InputError, match="^mean_diameter: got 0.0 m, must be a finite number > 0"):
        lead_angle(0.005, 0.0)


def test_shigley_example_8_1_square_thread_with_collar():
    """Shigley's Mechanical Engineering Design (9th/10th ed.), Example 8-1: 32 mm square thread,
    p = 4 mm, double start (l = 8 mm, d_m = 30 mm), f = f_c = 0.08, d_c = 40 mm, F = 6.4 kN:
    T_R = 15.94 + 10.24 = 26.18 N·m, T_L = −0.466 + 10.24 = 9.77 N·m, e = 0.31."""
    kw = dict(collar_friction=0.08, collar_diameter=40 * mm)
    thread_only = raise_torque(6400, 8 * mm, 30 * mm, 0.08, 0.0)
    assert thread_only == pytest.approx(15.94, abs=0.005)
    assert raise_torque(6400, 8 * mm, 30 * mm, 0.08, 0.0, **kw) == pytest.approx(26.18, abs=0.005)
    assert lower_torque(6400, 8 * mm, 30 * mm, 0.08, 0.0) == pytest.approx(-0.466, abs=0.0005)
    assert lower_torque(6400, 8 * mm, 30 * mm, 0.08, 0.0, **kw) == pytest.approx(9.77, abs=0.005)
    assert thread_efficiency(8 * mm, 30 * mm, 0.08, 0.0, **kw) == pytest.approx(0.31, abs=0.005)


def test_a_frictionless_screw_turns_all_its_work_into_thrust():
    """With f = 0 the work of one turn, 2π·T, equals F·l whatever the thread angle, both ways."""
    F, l = 1000.0, 5 * mm
    for angle in (0.0, ACME_HALF_ANGLE, TRAPEZOIDAL_HALF_ANGLE):
        assert raise_torque(F, l, 18 * mm, 0.0, angle) == pytest.approx(F * l / (2 * math.pi))
        assert lower_torque(F, l, 18 * mm, 0.0, angle) == pytest.approx(-F * l / (2 * math.pi))
        assert thread_efficiency(l, 18 * mm, 0.0, angle) == pytest.approx(1.0)


def test_square_thread_efficiency_is_tan_lambda_over_tan_lambda_plus_rho():
    """The classical form: with the friction angle ρ = atan f, e = tan λ / tan(λ + ρ)."""
    l, dm, f = 5 * mm, 22.5 * mm, 0.08
    lam, rho = math.atan(l / (math.pi * dm)), math.atan(f)
    assert thread_efficiency(l, dm, f, 0.0) == pytest.approx(math.tan(lam) / math.tan(lam + rho))


def test_the_thread_angle_raises_the_friction_and_can_make_a_thread_self_locking():
    """Self-locking when π·f·d_m·sec α > l: l = 0.2 in, d_m = 0.9 in, f = 0.07 gives
    π·0.07·0.9 = 0.1979 in (square: back-drives) and 0.1979/cos 14.5° = 0.2044 in (Acme: locks)."""
    l, dm = 0.2 * inch, 0.9 * inch
    assert not self_locking(l, dm, 0.07, 0.0)
    assert self_locking(l, dm, 0.07, ACME_HALF_ANGLE)
    # a self-locking thread needs a positive torque to lower; one that back-drives, a negative
    assert lower_torque(100.0, l, dm, 0.07, ACME_HALF_ANGLE) > 0
    assert lower_torque(100.0, l, dm, 0.07, 0.0) < 0
    with pytest.raises(InputError, match="^half_angle: got"):
        self_locking(l, dm, 0.07, math.pi / 2)
    with pytest.raises(InputError, match="^half_angle: got"):
        raise_torque(100.0, l, dm, 0.07, -0.1)


def test_ball_screw_efficiencies_are_the_classical_screw_forms():
    """THK's η1 = (1 − μ tan β)/(1 + μ/tan β) is tan β / tan(β + ρ), and
    η2 = (1 − μ/tan β)/(1 + μ tan β) is tan(β − ρ) / tan β, with ρ = atan μ."""
    l, D, mu = 10 * mm, 20 * mm, 0.005
    beta, rho = math.atan(l / (math.pi * D)), math.atan(mu)
    e1, e2 = ball_screw_efficiency(l, D, mu)
    assert e1 == pytest.approx(math.tan(beta) / math.tan(beta + rho), rel=1e-12)
    assert e2 == pytest.approx(math.tan(beta - rho) / math.tan(beta), rel=1e-12)
    assert ball_screw_efficiency(l, D, 0.0) == pytest.approx((1.0, 1.0))
    # a lead angle below the friction angle does not back-drive: η2 <= 0
    assert ball_screw_efficiency(0.0001, 0.05, 0.005)[1] < 0
    with pytest.raises(InputError, match="^friction: got -0.1"):
        ball_screw_efficiency(l, D, -0.1)


def test_holding_torque_is_the_back_driven_work_per_turn():
    """One turn of the load W lowers it by l and gives the screw W·l·η2 of work: the brake holds
    T = S·W·l·η2/(2π); a self-locking screw (η2 <= 0) needs none."""
    W, l = 50 * 9.80665, 5 * mm
    assert holding_torque(W, l, 0.85) == pytest.approx(W * l * 0.85 / (2 * math.pi))
    assert holding_torque(W, l, 0.85, 2.0) == pytest.approx(2 * W * l * 0.85 / (2 * math.pi))
    assert holding_torque(W, l, -0.3) == 0.0
    with pytest.raises(InputError, match="^back_efficiency: got 1.2, must be <= 1"):
        holding_torque(W, l, 1.2)
    with pytest.raises(InputError, match="^safety_factor: got 0.5, must be a finite number >= 1"):
        holding_torque(W, l, 0.85, 0.5)
    with pytest.raises(InputError, match="^weight: got -1.0 N"):
        holding_torque(-1.0, l, 0.85)


def test_torques_take_arrays_of_force():
    F = [0.0, 1000.0, 2000.0]
    T = raise_torque(F, 5 * mm, 18 * mm, 0.1, TRAPEZOIDAL_HALF_ANGLE)
    assert T[0] == 0.0 and T[2] == pytest.approx(2 * T[1])
    with pytest.raises(InputError, match=r"^force: got nan at index 1"):
        raise_torque([1.0, math.nan], 5 * mm, 18 * mm, 0.1)


def test_units_used_here_are_the_packages():
    assert (inch, mm, deg) == pytest.approx((0.0254, 0.001, math.pi / 180))
