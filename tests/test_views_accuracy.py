"""03, accuracy (leadscrew.views.accuracy): the AccuracyView's error budget and export are the
engine's."""

import pytest

from leadscrew import accuracy, views
from leadscrew.units import um

from views_helpers import click_export, named_input, value_of


def test_accuracy_view_plots_the_error_budget():
    v = views.AccuracyView(units="metric")
    std, grade = v.controls["grade"].value
    v.controls["travel"].value = 0.8
    b = accuracy.error_budget(0.8, grade, standard=std, delta_t=2.0, axial_force=100.0,
                              stiffness=200e6, backlash=10e-6, repeatability=5e-6)
    assert value_of(v, "accuracy, worst case") == pytest.approx(b.summary()[
        "accuracy (worst case)"])
    x, y = v.lines["accuracy"].get_data()
    assert x == pytest.approx(b.position / 1e-3) and y == pytest.approx(b.accuracy / um)


def test_accuracy_view_exports_its_sliders(tmp_path):
    v = views.AccuracyView(units="metric")
    v.controls["travel"].value = 0.6
    v.controls["need_accuracy"].value = 120 * um
    std, grade = v.controls["grade"].value
    path = click_export(v, tmp_path)
    assert named_input(path, "profile_stroke") == pytest.approx(0.6)
    assert named_input(path, "req_accuracy") == pytest.approx(120 * um)
    assert named_input(path, "screw_accuracy_grade") == grade
    assert named_input(path, "inst_bearing_stiffness") == pytest.approx(200e6)
    assert named_input(path, "screw_backlash") == pytest.approx(10 * um)

