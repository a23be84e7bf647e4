"""The notebook views, driven without a browser: set a control, check table and plot data.

Every number a view shows must be the engine's number; these tests recompute it with the engine
and compare.
"""

import math

import numpy as np
import pytest

from leadscrew import accuracy, backlash, resolution, speed, thrust, views
from leadscrew.units import INCH, METRIC, inch, lbf, lbf_in, rpm, um

ALL = list(views.VIEWS.values())


def value_of(view, quantity):
    return view.row(quantity).value


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_every_view_builds_with_a_table_and_a_png(cls):
    v = cls()
    assert v.error is None
    assert v.table_rows() and "<table" in v.table.value
    assert v.image.value[:8] == b"\x89PNG\r\n\x1a\n"
    assert v.report().splitlines()[0].startswith("quantity")


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_unit_toggle_changes_labels_not_results(cls):
    v = cls(units="inch")
    before = [(r.quantity, r.value, r.limit) for r in v.table_rows()]
    inch_png = v.image.value
    v.unit_toggle.value = "metric"
    assert v.units is METRIC
    after = [(r.quantity, r.value, r.limit) for r in v.table_rows()]
    for (q1, a, la), (q2, b, lb) in zip(before, after):
        assert q1 == q2
        assert a == pytest.approx(b, rel=2e-5), q1
        if la is not None:
            assert la == pytest.approx(lb, rel=2e-5), q1
    if cls is not views.ReadersLetterView:       # that plot is in rpm in both systems
        assert v.image.value != inch_png
    labels = " ".join(shown_text(c.unit_label.value, "metric") for c in v.controls.values()
                      if isinstance(c, views.NumberControl))
    assert " in" not in f" {labels} " or cls is views.ReadersLetterView
    assert "ls-show-metric" in v.widget._dom_classes
    assert "ls-show-inch" not in v.widget._dom_classes


def shown_text(label_html, system):
    """The text of a control's label the page shows in unit ``system``: the span of that
    system (the page's CSS hides the other's), or the label where it has no spans; inner tags
    dropped, entities read, as the browser's innerText gives it."""
    import html
    import re
    parts = re.split(r"<span class='ls-u-(\w+)'>", label_html)
    spans = {name: body[:-len("</span>")] for name, body in zip(parts[1::2], parts[2::2])}
    return html.unescape(re.sub(r"<[^>]+>", "", spans[system] if spans else label_html))


def test_a_long_label_wraps_between_words_never_before_or_inside_its_unit():
    """03 at 1366 px: 'axial force while positioning [N]' put '[N]' on a line of its own and
    'axial stiffness of the axis [N/µm]' broke after the '/'; the last word and the unit now
    stay together in a span that does not wrap, in a block of close lines."""
    v = views.AccuracyView(units="metric")
    for name, tail in (("axial_force", "positioning [N]"), ("stiffness", "axis [N/µm]")):
        label = v.controls[name].name_label.value
        assert f"<span style='white-space:nowrap'>{tail}</span>" in label, label
    assert shown_text(v.controls["stiffness"].name_label.value, "inch") == \
        "axial stiffness of the axis [lbf/in]"
    # a drop-down's long label wraps with the same close lines (05: 'motor steps or encoder
    # counts per rev' stood on two 28-px lines)
    counts = views.ResolutionView().controls["counts"].name_label.value
    assert counts == "<span style='display:inline-block;line-height:16px'>motor steps or " \
        "encoder counts per rev</span>"


def test_labels_hold_each_systems_unit_and_a_toggle_sends_no_label():
    v = views.ThrustView(units="inch")
    d = v.controls["root_diameter"]
    name, unit = d.name_label.value, d.unit_label.value
    assert shown_text(name, "inch") == "root diameter d [in]"
    assert shown_text(name, "metric") == "root diameter d [mm]"
    assert (shown_text(unit, "inch"), shown_text(unit, "metric")) == ("in", "mm")
    assert d.slider._dom_classes == ("ls-u-inch",)
    v.unit_toggle.value = "metric"
    assert (d.name_label.value, d.unit_label.value) == (name, unit)   # unchanged: no message
    assert d.slider._dom_classes == ("ls-u-metric",)
    assert "ls-u-metric" in views.tables.TABLE_CSS and ".ls-show-inch .ls-u-metric" in \
        views.tables.TABLE_CSS
    assert v.controls["efficiency"].unit_label.value == "%"          # the same in both
    # each system has its own text box, hidden by the same CSS: a toggle there and back changes
    # no box (no message), and the box shown is the one of the system on
    assert d.text is d._texts["metric"] and d.text.value == pytest.approx(19.05)
    assert d._texts["metric"]._dom_classes == ("ls-u-metric",)
    v.unit_toggle.value = "inch"
    changed = []
    for c in v.controls.values():
        for box in getattr(c, "_texts", {}).values():
            box.observe(changed.append, names="value")
    for _ in range(3):
        v.unit_toggle.value = "metric"
        v.unit_toggle.value = "inch"
    assert changed == [] and d.text.value == 0.75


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


def test_engine_refusal_shows_message_and_keeps_last_result():
    v = views.ThrustView()
    good = v.table_rows()
    png = v.image.value
    v.controls["root_diameter"].text.value = -1.0
    assert v.error.startswith("root diameter d: got -1.0 in")
    assert v.table_rows() == good and v.image.value == png
    v.controls["root_diameter"].text.value = 0.75
    assert v.error is None and v.message.value == ""


def test_thk_convention_without_a_factor_is_reported():
    v = views.ThrustView()
    v.controls["supports"].value = "supported-supported"
    v.controls["convention"].value = "thk"
    assert v.error and "thk" in v.error and "supports" in v.error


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


def test_schematic_follows_the_chosen_supports():
    v = views.SpeedView()
    png = v.schematic_image.value
    v.controls["supports"].value = "fixed-free"
    assert v.schematic_image.value != png
    assert v._sax.get_title() == "fixed – free"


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


def test_views_package_imports_no_pyplot():
    from pathlib import Path
    files = sorted(Path(views.__file__).parent.glob("*.py"))
    assert len(files) > 10                       # the package, every module of it
    for path in files:
        src = path.read_text(encoding="utf-8")
        assert "import matplotlib.pyplot" not in src and "from matplotlib import pyplot" \
            not in src, path.name


def test_views_modules_import_no_private_name_of_another():
    """No module of the package imports another module's private (_x) names: what they
    share is public."""
    import re
    from pathlib import Path
    for path in Path(views.__file__).parent.glob("*.py"):
        src = path.read_text(encoding="utf-8")
        for m in re.finditer(r"^from \S+ import \(?([^)]*?)\)?$", src, flags=re.M | re.S):
            names = [n.strip().split(" as ")[0] for n in m.group(1).split(",")]
            assert not [n for n in names if n.startswith("_")], (path.name, m.group(0))


# --- the export button ------------------------------------------------------------------------

def named_input(path, name):
    """The SI value (or text) of the workbook input called ``name``: its defined name points at
    the SI cell (display value x the size of its unit, as the sheet's formula computes) or, for
    a text input, at the text cell."""
    from openpyxl import load_workbook
    from leadscrew.excel import INPUTS, input_name
    from leadscrew.units import unit_system
    wb = load_workbook(path)
    (sheet, ref), = wb.defined_names[name].destinations
    ws = wb[sheet]
    cell = ws[ref.replace("$", "")]
    (usheet, uref), = wb.defined_names["units"].destinations
    units = unit_system(wb[usheet][uref.replace("$", "")].value)
    kind = {input_name(g, f): k for g, f, k, *_ in INPUTS}[name]
    if kind is None:
        return cell.value
    assert f"C{cell.row}*INDEX(unit_sizes" in str(cell.value)       # SI = display x unit
    shown = ws.cell(cell.row, 3).value
    return shown if kind in ("dn", "count", "ratio") else units.from_display(shown, kind)


def click_export(view, folder):
    view.exporter.folder.value = str(folder)
    view.exporter.button.click()
    assert view.exporter.error is None, view.exporter.error
    assert view.exporter.path.exists()
    assert "wrote" in view.exporter.status.value
    return view.exporter.path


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


def test_export_button_refuses_an_existing_file_and_a_bad_input(tmp_path):
    v = views.ThrustView()
    path = click_export(v, tmp_path)
    stamp = path.stat().st_mtime_ns, path.read_bytes()
    v.exporter.button.click()
    assert "already exists" in v.exporter.error and "overwrite" in v.exporter.error
    assert "⚠" in v.exporter.status.value
    assert (path.stat().st_mtime_ns, path.read_bytes()) == stamp
    v.controls["root_diameter"].text.value = -1.0          # refused by the engine
    v.exporter.overwrite.value = True
    v.exporter.button.click()
    assert v.exporter.error.startswith("root diameter d: got -1.0 in")
    assert path.read_bytes() == stamp[1]
    v.controls["root_diameter"].text.value = 1.25
    v.exporter.button.click()
    assert v.exporter.error is None
    assert named_input(path, "screw_root_diameter") == pytest.approx(1.25 * inch)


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


def test_backlash_view_exports_its_sliders(tmp_path):
    v = views.BacklashView()
    v.controls["held"].value = "negative"
    v.controls["tolerance"].value = 0.002 * inch
    path = click_export(v, tmp_path)
    assert named_input(path, "axis_orientation") == "vertical-up"
    assert named_input(path, "req_backlash") == pytest.approx(0.002 * inch)
    assert named_input(path, "screw_backlash") == pytest.approx(0.010 * inch)
    assert named_input(path, "profile_stroke") == pytest.approx(10 * inch)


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


def test_readers_letter_view_exports_its_sliders(tmp_path):
    v = views.ReadersLetterView()
    v.controls["axial_force"].value = 800 * lbf
    path = click_export(v, tmp_path)
    assert named_input(path, "axis_external_out_run") == pytest.approx(800 * lbf)
    assert named_input(path, "inst_speed_span") == pytest.approx(48 * inch)
    assert named_input(path, "screw_material") == v.controls["material"].value


# --- 07 sizing: from the requirements to a purchase -------------------------------------------

def example(name):
    from leadscrew.cases import example_cases
    return next(p for p in example_cases() if p.name == name)


def test_sizing_view_candidates_and_report_are_the_engines():
    from dataclasses import replace
    from leadscrew.cases import load_case
    from leadscrew.selection import screen
    from leadscrew.sizing import size_axis
    v = views.SizingView(case=example("thk_transfer.toml"))
    assert v.error is None and v.units.name == "metric"
    ax = load_case(example("thk_transfer.toml")).axis()
    assert v.controls["mass"].value == pytest.approx(ax.axis.mass)
    assert v.controls["ramp_by"].value == "ramp_time"
    # change a control: the screen and the report follow, equal to the engine's
    v.controls["mass"].value = 200.0
    edited = replace(ax, axis=replace(ax.axis, mass=200.0))
    want = screen(edited)
    got = v.result["selection"]
    assert got.count == want.count and got.passed_count == v.result["selection"].passed_count
    assert np.array_equal(np.nan_to_num(got.margins, nan=9), np.nan_to_num(want.margins, nan=9))
    assert f"{want.count} candidates screened, {want.passed_count} pass" in \
        v.candidates_table.value
    frame = want.to_frame("metric")
    assert list(v.candidates_frame()["designation"]) == list(frame["designation"])
    assert len(v.candidate.input.options) == views.SizingView.TOP
    i = int(want.order()[0])
    assert v.result["chosen"] == i
    screw, inst = want.candidate(i)
    rep = size_axis(edited.axis, edited.profile, screw, inst, edited.motor, edited.requirements)
    shown = {r.quantity: r for r in v.table_rows() if r.role == "result"}
    for c in rep.checks:
        assert shown[c.name].value == pytest.approx(c.value)
        if c.limit is not None:
            assert shown[c.name].margin == pytest.approx(c.margin)
    gov = rep.governing
    assert "class='result governing'" in v.table.value
    assert f"<td>{gov.name}</td>" in v.table.value.split("governing'>")[1][:200]
    assert "out accelerate" in v.phase_table.value
    # choose another candidate: its own report, the file name follows
    third = v.candidate.input.options[2][1]
    v.candidate.value = third
    s3, i3 = want.candidate(third)
    assert v.result["report"].name == s3.designation
    assert v.row("screw").value == s3.designation
    assert views.slug(s3.designation) in v.exporter.filename.value
    # ... and stays chosen while another input moves
    v.controls["dwell"].value = 3.0
    assert v.result["report"].name == s3.designation


def test_sizing_view_machine_case_picks_an_axis():
    v = views.SizingView(case=example("machine_xyz.toml"))
    assert v.axis_choice.widget.layout.display == ""
    v.axis_choice.value = "Z"
    assert v.controls["mass"].value == pytest.approx(10.0)
    assert v.result["axis_case"].axis.orientation == "vertical-up"
    assert v.exporter.filename.value.startswith("machine_xyz-z-")
    v.case_choice.value = str(example("teaching.toml"))
    assert v.units.name == "inch" and v.axis_choice.widget.layout.display == "none"
    assert all(s.kind in ("acme", "trapezoidal") for s in v.result["selection"].screws)


def test_sizing_view_bad_input_shows_a_message():
    v = views.SizingView(case=example("thk_transfer.toml"))
    before = v.table.value
    v.controls["ramp_time"].value = 2.0          # 1 m/s x 2 s is more than the 1 m stroke
    assert v.error.startswith("ramp time: got 2 s, is too long")
    assert "⚠" in v.message.value and v.table.value == before
    v.exporter.button.click()
    assert v.exporter.error.startswith("ramp_time")
    v.controls["ramp_by"].value = "acceleration"
    assert v.error is None and v.controls["ramp_time"].text.disabled


def test_sizing_view_exports_the_chosen_candidate(tmp_path):
    from openpyxl import load_workbook
    v = views.SizingView(case=example("thk_transfer.toml"))
    v.controls["mass"].value = 120.0
    v.candidate.value = v.candidate.input.options[2][1]
    path = click_export(v, tmp_path)
    assert path.parent == tmp_path and path.name == v.exporter.filename.value
    wb = load_workbook(path)
    assert "Candidates" in wb.sheetnames
    assert named_input(path, "axis_mass") == pytest.approx(120.0)
    assert named_input(path, "screw_designation") == v.result["report"].name
    cand = wb["Candidates"]
    assert [c.value for c in cand[4]][:2] == ["rank", "designation"]
    assert sum(1 for row in cand.iter_rows(min_row=5) if row[1].value) == \
        v.result["selection"].screw_count          # each screw once, on its best mounting
    # a second click without 'overwrite' says so and leaves the file as it was
    stamp = path.read_bytes()
    v.controls["mass"].value = 150.0
    v.exporter.button.click()
    assert "already exists" in v.exporter.error and "overwrite" in v.exporter.status.value
    assert path.read_bytes() == stamp
    v.exporter.overwrite.value = True
    v.exporter.button.click()
    assert v.exporter.error is None
    assert named_input(path, "axis_mass") == pytest.approx(150.0)


def test_sizing_view_exports_a_machine(tmp_path):
    from leadscrew.export import read_inputs
    v = views.SizingView(case=example("machine_xyz.toml"))
    v.axis_choice.value = "Y"
    v.controls["stroke"].value = 0.4
    path = click_export(v, tmp_path)
    axes = read_inputs(path)
    assert set(axes) == {"X", "Y", "Z"}
    assert axes["Y"][1].stroke == pytest.approx(0.4)
    assert axes["Y"][2].designation == v.result["report"].name
    assert axes["X"][1].stroke == pytest.approx(0.8)              # as in the case file


def test_sizing_view_phase_table_is_the_duty_cycle():
    v = views.SizingView(case=example("thk_transfer.toml"))
    frame = v.result["report"].phase_table.to_frame()
    shown = v.phase_table.value
    for col in ("mean screw speed [rpm]", "axial force [N]", "time [s]"):   # metric display
        for x in frame[col]:
            assert f"<td class='num'>{views.fmt(x)}</td>" in shown, (col, x)
    assert "<td class='num'>1,500</td>" in shown        # 1 m/s on the 40 mm lead
    assert "motor torque [N·m]" in shown


def test_sizing_view_screens_again_only_when_an_input_changes():
    """A unit toggle shows the same screen in other units (the inputs in SI are the same);
    a changed input, and a candidate picked, screen again."""
    v = views.SizingView(case=example("thk_transfer.toml"))
    r = v.result
    v.unit_toggle.value = "inch"
    assert v.result is r and "lbf" in v.table.value
    v.unit_toggle.value = "metric"
    assert v.result is r
    v.controls["mass"].value = 120.0
    assert v.result is not r and v.result["axis_case"].axis.mass == pytest.approx(120.0)
    r = v.result
    v.candidate.value = int(r["order"][1])            # a pick: the screen is kept for it
    assert v.result["chosen"] == int(r["order"][1])
    v.unit_toggle.value = "inch"
    assert v.result["chosen"] == int(r["order"][1])   # the pick stays across the toggle


def test_a_replaced_slider_and_the_browser_snap_cannot_change_an_input():
    """What a browser sends back (a slider snapped to its grid, a slider the toggle replaced)
    is not the user: the value in SI stays what it was, across any number of toggles."""
    v = views.ThrustView(units="inch")
    d = v.controls["root_diameter"]
    before = [(r.quantity, r.value) for r in v.table_rows()]
    d.text.value = 0.7777                         # typed, between the 0.01-in steps
    typed = d.value
    assert typed == pytest.approx(0.7777 * inch)
    d.slider.value = 0.78                         # the browser snaps the slider: not a move
    assert d.value == typed
    old = d.slider
    v.unit_toggle.value = "metric"
    assert d.slider is not old and d.text.value == pytest.approx(19.7536)
    old.value = old.min                           # a late message from the replaced slider
    assert d.value == typed
    for _ in range(5):
        v.unit_toggle.value = "inch"
        v.unit_toggle.value = "metric"
    v.unit_toggle.value = "inch"
    assert d.value == typed and d.text.value == 0.7777
    d.text.value = 0.75
    assert [(r.quantity, r.value) for r in v.table_rows()] == before
    d.slider.value = 0.80                         # a real move: five steps
    assert d.value == pytest.approx(0.80 * inch)


def test_an_engine_refusal_speaks_in_the_controls_label_and_units():
    """An engine's InputError names its own parameter in SI ('axial_force: got 88964.4 N');
    the view shows the control's label and every number of that quantity in display units."""
    v = views.ReadersLetterView(units="inch")
    force = v.controls["axial_force"]
    force.value = force.hi
    assert v.error.startswith("axial force (+ compression, − tension): got 20,000 lbf")
    assert " N" not in v.error and "lbf, must be below the buckling load" in v.error
    v.unit_toggle.value = "metric"
    assert v.error.startswith("axial force (+ compression, − tension): got 88,964 N")


@pytest.mark.parametrize("cls", [views.ThrustView, views.SpeedView, views.ResolutionView])
def test_a_toggle_there_and_back_reuses_the_plot_only_for_the_same_inputs(cls):
    """The plot's static background of a unit system is reused when the toggle comes back to
    it with the same inputs (the same PNG, no full redraw), never after an input changed."""
    v = cls(units="inch")
    inch_png = v.image.value
    v.unit_toggle.value = "metric"
    draws = v.blitter.full_draws
    v.unit_toggle.value = "inch"
    assert v.image.value == inch_png and v.blitter.full_draws == draws
    name, c = next((n, c) for n, c in v.controls.items() if isinstance(c, views.NumberControl))
    c.value = c.raw() * 1.05
    v.unit_toggle.value = "metric"
    draws = v.blitter.full_draws
    v.unit_toggle.value = "inch"
    assert v.blitter.full_draws == draws + 1          # drawn again for the new inputs
    fresh = cls(units="inch")
    fresh.controls[name].value = c.raw()
    assert v.image.value == fresh.image.value


@pytest.mark.parametrize("cls", list(views.VIEWS.values()) + [views.PreloadView])
def test_plots_read_on_a_projector(cls):
    """Issue 8 at 1366 x 768: legend, tick and label text at least 12 px on screen (the PNG is
    shown at its own pixel size), operating-point markers never clipped at the axes' edge, and
    the controls and the plot side by side within 1366 px (page margins included)."""
    v = cls()
    px = v.figure.dpi / 72
    for ax in v.figure.axes:
        texts = [t for t in ax.get_xticklabels() + ax.get_yticklabels() if t.get_text()]
        texts += [ax.xaxis.label, ax.yaxis.label] + list(ax.texts)
        legend = ax.get_legend()
        if legend is not None:
            texts += list(legend.get_texts()) + [legend.get_title()]
        for t in texts:
            if t.get_text():
                assert t.get_fontsize() * px >= 12, (t.get_text(), t.get_fontsize() * px)
    markers = [a for a in v.lines.values() if getattr(a, "get_marker", None)
               and a.get_marker() in ("o", "D")]
    assert markers and all(not m.get_clip_on() for m in markers)
    controls = 200 + 180 + 95 + 60 + 16 + 12           # label, slider, box, unit, margin, gaps
    assert controls + v.figure.get_figwidth() * v.figure.dpi <= 1366 - 2 * 20


@pytest.mark.parametrize("units", ["inch", "metric"])
@pytest.mark.parametrize("cls", list(views.VIEWS.values()) + [views.PreloadView],
                         ids=lambda c: c.__name__)
def test_no_plot_text_is_cut_off_at_the_figures_edge(cls, units):
    """Everything each axes draws (ticks, labels, title, legend) lies inside the figure: 02's
    legend entry 'capacity: permissible speed' ran 3 px past the right edge ('speec') and 04's
    'load − command' label past the left one."""
    fig = cls(units=units).figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        box = ax.get_tightbbox(renderer)
        assert box.x0 >= 0 and box.y0 >= 0, (box, ax.get_ylabel())
        assert box.x1 <= fig.bbox.width and box.y1 <= fig.bbox.height, box


def tick_labels(axis):
    """The tick labels an axis draws (major and minor), as text."""
    axis.figure.canvas.draw()
    lo, hi = sorted(axis.get_view_interval())
    ticks = axis.get_major_ticks() + axis.get_minor_ticks()
    return [t.label1.get_text() for t in ticks
            if t.label1.get_visible() and t.label1.get_text()
            and lo * (1 - 1e-9) <= t.get_loc() <= hi * (1 + 1e-9)]


def test_plot_ticks_are_plain_grouped_numbers():
    """06's speed axis read '2500' (no thousands grouping) and 05's lead axis '10⁻¹' and
    '10⁰' for leads of 0.02 to 1 in; a log axis that spans many decades (01's Pcr/S) keeps
    powers of ten on every decade."""
    letter = views.ReadersLetterView(units="inch")
    assert "2,500" in tick_labels(letter.ax.yaxis)
    assert "−0.50" in tick_labels(letter.ax.xaxis)               # a true minus sign
    res = views.ResolutionView(units="inch")
    lead = tick_labels(res.axes[-1].xaxis)
    assert {"0.02", "0.05", "0.1", "0.2", "0.5", "1"} <= set(lead), lead
    assert not any("10^" in t for t in lead)
    assert "0.0001" in tick_labels(res.axes[0].yaxis)
    assert "1,000" in tick_labels(views.ResolutionView(units="metric").axes[1].yaxis)
    thrust_y = tick_labels(views.ThrustView(units="inch").ax.yaxis)
    assert thrust_y and all(t.startswith("$10^{") for t in thrust_y), thrust_y
    assert "1,000" in tick_labels(views.ThrustView(units="metric").ax.xaxis)


def test_formula_notes_are_whole_formulas():
    """01's Euler row read 'π³E·d⁴/64 with the steel modulus': no Fc, no L², not a load."""
    note = views.ThrustView().row("Euler buckling load").note
    assert note.startswith("Fc·π³E·d⁴/(64·L²)"), note


def test_backlash_plot_runs_along_the_distance_travelled():
    """04's plot ran against 'sample along the move' (0 to 298, a number of the program's
    own); it runs against the distance the nut has travelled: 10 in out, 5 in back."""
    v = views.BacklashView(units="inch")
    x, _ = v.lines["commanded"].get_data()
    assert x[0] == 0 and x[-1] == pytest.approx(15.0)
    assert v.ax_err.get_xlabel() == "distance the nut has travelled [in]"
    assert v.lines["point"].get_data()[0][0] == pytest.approx(15.0)


@pytest.mark.parametrize("cls, name, typed", [
    (views.ThrustView, "screw_length", 1 * inch),        # below the nut-to-bearing minimum
    (views.SpeedView, "root_diameter", 4.5 * inch),      # above the ball-centre maximum
    (views.BacklashView, "first", -1 * inch)],           # below the return target's minimum
    ids=["01", "02", "04"])
def test_a_bounding_input_typed_out_of_range_gives_its_message_not_a_traceback(cls, name,
                                                                               typed):
    """A typed value outside a control's range that bounds another control set that one's
    maximum below its minimum: the slider refused it (TraitError 'setting max < min') and the
    page showed a traceback. Now the input's own message is shown and the last result kept."""
    v = cls(units="inch")
    before = v.table.value
    v.controls[name].value = typed
    assert v.error and v.error.startswith(v.controls[name].label + ": got"), v.error
    assert v.table.value == before
    for c in v.controls.values():
        if isinstance(c, views.NumberControl):
            assert c.slider.min <= c.slider.max


@pytest.mark.parametrize("cls, choice, off, unused", [
    (views.ThrustView, "nut", "bronze", ("ball", "nut_length")),
    (views.SpeedView, "nut", "rolled", ("none", "ball_diameter"))], ids=["01", "02"])
def test_a_control_no_result_reads_is_switched_off(cls, choice, off, unused):
    """02 with an Acme nut kept the ball-centre diameter live (nothing reads it: no DN limit)
    and 01 with a ball nut the Acme nut length; moving them changed nothing on the page. They
    are greyed out now, and the review report lists them as not used."""
    v = cls(units="inch")
    value, name = unused
    assert not v.controls[name].disabled and v.controls[choice].value == off
    v.controls[choice].value = value
    assert v.controls[name].disabled and v.controls[name].slider.disabled
    line = next(ln for ln in v.review_part().inputs if ln.label == v.controls[name].label)
    assert line.note == "not used"
    v.controls[choice].value = off
    assert not v.controls[name].disabled


def test_a_range_message_writes_small_bounds_out():
    """03 in inch-pound said 'must lie between 3.937e-05 and 0.07874 in' where the box shows
    0.00003937; the bounds are written out as plain numbers now."""
    v = views.AccuracyView(units="inch")
    v.controls["need_accuracy"].value = 0.0
    assert "must lie between 0.00003937 and 0.07874 in" in v.error, v.error
    assert "e-0" not in v.error


# --- 04: preload and stiffness ------------------------------------------------------------------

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
