import numpy as np
import pytest
from hypothesis import given, strategies as st

from leadscrew import InputError
from leadscrew.supports import SUPPORT_CASES, conventions
from leadscrew.thrust import (acme_nut_rating, buckling_constant, buckling_load_article,
                              buckling_load_euler, drive_torque, drive_torque_article_text,
                              modulus_from_buckling_constant, root_section_load,
                              static_safety_factor, thrust_from_torque, torque_budget)
from leadscrew.units import inch, lbf, lbf_in, mm, psi

lengths = st.floats(0.05, 5.0)
diameters = st.floats(2e-3, 0.1)


# Machine Design (2009), section Thrust: 100 lb, 0.2-in and 0.5-in leads, 40 % efficiency.
# The article prints 8 and 20 lb-in, which hold only with 2*pi (its text omits the pi).
@pytest.mark.parametrize("lead_in, published", [(0.2, 8.0), (0.5, 20.0)])
def test_article_drive_torque_examples(lead_in, published):
    T = drive_torque(100 * lbf, lead_in * inch, 0.40) / lbf_in
    assert T == pytest.approx(published, rel=0.01)  # article rounds to whole lb-in


def test_article_printed_torque_formula_is_pi_too_large():
    # the printed T = F*l/(2*eta) gives 25 lb-in for the 0.2-in example, not the article's 8
    assert drive_torque_article_text(100 * lbf, 0.2 * inch, 0.4) / lbf_in == pytest.approx(25.0)


def test_article_buckling_constant_implies_29e6_psi():
    # Euler's column with I = pi d^4 / 64 (Timoshenko & Gere, Theory of Elastic Stability,
    # 2nd ed. 1961, sec. 2.1): pi^3 E / 64 with E = 29.0e6 psi is 14.05e6; the article uses 14.03e6
    assert buckling_constant(29.0e6 * psi) / psi == pytest.approx(14.05e6, rel=5e-4)
    assert modulus_from_buckling_constant() / psi == pytest.approx(29.0e6, rel=0.005)


def test_article_form_against_hand_calculation():
    # 14.03e6 * 2.0 * 0.75^4 / 40^2 = 5549.4 lb
    P = buckling_load_article(0.75 * inch, 40 * inch, "fixed-simple") / lbf
    assert P == pytest.approx(14.03e6 * 2.0 * 0.75**4 / 40**2, rel=1e-12)


def test_thk_buckling_of_wtf2040_fixed_fixed():
    # THK General Catalog, Ball Screw, selection example "High-speed Transfer Equipment":
    # 15,500 N; eta2 = 20 gives 20*17.5^4/1100^2*1e4
    P = buckling_load_euler(17.5 * mm, 1100 * mm, "fixed-fixed", modulus=206e9,
                            convention="thk", safety_factor=2)
    assert P == pytest.approx(15_500, rel=0.005)


def test_hiwin_buckling_constant():
    # HIWIN Ball Screws Technical Information, buckling load: Fk = 4.072e5 fk dk^4/ls^2 (N, mm),
    # fk = 1 for fixed-fixed, which is Euler with E = 2.1e5 N/mm^2 (4 * pi^3 * 2.1e5 / 64 = 4.069e5)
    P = buckling_load_euler(20 * mm, 1000 * mm, "fixed-fixed", modulus=2.1e11, convention="hiwin")
    assert P == pytest.approx(4.072e5 * 20**4 / 1000**2, rel=0.002)


def test_root_section_load_thk():
    # THK P2 = 116 d1^2 N (sigma = 147 MPa); 116 is 147*pi/4 rounded
    assert root_section_load(17.5 * mm) == pytest.approx(116 * 17.5**2, rel=0.005)


def test_article_nut_materials():
    assert acme_nut_rating("resin") / lbf == pytest.approx(625)
    assert acme_nut_rating("bronze") / lbf == pytest.approx(1250)
    with pytest.raises(InputError, match=r"nut_material: got 'brass', must be one of"):
        acme_nut_rating("brass")


def test_static_safety_factor_thk():
    # THK chain: C0a = 13.6 kN against the 550 N peak
    assert static_safety_factor(13.6e3, -550) == pytest.approx(24.7, abs=0.05)


def test_torque_budget_sums_its_parts():
    b = torque_budget(100.0, 0.01, 0.9, friction_force=20.0, gravity_force=-30.0,
                      preload_torque=0.05, bearing_torque=0.02, breakaway_torque=0.1)
    assert b.running == pytest.approx(drive_torque(90.0, 0.01, 0.9) + 0.07)
    assert b.starting == pytest.approx(b.running + 0.1)
    frame = b.to_frame()
    assert frame.loc["running total"].iloc[0] == pytest.approx(b.running)


def test_torque_and_thrust_are_inverse():
    assert thrust_from_torque(drive_torque(321.0, 0.005, 0.35), 0.005, 0.35) == pytest.approx(321.0)


@given(diameters, lengths, st.sampled_from(SUPPORT_CASES), st.floats(1.1, 4.0))
def test_buckling_scales_with_d4_over_L2(d, L, supports, k):
    base = buckling_load_article(d, L, supports)
    assert buckling_load_article(k * d, L, supports) == pytest.approx(base * k**4, rel=1e-9)
    assert buckling_load_article(d, k * L, supports) == pytest.approx(base / k**2, rel=1e-9)


@given(diameters, lengths, st.sampled_from(conventions("buckling")))
def test_buckling_rises_with_end_fixity_and_is_finite(d, L, convention):
    from leadscrew.supports import convention_table
    cases = [c for c in SUPPORT_CASES if c in convention_table("buckling")[convention]]
    loads = [buckling_load_euler(d, L, c, convention=convention) for c in cases]
    assert all(np.isfinite(loads)) and all(x > 0 for x in loads)
    assert loads == sorted(loads)


@given(st.floats(1.0, 1e5), st.floats(1e-4, 0.05), st.floats(0.05, 1.0))
def test_torque_is_finite_positive_and_falls_with_efficiency(F, lead, eta):
    T = drive_torque(F, lead, eta)
    assert np.isfinite(T) and T > 0
    assert drive_torque(F, lead, min(1.0, eta * 1.1)) <= T


def test_arrays_are_accepted():
    L = np.linspace(0.2, 2.0, 50)
    P = buckling_load_article(0.02, L, "fixed-fixed")
    assert P.shape == L.shape and np.all(np.diff(P) < 0)


@pytest.mark.parametrize("kwargs, message", [
    (dict(root_diameter=0.0, length=1.0), r"root_diameter: got 0.0 m, must be a finite number > 0"),
    (dict(root_diameter=0.02, length=-1.0), r"length: got -1.0 m, must be a finite number > 0"),
    (dict(root_diameter=float("nan"), length=1.0), r"root_diameter: got nan m"),
    (dict(root_diameter=0.02, length=float("inf")), r"length: got inf m"),
    (dict(root_diameter=0.02, length=1.0, supports="free-free"),
     r"supports: got 'free-free', must be one of 'fixed-free'"),
    (dict(root_diameter=0.02, length=1.0, convention="nsk"), r"convention: got 'nsk', must be one of"),
    (dict(root_diameter=0.02, length=1.0, safety_factor=0.5), r"safety_factor: got 0.5, must be"),
    (dict(root_diameter=[0.02, -1.0], length=1.0), r"root_diameter: got -1.0 at index 1"),
])
def test_bad_buckling_input_is_named(kwargs, message):
    with pytest.raises(InputError, match=message):
        buckling_load_article(**kwargs)


@pytest.mark.parametrize("eta", [0.0, 1.2, -0.3, float("nan")])
def test_efficiency_outside_0_1_is_refused(eta):
    with pytest.raises(ValueError, match=r"efficiency: got .*, must lie in \(0, 1\]"):
        drive_torque(100.0, 0.005, eta)


def test_convention_without_a_case_says_which_cases_it_has():
    with pytest.raises(InputError, match=r"convention 'thk' gives buckling factors only for"):
        buckling_load_euler(0.02, 1.0, "supported-supported", convention="thk")


@pytest.mark.parametrize("spelling, canon", [
    ("Fixed - Simple", "fixed-supported"), ("pinned-pinned", "supported-supported"),
    ("Fixed – Free", "fixed-free"), ("supported/fixed", "fixed-supported"),
    ("simply supported - fixed", "fixed-supported"), ("rigid_rigid", "fixed-fixed"),
])
def test_end_support_spellings(spelling, canon):
    from leadscrew.supports import end_supports
    assert end_supports(spelling) == canon
