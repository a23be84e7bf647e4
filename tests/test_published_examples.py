"""Published worked examples beyond the article, each naming its source.

The sources and the excerpts the numbers were read from are in docs/worked-examples-found.md;
tolerances follow each source's rounding.
"""

import math

import pytest

from leadscrew.drive import Motor, drive_torques, load_inertia, screw_inertia
from leadscrew.life import life_hours, life_revolutions, required_dynamic_rating
from leadscrew.motion import Axis, MoveProfile, phases
from leadscrew.speed import screw_speed
from leadscrew.threads import lead_angle, raise_torque, lower_torque
from leadscrew.thrust import buckling_load_euler, drive_torque
from leadscrew.supports import SUPPORT_CASES
from leadscrew.units import deg, inch, kg_cm2, lbf, lbf_in, mm, rpm

# ---------------------------------------------------------------- issue 2 quantities


def test_misumi_allowable_axial_load():
    # MISUMI Economy Series e-catalog 2025, Selection of Ball Screws 2, sec. 4 (p. 1676):
    # d = 12.5 mm, l1 = 820 mm, fixed-supported, m = 10 (0.5 folded in), E = 2.06e5 N/mm^2
    # -> P = 10 * 12.5^4 / 820^2 * 1e4 = 3630 N
    P = buckling_load_euler(12.5 * mm, 820 * mm, "fixed-supported", modulus=2.06e11,
                            convention="thk", safety_factor=2)
    assert P == pytest.approx(3630, rel=0.003)


def test_ipiranga_column_load_ratios():
    # Ipiranga Husillos catalogue, "Column load": d0 63 mm, 5 m between supports:
    # 4.7 - 18.8 - 37.6 - 75.2 kN for the four mountings (ratios 1 : 4 : 8 : 16)
    loads = [buckling_load_euler(55e-3, 5.0, s, convention="hiwin") for s in SUPPORT_CASES]
    published = [4.7, 18.8, 37.6, 75.2]
    for P, pub in zip(loads, published):
        assert P / loads[-1] == pytest.approx(pub / published[-1], rel=0.01)


def test_mitcalc_drive_torque_and_dn():
    # MITCalc ball-screw sheet (ISO 3408-5): Fm = 1000 N, Ph = 20 mm, eta = 0.9484 -> Mk = 3.3564 N m;
    # 800 mm/s -> 2400 /min; Dn = d1 * n = 32 * 2400 = 76,800
    # (eta is printed to 4 digits, so the torque is known to about 1e-4)
    assert drive_torque(1000, 20 * mm, 0.9484) == pytest.approx(3.3564, rel=1e-4)
    n = screw_speed(0.8, 20 * mm) / rpm
    assert n == pytest.approx(2400)
    assert 32 * n == pytest.approx(76_800)


def test_fanuc_constant_load_torque():
    # FANUC AC Servo Motor alpha-i Descriptions B-65262EN/03 sec. 3.2.1: F = 0.05 (11760 + 490)
    # = 612.5 N; Tm = 612.5 * 20e-3 / (2 pi 0.9) + 0.8 = 3.0 N m
    F = 0.05 * (11_760 + 490)
    assert F == pytest.approx(612.5)
    assert drive_torque(F, 20 * mm, 0.9) + 0.8 == pytest.approx(3.0, abs=0.05)


# ---------------------------------------------------------------- issue 3 quantities


def test_misumi_life_hours():
    # MISUMI e-catalog 2025 sec. 6-1 (p. 1678): BSS1520, C = 4400 N, Pm = 250 N, Nm = 2118 rpm,
    # fw = 1.2 -> Lh = 24,824 h (MISUMI rounds an intermediate: 2e-4)
    L = life_revolutions(4400, 250, 1.2)
    assert life_hours(L, 2118 * rpm) == pytest.approx(24_824, rel=2e-4)


def test_mitcalc_required_dynamic_rating():
    # MITCalc: Fm = 1000 N, nm = 2400 /min, fw = 1.2, Lh = 20,000 h -> Ca,req = 17,073.1 N
    revs = 20_000 * 60 * 2400
    assert required_dynamic_rating(1000, revs, 1.2) == pytest.approx(17_073.1, abs=0.1)


def test_shigley_problem_8_4_square_thread_with_collar():
    # Shigley's Mechanical Engineering Design, solutions manual, problem 8-4: F = 6 kN, l = 5 mm,
    # dm = 22.5 mm, f = 0.08, fc = 0.05, dc = 40 mm -> TR = 16.23 N m, TL = 6.622 N m, e = 0.294
    kw = dict(collar_friction=0.05, collar_diameter=40 * mm)
    TR = raise_torque(6000, 5 * mm, 22.5 * mm, 0.08, 0.0, **kw)
    TL = lower_torque(6000, 5 * mm, 22.5 * mm, 0.08, 0.0, **kw)
    assert TR == pytest.approx(16.23, abs=0.005)
    assert TL == pytest.approx(6.622, abs=0.0005)
    assert 6000 * 5 * mm / (2 * math.pi * TR) == pytest.approx(0.294, abs=0.0005)


def test_shigley_problem_8_6_acme_press():
    # Shigley solutions manual, problem 8-6: 2500 lbf per screw, dm = 2.75 in, lead 0.5 in,
    # f = 0.05, Acme 29 deg, collar fc = 0.06 at 5/2 in radius: TR = 377.6 lbf in, Tc = 375 lbf in;
    # motor (two screws, 75:1, 95 %) 21.1 lbf in; 1720 rpm -> 0.58 hp
    TR = raise_torque(2500 * lbf, 0.5 * inch, 2.75 * inch, 0.05, 14.5 * deg)
    total = raise_torque(2500 * lbf, 0.5 * inch, 2.75 * inch, 0.05, 14.5 * deg,
                         collar_friction=0.06, collar_diameter=5 * inch)
    assert TR / lbf_in == pytest.approx(377.6, abs=0.05)
    assert (total - TR) / lbf_in == pytest.approx(375.0, abs=1e-9)
    T_motor = 2 * total / (75 * 0.95)
    assert T_motor / lbf_in == pytest.approx(21.1, abs=0.05)
    assert T_motor * 1720 * rpm / 745.69987 == pytest.approx(0.58, abs=0.005)


def test_adaptive_books_square_thread_jack():
    # adaptivebooks.org Statics sec. 5.6 problem 2: 10,000 lb, 2 threads per inch, dm = 2 in,
    # f = 0.2 -> 2840 in lb
    T = raise_torque(10_000 * lbf, 0.5 * inch, 2 * inch, 0.2, 0.0)
    assert T / lbf_in == pytest.approx(2840, rel=0.001)


def test_mott_acme_hatch_lift():
    # Mott, Machine Elements in Mechanical Design 4th ed., example 17-1: 12,500 lb, 1 1/2-4 Acme,
    # Dp = 1.3429 in, f = 0.15: lambda = 3.39 deg, Tu = 1809 lb in (recomputed 1814: 0.5 %)
    lam = lead_angle(0.25 * inch, 1.3429 * inch)
    assert math.degrees(lam) == pytest.approx(3.39, abs=0.005)
    # Mott puts cos(phi) on tan(lambda) (the normal-plane form); ours puts sec(alpha) on f,
    # which agrees to within the book's rounding
    T = raise_torque(12_500 * lbf, 0.25 * inch, 1.3429 * inch, 0.15, 14.5 * deg)
    assert T / lbf_in == pytest.approx(1809, rel=0.005)


def test_yaskawa_sigma_v_selection():
    # Yaskawa Sigma-V-MD user's manual sec. 2.2.2: 250 kg, 15 m/min, lead 10 mm, screw 20 mm x
    # 1.0 m (7.87e3 kg/m^3), gear 1/2, JG = 0.40e-4, mu = 0.2, eta = 0.9, 0.275 m in 1.2 s:
    # ta = 0.1 s, nM = 3000 rpm, TL = 0.43 N m, JL1 = 1.58e-4, JB = 0.31e-4, JL = 2.29e-4, PO = 135 W
    axis = Axis(250, friction=0.2)
    profile = MoveProfile(0.275, 15 / 60, ramp_time=0.1)
    assert profile.move_time == pytest.approx(1.2)
    Js = screw_inertia(0.02, 1.0, 7.87e3)
    # the rotor is what the example goes on to choose: it enters none of the load-side
    # numbers checked here (a rotor inertia of 0 is refused: it is no motor)
    motor = Motor(1e-5, coupling_inertia=0.40e-4, gear_ratio=2)
    d = drive_torques(phases(axis, profile), axis, 0.01, 0.9, motor, screw_inertia=Js)
    TL = d.torque[1]                                   # constant-speed phase
    assert TL == pytest.approx(0.43, abs=0.005)
    assert load_inertia(250, 0.01) / 4 == pytest.approx(1.58e-4, abs=0.005e-4)
    assert Js / 4 == pytest.approx(0.31e-4, abs=0.005e-4)
    assert d.inertia_load == pytest.approx(2.29e-4, abs=0.005e-4)
    assert d.max_speed / rpm == pytest.approx(3000)
    assert 2 * math.pi * 3000 / 60 * 0.43 == pytest.approx(135, abs=0.5)  # with rounded TL
    assert d.max_speed * TL == pytest.approx(136, abs=0.5)                 # unrounded


def test_mitsubishi_screw_inertia():
    # Mitsubishi MDS-B-SVJ2 specifications sec. 11-5-1: 40 mm x 1000 mm, 7.80e-3 kg/cm^3:
    # JB = 19.6 kg cm^2
    assert screw_inertia(0.040, 1.0, 7800) / kg_cm2 == pytest.approx(19.6, abs=0.05)
