import numpy as np
import pytest
from hypothesis import given, strategies as st

from leadscrew import InputError
from leadscrew.speed import (
    allowable_speed, critical_speed_article, critical_speed_beam, critical_speed_constant,
    critical_speed_under_axial_load, dn_speed_limit, linear_speed, modulus_from_speed_constant,
    permissible_speed, screw_speed,
)
from leadscrew.supports import SUPPORT_CASES
from leadscrew.thrust import buckling_load_euler
from leadscrew.units import inch, lb_in3, mm, psi, rpm

G_IN = 386.09  # in/s^2: standard gravity 9.80665 m/s^2 (3rd CGPM, 1901) over 0.0254 m/in


def test_article_rpm_rule():
    # rpm = 60 v / lead: 5 in/s on a 0.5-in lead is 600 rpm
    assert screw_speed(5 * inch, 0.5 * inch) / rpm == pytest.approx(600.0)
    assert linear_speed(600 * rpm, 0.5 * inch) / inch == pytest.approx(5.0)


def test_speed_constant_from_modulus_and_density():
    # pinned-pinned beam (Blevins, Formulas for Natural Frequency and Mode Shape, 1979,
    # table 8-1, I/A = d^2/16): (60/2pi)(pi^2/4) sqrt(E g / w), w = 0.283 lb/in^3, by hand:
    # 4.69e6 at E = 29e6 psi, 4.77e6 at E = 30e6 psi
    for E, published in [(29e6, 4.69e6), (30e6, 4.77e6)]:
        K = critical_speed_constant(E * psi, 0.283 * lb_in3) / (rpm * inch)
        assert K == pytest.approx(published, rel=0.0015)  # published to 3 digits
    # and the article's 4.76e6 implies about 30e6 psi (reader's letter), within 0.5 %
    assert modulus_from_speed_constant(density=0.283 * lb_in3) / psi == pytest.approx(30e6, rel=0.005)


def test_white_paper_critical_speed_cross_check():
    # white paper "10 Steps to Achieve Optimal Ball Screw Selection", step 7: a 100-in screw
    # of 1-in root runs near 18 Hz fixed-fixed, near 8 Hz supported-supported
    ff = critical_speed_article(1 * inch, 100 * inch, "fixed-fixed") / (2 * np.pi)
    ss = critical_speed_article(1 * inch, 100 * inch, "supported-supported") / (2 * np.pi)
    assert ff == pytest.approx(18, abs=0.5)
    assert ss == pytest.approx(8, abs=0.5)


def test_machinerys_handbook_constants():
    # Machinery's Handbook: N = 4,760,000 d/l^2 supported; 10,616,740 fixed; 1,695,500 fixed-free
    for case, K in [("supported-supported", 4_760_000), ("fixed-fixed", 10_616_740),
                    ("fixed-free", 1_695_500)]:
        N = critical_speed_article(1 * inch, 50 * inch, case, convention="machinerys") / rpm
        assert N == pytest.approx(K * 1 / 50**2, rel=1e-5)


def test_thk_wtf2040_critical_speed_and_dn_limit():
    # THK General Catalog, Ball Screw, selection example "High-speed Transfer Equipment":
    # 2180 rpm (lambda1 = 3.927, fixed-supported, 1100 mm, 0.8 folded in)
    # and DN limit 70,000 / 20.75 = 3370 rpm
    N = allowable_speed(critical_speed_beam(17.5 * mm, 1100 * mm, "fixed-supported",
                                            modulus=206e9, density=7850, convention="thk"))
    assert N / rpm == pytest.approx(2180, rel=0.005)
    assert dn_speed_limit(20.75 * mm, 70_000) / rpm == pytest.approx(3370, rel=0.002)
    assert permissible_speed(N / 0.8, dn_speed_limit(20.75 * mm)) == pytest.approx(N)


def test_thk_lambda2_constant():
    # THK N1 = lambda2 d1 / lb^2 * 1e7 rpm with lambda2 = 15.1 (fixed-supported), 0.8 folded in
    N = 0.8 * critical_speed_beam(20 * mm, 1000 * mm, "fixed-supported", modulus=206e9,
                                  density=7850, convention="thk") / rpm
    assert N == pytest.approx(15.1 * 20 / 1000**2 * 1e7, rel=0.005)


def test_hiwin_speed_constant():
    # HIWIN nk = 2.71e8 fn dk / ls^2 (rpm, mm), fn = 1 fixed-fixed; E = 2.1e5 N/mm^2?
    # The constant is published to three digits; the beam formula with HIWIN's steel gives it.
    N = critical_speed_beam(20 * mm, 1000 * mm, "fixed-fixed", modulus=2.1e11, density=7850,
                            convention="hiwin") / rpm
    assert N == pytest.approx(2.71e8 * 20 / 1000**2, rel=0.02)


def test_pinned_axial_load_shift_is_exact_for_euler_span():
    w0 = critical_speed_beam(0.02, 1.5, "supported-supported")
    Pcr = buckling_load_euler(0.02, 1.5, "supported-supported")
    assert critical_speed_under_axial_load(w0, 0.36 * Pcr, Pcr) == pytest.approx(0.8 * w0)
    assert critical_speed_under_axial_load(w0, -0.44 * Pcr, Pcr) == pytest.approx(1.2 * w0)
    with pytest.raises(InputError, match=r"axial_force: got .* must be below the buckling load"):
        critical_speed_under_axial_load(w0, Pcr, Pcr)


@given(st.floats(2e-3, 0.1), st.floats(0.05, 5.0), st.sampled_from(SUPPORT_CASES),
       st.floats(1.1, 3.0))
def test_critical_speed_scales_with_d_over_L2(d, L, supports, k):
    base = critical_speed_article(d, L, supports)
    assert critical_speed_article(k * d, L, supports) == pytest.approx(k * base, rel=1e-9)
    assert critical_speed_article(d, k * L, supports) == pytest.approx(base / k**2, rel=1e-9)
    beam = critical_speed_beam(d, L, supports)
    assert np.isfinite(beam) and beam > 0


@given(st.floats(1e-3, 0.1), st.floats(1e4, 3e5))
def test_dn_limit_falls_with_diameter(D, DN):
    assert dn_speed_limit(2 * D, DN) == pytest.approx(dn_speed_limit(D, DN) / 2)


def test_article_convention_is_the_default():
    a = critical_speed_article(0.02, 1.0, "fixed-fixed")
    b = critical_speed_article(0.02, 1.0, "fixed-fixed", convention="article")
    assert a == b
    assert critical_speed_article(0.02, 1.0, "fixed-fixed", convention="roton") == pytest.approx(
        a * 2.24 / 2.23)


@pytest.mark.parametrize("call, message", [
    (lambda: screw_speed(1.0, 0.0), r"lead: got 0.0 m, must be a finite number > 0"),
    (lambda: dn_speed_limit(0.02, "turbo"), r"dn_limit: got 'turbo', must be one of 'rolled'"),
    (lambda: allowable_speed(100.0, 1.5), r"margin: got 1.5, must lie in \(0, 1\]"),
    (lambda: critical_speed_beam(0.02, 1.0, density=-1), r"density: got -1.0 kg/m³"),
])
def test_bad_speed_input_is_named(call, message):
    with pytest.raises(InputError, match=message):
        call()
