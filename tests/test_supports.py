"""End supports and the end-fixity conventions (leadscrew.supports).

The 'euler' factors are recomputed here from beam theory (the roots of the buckling and the
vibration characteristic equations, found by bisection), the catalogue sets from the numbers
each catalogue prints, so a mistyped row of data/end_fixity.csv fails.
"""

import math

import pytest

from leadscrew import InputError, UnknownNameError
from leadscrew.supports import (DEFAULT_CONVENTION, SUPPORT_CASES, convention_table,
                                convention_used, conventions, end_fixity_factor, end_supports)


def root(f, lo, hi):
    """The root of ``f`` in [lo, hi] (a sign change there), by bisection to 1e-13."""
    flo = f(lo)
    while hi - lo > 1e-13:
        mid = (lo + hi) / 2
        if (f(mid) > 0) == (flo > 0):
            lo, flo = mid, f(mid)
        else:
            hi = mid
    return (lo + hi) / 2


def test_the_euler_buckling_factors_are_one_over_k_squared():
    """Timoshenko & Gere sec. 2.5: effective-length factor K = 2 (fixed-free), 1 (pinned), 0.5
    (fixed-fixed); fixed-pinned: kL is the first root of tan kL = kL above π, factor (kL/π)²."""
    kL = root(lambda x: math.tan(x) - x, math.pi + 0.1, 1.5 * math.pi - 1e-9)
    assert kL == pytest.approx(4.493409, abs=1e-6)
    expected = {"fixed-free": 1 / 2 ** 2, "supported-supported": 1.0,
                "fixed-supported": (kL / math.pi) ** 2, "fixed-fixed": 1 / 0.5 ** 2}
    for case, factor in expected.items():
        assert end_fixity_factor(case, "buckling", "euler") == pytest.approx(factor, abs=1e-6)


def test_the_euler_speed_factors_are_the_beam_eigenvalues_squared():
    """Blevins table 8-1, first bending mode: cos λ·cosh λ = −1 (clamped-free), tan λ = tanh λ
    (clamped-pinned), cos λ·cosh λ = 1 (clamped-clamped); the factor is (λ/π)²."""
    lam = {
        "fixed-free": root(lambda x: math.cos(x) * math.cosh(x) + 1, 1.0, 3.0),
        "supported-supported": math.pi,
        "fixed-supported": root(lambda x: math.tan(x) - math.tanh(x), math.pi + 0.1,
                                1.5 * math.pi - 1e-9),
        "fixed-fixed": root(lambda x: math.cos(x) * math.cosh(x) - 1, 4.0, 5.0),
    }
    assert lam["fixed-free"] == pytest.approx(1.875104, abs=1e-6)
    assert lam["fixed-fixed"] == pytest.approx(4.730041, abs=1e-6)
    for case, value in lam.items():
        assert end_fixity_factor(case, "critical_speed", "euler") == pytest.approx(
            (value / math.pi) ** 2, abs=1e-6)


def test_the_catalogue_sets_are_the_numbers_each_catalogue_prints():
    """HIWIN prints fn relative to fixed-fixed (0.147, 0.446, 0.692, 1.0): the factors are over
    the supported 0.446; THK prints λ1 = 1.875, 3.142, 3.927, 4.73: (λ1/π)²; Machinery's
    Handbook prints the constants 1,695,500, 4,760,000 and 10,616,740; the article rounds."""
    hiwin = {"fixed-free": 0.147, "supported-supported": 0.446, "fixed-supported": 0.692,
             "fixed-fixed": 1.0}
    thk = {"fixed-free": 1.875, "supported-supported": 3.142, "fixed-supported": 3.927,
           "fixed-fixed": 4.73}
    for case in SUPPORT_CASES:
        assert end_fixity_factor(case, "critical_speed", "hiwin") == pytest.approx(
            hiwin[case] / 0.446, abs=1e-6)
        # the table's THK factors sit up to 8 ppm below (λ1/π)² (rounding in the table)
        assert end_fixity_factor(case, "critical_speed", "thk") == pytest.approx(
            (thk[case] / math.pi) ** 2, rel=1e-5)
    assert end_fixity_factor("fixed-free", "critical_speed", "machinerys") == pytest.approx(
        1_695_500 / 4_760_000, abs=1e-6)
    assert end_fixity_factor("fixed-fixed", "critical_speed", "machinerys") == pytest.approx(
        10_616_740 / 4_760_000, abs=1e-6)
    # Machine Design (2009): Fc 0.25/1/2/4 for buckling, 0.36/1/1.47/2.23 for speed
    assert [end_fixity_factor(c, "buckling") for c in SUPPORT_CASES] == [0.25, 1.0, 2.0, 4.0]
    assert [end_fixity_factor(c, "critical_speed") for c in SUPPORT_CASES] == [
        0.36, 1.0, 1.47, 2.23]


def test_every_convention_puts_the_cases_in_the_order_of_stiffness():
    """More fixity, higher factor, in every set; the pinned span is 1 where it is given."""
    for kind in ("buckling", "critical_speed"):
        for convention, factors in convention_table(kind).items():
            ordered = [factors[c] for c in SUPPORT_CASES if c in factors]
            assert ordered == sorted(ordered), (kind, convention)
            if "supported-supported" in factors and convention != "thk":
                assert factors["supported-supported"] == 1.0


def test_spellings_of_the_end_supports():
    assert end_supports("pinned-pinned") == "supported-supported"
    assert end_supports("Fixed – Free") == "fixed-free"
    assert end_supports("supported/fixed") == "fixed-supported"     # either order
    assert end_supports("simply supported - built in") == "fixed-supported"
    assert end_supports("  CLAMPED_clamped ") == "fixed-fixed"
    for bad in ("free-free", "fixed", "fixed-fixed-fixed", "", 3, None):
        with pytest.raises(UnknownNameError) as e:
            end_supports(bad)
        assert e.value.parameter == "supports" and e.value.choices == SUPPORT_CASES


def test_the_conventions_and_which_give_which_factors():
    assert DEFAULT_CONVENTION == "article"
    assert {"article", "euler", "thk", "hiwin", "roton", "machinerys",
            "steinmeyer"} == set(conventions())
    assert "machinerys" not in conventions("buckling")       # speed constants only
    assert "steinmeyer" not in conventions("critical_speed")  # buckling only
    with pytest.raises(UnknownNameError, match="^kind: got 'torsion'"):
        conventions("torsion")


def test_a_factor_the_convention_does_not_publish_is_refused_naming_what_it_has():
    with pytest.raises(InputError) as e:
        end_fixity_factor("supported-supported", "buckling", "thk")
    assert e.value.parameter == "supports" and e.value.value == "supported-supported"
    assert "'fixed-free', 'fixed-supported', 'fixed-fixed'" in str(e.value)
    with pytest.raises(UnknownNameError, match="^convention: got 'machinerys'"):
        end_fixity_factor("fixed-fixed", "buckling", "machinerys")
    with pytest.raises(UnknownNameError, match="^convention: got 'nsk'"):
        end_fixity_factor("fixed-fixed", "buckling", "nsk")


def test_the_euler_form_gives_the_articles_rounded_factors_up_for_exact_theory():
    assert convention_used("article", "article") == "article"
    assert convention_used("euler", "article") == "euler"
    assert convention_used("euler", "hiwin") == "hiwin"
    assert convention_used("article", "thk") == "thk"
