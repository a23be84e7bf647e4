"""05, resolution (leadscrew.views.resolution): the ResolutionView's table and export are the
engine's lead trade-off."""

import pytest

from leadscrew import resolution, views
from leadscrew.units import INCH, inch, lbf, lbf_in, rpm

from views_helpers import click_export, named_input, value_of


def test_resolution_view_matches_lead_tradeoff():
    v = views.ResolutionView()
    v.controls["lead"].value = 0.5 * inch
    t = resolution.lead_tradeoff(0.5 * inch, 1500 * rpm, 5 * lbf_in, 0.40, 200, 8)
    assert value_of(v, "resolution per count") == pytest.approx(t.resolution[0])
    assert value_of(v, "top linear speed") == pytest.approx(t.max_speed[0])
    assert value_of(v, "thrust at motor torque") == pytest.approx(t.max_force[0])
    assert INCH.to_display(value_of(v, "travel per degree"), "linear_per_angle") == \
        pytest.approx(0.5 / 360)
    px, py = v.lines["force_point"].get_data()
    assert px[0] == pytest.approx(0.5) and py[0] == pytest.approx(t.max_force[0] / lbf)


def test_resolution_view_exports_its_sliders(tmp_path):
    v = views.ResolutionView()
    v.controls["lead"].value = 0.5 * inch
    v.controls["microsteps"].value = 16
    path = click_export(v, tmp_path)
    assert named_input(path, "screw_lead") == pytest.approx(0.5 * inch)
    assert named_input(path, "motor_microsteps") == 16
    assert named_input(path, "motor_counts_per_rev") == 200
    assert named_input(path, "req_resolution") == pytest.approx(0.0005 * inch)
    assert named_input(path, "profile_speed") == pytest.approx(2 * inch)
    assert named_input(path, "motor_max_speed") == pytest.approx(1500 * rpm)

