"""The reader's-letter view (leadscrew.views.letter): how an axial force shifts the critical
speed. Moving its controls changes the table to numbers worked out here from first principles
for a pinned-pinned shaft of root diameter d over L (Timoshenko, Vibration Problems in
Engineering; Euler's column): I = π·d⁴/64, A = π·d²/4, ω₀ = (π/L)²·√(E·I/(ρ·A)),
P_cr = π²·E·I/L², and under an axial force P, ω = ω₀·√(1 − P/P_cr).
"""

import math

import pytest

from leadscrew import speed, views
from leadscrew.data import materials
from leadscrew.units import inch, lbf

from views_helpers import click_export, named_input


@pytest.fixture(scope="module")
def view():
    return views.ReadersLetterView()


def pinned(d, L, E, rho):
    I, A = math.pi * d**4 / 64, math.pi * d**2 / 4
    return (math.pi / L) ** 2 * math.sqrt(E * I / (rho * A)), math.pi**2 * E * I / L**2


def test_the_table_follows_the_controls_to_the_hand_derived_speeds(view):
    c = view.controls
    c["supports"].value = "supported-supported"
    c["root_diameter"].value = 0.75 * inch
    c["span"].value = 40 * inch
    c["axial_force"].value = 1000 * lbf
    m = materials()[c["material"].value]
    w0, pcr = pinned(0.75 * inch, 40 * inch, m["modulus"], m["density"])
    assert view.error is None
    assert view.row("buckling load Pcr (Euler, exact factors)").value == pytest.approx(pcr,
                                                                                      rel=1e-9)
    assert view.row("critical speed without axial force").value == pytest.approx(w0, rel=1e-9)
    w = w0 * math.sqrt(1 - 1000 * lbf / pcr)
    assert view.row("critical speed under P").value == pytest.approx(w, rel=1e-9)
    assert view.row("change of critical speed").value == pytest.approx(w / w0 - 1, rel=1e-9)
    # a tension raises the critical speed: ω₀·√(1 + P/P_cr)
    c["axial_force"].value = -1000 * lbf
    assert view.row("critical speed under P").value == pytest.approx(
        w0 * math.sqrt(1 + 1000 * lbf / pcr), rel=1e-9)


def test_doubling_the_span_quarters_both_the_speed_and_the_buckling_load(view):
    c = view.controls
    c["supports"].value = "supported-supported"
    c["axial_force"].value = 0.0
    c["span"].value = 30 * inch
    w1 = view.row("critical speed without axial force").value
    p1 = view.row("buckling load Pcr (Euler, exact factors)").value
    c["span"].value = 60 * inch
    assert view.row("critical speed without axial force").value == pytest.approx(w1 / 4,
                                                                                 rel=1e-9)
    assert view.row("buckling load Pcr (Euler, exact factors)").value == pytest.approx(
        p1 / 4, rel=1e-9)


def test_readers_letter_view_and_buckled_column_message():
    v = views.ReadersLetterView()
    r = v.result
    assert r["w"] == pytest.approx(speed.critical_speed_under_axial_load(r["w0"], 500 * lbf,
                                                                         r["pcr"]))
    v.controls["axial_force"].value = 1.5 * r["pcr"]
    assert v.error and "buckling load" in v.error
    assert v.result is r


def test_readers_letter_view_exports_its_sliders(tmp_path):
    v = views.ReadersLetterView()
    v.controls["axial_force"].value = 800 * lbf
    path = click_export(v, tmp_path)
    assert named_input(path, "axis_external_out_run") == pytest.approx(800 * lbf)
    assert named_input(path, "inst_speed_span") == pytest.approx(48 * inch)
    assert named_input(path, "screw_material") == v.controls["material"].value
