"""What every lesson's calculator shares (leadscrew.views.base, SectionView): it builds with a
table and a PNG, the unit toggle changes labels and not results, a refused input shows its
message and keeps the last result, the export button, the plot reused across a toggle, and the
plots readable on a projector."""

import pytest

from leadscrew import views
from leadscrew.units import METRIC, inch

from views_helpers import click_export, named_input, shown_text

ALL = list(views.VIEWS.values())


@pytest.fixture(scope="module")
def built():
    """``built(cls, units)``: a view of that class in that unit system, built once for this
    file. Only tests that read a view (its table, report, figure, PNG) and set no control, no
    unit toggle and no button take it; a test that changes a view builds its own."""
    made = {}

    def view(cls, units="inch"):
        if (cls, units) not in made:
            made[cls, units] = cls(units=units)
        return made[cls, units]
    return view

@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_every_view_builds_with_a_table_and_a_png(cls, built):
    v = built(cls)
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


def test_engine_refusal_shows_message_and_keeps_last_result():
    v = views.ThrustView()
    good = v.table_rows()
    png = v.image.value
    v.controls["root_diameter"].text.value = -1.0
    assert v.error.startswith("root diameter d: got -1.0 in")
    assert v.table_rows() == good and v.image.value == png
    v.controls["root_diameter"].text.value = 0.75
    assert v.error is None and v.message.value == ""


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
def test_plots_read_on_a_projector(cls, built):
    """Issue 8 at 1366 x 768: legend, tick and label text at least 12 px on screen (the PNG is
    shown at its own pixel size), operating-point markers never clipped at the axes' edge, and
    the controls and the plot side by side within 1366 px (page margins included)."""
    v = built(cls)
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
def test_no_plot_text_is_cut_off_at_the_figures_edge(cls, units, built):
    """Everything each axes draws (ticks, labels, title, legend) lies inside the figure: 02's
    legend entry 'capacity: permissible speed' ran 3 px past the right edge ('speec') and 04's
    'load − command' label past the left one."""
    fig = built(cls, units).figure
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

