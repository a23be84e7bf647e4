"""07, sizing (leadscrew.views.sizing): from the requirements to a purchase; the SizingView's
candidates, report, phase table and export are the engine's."""

import numpy as np
import pytest

from leadscrew import views

from views_helpers import click_export, named_input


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
    # the sheet stays on the case file's screw and mounting (not rank 1 of the new screen)
    i = next(int(k) for k in want.order()
             if want.screws[int(want.screw_index[k])].designation == ax.screw.designation
             and str(want.buckling_supports[k]) == ax.installation.buckling_supports
             and str(want.speed_supports[k]) == ax.installation.speed_supports)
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



@pytest.mark.parametrize("name", ["vertical_axis", "thk_transfer", "article_acme", "teaching",
                                  "machine_xyz"])
def test_the_sheet_sizes_the_case_files_own_screw_as_the_report_does(name):
    """07 opens on the screw the case file names, on its mounting, and its sheet is the
    command line's report of the file, check for check (it sized rank 1 of the screen:
    vertical_axis's sheet showed R12-05K4, motor speed +0.0 %, where the file names
    R20-10K3, positioning accuracy +21.3 %; issue 21)."""
    from leadscrew.cases import load_case
    from leadscrew.data import data_dir
    path = data_dir() / "cases" / f"{name}.toml"
    v = views.SizingView(case=path)
    case = load_case(path)
    axis = next(iter(case.axes))
    want, got = case.report(axis), v.result["report"]
    assert got.name == case.axis(axis).screw.designation
    assert [c.key for c in got.checks] == [c.key for c in want.checks]
    for g, w in zip(got.checks, want.checks):
        assert g.value == pytest.approx(w.value, rel=1e-12), g.key
        assert (g.limit is None and w.limit is None) or \
            g.limit == pytest.approx(w.limit, rel=1e-12), g.key
    assert got.governing.key == want.governing.key
