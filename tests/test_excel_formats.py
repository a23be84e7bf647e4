"""Number formats of the workbook's printed cells (leadscrew.excel.formats): the decimals a
format shows are worked out here from the significant figures asked for."""

import math

import pytest

from leadscrew.excel.formats import (display_format, input_format, percent_format,
                                     shown_length, sig_format)


@pytest.mark.parametrize("value, decimals", [
    (1234.5, 0), (123.45, 1), (12.345, 2), (1.2345, 3), (0.12345, 4), (0.0012345, 6),
    (1e-9, 6), (98765.0, 0), (-12.345, 2)])
def test_four_significant_figures_need_3_minus_the_exponent_decimals(value, decimals):
    """4 figures of a number with leading digit at 10^e need 3 − e decimals (0 to 6)."""
    e = math.floor(math.log10(abs(value)))
    assert decimals == max(0, min(6, 3 - e))
    assert sig_format(value) == "#,##0" + ("." + "0" * decimals if decimals else "")


def test_formats_of_what_is_not_a_number():
    assert sig_format(0) == sig_format(math.nan) == sig_format("x") == "#,##0.00"
    assert display_format("yes") == display_format(math.inf) == "General"
    assert input_format(None) == input_format(math.nan) == "General"
    assert percent_format(None) == "0.0%"


def test_display_formats():
    assert display_format(3, "count") == "0"
    assert display_format(2.5e6) == display_format(2e-4) == "0.000E+00"   # too long written out
    assert display_format(1500.0) == "#,##0"                              # a whole number
    assert display_format(0.0) == "#,##0"
    assert display_format(12.34) == "#,##0.00"
    assert percent_format(0.123) == "0.0%" and percent_format(-3.5) == "#,##0%"


def test_a_shown_number_takes_as_many_characters_as_its_text():
    """'1,234' is 5 characters; a number in 0.000E+00 takes 10 ('1.235E+07' and a sign)."""
    assert shown_length(1234.5) == len("1,234")             # 4 figures: no decimals
    assert shown_length(123456.7) == len("123,457")
    assert shown_length(0.012345) == len("0.01235")
    assert shown_length(1.2345e7) == 10


@pytest.mark.parametrize("value, fmt", [
    (5, "#,##0"), (1126.0, "#,##0"), (2.5, "#,##0.####"), (0.0254, "#,##0.######"),
    (1e9, "General"), (1.5e7, "#,##0"), (1.5e7 + 0.5, "0.0###E+00"), (2e-4, "0.0###E+00"),
    (1125.9999999, "#,##0")])
def test_an_input_shows_what_was_typed_to_five_figures(value, fmt):
    """4 − e optional decimals (1 to 8) for a number whose leading digit is at 10^e: 2.5 has
    e = 0, 4 decimals; 0.0254 has e = −2, 6; none when it rounds to a whole number."""
    assert input_format(value) == fmt
