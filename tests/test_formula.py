import math

import numpy as np
import pytest

from leadscrew.formula import Expr, excel_number, formula, maximum, minimum, sqrt, where


@formula
def _sample(a, b, c):
    return (a - b) / (b - c) ** 2 - a ** (b ** c) + -a * c


def test_excel_number_keeps_full_precision_and_signed_exponent():
    assert excel_number(14.03e6) == "14030000"
    assert excel_number(1.5e-7) == "1.5E-07"
    assert excel_number(1e20) == "1E+20"
    assert float(excel_number(0.1 + 0.2)) == 0.1 + 0.2
    assert excel_number(math.pi) == "PI()"


def test_expression_brackets_follow_excel_precedence():
    text = _sample.excel(a="A", b="B", c="C")
    assert text == "=(A-B)/(B-C)^2-A^(B^C)+(-A)*C"


def test_kernel_evaluates_arrays_and_scalars():
    a = np.array([3.0, 4.0])
    out = _sample(a, 2.0, 1.0)
    expected = (a - 2.0) / 1.0 - a ** 2.0 + -a
    assert np.allclose(out, expected)
    assert isinstance(_sample(3.0, 2.0, 1.0), float)


def test_helpers_dispatch_on_expression():
    x = Expr("x")
    assert sqrt(x).text == "SQRT(x)"
    assert minimum(x, 2).text == "MIN(x,2)"
    assert maximum(1.5, x).text == "MAX(1.5,x)"
    assert where(x > 1, x, 0).text == "IF(x>1,x,0)"
    assert float(sqrt(4.0)) == 2.0


def test_excel_needs_every_parameter():
    with pytest.raises(TypeError, match="needs cells for"):
        _sample.excel(a="A")


def test_equality_writes_excel_comparisons_not_python_identity():
    x = Expr("x")
    assert where(x == 0, 1, x).text == "IF(x=0,1,x)"
    assert where(x != 0, x, 1).text == "IF(x<>0,x,1)"
    with pytest.raises(TypeError):
        bool(x == 0)                     # no silent IF(FALSE, ...) from a Python comparison


def test_non_finite_numbers_are_refused_not_written():
    for bad in (math.inf, -math.inf, math.nan):
        with pytest.raises(ValueError, match="cannot hold"):
            excel_number(bad)
    with pytest.raises(ValueError):
        (Expr("x") + math.inf).text


def test_expressions_compose_without_formula_text():
    inner = _sample.expr(a="A", b="B", c="C")
    assert isinstance(inner, Expr)
    assert ("=" + (2 * inner).text) == "=2*((A-B)/(B-C)^2-A^(B^C)+(-A)*C)"
    assert _sample.excel(a="A", b="B", c="C") == "=" + inner.text
    with pytest.raises(TypeError, match="no parameters"):
        _sample.excel(a="A", b="B", c="C", d="D")
