"""02, critical speed (leadscrew.views.speed): the SpeedView's table, plot and export are the
engine's numbers for the sliders set."""

import numpy as np
import pytest

from leadscrew import speed, views
from leadscrew.units import inch, rpm

from views_helpers import click_export, named_input, value_of


def test_speed_view_matches_engine_and_plots_80_percent_and_dn():
    v = views.SpeedView()
    v.controls["span"].value = 60 * inch
    v.controls["velocity"].value = 6 * inch
    d, L = 0.75 * inch, 60 * inch
    crit = speed.critical_speed_article(d, L, "fixed-supported")
    dn = speed.dn_speed_limit(0.85 * inch, "rolled")
    assert value_of(v, "critical speed Nc") == pytest.approx(crit)
    assert value_of(v, "allowable speed") == pytest.approx(speed.SPEED_MARGIN * crit)
    row = v.row("screw speed needed")
    assert row.value == pytest.approx(speed.screw_speed(6 * inch, 0.2 * inch))
    assert row.limit == pytest.approx(speed.permissible_speed(crit, dn))
    x, y = v.lines["allowable"].get_data()
    assert y == pytest.approx(0.8 * speed.critical_speed_article(d, x * inch,
                                                                 "fixed-supported") / rpm)
    assert v.lines["dn"].get_ydata()[0] == pytest.approx(dn / rpm)
    xp, yp = v.lines["permissible"].get_data()
    assert np.all(yp <= y + 1e-9) and np.all(yp <= dn / rpm + 1e-9)
    v.controls["nut"].value = "none"
    assert not v.lines["dn"].get_visible()
    # the ball-centre diameter is bounded below by the root diameter
    v.controls["root_diameter"].value = 1.0 * inch
    assert v.controls["ball_diameter"].value >= 1.0 * inch * (1 - 1e-9)


def test_speed_view_exports_its_sliders(tmp_path):
    v = views.SpeedView(units="metric")
    v.controls["span"].value = 1.2
    v.controls["velocity"].value = 0.15
    v.controls["nut"].value = "precision"
    path = click_export(v, tmp_path)
    assert named_input(path, "inst_speed_span") == pytest.approx(1.2)
    assert named_input(path, "profile_speed") == pytest.approx(0.15)
    assert named_input(path, "screw_root_diameter") == pytest.approx(0.75 * inch)
    assert named_input(path, "screw_dn_limit") == pytest.approx(speed.DN_LIMITS["precision"])
    assert named_input(path, "screw_ball_center_diameter") == pytest.approx(0.85 * inch)
    # the move reaches the view's speed: the sheet's screw speed is the view's
    from leadscrew.export import read_inputs
    from leadscrew.sizing import size_axis
    (objs,) = read_inputs(path).values()
    rep = size_axis(*objs)
    assert rep.check("critical_speed").value == pytest.approx(v.row("screw speed needed").value)
    assert rep.check("critical_speed").limit == pytest.approx(value_of(v, "allowable speed"))

