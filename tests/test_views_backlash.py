"""04, backlash and preload (leadscrew.views.backlash): the BacklashView reproduces the article's
example and exports its sliders; the PreloadView gives the hand derivation."""

import math

import numpy as np
import pytest

from leadscrew import backlash, views
from leadscrew.units import inch

from views_helpers import click_export, named_input, value_of


def test_backlash_view_reproduces_the_article_example():
    v = views.BacklashView()
    assert value_of(v, "where the load really is") == pytest.approx(5.010 * inch)
    assert value_of(v, "lost motion") == pytest.approx(0.010 * inch)
    v.controls["held"].value = "negative"
    assert value_of(v, "lost motion") == pytest.approx(0.0, abs=1e-12)
    _, err = v.lines["error"].get_data()
    assert np.allclose(err, 0.0)
    v.controls["held"].value = "none"
    _, y = v.lines["load"].get_data()
    path = views.reversing_path(10 * inch, 5 * inch)
    assert y == pytest.approx(backlash.load_positions(path, 0.010 * inch) / inch)
    v.controls["first"].value = 4 * inch        # the return target follows below it
    assert v.controls["second"].value <= 4 * inch * (1 + 1e-9)


def test_backlash_plot_runs_along_the_distance_travelled():
    """04's plot ran against 'sample along the move' (0 to 298, a number of the program's
    own); it runs against the distance the nut has travelled: 10 in out, 5 in back."""
    v = views.BacklashView(units="inch")
    x, _ = v.lines["commanded"].get_data()
    assert x[0] == 0 and x[-1] == pytest.approx(15.0)
    assert v.ax_err.get_xlabel() == "distance the nut has travelled [in]"
    assert v.lines["point"].get_data()[0][0] == pytest.approx(15.0)


def test_backlash_view_exports_its_sliders(tmp_path):
    v = views.BacklashView()
    v.controls["held"].value = "negative"
    v.controls["tolerance"].value = 0.002 * inch
    path = click_export(v, tmp_path)
    assert named_input(path, "axis_orientation") == "vertical-up"
    assert named_input(path, "req_backlash") == pytest.approx(0.002 * inch)
    assert named_input(path, "screw_backlash") == pytest.approx(0.010 * inch)
    assert named_input(path, "profile_stroke") == pytest.approx(10 * inch)


def test_preload_view_gives_the_hand_derivation():
    """Preload holds (F <= 2^1.5 F_pr): no free play, drag Kp·F_pr·l/(2π) with Kp = 1/0.9 - 0.8,
    shaft π d² E/(4 ℓ1), springs in series, reversal 2F/k; every number by hand here."""
    from leadscrew.data import material
    v = views.PreloadView(units="metric")
    E = material("steel")["modulus"]
    F, pre, lead, d, l1 = 1000.0, 500.0, 0.010, 16.9e-3, 0.5
    kn, kb = 400e6, 1000e6
    drag = (1 / 0.9 - 0.8) * pre * lead / (2 * math.pi)
    ks = math.pi * d**2 * E / (4 * l1)
    k = 1 / (1 / ks + 1 / kn + 1 / kb)
    assert value_of(v, "preload drag torque") == pytest.approx(drag, rel=1e-12)
    assert v.row("peak force vs load that unloads").limit == pytest.approx(2**1.5 * pre)
    assert value_of(v, "shaft stiffness") == pytest.approx(ks, rel=1e-12)
    assert value_of(v, "axis stiffness") == pytest.approx(k, rel=1e-12)
    assert value_of(v, "free play") == 0.0
    assert value_of(v, "lost motion on reversal") == pytest.approx(2 * F / k, rel=1e-12)
    (x,), (y,) = v.lines["point"].get_data()
    assert x == pytest.approx(500.0) and y == pytest.approx(2 * F / k / 1e-6)
    # a force beyond 2^1.5 F_pr unloads the preload: the backlash is back
    v.controls["force"].value = 1500.0
    assert value_of(v, "free play") == pytest.approx(20e-6)
    assert not v.row("peak force vs load that unloads").ok
    # no preload: no drag, no preload check, the backlash in every reversal
    v.controls["preload"].value = 0.0
    assert value_of(v, "preload drag torque") == 0.0 and value_of(v, "free play") == \
        pytest.approx(20e-6)
    with pytest.raises(KeyError):
        v.row("peak force vs load that unloads")


def test_preload_view_toggle_is_display_only():
    v = views.PreloadView(units="metric")
    before = [(r.quantity, r.value, r.limit) for r in v.table_rows()]
    for _ in range(3):
        v.unit_toggle.value = "inch"
        v.unit_toggle.value = "metric"
    assert [(r.quantity, r.value, r.limit) for r in v.table_rows()] == before

