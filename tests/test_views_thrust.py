"""01, thrust and buckling (leadscrew.views.thrust): the ThrustView's table, plot and export
are the engine's numbers for the sliders set."""

import numpy as np
import pytest

from leadscrew import thrust, views
from leadscrew.units import inch, lbf, lbf_in

from views_helpers import click_export, named_input, value_of


def test_thrust_slider_moves_table_and_plot_to_engine_values():
    v = views.ThrustView()
    v.controls["root_diameter"].slider.value = 1.0           # inches, as displayed
    v.controls["length"].value = 30 * inch
    v.controls["supports"].value = "fixed-fixed"
    d, L = 1.0 * inch, 30 * inch
    assert value_of(v, "theoretical buckling load") == pytest.approx(
        thrust.buckling_load_article(d, L, "fixed-fixed"))
    permissible = thrust.buckling_load_article(d, L, "fixed-fixed", safety_factor=2.0)
    assert v.row("peak thrust vs Pcr/S").limit == pytest.approx(permissible)
    # the plotted curve of each case is the engine's curve, in displayed units (lbf vs in)
    x, y = v.lines["fixed-free"].get_data()
    assert y == pytest.approx(thrust.buckling_load_article(d, x * inch, "fixed-free",
                                                           safety_factor=2.0) / lbf)
    px, py = v.lines["capacity"].get_data()
    assert px[0] == pytest.approx(30.0) and py[0] == pytest.approx(permissible / lbf)
    assert v.lines["fixed-fixed"].get_linewidth() > v.lines["fixed-free"].get_linewidth()
    assert v.row("drive torque at continuous").value == pytest.approx(
        thrust.drive_torque(100 * lbf, 0.2 * inch, 0.40))
    assert v.row("  … by the article").value == pytest.approx(
        thrust.drive_torque_article_text(100 * lbf, 0.2 * inch, 0.40))


def test_thrust_nut_limit_grows_with_the_nut_where_the_articles_rating_does_not():
    """01: the article's bronze rating is one number for every size; the pressure limit is
    the allowable pressure (5 MPa) on this nut's flank area, by hand: nominal = root + lead,
    mean = root + lead/2, depth lead/2, threads = nut length / lead (Shigley eq. 8-10)."""
    v = views.ThrustView()
    limits = []
    for d, L_nut in ((0.75, 1.0), (1.5, 1.0), (1.5, 2.0)):
        v.controls["root_diameter"].value = d * inch
        v.controls["nut_length"].value = L_nut * inch
        lead = 0.2 * inch
        mean = d * inch + lead / 2
        area = np.pi * mean * (lead / 2) * (L_nut * inch / lead)
        assert v.row("peak thrust vs bronze nut pressure limit").limit == pytest.approx(
            5e6 * area, rel=1e-12)
        assert v.row("continuous thrust vs bronze nut rating").limit == pytest.approx(
            1250 * lbf)
        limits.append(5e6 * area)
    assert limits[0] < limits[1] < limits[2]


def test_thrust_dependent_limit_nut_length_within_screw_length():
    v = views.ThrustView()
    v.controls["screw_length"].value = 30 * inch
    length = v.controls["length"]
    assert length.hi == pytest.approx(30 * inch)
    assert length.slider.max == pytest.approx(30.0)
    assert length.value <= 30 * inch * (1 + 1e-9)       # clamped from 40 in
    # a typed value beyond the screw length is refused with a message, last result kept
    rows = v.table_rows()
    length.text.value = 45.0
    assert v.error and "nut-to-bearing length" in v.error and "screw length" in v.error
    assert "⚠" in v.message.value
    assert v.table_rows() == rows


def test_thk_convention_without_a_factor_is_reported():
    v = views.ThrustView()
    v.controls["supports"].value = "supported-supported"
    v.controls["convention"].value = "thk"
    assert v.error and "thk" in v.error and "supports" in v.error


def test_formula_notes_are_whole_formulas():
    """01's Euler row read 'π³E·d⁴/64 with the steel modulus': no Fc, no L², not a load."""
    note = views.ThrustView().row("Euler buckling load").note
    assert note.startswith("Fc·π³E·d⁴/(64·L²)"), note


def test_thrust_view_exports_its_sliders(tmp_path):
    v = views.ThrustView()
    v.controls["root_diameter"].slider.value = 1.0
    v.controls["length"].value = 30 * inch
    v.controls["supports"].value = "fixed-fixed"
    v.controls["peak"].value = 400 * lbf
    path = click_export(v, tmp_path)
    assert path.name == "thrust.xlsx"
    assert named_input(path, "screw_root_diameter") == pytest.approx(1.0 * inch)
    assert named_input(path, "inst_buckling_length") == pytest.approx(30 * inch)
    assert named_input(path, "inst_buckling_supports") == "fixed-fixed"
    assert named_input(path, "axis_external_out_accelerate") == pytest.approx(400 * lbf)
    assert named_input(path, "axis_external_out_run") == pytest.approx(100 * lbf)
    assert named_input(path, "screw_nut_rating") == pytest.approx(thrust.acme_nut_rating("bronze"))
    assert named_input(path, "motor_peak_torque") == pytest.approx(30 * lbf_in)
    assert named_input(path, "screw_efficiency") == pytest.approx(0.40)
    # the sheet's buckling check is the view's: same supports, length, root and safety factor
    from leadscrew.export import read_inputs
    from leadscrew.sizing import size_axis
    (objs,) = read_inputs(path).values()
    rep = size_axis(*objs)
    assert rep.check("buckling").limit == pytest.approx(v.row("peak thrust vs Pcr/S").limit)

