"""The base of every lesson's calculator (:class:`SectionView`): controls, a unit toggle, a
results table, one persistent plot, the export buttons and the review report."""

import datetime
import html
import io
import re

import ipywidgets as widgets

from .. import review
from ..errors import InputError
from ..units import UNIT_SYSTEMS, unit_system
from .controls import NumberControl
from .downloads import ExportControl, case_from_spec, slug
from .plots import Blitter, new_figure, plain_ticks, snapshot_png
from .tables import (fmt, inline_table_css, message_html, render_table, round_display,
                     text_table)


UNIT_OPTIONS = [("inch-pound", "inch"), ("metric", "metric")]


def beside():
    """The layout of the controls and the plot side by side (the plot wraps below them on a
    narrow page)."""
    return widgets.Layout(flex_flow="row wrap", align_items="flex-start")


def _input_text(x):
    """A control's value as the box shows it (6 significant digits), thousands grouped."""
    return f"{round_display(x):,.6g}"


def _control_lines(controls, units):
    """Every control of a view as :class:`leadscrew.review.Line` in ``units`` (a number with
    its unit, a choice by its label); a control switched off says so."""
    out = []
    for c in controls.values():
        if isinstance(c, NumberControl):
            out.append(review.Line(c.label, _input_text(units.to_display(c.raw(), c.kind)),
                                   units.label(c.kind), "not used" if c.disabled else ""))
        else:
            label = next((lab for lab, v in c.input.options if v == c.value), str(c.value))
            out.append(review.Line(c.label, label))
    return tuple(out)


def _figure_png(figure, dpi=160):
    """A view's figure as PNG bytes at print resolution (the view's own image is untouched)."""
    buf = io.BytesIO()
    figure.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


# ---------------------------------------------------------------------------------------------
# the base view

class SectionView:
    """Controls, a results table and one persistent plot for a section of the article.

    Subclasses define :meth:`_build_controls`, :meth:`_build_plot`, :meth:`compute` (engine
    calls only, returns a dict of SI results), :meth:`make_rows` and :meth:`draw`.
    """

    title = ""
    figsize = (8.2, 3.8)
    #: label a log x axis at 2 and 5 times each decade too (a lead axis of under two decades)
    minor_x_labels = False

    def __init__(self, units="inch"):
        self.units = unit_system(units)
        self.controls = {}
        self.lines = {}
        self.result = None
        self.inputs = None
        self.error = None
        self._rows = []
        self._quiet = False
        self.output = widgets.Output()
        self.message = widgets.HTML()
        self.table = widgets.HTML()
        self.image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.image.add_class("ls-plot")
        self.table.add_class("ls-results")
        self.message.add_class("ls-message")
        self.unit_toggle = widgets.ToggleButtons(options=UNIT_OPTIONS, value=self.units.name,
                                                 description="units")
        self.unit_toggle.style.button_width = "110px"
        self._build_controls()
        for c in self.controls.values():
            c.set_units(self.units)
        self.figure = self.blitter = None
        if self.figsize:
            self.figure = new_figure(*self.figsize)
            # show the PNG at its own pixel size (no blurry up-scaling in the browser)
            self.image.layout.width = f"{int(self.figure.get_figwidth() * self.figure.dpi)}px"
            self._build_plot()
            for ax in self.figure.axes:      # 2,500 rpm and a 0.2-in lead, not 2500 and 2×10⁻¹
                plain_ticks(ax, minor_x=self.minor_x_labels)
            self.blitter = Blitter(self.figure, [a for a in self.lines.values()])
        else:
            self.image.layout.display = "none"
        self.exporter = None
        if type(self).export_objects is not SectionView.export_objects:
            self.exporter = ExportControl(self.export_spec, self.export_filename(),
                                          case=self.export_case, report=self.review_report,
                                          watch=self.table)
        for c in self.controls.values():
            c.observe(self._changed)
        self.unit_toggle.observe(self._units_changed, names="value")
        self.widget = self._layout()
        self.widget.add_class("ls-view")
        self.widget.add_class(f"ls-show-{self.units.name}")     # the CSS shows its sliders
        self.update()

    # --- to be provided by subclasses
    def _build_controls(self):
        raise NotImplementedError

    def _build_plot(self):
        raise NotImplementedError

    def compute(self, x):
        raise NotImplementedError

    def make_rows(self, x, r):
        raise NotImplementedError

    def draw(self, x, r):
        raise NotImplementedError

    def _limits(self):
        """Apply dependent limits (one input bounding another); called before each update."""

    # --- the export button (a view that defines export_objects gets one)
    #: what the exported case assumes for the inputs this section has no controls for
    export_notes = ""

    def export_objects(self, x):
        """``(axis, profile, screw, installation, motor, requirements)`` of the case the
        controls describe (SI inputs ``x``); :attr:`export_notes` documents the defaults."""
        raise NotImplementedError

    def export_filename(self):
        return slug(self.title) + ".xlsx"

    def export_spec(self):
        """``(axes, meta, candidates)`` for :func:`leadscrew.excel.export_axes`: the case as
        the controls now stand (an invalid control raises its :class:`InputError`)."""
        x = self.read_inputs()
        self.compute(x)              # the engine's own refusal first, as the view shows it
        objs = self.export_objects(x)
        meta = dict(name=f"{self.title}: notebook view", revision="",
                    date=datetime.date.today().isoformat(), units=self.units.name,
                    notes=self.export_notes)
        return {self.title: objs}, meta, None

    def export_case(self):
        """The :class:`~leadscrew.cases.Case` the controls describe (what the exported
        workbook holds), for the case-file download."""
        axes, meta, _ = self.export_spec()
        return case_from_spec(axes, meta)

    #: where a view's review report says it comes from
    report_source = "notebook view"

    def review_part(self):
        """The :class:`leadscrew.review.Part` of the view as it stands: every control, the
        results table's checks (the least margin governing) and other results, the plots."""
        rows, u = self.table_rows(), self.units
        inputs = _control_lines(self.controls, u)
        shown = {(ln.value, ln.unit) for ln in inputs}      # echoes of a control left out
        inputs += tuple(ln for ln in review.inputs_from_rows(rows, u)
                        if (ln.value, ln.unit) not in shown)
        checks = review.checks_from_rows(rows, u)
        figures = []
        if self.figure is not None:
            figures.append(review.Figure(self.figure_caption(), _figure_png(self.figure)))
        schematic = getattr(self, "schematic", None)
        if schematic is not None:
            figures.append(review.Figure("End supports and the length L",
                                         _figure_png(schematic), width="55%"))
        chart = review.margin_chart(checks)
        if chart is not None:
            figures.append(review.Figure("Margin of every check (governing outlined)", chart,
                                         width="82%"))
        return review.Part(inputs=inputs, checks=checks, results=review.results_from_rows(
            rows, u), figures=tuple(figures))

    def figure_caption(self):
        """The caption of the view's plot in the review report."""
        titles = [ax.get_title() for ax in self.figure.axes if ax.get_title()]
        return f"{self.title}: " + (titles[0] if titles else "the plot of the view") + \
            f" ({'inch-pound' if self.units.name == 'inch' else 'metric'} units)"

    def review_report(self, notes=""):
        """The review report (HTML text) of the view as it stands, ``notes`` under Notes; an
        input the view refuses raises its :class:`InputError` (no report of stale results)."""
        self.read_inputs()
        if self.error:
            raise InputError("inputs", "refused", f"must be valid for a report: {self.error}")
        return review.review_html(
            f"{self.title} (notebook view)", [self.review_part()],
            date=datetime.date.today().isoformat(), units=self.units,
            source=self.report_source, notes=notes)

    def _export_widgets(self):
        return [self.exporter.widget] if self.exporter is not None else []

    # --- the common machinery
    def add(self, control):
        self.controls[control.name] = control
        return control

    def _layout(self):
        """The controls beside the plot (one projector screen holds both; a narrow window
        puts the plot below), then the message, the results table and the downloads."""
        return widgets.VBox([
            widgets.HBox([self.controls_box(), self.image], layout=beside()),
            self.message, self.table] + self._export_widgets() + [self.output])

    def controls_box(self):
        """The unit toggle and every control, one above the other."""
        return widgets.VBox([self.unit_toggle] + [c.widget for c in self.controls.values()],
                            layout=widgets.Layout(margin="0 16px 0 0"))

    def _changed(self, change=None):
        if self._quiet:
            return
        with self.output:
            self.update()

    def _units_changed(self, change):
        if change["new"] == self.units.name:
            return
        with self.output:
            self.set_units(change["new"])

    def set_units(self, name, update=True):
        """Show everything in unit system ``name`` ('inch' or 'metric'); display only: no
        input and no result changes. ``update=False`` leaves the redraw to the caller."""
        quiet, self._quiet = self._quiet, True
        try:
            old, self.units = self.units, unit_system(name)
            if old is not self.units and hasattr(self, "widget"):
                keep = tuple(c for c in self.widget._dom_classes if not c.startswith("ls-show-"))
                self.widget._dom_classes = keep + (f"ls-show-{self.units.name}",)   # one message
            for c in self.controls.values():
                c.set_units(self.units)
            if self.unit_toggle.value != self.units.name:
                self.unit_toggle.value = self.units.name
        finally:
            self._quiet = quiet
        if update:
            self.update()

    def read_inputs(self):
        return {name: c.si() for name, c in self.controls.items()}

    def update(self):
        """Recompute and redraw; on a refused input show its message, keep the last result.

        Returns True when the table and plot were refreshed.
        """
        self._quiet = True
        try:
            self._limits()
        finally:
            self._quiet = False
        try:
            x = self.read_inputs()
            r = self.compute(x)
        except InputError as err:
            self.error = self.shown_error(err)
            self.message.value = message_html(html.escape(self.error) + " — the "
                                          + self.kept_text + " still show the last valid input.")
            return False
        self.error = None
        self.message.value = ""
        self.inputs, self.result = x, r
        self._rows = self.make_rows(x, r)
        self.table.value = self.render_rows(self._rows)
        self.draw(x, r)
        if self.blitter is not None:
            state = tuple(sorted((k, v if isinstance(v, (str, float, int)) else repr(v))
                                 for k, v in x.items()))
            self.image.value = self.blitter.render(self.units.name, state=state)
        return True

    #: what an input error leaves on screen (for its message)
    kept_text = "table and plot"

    def shown_error(self, err):
        """The message of an engine's :class:`InputError` as the user sees the input: the
        control's label for the engine's parameter name, its value and any number in its unit
        in the displayed units ('peak thrust: got 500 lbf, must be below the buckling load
        0.63 lbf', not 'axial_force: got 2224.11 N ...')."""
        c = self.controls.get(getattr(err, "parameter", None))
        value = err.value
        if not isinstance(c, NumberControl) or isinstance(value, bool) or \
                not isinstance(value, (int, float)):
            return str(err)
        si = UNIT_SYSTEMS["SI"].label(c.kind)
        unit = self.units.label(c.kind)

        def shown(number):
            return f"{fmt(self.units.to_display(number, c.kind))} {unit}".rstrip()
        allowed = err.allowed
        if si:
            allowed = re.sub(rf"([-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?) {re.escape(si)}(?!\w)",
                             lambda m: shown(float(m.group(1))), allowed)
        return f"{c.label}: got {shown(float(value))}, {allowed}"

    def render_rows(self, rows):
        return render_table(rows, self.units)

    def table_rows(self):
        """The current results table as :class:`Row` objects (SI units)."""
        return list(self._rows)

    def row(self, quantity):
        """The row whose quantity starts with ``quantity``."""
        for r in self._rows:
            if r.quantity.startswith(quantity):
                return r
        raise KeyError(quantity)

    def report(self):
        """The results table as text, in the current units (for a printed notebook cell)."""
        return text_table(self._rows, self.units)

    def u(self, value, kind):
        return self.units.to_display(value, kind)

    def lab(self, kind):
        return self.units.label(kind)

    # --- what a notebook saved with its outputs shows where the live widget cannot run
    #: the line a saved notebook shows in place of the live calculator
    static_note = ("Live calculator: run the notebook (Run ▸ Run All Cells) or open it in Voilà "
                   "to use the controls.")

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        """Display the view (``view`` as a cell's last line): the live widget, with a readable
        text/plain and text/html fallback. A notebook opened without running it (JupyterLab on
        an untrusted notebook, nbviewer, GitHub) shows the fallback: a static snapshot of the
        starting values (plot and results table) under a line saying how to get the live one."""
        data = dict(self.widget._repr_mimebundle_())
        data["text/plain"] = self.static_text()
        data["text/html"] = self.static_html()
        return data

    def static_text(self):
        return (f"{self.title}: {self.static_note}\nSaved results of the starting values "
                f"({'inch-pound' if self.units.name == 'inch' else 'metric'} units):\n\n"
                + self.report())

    def static_html(self):
        note = html.escape(f"{self.title}. {self.static_note} Below: a saved picture of the "
                           "starting values.")
        parts = [f"<div style='background:#fff3cd;border:1px solid #d39e00;color:#5c3d00;"
                 f"padding:4px 8px;font:14px sans-serif;max-width:760px;margin:2px 0 6px'>"
                 f"⚠ {note}</div>"]
        images = [getattr(self, "schematic_image", None), self.image]
        for img in images:
            if img is not None and img.value and img.layout.display != "none":
                parts.append(f"<div><img alt='{html.escape(self.title)} (saved picture)' "
                             f"src='data:image/png;base64,{snapshot_png(img.value)}'></div>")
        parts.append(inline_table_css(self.render_rows(self._rows)))
        return "<div>" + "".join(parts) + "</div>"
