"""What a sizing returns (leadscrew.results): Check, Quantity and SizingReport.

The reports here are built by hand from checks whose margins are worked out in each test
((limit − value)/limit for a maximum, (value − limit)/limit for a minimum), so that the
governing check, the verdict and the tables are checked against numbers known beforehand; the
inch table against the definitions 1 lbf = 4.4482216152605 N (NIST SP 811) and 1 in = 25.4 mm.
"""

import dataclasses

import pandas as pd
import pytest

from leadscrew import InputError
from leadscrew.model import CHECK_DECLARATIONS
from leadscrew.results import Check, Quantity, SizingReport, declared_check

LBF = 4.4482216152605           # N, NIST SP 811
INCH = 0.0254                   # m


def report():
    """Three checks with margins known by hand: buckling 1000 N of 4000 N allowed
    (1 − 1000/4000 = 0.75), life 15000 h of 20000 h required ((15000 − 20000)/20000 = −0.25),
    torque 0.5 N·m of 2 N·m (0.75); and the holding torque, information without a limit."""
    checks = (declared_check("buckling", 1000.0, 4000.0, "force", "Euler"),
              declared_check("life", 15000.0, 20000.0, "hours"),
              Check("rms_torque", "motor RMS torque", 0.5, 2.0, "max", "torque"),
              declared_check("holding", 0.3, None, "torque"))
    quantities = {"peak_force": Quantity(1000.0, "force", "peak axial force"),
                  "lead": Quantity(0.005, "length", "lead"),
                  "self_locking": Quantity("no", "text", "self-locking")}
    return SizingReport("X", checks, quantities)


def test_a_checks_margin_is_the_unused_fraction_of_its_limit():
    """max: (limit − value)/limit; min: (value − limit)/limit; it passes at margin >= 0."""
    assert Check("k", "n", 90.0, 100.0, "max", "force").margin == pytest.approx(0.1)
    assert Check("k", "n", 120.0, 100.0, "min", "force").margin == pytest.approx(0.2)
    over = Check("k", "n", 110.0, 100.0, "max", "force")
    assert over.margin == pytest.approx(-0.1) and over.passed is False
    exact = Check("k", "n", 100.0, 100.0, "max", "force")
    assert exact.margin == 0.0 and exact.passed is True


def test_a_check_without_a_limit_has_no_margin_and_no_verdict():
    c = declared_check("holding", 0.3, None, "torque")
    assert c.margin is None and c.passed is None


def test_a_zero_limit_takes_the_margin_against_the_value():
    """A required backlash of 0: 0 against 0 passes with margin 0, 3 µm against 0 is −100 %."""
    assert Check("backlash", "b", 0.0, 0.0, "max", "small_length").margin == 0.0
    assert Check("backlash", "b", 3e-6, 0.0, "max", "small_length").margin == -1.0


def test_an_unknown_sense_is_refused_naming_it():
    with pytest.raises(InputError, match=r"^sense: got 'most', must be 'max' or 'min'$"):
        Check("k", "n", 1.0, 2.0, "most", "force").margin


def test_a_declared_check_takes_its_name_and_sense_from_the_declarations():
    for key, name, sense in CHECK_DECLARATIONS:
        c = declared_check(key, 1.0, 2.0, "ratio", "src")
        assert (c.key, c.name, c.sense, c.source) == (key, name, sense, "src")
    with pytest.raises(KeyError):
        declared_check("no_such_check", 1.0, 2.0, "ratio")
    # static safety is a minimum to reach: 3 against 2 is +50 %
    assert declared_check("static_safety", 3.0, 2.0, "ratio").margin == pytest.approx(0.5)


def test_checks_and_reports_are_frozen():
    c = declared_check("buckling", 1.0, 2.0, "force")
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.value = 3.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        report().name = "Y"


def test_a_quantity_unpacks_into_value_kind_and_text():
    value, kind, text = Quantity(0.005, "length", "lead")
    assert (value, kind, text) == (0.005, "length", "lead")
    assert Quantity(0.005, "length", "lead").value == 0.005


def test_the_governing_check_is_the_least_margin_and_one_failure_fails_the_report():
    """life −0.25 < buckling 0.75 = torque 0.75: life governs, the report fails; the check
    without a limit never governs."""
    r = report()
    assert r.governing.key == "life" and r.passed is False
    ok = SizingReport("Y", tuple(c for c in r.checks if c.key != "life"))
    # buckling and torque tie at 0.75: the first in the report's order governs
    assert ok.governing.key == "buckling" and ok.passed is True


def test_a_report_of_information_only_has_no_governing_check_and_passes():
    r = SizingReport("Z", (declared_check("holding", 0.3, None, "torque"),))
    assert r.governing is None and r.passed is True
    assert SizingReport("empty", ()).governing is None


def test_a_check_is_found_by_key_and_an_unknown_key_is_refused_with_the_list():
    r = report()
    assert r.check("life").value == 15000.0
    with pytest.raises(InputError, match=r"^key: got 'lifetime', must be one of buckling, "
                                         r"life, rms_torque, holding$"):
        r.check("lifetime")


def test_the_metric_table_shows_each_check_with_its_verdict():
    f = report().to_frame()
    assert list(f.index) == ["column buckling", "rating life", "motor RMS torque",
                             "brake torque to hold"]
    assert list(f["result"]) == ["pass", "FAIL", "pass", "info"]
    assert list(f["governing"]) == [False, True, False, False]
    assert f.loc["column buckling", "unit"] == "N" and f.loc["rating life", "unit"] == "h"
    assert f.loc["rating life", "margin"] == pytest.approx(-0.25)
    assert pd.isna(f.loc["brake torque to hold", "limit"])         # no limit: blank


def test_the_inch_table_converts_value_and_limit_but_not_the_margin():
    """1000 N = 1000/4.4482216152605 = 224.809 lbf; 0.5 N·m = 0.5/(4.4482 N × 0.0254 m) =
    4.4254 lbf·in; a margin is a ratio and stays 0.75."""
    f = report().to_frame("inch")
    assert f.loc["column buckling", "value"] == pytest.approx(1000 / LBF, rel=1e-12)
    assert f.loc["column buckling", "limit"] == pytest.approx(4000 / LBF, rel=1e-12)
    assert f.loc["column buckling", "unit"] == "lbf"
    assert f.loc["motor RMS torque", "value"] == pytest.approx(0.5 / (LBF * INCH), rel=1e-12)
    assert f.loc["motor RMS torque", "unit"] == "lbf·in"
    assert f.loc["motor RMS torque", "margin"] == pytest.approx(0.75)
    with pytest.raises(InputError, match="furlongs"):
        report().to_frame("furlongs")


def test_the_dict_for_json_has_every_quantity_every_check_and_the_governing_key():
    """SI by default (the lead stays 0.005 m); metric shows it as 5 mm; a text stays a text."""
    d = report().to_dict()
    assert d["lead"] == {"value": 0.005, "unit": "m", "description": "lead"}
    assert d["self_locking"]["value"] == "no"
    assert d["governing"] == "life"
    assert [c["key"] for c in d["checks"]] == ["buckling", "life", "rms_torque", "holding"]
    life = d["checks"][1]
    assert (life["value"], life["limit"], life["passed"]) == (15000.0, 20000.0, False)
    assert life["margin"] == pytest.approx(-0.25)
    assert d["checks"][3]["limit"] is None and d["checks"][3]["passed"] is None
    m = report().to_dict("metric")
    assert m["lead"]["value"] == pytest.approx(5.0) and m["lead"]["unit"] == "mm"
    assert SizingReport("Z", ()).to_dict()["governing"] is None


def test_the_html_table_colours_pass_fail_and_information():
    html = report()._repr_html_()
    assert "#c8f0c8" in html and "#f4c2c2" in html and "#eeeeee" in html
    assert "rating life" in html and "FAIL" in html
