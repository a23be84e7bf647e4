"""The controls (leadscrew.views.controls): a NumberControl's labels in both unit systems, its
text boxes, its range and range message, and what a browser sends back that is not the user."""

import pytest

from leadscrew import views
from leadscrew.units import inch

from views_helpers import shown_text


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


def test_a_range_message_writes_small_bounds_out():
    """03 in inch-pound said 'must lie between 3.937e-05 and 0.07874 in' where the box shows
    0.00003937; the bounds are written out as plain numbers now."""
    v = views.AccuracyView(units="inch")
    v.controls["need_accuracy"].value = 0.0
    assert "must lie between 0.00003937 and 0.07874 in" in v.error, v.error
    assert "e-0" not in v.error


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

