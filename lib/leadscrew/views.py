"""Views: the widgets, results tables and plots of the workbook's notebooks.

The engine (every other module of the package) computes; this module only shows. Each section
of the article has one view class. A view owns

* ``controls``: a dict of controls (sliders with a typed readout, drop-downs) whose ``.value``
  is in SI units whatever unit system is displayed;
* ``unit_toggle``: inch-pound or metric; switching relabels and converts every control, the
  table and the plot, and changes no result;
* ``table_rows()``: the spreadsheet-style results (:class:`Row`: quantity, value, limit,
  margin, pass/fail) in SI units, and ``table`` that shows them as HTML;
* ``figure``: one persistent matplotlib figure (Agg canvas, no pyplot) whose artists are updated
  with ``set_data`` and rendered to PNG into ``image``; the artists are kept in ``lines`` so
  tests can read the plotted data;
* ``update()``: recompute, refresh table and plot. An input the engine refuses
  (:class:`~leadscrew.errors.InputError`), or a typed value outside a control's range, shows its
  message in ``message`` and keeps the last good result on screen.

``widget`` is what a notebook displays. Every callback runs inside ``output`` (an ipywidgets
``Output``), so an unexpected error is shown there instead of being lost.

Numbers shown are computed by the engine's functions; the few helpers here only format them.
"""

import base64
import datetime
import html
import io
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import ipywidgets as widgets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon, Rectangle
from PIL import Image as PILImage

from . import accuracy, backlash, margins, resolution, speed, supports, thrust
from .cases import THREAD_FRICTION, catalogue_screw, example_cases, load_case
from .data import data_dir, materials
from .drive import Motor
from .errors import InputError
from .export import export_axes
from .motion import Axis, MoveProfile
from .selection import BELOW_MINIMUM, screen
from .compare import compare_reports
from .sizing import Installation, Requirements, Screw
from .units import INCH, UNIT_SYSTEMS, N, deg, in_s, inch, lbf, lbf_in, mm, rpm, um, unit_system
from . import review
from .review import number
from .cases import AxisCase, Case, loads_case

__all__ = ["Row", "fmt", "render_table", "text_table", "render_png", "NumberControl",
           "ChoiceControl", "ExportControl", "SectionView", "SizingView", "render_frame", "ThrustView", "SpeedView", "AccuracyView",
           "BacklashView", "ResolutionView", "ReadersLetterView", "draw_supports",
           "VIEWS", "compare", "comparison_table", "grade_key", "nice_ceil",
           "decade_limits", "Blitter", "reversing_path"]

SUPPORT_LABELS = {
    "fixed-free": "fixed – free",
    "supported-supported": "supported – supported",
    "fixed-supported": "fixed – supported",
    "fixed-fixed": "fixed – fixed",
}
CASE_COLOURS = {"fixed-free": "#d62728", "supported-supported": "#ff7f0e",
                "fixed-supported": "#2ca02c", "fixed-fixed": "#1f77b4"}
UNIT_OPTIONS = [("inch-pound", "inch"), ("metric", "metric")]


# ---------------------------------------------------------------------------------------------
# formatting and the results table

def fmt(x, sig=4):
    """A number at engineering precision: 4 significant digits, thousands separated; the one
    number format of the views and the review report (:func:`leadscrew.review.number`)."""
    return number(x, sig)


def _round_display(x):
    """A display value rounded to 6 significant digits (no 0.75000000001 in the readout)."""
    return float(f"{x:.6g}")


@dataclass(frozen=True)
class Row:
    """One line of a results table, in SI units.

    ``sense`` says how ``value`` is judged against ``limit``: 'max' (must not exceed it) or
    'min' (must reach it). ``role`` is 'input' (an echo of a control) or 'result'.
    """

    quantity: str
    value: float
    kind: str
    limit: float = None
    sense: str = "max"
    role: str = "result"
    note: str = ""

    @property
    def margin(self):
        """Fraction of the limit left over (negative: the check fails); None without a limit
        (the one rule of :mod:`leadscrew.margins`, as the report and the workbook use it)."""
        return margins.margin(self.value, self.limit, self.sense)

    @property
    def ok(self):
        return margins.passes(self.margin)

    def shown(self, units):
        """(quantity, value, unit, limit, margin, status) as display text."""
        conv = (lambda v: units.to_display(v, self.kind)) if self.kind else (lambda v: v)
        label = units.label(self.kind) if self.kind else ""
        value = self.value if isinstance(self.value, str) else fmt(conv(self.value))
        limit = "" if self.limit is None else fmt(conv(self.limit))
        limit = ("≤ " if self.sense == "max" else "≥ ") + limit if limit else ""
        margin = "" if self.margin is None else f"{100 * self.margin:+.1f} %"
        status = "" if self.ok is None else ("PASS" if self.ok else "FAIL")
        return self.quantity, value, label, limit, margin, status


_TABLE_CSS = (
    "<style>.ls-table{border-collapse:collapse;font:13px/1.35 sans-serif;min-width:560px}"
    ".ls-table th{background:#34495e;color:#fff;padding:3px 8px;text-align:left}"
    ".ls-table td{border-bottom:1px solid #ddd;padding:2px 8px}"
    ".ls-table td.num{text-align:right;font-family:monospace}"
    ".ls-table tr.input td{background:#f3f5f7;color:#333}"
    ".ls-table tr.section td{background:#e8ecef;font-weight:bold}"
    ".ls-table td.pass{background:#c8e6c9;color:#1b5e20;font-weight:bold;text-align:center}"
    ".ls-table td.fail{background:#ffcdd2;color:#b71c1c;font-weight:bold;text-align:center}"
    ".ls-table tr.governing td{background:#fff3b0;font-weight:bold}"
    ".ls-table tr.governing td.pass{background:#c8e6c9}"
    ".ls-table tr.governing td.fail{background:#ffcdd2}"
    ".ls-table tr.chosen td{background:#e3f2fd}"
    ".ls-table caption{caption-side:top;text-align:left;font:bold 13px sans-serif;"
    "padding:6px 0 3px}"
    ".ls-error{background:#fff3cd;border:1px solid #d39e00;color:#7a5200;padding:4px 8px;"
    "font:13px sans-serif;max-width:760px}"
    ".ls-ok{background:#e8f5e9;border:1px solid #2e7d32;color:#1b5e20;padding:4px 8px;"
    "font:13px sans-serif;max-width:760px;word-break:break-all}"
    ".ls-note{font:13px sans-serif;color:#333;padding:2px 0}</style>")


def render_table(rows, units, highlight=None, caption=""):
    """The rows as a spreadsheet-style HTML table in ``units`` (inputs shaded, pass/fail
    coloured). The row whose quantity is ``highlight`` (the governing check) is marked."""
    out = [_TABLE_CSS, "<table class='ls-table'>"]
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    out.append("<tr><th>quantity</th><th>value</th><th>unit</th>"
               "<th>limit</th><th>margin</th><th>check</th><th>note</th></tr>")
    last_role = None
    for r in rows:
        if r.role != last_role:
            title = "inputs" if r.role == "input" else "results"
            out.append(f"<tr class='section'><td colspan='7'>{title}</td></tr>")
            last_role = r.role
        q, v, u, lim, m, s = r.shown(units)
        cls = "pass" if s == "PASS" else "fail" if s == "FAIL" else ""
        governing = highlight is not None and r.role != "input" and r.quantity == highlight
        note = ("◀ governing (least margin)" + ("; " if r.note else "") if governing else "") \
            + r.note
        out.append(f"<tr class='{r.role}{' governing' if governing else ''}'>"
                   f"<td>{html.escape(q)}</td><td class='num'>{html.escape(str(v))}</td>"
                   f"<td>{html.escape(u)}</td><td class='num'>{html.escape(lim)}</td>"
                   f"<td class='num'>{m}</td><td class='{cls}'>{s}</td>"
                   f"<td>{html.escape(note)}</td></tr>")
    out.append("</table>")
    return "".join(out)


def render_frame(frame, caption="", status=(), percent=(), chosen=None, index=True,
                 number=None):
    """A DataFrame as an HTML table in the style of :func:`render_table`.

    Numbers are shown by ``number`` (default :func:`fmt`); columns named in ``percent`` as
    signed percentages;
    boolean columns named in ``status`` as coloured PASS/FAIL; the row whose index label is
    ``chosen`` is shaded.
    """
    cols = list(frame.columns)
    out = [_TABLE_CSS, "<table class='ls-table'>"]
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    head = ([html.escape(str(frame.index.name or ""))] if index else []) + \
        [html.escape(str(c)) for c in cols]
    out.append("<tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>")
    for label, row in frame.iterrows():
        cells = [f"<td>{html.escape(str(label))}</td>"] if index else []
        for c in cols:
            v = row[c]
            if c in status:
                ok = bool(v)
                cells.append(f"<td class='{'pass' if ok else 'fail'}'>"
                             f"{'PASS' if ok else 'FAIL'}</td>")
            elif c in percent and isinstance(v, (int, float, np.floating)):
                cells.append(f"<td class='num'>{_percent(v)}</td>")
            elif isinstance(v, (int, float, np.integer, np.floating)) and \
                    not isinstance(v, (bool, np.bool_)):
                cells.append(f"<td class='num'>{(number or fmt)(v)}</td>")
            else:
                cells.append(f"<td>{html.escape(str(v))}</td>")
        cls = " class='chosen'" if chosen is not None and label == chosen else ""
        out.append(f"<tr{cls}>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def _percent(fraction):
    """A margin as a signed percentage ('+12.3 %'), '—' where it is not finite."""
    f = float(fraction)
    return f"{100 * f:+.1f} %" if math.isfinite(f) else "—"


def _message(text, ok=False):
    """A message box (warning, or a green confirmation) in the view's style."""
    return (_TABLE_CSS + f"<div class='{'ls-ok' if ok else 'ls-error'}'>"
            + ("✔ " if ok else "⚠ ") + text + "</div>")


def text_table(rows, units):
    """The rows as fixed-width text (what a notebook prints for nbval to check)."""
    shown = [r.shown(units) for r in rows]
    head = ("quantity", "value", "unit", "limit", "margin", "check")
    widths = [max(len(str(s[i])) for s in shown + [head]) for i in range(6)]
    lines = []
    for s in [head] + shown:
        cells = [str(s[0]).ljust(widths[0])] + [str(c).rjust(w) for c, w in
                                                 zip(s[1:], widths[1:])]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines)


def compare(label, article, library, unit=""):
    """One line 'label: published A, library L, difference D (P %)' for a worked example."""
    diff = library - article
    rel = diff / article * 100 if article else float("nan")
    return (f"{label}: published {fmt(article)} {unit}, library {fmt(library)} {unit}, "
            f"difference {fmt(diff)} {unit} ({rel:+.2f} %)").replace("  ", " ")


def comparison_table(items):
    """Print-ready text for a list of (label, published value, library value, unit)."""
    head = ("worked example", "published", "library", "difference", "unit")
    rows = [(lab, fmt(a), fmt(b), f"{(b - a) / a * 100:+.2f} %" if a else "", u)
            for lab, a, b, u in items]
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(5)]
    out = []
    for r in [head] + rows:
        out.append("  ".join([r[0].ljust(widths[0])] + [c.rjust(w) for c, w in
                                                          zip(r[1:4], widths[1:4])]
                             + [r[4]]).rstrip())
    return "\n".join(out)


def point_marker(ax, label="operating point", ms=9):
    """The open black circle that marks the operating point on every plot."""
    marker, = ax.plot([], [], "o", ms=ms, mfc="none", mec="k", mew=2, label=label)
    return marker


def side_legend(ax, *handles_and_labels):
    """A small legend outside the axes, on the right (room is left for it by each view)."""
    return ax.legend(*handles_and_labels, fontsize=8, loc="upper left",
                     bbox_to_anchor=(1.01, 1.0), frameon=False)


def render_png(figure):
    """Draw an Agg figure completely and encode it as PNG bytes (fast compression)."""
    figure.canvas.draw()
    return _encode(figure.canvas)


def _encode(canvas):
    w, h = canvas.get_width_height()
    img = PILImage.frombuffer("RGBA", (w, h), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    buf = io.BytesIO()
    img.convert("RGB").save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


class Blitter:
    """Renders a persistent figure fast: the static parts (axes, ticks, labels, legend) are
    drawn once and cached; an update redraws only the ``animated`` artists over the cache.

    The cache is redrawn whenever ``key`` (axis limits, labels, units ...) changes.
    """

    #: how many static backgrounds are kept (a unit toggle goes back and forth between two)
    KEEP = 4

    def __init__(self, figure, animated):
        self.figure = figure
        self.animated = list(animated)
        for a in self.animated:
            a.set_animated(True)
        self._key = None
        self._background = None
        self._cache = {}
        self.full_draws = 0

    def static_key(self):
        return tuple((ax.get_xlim(), ax.get_ylim(), ax.get_xlabel(), ax.get_ylabel(),
                      ax.get_title(), ax.get_xscale(), ax.get_yscale())
                     for ax in self.figure.axes)

    def render(self, extra_key=(), state=None):
        """Draw and encode the figure. ``state`` (hashable: the inputs) lets a background drawn
        earlier for the same inputs be reused when the key comes back (a unit toggle there and
        back), never one drawn for other inputs."""
        canvas = self.figure.canvas
        key = (self.static_key(), extra_key)
        if key != self._key or self._background is None:
            cached = self._cache.get(key)
            if cached is not None and state is not None and cached[1] == state:
                self._background = cached[0]
                canvas.restore_region(self._background)
            else:
                canvas.draw()
                self._background = canvas.copy_from_bbox(self.figure.bbox)
                self._cache[key] = (self._background, state)
                while len(self._cache) > self.KEEP:
                    self._cache.pop(next(iter(self._cache)))
                self.full_draws += 1
            self._key = key
        else:
            canvas.restore_region(self._background)
        for a in self.animated:
            a.axes.draw_artist(a)
        return _encode(canvas)


_NICE = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)


def nice_ceil(x):
    """The next 'round' number at or above x > 0 (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10^n):
    axis limits that stay put while a slider moves a little."""
    if x <= 0:
        return 1.0
    e = math.floor(math.log10(x))
    m = x / 10**e
    return next(n for n in _NICE if n >= m - 1e-12) * 10**e


def decade_limits(lo, hi):
    """Whole decades enclosing [lo, hi] (for a log axis)."""
    lo, hi = max(lo, 1e-300), max(hi, 1e-300)
    return 10.0 ** math.floor(math.log10(lo)), 10.0 ** math.ceil(math.log10(hi))


def _new_figure(width, height, dpi=90):
    fig = Figure(figsize=(width, height), dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


# ---------------------------------------------------------------------------------------------
# controls

class NumberControl:
    """A slider with a typed readout and a unit label; ``value`` is in SI units.

    ``lo`` and ``hi`` bound the value (SI); ``steps`` gives the slider step per unit system
    (display units). A typed value outside the range is kept in the text box and reported by
    :meth:`si` as an :class:`InputError`, so the view can say what is wrong.

    The SI value is the control's one state: the slider and the text box only show it. Python
    never changes the grid (min, max, step) of a slider, nor the value of one that is shown (a
    browser clamps and snaps a slider whose min, max, step or value change, and sends the result
    back, late, as if the user had moved it): a new range or a value set from Python (typed in
    the box, loaded from a case) builds a new slider with its whole state at once and closes the
    old one. A unit toggle hides the slider of the old system and shows the other system's (kept
    hidden since the last toggle, its value set while it is hidden; built anew when there is
    none). Only the shown slider's messages are listened to, and only when they move it by at
    least half a step from where it last stood (less is the browser snapping it to its grid).
    """

    def __init__(self, name, label, kind, value, lo, hi, steps, units=INCH):
        self.name, self.label, self.kind = name, label, kind
        self.lo, self.hi = lo, hi
        self.steps = steps
        self.units = unit_system(units)
        self.reason = ""
        self._si = float(value)
        self._callbacks = []
        self._disabled = False
        self._syncing = False
        self.slider = None
        self._slider_units = self._slider_grid = None
        self._kept = {}         # unit system -> (hidden slider, its grid), for a toggle back
        self.text = widgets.FloatText(layout=widgets.Layout(width="95px"))
        self.unit_label = widgets.HTML(layout=widgets.Layout(width="60px"))
        self.name_label = widgets.HTML(layout=widgets.Layout(width="230px"))
        self.widget = widgets.HBox([self.name_label, self.text, self.unit_label])
        self.widget.add_class("ls-control")
        self.text.observe(self._from_text, names="value")
        self._show()

    # --- what the control shows
    def _display(self, si):
        return _round_display(self.units.to_display(si, self.kind))

    def _grid(self):
        """(min, max, step) of the slider in display units: a grid of whole steps in range."""
        lo, hi = self._display(self.lo), self._display(self.hi)
        step = self.steps[self.units.name]
        smin = _round_display(math.ceil(lo / step - 1e-9) * step)
        smax = _round_display(math.floor(hi / step + 1e-9) * step)
        if smax <= smin:
            smin, smax = lo, hi
        return smin, smax, step

    def _slider_position(self):
        smin, smax, _ = self._grid()
        return min(max(self._display(self._si), smin), smax)

    def _show(self, text=True, toggle=False):
        """Show the SI value in the current units: the slider, the text box, the labels.

        A new slider is built, except on a unit ``toggle`` back to a system whose slider is
        kept hidden with the same grid: that one is shown again (at the value's position) and
        the one of the other system is kept hidden, so a toggle there and back builds no
        widgets. Any other change (a value set from Python, a new range) builds a new slider
        and drops the kept ones."""
        grid, position = self._grid(), self._slider_position()
        slider = None
        kept = self._kept.pop(self.units.name, None)
        if toggle and kept is not None and kept[1] == grid:
            slider = kept[0]
            self._syncing = True
            try:
                if slider.value != position:
                    slider.value = position
                slider.disabled = self._disabled
            finally:
                self._syncing = False
            slider.layout.display = ""
        elif kept is not None:
            self._drop(kept[0])
        if slider is None:
            slider = widgets.FloatSlider(min=grid[0], max=grid[1], step=grid[2],
                                         value=position, readout=False,
                                         continuous_update=True, disabled=self._disabled,
                                         layout=widgets.Layout(width="230px"))
            slider.observe(self._from_slider, names="value")
        self._slider_at = slider.value
        old, old_units, old_grid = self.slider, self._slider_units, self._slider_grid
        self.slider, self._slider_units, self._slider_grid = slider, self.units.name, grid
        if old is not None and old is not slider:
            if toggle:                          # kept, hidden, for the way back
                old.layout.display = "none"
                self._kept[old_units] = (old, old_grid)
            else:
                self._drop(old)
        if not toggle:
            for units, (other, _) in list(self._kept.items()):
                self._drop(other)
                del self._kept[units]
        unit = self.units.label(self.kind)
        if text:
            self._show_text()
        self.unit_label.value = html.escape(unit)
        self.name_label.value = html.escape(f"{self.label}" + (f" [{unit}]" if unit else ""))
        sliders = {self._slider_units: slider, **{u: k[0] for u, k in self._kept.items()}}
        children = [self.name_label] + [sliders[u] for u in sorted(sliders)] + \
            [self.text, self.unit_label]
        if list(self.widget.children) != children:
            self.widget.children = children

    def _show_text(self):
        """The value in the text box (a change made here is not the user's)."""
        self._syncing = True
        try:
            self.text.value = self._display(self._si)
        finally:
            self._syncing = False

    def _drop(self, slider):
        slider.unobserve(self._from_slider, names="value")
        slider.close()

    # --- what the user does
    def _from_slider(self, change):
        if self._syncing or change["owner"] is not self.slider:
            return
        # the browser snaps a slider to its step grid (min + k·step); a move smaller than half a
        # step is that snapping, not the user, and must not change the value
        if abs(change["new"] - self._slider_at) < 0.5 * self.slider.step * (1 + 1e-9):
            return
        self._slider_at = change["new"]
        shown = _round_display(change["new"])
        self._set(self.units.from_display(shown, self.kind), shown=True)

    def _from_text(self, change):
        if self._syncing:
            return
        new = change["new"]
        if new is None or not math.isfinite(new):
            return
        if new == self._display(self._si):          # what is shown already
            return
        self._set(self.units.from_display(float(new), self.kind), typed=True)

    def _set(self, si, shown=False, typed=False):
        """Take ``si`` as the value and tell the observers. ``shown``: the slider shows it
        already (the user moved it), so only the box follows; otherwise a new slider shows it
        (and the box too, unless the user ``typed`` it there)."""
        old, self._si = self._si, float(si)
        if shown:
            self._show_text()
        else:
            self._show(text=not typed)
        if self._si != old:
            change = {"name": "value", "old": old, "new": self._si, "owner": self}
            for callback in list(self._callbacks):
                callback(change)

    def observe(self, callback):
        """Call ``callback(change)`` when the value changes (``change['new']`` in SI)."""
        self._callbacks.append(callback)

    # --- the view's side
    def set_units(self, units):
        """Show the control in another unit system; the value (SI) does not change."""
        units = unit_system(units)
        if units is not self.units:
            self.units = units
            self._show(toggle=True)

    @property
    def disabled(self):
        return self._disabled

    @disabled.setter
    def disabled(self, off):
        self._disabled = bool(off)
        self.slider.disabled = self.text.disabled = self._disabled

    def raw(self):
        """The value in SI, unchecked."""
        return self._si

    def si(self):
        """The value in SI, checked against the control's range."""
        x = self._si
        tol = 1e-9
        if not (math.isfinite(x) and self.lo - tol * abs(self.lo) <= x
                <= self.hi + tol * abs(self.hi)):
            unit = self.units.label(self.kind)
            lo, hi = self._display(self.lo), self._display(self.hi)
            raise InputError(self.label, self._display(x),
                             f"must lie between {fmt(lo)} and {fmt(hi)} {unit}".rstrip()
                             + self.reason, unit=unit)
        return x

    @property
    def value(self):
        return self.si()

    @value.setter
    def value(self, si):
        """Set in SI units (moves slider and readout; the view updates)."""
        self._set(si)

    def set_range(self, lo=None, hi=None, reason=""):
        """Change the bounds (SI), e.g. when another input bounds this one; clamps the value."""
        if (lo is None or lo == self.lo) and (hi is None or hi == self.hi):
            return
        si = self._si
        inside = self.lo * (1 - 1e-9) <= si <= self.hi * (1 + 1e-9) or self.lo == si
        if lo is not None:
            self.lo = lo
        if hi is not None:
            self.hi = hi
        self.reason = reason
        # a value inside the old range follows the moved bound; a typed value outside it is
        # left alone so that si() reports it
        if inside:
            self._si = min(max(si, self.lo), self.hi)
        self._show()


class ChoiceControl:
    """A drop-down (or toggle buttons) with a label; ``value`` is the chosen key."""

    def __init__(self, name, label, options, value, buttons=False):
        self.name, self.label, self.kind = name, label, None
        cls = widgets.ToggleButtons if buttons else widgets.Dropdown
        self.input = cls(options=options, value=value,
                         layout=widgets.Layout(width="auto" if buttons else "330px"))
        if buttons:
            self.input.style.button_width = "150px"
        self.name_label = widgets.HTML(html.escape(label), layout=widgets.Layout(width="230px"))
        self.widget = widgets.HBox([self.name_label, self.input])

    def observe(self, callback):
        self.input.observe(callback, names="value")

    def set_units(self, units):
        pass

    def si(self):
        return self.input.value

    @property
    def value(self):
        return self.input.value

    @value.setter
    def value(self, v):
        self.input.value = v


def _length(name, label, value, lo, hi, steps=(0.1, 1.0), units=INCH):
    return NumberControl(name, label, "length", value, lo, hi,
                         {"inch": steps[0], "metric": steps[1]}, units)


def _slug(text):
    """A file-name-safe version of ``text`` ('THK WTF2040-2' -> 'thk_wtf2040-2')."""
    t = re.sub(r"[^A-Za-z0-9.-]+", "_", str(text).strip()).strip("_.").lower()
    return re.sub(r"_+", "_", t) or "case"


#: characters a written file name may hold (anything else becomes '_')
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")
#: names Windows refuses whatever the suffix
_RESERVED = {"CON", "PRN", "AUX", "NUL"} | {f"{d}{i}" for d in ("COM", "LPT") for i in range(10)}


def safe_filename(name, suffix=".xlsx", default="workbook"):
    """A file name that can only land in the folder it is joined to: no folder part, no
    '..', only letters, digits, '.', '_' and '-', at most 120 characters before ``suffix``
    (always the suffix; a typed one is not doubled). ``default`` replaces a name that is
    empty once cleaned. '../../etc/passwd' -> 'etc_passwd.xlsx'."""
    base = str(name or "").strip()
    if base.lower().endswith(suffix.lower()):
        base = base[:-len(suffix)]
    base = _UNSAFE.sub("_", base)                 # slashes, spaces, colons, NULs ...
    base = re.sub(r"\.{2,}", ".", base)           # no '..'
    base = re.sub(r"_{2,}", "_", base).strip("._-")[:120].strip("._-") or default
    if base.split(".")[0].upper() in _RESERVED:
        base = "_" + base
    return base + suffix


def download_link(data, filename, mime, text=None, note=""):
    """HTML of a link that downloads ``data`` (bytes or text) as ``filename`` (an
    ``<a download>`` with a base64 data URI: no server route is needed, Voilà included)."""
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    href = f"data:{mime};base64," + base64.b64encode(raw).decode("ascii")
    size = f"{len(raw) / 1024:,.0f} kB" if len(raw) >= 1024 else f"{len(raw)} bytes"
    text = text or f"Download {filename}"
    return (f"<a class='ls-download' download='{html.escape(filename, quote=True)}' "
            f"href='{href}' style='display:inline-block;padding:4px 10px;margin:2px 8px 2px 0;"
            "border:1px solid #1565c0;border-radius:3px;background:#e3f2fd;color:#0d47a1;"
            f"font:13px sans-serif;text-decoration:none'>⬇ {html.escape(text)}</a>"
            f"<span class='ls-download-note' style='font:12px sans-serif;color:#555'>"
            f"{html.escape(size)}{'; ' + html.escape(note) if note else ''}</span>")


def link_bytes(link_html):
    """The bytes a :func:`download_link` downloads (for tests and tools)."""
    m = re.search(r"href='data:[^;]+;base64,([^']*)'", link_html)
    return base64.b64decode(m.group(1)) if m else None


XLSX_MIME = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"


class _Setting:
    """A value set from Python only (a test, a script): it has no widget, so nothing on the
    page can change it."""

    def __init__(self, value):
        self.value = value

    def __repr__(self):
        return f"_Setting({self.value!r})"


class ExportControl:
    """What a view hands over: the Excel workbook, the case file and the review report.

    A row of buttons ('Export to Excel (.xlsx)', 'Case file (.toml)', 'Review report
    (.html)'), the workbook's file name, an 'overwrite' tick box, a notes box for the report,
    a status line and one download link per file.

    ``spec`` is a callable that returns ``(axes, meta, candidates)`` for
    :func:`leadscrew.export.export_axes` from the view's current inputs; ``case`` one that
    returns the :class:`~leadscrew.cases.Case` of the current inputs; ``report`` one that
    takes the notes typed and returns the review report's HTML text. A workbook is written
    only into ``folder`` (the repository's ``out/``; a :class:`_Setting` that Python code
    may point elsewhere, and the page cannot: there is no folder box), under the file name
    typed, made safe by :func:`safe_filename`; ``export_axes`` writes a temporary file and
    renames it, so nothing half-written is left. An existing file is replaced only with
    'overwrite' ticked. After each export ``workbook_link`` offers the bytes written as a
    download; the case file and the report are never written on the server, only offered
    (``case_link``, ``report_link``). When ``watch`` (a widget, the view's results table)
    changes, the links say they were made from earlier inputs.

    An input the engine refuses, or an existing file, shows its message in ``status`` and
    writes nothing. ``path`` is the last workbook written, ``error`` the last message (None
    after a success).
    """

    def __init__(self, spec, filename, folder=None, case=None, report=None, watch=None):
        if folder is None:     # the repository's out/, as `make sheet` uses
            folder = data_dir().parent / "out"
        self.spec, self.case, self.report = spec, case, report
        self.folder = _Setting(Path(folder))
        self.path = None
        self.error = None
        self.button = widgets.Button(description="Export to Excel (.xlsx)",
                                     button_style="primary",
                                     tooltip="write the sizing workbook of these inputs and "
                                     "offer it as a download",
                                     layout=widgets.Layout(width="190px"))
        self.filename = widgets.Text(value=filename, description="file",
                                     layout=widgets.Layout(width="380px"))
        self.filename.style.description_width = "30px"
        self.overwrite = widgets.Checkbox(value=False, description="overwrite", indent=False,
                                          layout=widgets.Layout(width="100px"))
        self.case_button = widgets.Button(description="Case file (.toml)",
                                          tooltip="download the case file of these inputs",
                                          layout=widgets.Layout(width="190px"),
                                          disabled=case is None)
        self.report_button = widgets.Button(description="Review report (.html)",
                                            tooltip="a printable report: inputs, every check "
                                            "and its margin, plots, notes, sign-off",
                                            layout=widgets.Layout(width="190px"),
                                            disabled=report is None)
        self.notes = widgets.Textarea(value="", placeholder="notes for the review report "
                                      "(printed under Notes)",
                                      layout=widgets.Layout(width="580px", height="48px"))
        self.status = widgets.HTML()
        self.status.add_class("ls-export-status")
        self.workbook_link, self.case_link, self.report_link = (widgets.HTML()
                                                                for _ in range(3))
        for w, cls in ((self.workbook_link, "xlsx"), (self.case_link, "toml"),
                       (self.report_link, "html")):
            w.add_class("ls-link")
            w.add_class(f"ls-link-{cls}")
        self._links = {}           # link widget -> its fresh HTML
        self.output = widgets.Output()
        self.button.on_click(self._clicked)
        self.case_button.on_click(lambda b: self._run(self.case_file))
        self.report_button.on_click(lambda b: self._run(self.review))
        if watch is not None:
            watch.observe(self._inputs_changed, names="value")
        row = lambda *c: widgets.HBox(list(c), layout=widgets.Layout(  # noqa: E731
            flex_flow="row wrap", align_items="center"))
        self.widget = widgets.VBox([
            row(self.button, self.filename, self.overwrite),
            row(self.case_button, self.report_button),
            self.notes, self.status, self.workbook_link, self.case_link, self.report_link,
            self.output], layout=widgets.Layout(margin="10px 0 4px 0"))
        self.widget.add_class("ls-export")

    def _clicked(self, button=None):
        self._run(self.export)

    def _run(self, action):
        with self.output:
            action()

    def _fail(self, err):
        self.error = str(err)
        self.status.value = _message(html.escape(self.error))
        return None

    def _offer(self, widget, data, name, mime, what):
        stamp = datetime.datetime.now().strftime("%H:%M:%S")
        fresh = download_link(data, name, mime, note=f"{what} at {stamp}")
        self._links[widget] = fresh
        widget.value = fresh

    def _inputs_changed(self, change=None):
        for widget, fresh in self._links.items():
            if widget.value == fresh:
                widget.value = fresh + (
                    "<span style='font:12px sans-serif;color:#7a5200'> · ⚠ made from earlier "
                    "inputs: click again for the current ones</span>")

    def stem(self):
        """The safe file name without suffix (the case file and the report use it too)."""
        return safe_filename(self.filename.value)[:-len(".xlsx")]

    def target(self):
        """The file a click writes to (absolute): the safe file name inside ``folder``."""
        folder = Path(self.folder.value).expanduser().absolute()
        target = folder / safe_filename(self.filename.value)
        if target.parent != folder:          # cannot happen with a safe name; never write
            raise InputError("file", self.filename.value, "must be a plain file name")
        return target

    def export(self):
        """Write the workbook and offer it as a download; returns its path, or None with the
        message in ``status``."""
        try:
            target = self.target()
            if target.exists() and not self.overwrite.value:
                raise InputError("file", target.name, "already exists; tick 'overwrite' to "
                                 "replace it (nothing was written)")
            axes, meta, candidates = self.spec()
            target.parent.mkdir(parents=True, exist_ok=True)
            written = export_axes(target, axes, meta, candidates=candidates,
                                  overwrite=self.overwrite.value)
            data = Path(written).read_bytes()
        except (InputError, OSError) as err:
            return self._fail(err)
        self.error = None
        self.path = Path(written)
        typed = self.filename.value.strip()
        renamed = (f" (the name typed, <code>{html.escape(typed)}</code>, made safe)"
                   if typed != self.path.name else "")
        self.status.value = _message(
            f"wrote <code>{html.escape(self.path.name)}</code>{renamed} into the workbook's "
            "output folder; download it with the link below", ok=True)
        self._offer(self.workbook_link, data, self.path.name, XLSX_MIME, "exported")
        return self.path

    def case_file(self):
        """Offer the case file (.toml) of the current inputs; returns its text, or None with
        the message in ``status``."""
        from .cases import dumps_case
        try:
            text = dumps_case(self.case())
        except InputError as err:
            return self._fail(err)
        self.error = None
        name = self.stem() + ".toml"
        self.status.value = _message(f"case file <code>{html.escape(name)}</code> ready: "
                                     "download it with the link below", ok=True)
        self._offer(self.case_link, text, name, "application/toml", "made")
        return text

    def review(self):
        """Offer the review report (.html) of the current inputs; returns its HTML text, or
        None with the message in ``status``."""
        try:
            text = self.report(self.notes.value)
        except InputError as err:
            return self._fail(err)
        self.error = None
        name = self.stem() + "-review.html"
        self.status.value = _message(
            f"review report <code>{html.escape(name)}</code> ready: download it with the link "
            "below, open it in a browser and print it (or save it as PDF)", ok=True)
        self._offer(self.report_link, text, name, "text/html", "made")
        return text


def _case_from_spec(axes, meta):
    """A :class:`~leadscrew.cases.Case` from what :func:`export_axes` takes: ``axes``
    ``{name: (axis, profile, screw, installation, motor, requirements)}`` and ``meta``."""
    machine = bool(meta.get("machine")) or len(axes) > 1
    cases = {}
    for name, (axis, profile, screw, inst, motor, req) in axes.items():
        key = name if machine else "main"
        cases[key] = AxisCase(key, axis, profile, inst, motor, req, screw)
    date = meta.get("date") or None
    if isinstance(date, str):
        try:
            date = datetime.date.fromisoformat(date)
        except ValueError:
            pass
    return Case(name=meta.get("name") or "case", axes=cases, revision=meta.get("revision", ""),
                date=date, units=meta.get("units", "metric"), notes=meta.get("notes", ""),
                machine=machine)


def _input_text(x):
    """A control's value as the box shows it (6 significant digits), thousands grouped."""
    return f"{_round_display(x):,.6g}"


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
    figsize = (8.0, 3.8)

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
            self.figure = _new_figure(*self.figsize)
            # show the PNG at its own pixel size (no blurry up-scaling in the browser)
            self.image.layout.width = f"{int(self.figure.get_figwidth() * self.figure.dpi)}px"
            self._build_plot()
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

    def _extra_widgets(self):
        return []

    # --- the export button (a view that defines export_objects gets one)
    #: what the exported case assumes for the inputs this section has no controls for
    export_notes = ""

    def export_objects(self, x):
        """``(axis, profile, screw, installation, motor, requirements)`` of the case the
        controls describe (SI inputs ``x``); :attr:`export_notes` documents the defaults."""
        raise NotImplementedError

    def export_filename(self):
        return _slug(self.title) + ".xlsx"

    def export_spec(self):
        """``(axes, meta, candidates)`` for :func:`leadscrew.export.export_axes`: the case as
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
        return _case_from_spec(axes, meta)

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
        controls = widgets.VBox([self.unit_toggle] + [c.widget for c in self.controls.values()])
        left = widgets.VBox([controls] + self._extra_widgets())
        return widgets.VBox([
            widgets.HBox([left], layout=widgets.Layout(flex_flow="row wrap")),
            self.message, self.image, self.table] + self._export_widgets() + [self.output])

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
            self.units = unit_system(name)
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
            self.message.value = _message(html.escape(self.error) + " — the "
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
        if c is None:
            c = next((x for x in self.controls.values()
                      if getattr(x, "engine_name", None) == err.parameter), None)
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
                             f"src='data:image/png;base64,{_snapshot_png(img.value)}'></div>")
        parts.append(_inline_table_css(self.render_rows(self._rows)))
        return "<div>" + "".join(parts) + "</div>"


def _snapshot_png(png):
    """A saved picture of a plot: the PNG re-encoded with a 128-colour palette (about a
    quarter of the size; it is stored in the notebook), base64 text."""
    img = PILImage.open(io.BytesIO(png)).convert("RGB").quantize(colors=128)
    buf = io.BytesIO()
    img.save(buf, format="PNG", optimize=True)
    return base64.b64encode(buf.getvalue()).decode("ascii")


#: the inline styles of :data:`_TABLE_CSS` for HTML that is shown without its style sheet
_INLINE = {
    "table": "border-collapse:collapse;font:13px/1.35 sans-serif",
    "th": "background:#34495e;color:#fff;padding:3px 8px;text-align:left",
    "td": "border-bottom:1px solid #ddd;padding:2px 8px;text-align:left",
    "td.num": "text-align:right;font-family:monospace",
    "td.pass": "background:#c8e6c9;color:#1b5e20;font-weight:bold;text-align:center",
    "td.fail": "background:#ffcdd2;color:#b71c1c;font-weight:bold;text-align:center",
    "tr.input": "background:#f3f5f7;color:#333",
    "tr.section": "background:#e8ecef;font-weight:bold",
    "tr.governing": "background:#fff3b0;font-weight:bold",
    "tr.chosen": "background:#e3f2fd",
    "caption": "caption-side:top;text-align:left;font:bold 13px sans-serif;padding:6px 0 3px",
}


def _inline_table_css(text):
    """A results table of :func:`render_table` with its classes written as inline styles (a
    notebook's HTML sanitizer drops ``<style>`` blocks but keeps ``style`` attributes)."""
    text = re.sub(r"<style>.*?</style>", "", text, flags=re.S)

    def tag(m):
        name, classes = m.group(1), (m.group(3) or "").split()
        style = ";".join(filter(None, [_INLINE.get(name, "")]
                                + [_INLINE.get(f"{name}.{c}", "") for c in classes]))
        return f"<{name}" + (f" style='{style}'" if style else "") + m.group(4) + ">"

    return re.sub(r"<(table|tr|th|td|caption)(\s+class='([^']*)')?([^>]*)>", tag, text)


# ---------------------------------------------------------------------------------------------
# the end-support schematic

def _fixed_symbol(ax, x, side):
    """Two bearing blocks and a hatched wall: a moment-resisting (fixed) support at x."""
    s = -1 if side == "left" else 1
    for dx in (0.0, 0.035):
        ax.add_patch(Rectangle((x + s * dx - 0.015, -0.11), 0.03, 0.22, fc="#90a4ae", ec="k",
                               lw=0.8))
    wall = x + s * 0.07
    ax.add_patch(Rectangle((wall - 0.01 if s > 0 else wall - 0.02, -0.22), 0.03, 0.44,
                           fc="none", ec="k", hatch="////", lw=0.8))


def _supported_symbol(ax, x):
    """A triangle on a hatched ground: a simple (pinned) support at x."""
    ax.add_patch(Polygon([[x, -0.035], [x - 0.04, -0.16], [x + 0.04, -0.16]], closed=True,
                         fc="#ffe0b2", ec="k", lw=0.8))
    ax.add_patch(Rectangle((x - 0.06, -0.2), 0.12, 0.04, fc="none", ec="k", hatch="////",
                           lw=0.6))


#: what the schematic's dimension L measures: the column length (01, buckling) or the span
#: between the bearings (02, critical speed); written under the screw
SCHEMATIC_DIMENSIONS = {"nut": "L = nut to bearing", "span": "L = between the bearings"}


def draw_supports(ax, case, nut=None, length_label="L", dimension="nut"):
    """Draw a screw span with the symbols of an end-support ``case`` on an axes.

    ``nut`` (0..1) places the nut at that fraction of the span from the left bearing.
    ``dimension`` says what L measures: 'nut' dims the column length from the load-carrying
    (left) bearing to the nut (buckling); 'span' dims the whole length between the two bearings
    (critical speed), wherever the nut is.
    """
    if dimension not in SCHEMATIC_DIMENSIONS:
        raise ValueError(f"dimension must be one of {sorted(SCHEMATIC_DIMENSIONS)}, "
                         f"got {dimension!r}")
    case = supports.end_supports(case)
    left, right = case.split("-")
    ax.clear()
    ax.set_xlim(-0.12, 1.12)
    ax.set_ylim(-0.3, 0.3)
    ax.set_axis_off()
    ax.add_patch(Rectangle((0.0, -0.03), 1.0 if right != "free" else 1.04, 0.06, fc="#cfd8dc",
                           ec="k", lw=0.8))
    for xi in np.linspace(0.02, 0.98, 40):
        ax.plot([xi, xi + 0.015], [-0.03, 0.03], color="#78909c", lw=0.5)
    for end, x, side in ((left, 0.0, "left"), (right, 1.0, "right")):
        if end == "fixed":
            _fixed_symbol(ax, x, side)
        elif end == "supported":
            _supported_symbol(ax, x)
    nut_patch = Rectangle((0.5 - 0.04, -0.07), 0.08, 0.14, fc="#ffca28", ec="k", lw=0.8)
    ax.add_patch(nut_patch)
    ax.set_title(SUPPORT_LABELS[case], fontsize=10)
    meaning = SCHEMATIC_DIMENSIONS[dimension]
    if dimension == "span" and right == "free":
        meaning = "L = bearing to free end"
    ax.text(0.5, -0.29, meaning, ha="center", va="bottom", fontsize=8, color="#333")
    if dimension == "span":
        # bearing to bearing (a fixed-free screw: the bearing to its free end)
        end = 1.04 if right == "free" else 1.0
        dim, = ax.plot([0, end], [0.17, 0.17], color="k", lw=0.8, marker="|")
        text = ax.text(end / 2, 0.2, length_label, ha="center", va="bottom", fontsize=9)
        artists = {"nut": nut_patch, "span": dim, "span_label": text}
        if nut is not None:
            nut_patch.set_x(float(min(max(nut, 0.0), 1.0)) - 0.04)
        return artists
    dim, = ax.plot([0, 0.5], [0.17, 0.17], color="k", lw=0.8, marker="|")
    text = ax.text(0.25, 0.2, length_label, ha="center", va="bottom", fontsize=9)
    artists = {"nut": nut_patch, "dimension": dim, "label": text}
    if nut is not None:
        place_nut(artists, nut)
    return artists


def place_nut(artists, fraction):
    f = float(min(max(fraction, 0.0), 1.0))
    artists["nut"].set_x(f - 0.04)
    artists["dimension"].set_data([0, f], [0.17, 0.17])
    artists["label"].set_x(f / 2)


class _SchematicMixin:
    """A small end-support schematic beside the controls, redrawn when the case changes."""

    #: what the schematic's L measures (:data:`SCHEMATIC_DIMENSIONS`): the nut-to-bearing
    #: column length by default; a view of the span between the bearings sets 'span'
    schematic_dimension = "nut"

    def _build_schematic(self, length_label):
        self.schematic = _new_figure(3.4, 1.3, dpi=90)
        self.schematic.subplots_adjust(0, 0, 1, 0.8)
        self._sax = self.schematic.add_subplot()
        self._length_label = length_label
        self._schem_case = None
        self._schem_nut = None
        self.schematic_image = widgets.Image(format="png", layout=widgets.Layout(width="310px"))

    def _update_schematic(self, case, fraction):
        if case != self._schem_case:
            self._schem_artists = draw_supports(self._sax, case, fraction, self._length_label,
                                                dimension=self.schematic_dimension)
            self._schem_blitter = Blitter(self.schematic, self._schem_artists.values())
            self._schem_case, self._schem_nut = case, None
        if fraction != self._schem_nut:
            if "dimension" in self._schem_artists:
                place_nut(self._schem_artists, fraction)
            else:                       # L is the span: only the nut moves
                self._schem_artists["nut"].set_x(float(min(max(fraction, 0.0), 1.0)) - 0.04)
            self._schem_nut = fraction
            self.schematic_image.value = self._schem_blitter.render(case)

    def _extra_widgets(self):
        return [self.schematic_image]

    def _layout(self):
        controls = widgets.VBox([self.unit_toggle] + [c.widget for c in self.controls.values()])
        return widgets.VBox([
            widgets.HBox([controls, self.schematic_image],
                         layout=widgets.Layout(flex_flow="row wrap", align_items="center")),
            self.message, self.image, self.table] + self._export_widgets() + [self.output])


# --- what a section's export assumes for the inputs it has no controls for

#: moving mass of a section's exported axis [kg]: small, so that inertia adds almost nothing
EXPORT_MASS = 1.0
#: a slow move: 10 mm/s, 0.1 m/s² (inertia 0.1 N on EXPORT_MASS)
SLOW_SPEED, SLOW_ACCELERATION = 10 * mm, 0.1
#: screw used where a section has no screw geometry (04 backlash, 03 accuracy)
EXPORT_SCREW = "HIWIN R20-10K3-FSCDIN"


def _slow_move(stroke):
    """A slow round trip over ``stroke`` [m]: thrust and positioning, no dynamics."""
    return MoveProfile(stroke=stroke, speed=SLOW_SPEED, acceleration=SLOW_ACCELERATION)


def _move_at(stroke, speed_):
    """A round trip over ``stroke`` that reaches ``speed_``: each ramp takes 5 % of the stroke
    (acceleration v²/(0.1·stroke)), so the top speed is the section's speed."""
    return MoveProfile(stroke=stroke, speed=speed_, acceleration=speed_**2 / (0.1 * stroke))


def _thread(root, lead, length, **kw):
    """A generic single-start Acme thread: nominal diameter = root + lead (thread depth half
    the pitch on each side)."""
    kw.setdefault("friction", None if "efficiency" in kw else THREAD_FRICTION)
    return Screw(kind="acme", designation="generic Acme thread (from the view)",
                 nominal_diameter=root + lead, root_diameter=root, lead=lead, length=length,
                 **kw)


def _placeholder_ball(root, lead, length, peak, ball_center=None, **kw):
    """A ball screw whose ratings the section does not know: C0a = Ca = the static rating the
    required static safety needs at ``peak`` (so the static check passes at 0 % margin).
    They are placeholders: enter the maker's ratings in the workbook."""
    need = Requirements().static_safety * max(peak, 1.0)
    D = ball_center if ball_center is not None else root + lead
    return Screw(kind="ball", designation="ball screw (ratings are placeholders)",
                 nominal_diameter=D, root_diameter=root, lead=lead, length=length,
                 ball_center_diameter=D, dynamic_rating=need, static_rating=need, **kw)


def _export_screw(length, **overrides):
    return replace(catalogue_screw(EXPORT_SCREW, length), **overrides)


def _conventions_for(kind):
    return [(f"{c}", c) for c in supports.conventions(kind)]


def _support_choice(value="fixed-supported"):
    return ChoiceControl("supports", "end supports",
                         [(SUPPORT_LABELS[c], c) for c in supports.SUPPORT_CASES], value)


def _length_grid(lo, hi, n=200):
    return np.linspace(lo, hi, n)


# ---------------------------------------------------------------------------------------------
# 01 thrust

class ThrustView(_SchematicMixin, SectionView):
    """Column buckling, root strength, Acme nut rating and drive torque (article: Thrust)."""

    title = "Thrust"
    figsize = (8.0, 3.9)

    def _build_controls(self):
        u = self.units
        self.add(_length("root_diameter", "root diameter d", 0.75 * inch, 0.1 * inch, 3 * inch,
                         (0.01, 0.5), u))
        self.add(_length("screw_length", "screw length", 48 * inch, 4 * inch, 200 * inch,
                         (0.5, 10), u))
        self.add(_length("length", "nut-to-bearing length L", 40 * inch, 2 * inch, 200 * inch,
                         (0.5, 10), u))
        self.add(_support_choice())
        self.add(ChoiceControl("convention", "end-fixity factors", _conventions_for("buckling"),
                               "article"))
        self.add(NumberControl("continuous", "continuous (RMS) thrust", "force", 100 * lbf,
                               1 * lbf, 10_000 * lbf, {"inch": 10, "metric": 50}, u))
        self.add(NumberControl("peak", "peak thrust", "force", 300 * lbf, 1 * lbf,
                               20_000 * lbf, {"inch": 10, "metric": 50}, u))
        self.add(NumberControl("safety_factor", "safety factor on buckling S", "ratio", 2.0, 1.0,
                               5.0, {"inch": 0.1, "metric": 0.1}, u))
        self.add(ChoiceControl("nut", "nut", [("ball nut (rated by its maker)", "ball"),
                                              ("Acme, resin nut", "resin"),
                                              ("Acme, bronze nut", "bronze")], "bronze"))
        self.add(_length("lead", "lead l", 0.2 * inch, 0.02 * inch, 1.0 * inch, (0.01, 0.5), u))
        self.add(NumberControl("efficiency", "efficiency η", "percent", 0.40, 0.05, 0.95,
                               {"inch": 1, "metric": 1}, u))
        self.add(NumberControl("motor_torque", "motor torque available", "torque",
                               30 * lbf_in, 0.5 * lbf_in, 500 * lbf_in,
                               {"inch": 0.5, "metric": 0.05}, u))
        self._build_schematic("L")

    def _limits(self):
        c = self.controls
        screw = c["screw_length"].raw()
        c["length"].set_range(hi=screw, reason=" (the screw length)")
        cont = c["continuous"].raw()
        c["peak"].set_range(lo=cont, hi=max(20_000 * lbf, 5 * cont),
                            reason=" (peak thrust is at least the continuous thrust)")

    def compute(self, x):
        d, L, case, conv = x["root_diameter"], x["length"], x["supports"], x["convention"]
        r = {
            "factor": supports.end_fixity_factor(case, "buckling", conv),
            "buckling": thrust.buckling_load_article(d, L, case, convention=conv),
            "permissible": thrust.buckling_load_article(d, L, case, convention=conv,
                                                        safety_factor=x["safety_factor"]),
            "euler": thrust.buckling_load_euler(d, L, case),
            "root": thrust.root_section_load(d),
            "torque_cont": thrust.drive_torque(x["continuous"], x["lead"], x["efficiency"]),
            "torque_text": thrust.drive_torque_article_text(x["continuous"], x["lead"],
                                                            x["efficiency"]),
            "torque_peak": thrust.drive_torque(x["peak"], x["lead"], x["efficiency"]),
            "nut_rating": None if x["nut"] == "ball" else thrust.acme_nut_rating(x["nut"]),
        }
        lengths = _length_grid(self.controls["length"].lo, x["screw_length"])
        r["lengths"] = lengths
        r["curves"] = {s: thrust.buckling_load_article(d, lengths, s, convention=conv,
                                                       safety_factor=x["safety_factor"])
                       for s in supports.SUPPORT_CASES
                       if s in supports.convention_table("buckling")[conv]}
        return r

    def make_rows(self, x, r):
        S = x["safety_factor"]
        rows = [
            Row("root diameter d", x["root_diameter"], "length", role="input"),
            Row("nut-to-bearing length L", x["length"], "length", role="input"),
            Row("peak thrust", x["peak"], "force", role="input"),
            Row("continuous thrust", x["continuous"], "force", role="input"),
            Row(f"end-fixity factor Fc ({x['convention']})", r["factor"], "ratio"),
            Row("theoretical buckling load Pcr", r["buckling"], "force",
                note="14.03e6·Fc·d⁴/L²"),
            Row(f"peak thrust vs Pcr/S (S = {S:.3g})", x["peak"], "force", r["permissible"],
                note="column must not buckle"),
            Row("peak thrust vs root-section load", x["peak"], "force", r["root"],
                note="147 MPa on πd²/4 (tension and compression)"),
        ]
        if r["nut_rating"] is not None:
            rows.append(Row(f"continuous thrust vs {x['nut']} nut rating", x["continuous"],
                            "force", r["nut_rating"], note="on the 1-in, 0.125-in-lead Acme"))
        rows += [
            Row("Euler buckling load, exact factors", r["euler"], "force",
                note="π³E·d⁴/64 with the steel modulus"),
            Row("drive torque at continuous thrust", r["torque_cont"], "torque",
                note="F·l/(2π·η)"),
            Row("  … by the article's printed formula", r["torque_text"], "torque",
                note="F·l/(2η): π times too large"),
            Row("drive torque at peak thrust", r["torque_peak"], "torque", x["motor_torque"],
                note="motor must supply it"),
        ]
        return rows

    export_notes = (
        "Exported from the thrust view. A slow horizontal move (1 kg, 10 mm/s, 0.1 m/s²) over "
        "the nut-to-bearing length carries the thrust as an external force: the peak thrust "
        "while accelerating out, the continuous thrust for the rest of the outbound move, none "
        "on the way back. Thread: single-start Acme, nominal = root + lead, the view's "
        "efficiency and nut rating. Ball nut: its ratings are placeholders (C0a = Ca = 2 x "
        "peak thrust). Bearings at the screw's ends (critical-speed span = screw length), "
        "both spans on the chosen supports. Motor: the torque available as its peak torque, "
        "rotor inertia unknown (0).")

    def export_objects(self, x):
        peak, cont = x["peak"], x["continuous"]
        axis = Axis(mass=EXPORT_MASS, external_force={
            "out accelerate": peak, "out run": cont, "out decelerate": cont})
        length = x["screw_length"]
        if x["nut"] == "ball":
            screw = _placeholder_ball(x["root_diameter"], x["lead"], length, peak,
                                      efficiency=x["efficiency"])
        else:
            screw = _thread(x["root_diameter"], x["lead"], length, efficiency=x["efficiency"],
                            nut_rating=thrust.acme_nut_rating(x["nut"]), nut_material=x["nut"])
        inst = Installation(buckling_length=x["length"], speed_span=length,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            convention=x["convention"], buckling_safety=x["safety_factor"])
        motor = Motor(rotor_inertia=0.0, peak_torque=x["motor_torque"])
        return axis, _slow_move(x["length"]), screw, inst, motor, Requirements()

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.1, right=0.72, top=0.9, bottom=0.14)
        ax = self.ax = fig.add_subplot()
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        for s in supports.SUPPORT_CASES:
            self.lines[s], = ax.plot([], [], color=CASE_COLOURS[s], label=SUPPORT_LABELS[s])
        self.lines["thrust"] = ax.axhline(1.0, color="k", ls="--", lw=1,
                                          label="demand: peak thrust")
        # demand against capacity at your L, as in 02: the circle (demand) must stay below
        # the thick curve; lines['point'] is the capacity on the chosen curve at your L
        self.lines["demand"] = point_marker(ax, "operating point:\npeak thrust at your L")
        self.lines["point"], = ax.plot([], [], "D", ms=5, color="k",
                                       label="capacity at your L")
        legend = side_legend(ax)
        legend.set_title("capacity Pcr/S (thick: yours)", prop={"size": 8})
        legend.set_alignment("left")
        ax.set_title("Permissible column load Pcr/S against length", fontsize=10)

    def draw(self, x, r):
        ax, u = self.ax, self.units
        L = u.to_display(r["lengths"], "length")
        allv = []
        for s in supports.SUPPORT_CASES:
            line = self.lines[s]
            if s in r["curves"]:
                y = u.to_display(r["curves"][s], "force")
                line.set_data(L, y)
                allv.append(y)
            else:
                line.set_data([], [])
            line.set_linewidth(3.0 if s == x["supports"] else 1.2)
        peak = u.to_display(x["peak"], "force")
        self.lines["thrust"].set_ydata([peak, peak])
        self.lines["point"].set_data([u.to_display(x["length"], "length")],
                                     [u.to_display(r["permissible"], "force")])
        self.lines["demand"].set_data([u.to_display(x["length"], "length")], [peak])
        ax.set_xlim(0, nice_ceil(L[-1]))
        op = u.to_display(r["permissible"], "force")
        low = min(min(float(y.min()) for y in allv), peak, op)
        high = min(max(float(y.max()) for y in allv), 100 * max(peak, op))
        ax.set_ylim(*decade_limits(low, high))
        ax.set_xlabel(f"nut-to-bearing length L [{u.label('length')}]")
        ax.set_ylabel(f"Pcr / S [{u.label('force')}]")
        self._update_schematic(x["supports"], x["length"] / x["screw_length"])


# ---------------------------------------------------------------------------------------------
# 02 speed

class SpeedView(_SchematicMixin, SectionView):
    """Screw speed, critical speed and the 80 % rule, and the ball-nut DN limit (article:
    Speed)."""

    title = "Speed"
    schematic_dimension = "span"     # L is the critical-speed span, bearing to bearing

    def _build_controls(self):
        u = self.units
        self.add(_length("root_diameter", "root diameter d", 0.75 * inch, 0.1 * inch, 3 * inch,
                         (0.01, 0.5), u))
        self.add(_length("span", "length between bearings L", 48 * inch, 4 * inch, 200 * inch,
                         (0.5, 10), u))
        self.add(_support_choice())
        self.add(ChoiceControl("convention", "end-fixity factors",
                               _conventions_for("critical_speed"), "article"))
        self.add(NumberControl("velocity", "linear speed v", "linear_speed", 4 * in_s,
                               0.1 * in_s, 80 * in_s, {"inch": 0.1, "metric": 5}, u))
        self.add(_length("lead", "lead l", 0.2 * inch, 0.02 * inch, 2.0 * inch, (0.01, 0.5), u))
        self.add(ChoiceControl("nut", "nut (DN limit, mm·rpm)",
                               [("Acme / trapezoidal: no DN limit", "none")]
                               + [(f"ball nut, {k}: {v:,}", k) for k, v in
                                  speed.DN_LIMITS.items()], "rolled"))
        self.add(_length("ball_diameter", "ball-centre diameter D", 0.85 * inch, 0.1 * inch,
                         3.5 * inch, (0.01, 0.5), u))
        self._build_schematic("L")

    def _limits(self):
        d = self.controls["root_diameter"].raw()
        self.controls["ball_diameter"].set_range(
            lo=d, reason=" (the ball-centre diameter exceeds the root diameter)")

    def compute(self, x):
        d, L, case, conv = x["root_diameter"], x["span"], x["supports"], x["convention"]
        crit = speed.critical_speed_article(d, L, case, convention=conv)
        dn = None if x["nut"] == "none" else speed.dn_speed_limit(x["ball_diameter"], x["nut"])
        lengths = _length_grid(self.controls["span"].lo, self.controls["span"].hi)
        crit_curve = speed.critical_speed_article(d, lengths, case, convention=conv)
        return {
            "factor": supports.end_fixity_factor(case, "critical_speed", conv),
            "critical": crit,
            "allowable": speed.allowable_speed(crit),
            "dn": dn,
            "permissible": speed.permissible_speed(crit, dn),
            "required": speed.screw_speed(x["velocity"], x["lead"]),
            "lengths": lengths,
            "critical_curve": crit_curve,
            "allowable_curve": speed.allowable_speed(crit_curve),
            "permissible_curve": speed.permissible_speed(crit_curve, dn),
        }

    def make_rows(self, x, r):
        rows = [
            Row("root diameter d", x["root_diameter"], "length", role="input"),
            Row("length between bearings L", x["span"], "length", role="input"),
            Row("linear speed v", x["velocity"], "linear_speed", role="input"),
            Row("lead l", x["lead"], "length", role="input"),
            Row(f"end-fixity factor Fc ({x['convention']})", r["factor"], "ratio"),
            Row("critical speed Nc", r["critical"], "speed", note="4.76e6·d·Fc/L²"),
            Row(f"allowable speed {speed.SPEED_MARGIN:.0%} of Nc", r["allowable"], "speed",
                note="the 80 % rule"),
        ]
        if r["dn"] is not None:
            rows.append(Row("DN speed limit of the ball nut", r["dn"], "speed",
                            note=f"{speed.DN_LIMITS[x['nut']]:,} mm·rpm / D"))
        rows.append(Row("screw speed needed vs permissible", r["required"], "speed",
                        r["permissible"], note="rpm = 60·v/l"))
        return rows

    export_notes = (
        "Exported from the speed view. A 1 kg horizontal axis, no process force, moves over 90 % "
        "of the length between bearings at the view's linear speed (each ramp 5 % of the "
        "stroke). Both spans are the length between bearings on the chosen supports. No ball "
        "nut: a single-start Acme thread, nominal = root + lead, friction 0.15. Ball nut: the "
        "ball-centre diameter and DN value of the view; its load ratings are placeholders "
        "(C0a = Ca = 2 x peak force).")

    def export_objects(self, x):
        span = x["span"]
        if x["nut"] == "none":
            screw = _thread(x["root_diameter"], x["lead"], span)
        else:
            screw = _placeholder_ball(x["root_diameter"], x["lead"], span, 0.0,
                                      ball_center=x["ball_diameter"],
                                      dn_limit=speed.DN_LIMITS[x["nut"]])
        inst = Installation(buckling_length=span, speed_span=span,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            convention=x["convention"])
        return (Axis(mass=EXPORT_MASS), _move_at(0.9 * span, x["velocity"]), screw, inst, None,
                Requirements())

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.1, right=0.72, top=0.9, bottom=0.14)
        ax = self.ax = fig.add_subplot()
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        self.lines["critical"], = ax.plot([], [], color="0.5", ls=":", label="critical speed Nc")
        self.lines["allowable"], = ax.plot([], [], color="#1f77b4", ls="--",
                                           label=f"{speed.SPEED_MARGIN:.0%} of Nc")
        self.lines["dn"] = ax.axhline(1.0, color="#d62728", ls="-.", lw=1.2, label="DN limit")
        self.lines["permissible"], = ax.plot([], [], color="#2ca02c", lw=3, alpha=0.7,
                                             label="capacity: permissible speed")
        self.lines["need"] = ax.axhline(1.0, color="k", ls="--", lw=1,
                                        label="demand: screw speed needed")
        # demand against capacity at your L, as in 01: the circle (demand) must stay below
        # the thick curve
        self.lines["point"] = point_marker(ax, "operating point:\nspeed needed at your L")
        self.lines["capacity"], = ax.plot([], [], "D", ms=5, color="k",
                                          label="capacity at your L")
        side_legend(ax)
        ax.set_title("Permissible screw speed against length between bearings", fontsize=10)

    def draw(self, x, r):
        ax, u = self.ax, self.units
        L = u.to_display(r["lengths"], "length")
        to = lambda v: u.to_display(v, "speed")  # noqa: E731
        self.lines["critical"].set_data(L, to(r["critical_curve"]))
        self.lines["allowable"].set_data(L, to(r["allowable_curve"]))
        self.lines["permissible"].set_data(L, to(r["permissible_curve"]))
        if r["dn"] is None:
            self.lines["dn"].set_visible(False)
        else:
            self.lines["dn"].set_visible(True)
            self.lines["dn"].set_ydata([to(r["dn"])] * 2)
        req = to(r["required"])
        span = u.to_display(x["span"], "length")
        self.lines["point"].set_data([span], [req])
        self.lines["need"].set_ydata([req, req])
        self.lines["capacity"].set_data([span], [to(r["permissible"])])
        ax.set_xlim(0, nice_ceil(L[-1]))
        ax.set_ylim(*decade_limits(max(min(to(r["permissible_curve"]).min(), req), 1.0),
                                   max(to(r["critical_curve"]).max(), req)))
        ax.set_xlabel(f"length between bearings L [{u.label('length')}]")
        ax.set_ylabel(f"screw speed [{u.label('speed')}]")
        self._update_schematic(x["supports"], 0.5)


# ---------------------------------------------------------------------------------------------
# 03 accuracy

def grade_key(grade, family):
    """(standard, grade) of a lead-accuracy class whose standard starts with ``family``
    ('ISO', 'JIS'), as spelled in ``data/lead_accuracy.csv``."""
    keys = [k for k in accuracy.accuracy_classes() if k[1] == str(grade)
            and k[0].replace(" ", "").startswith(family.replace(" ", ""))]
    if not keys:
        raise InputError("grade", f"{family} {grade}", "is not in data/lead_accuracy.csv")
    return keys[0]


def _grade_options():
    try:
        classes = accuracy.accuracy_classes()
    except InputError:
        return [("ISO 3408-3 class 7", ("ISO 3408-3", "7"))]
    out = []
    for (std, grade), rows in classes.items():
        kinds = "/".join(sorted({r["kind"] for r in rows}))
        out.append((f"{std} {grade} ({kinds})", (std, grade)))
    return out


class AccuracyView(SectionView):
    """Accuracy and repeatability: an error budget over the travel (article: Accuracy)."""

    title = "Accuracy and repeatability"
    figsize = (8.0, 3.8)

    def _build_controls(self):
        u = self.units
        opts = _grade_options()
        default = next((v for _, v in opts if v[1] == "7" and v[0].startswith("ISO")),
                       opts[0][1])
        self.add(_length("travel", "useful travel", 1000 * mm, 50 * mm, 4000 * mm, (0.5, 10), u))
        self.add(ChoiceControl("grade", "lead-accuracy class", opts, default))
        self.add(NumberControl("delta_t", "screw temperature rise ΔT", "temperature_difference",
                               2.0, 0.0, 20.0, {"inch": 0.5, "metric": 0.5}, u))
        self.add(NumberControl("axial_force", "axial force while positioning", "force",
                               100 * N, 0.0, 10_000 * N, {"inch": 5, "metric": 10}, u))
        self.add(NumberControl("stiffness", "axial stiffness of the axis", "stiffness",
                               200 * N / um, 10 * N / um, 2000 * N / um,
                               {"inch": 10_000, "metric": 10}, u))
        self.add(NumberControl("backlash", "backlash b", "small_length", 10 * um, 0.0, 500 * um,
                               {"inch": 0.0001, "metric": 1}, u))
        self.add(NumberControl("repeatability", "unidirectional repeatability", "small_length",
                               5 * um, 0.0, 100 * um, {"inch": 0.0001, "metric": 1}, u))
        self.add(NumberControl("need_accuracy", "required accuracy", "small_length", 200 * um,
                               1 * um, 2000 * um, {"inch": 0.0005, "metric": 5}, u))
        self.add(NumberControl("need_repeat", "required bidirectional repeatability",
                               "small_length", 25 * um, 1 * um, 500 * um,
                               {"inch": 0.0001, "metric": 1}, u))

    def compute(self, x):
        std, grade = x["grade"]
        b = accuracy.error_budget(x["travel"], grade, standard=std, delta_t=x["delta_t"],
                                  axial_force=x["axial_force"], stiffness=x["stiffness"],
                                  backlash=x["backlash"], repeatability=x["repeatability"])
        return {"budget": b, "summary": b.summary()}

    def make_rows(self, x, r):
        s = r["summary"]
        return [
            Row("useful travel", x["travel"], "length", role="input"),
            Row("lead deviation over the travel", s["lead deviation"], "small_length",
                note=f"{x['grade'][0]} {x['grade'][1]}"),
            Row("thermal growth at the end", s["thermal growth"], "small_length",
                note="α·ΔT·x from the fixed bearing"),
            Row("elastic deflection F/k", s["elastic deflection"], "small_length"),
            Row("accuracy, worst case", s["accuracy (worst case)"], "small_length",
                x["need_accuracy"], note="sum of systematic terms"),
            Row("accuracy, RSS", s["accuracy (RSS)"], "small_length",
                note="likely value if independent"),
            Row("reversal value (backlash + 2F/k)", s["reversal value (backlash + elastic)"],
                "small_length"),
            Row("bidirectional repeatability", s["repeatability, bidirectional"],
                "small_length", x["need_repeat"], note="unidirectional + reversal"),
        ]

    export_notes = (
        "Exported from the accuracy view. Screw: " + EXPORT_SCREW + " from the catalogue with the "
        "view's accuracy class and backlash, 200 mm longer than the travel, fixed-supported "
        "over the travel + 100 mm. A slow 1 kg horizontal move over the travel pushes the "
        "view's axial force; the view's axial stiffness is written as the support bearing "
        "stiffness, so the workbook adds the shaft's own compliance. The required "
        "bidirectional repeatability has no place in the workbook.")

    def export_objects(self, x):
        std, grade = x["grade"]
        travel = x["travel"]
        screw = _export_screw(travel + 0.2, accuracy_grade=grade, accuracy_standard=std,
                              backlash=x["backlash"])
        inst = Installation(buckling_length=travel + 0.1, speed_span=travel + 0.1,
                            bearing_stiffness=x["stiffness"])
        req = Requirements(accuracy=x["need_accuracy"], delta_t=x["delta_t"],
                           repeatability=x["repeatability"])
        axis = Axis(mass=EXPORT_MASS, external_force=x["axial_force"])
        return axis, _slow_move(travel), screw, inst, None, req

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.11, right=0.72, top=0.9, bottom=0.14)
        ax = self.ax = fig.add_subplot()
        ax.grid(True, alpha=0.3)
        self.lines["lead"], = ax.plot([], [], color="#1f77b4", label="lead deviation")
        self.lines["thermal"], = ax.plot([], [], color="#d62728", label="thermal growth")
        self.lines["elastic"], = ax.plot([], [], color="#9467bd", label="elastic F/k")
        self.lines["accuracy"], = ax.plot([], [], color="k", lw=2.5,
                                          label="accuracy (worst case)")
        self.lines["rss"], = ax.plot([], [], color="k", lw=1, ls=":", label="accuracy (RSS)")
        self.lines["limit"] = ax.axhline(1.0, color="#2ca02c", ls="--", lw=1.2,
                                         label="required accuracy")
        self.lines["point"] = point_marker(ax, "end of travel")
        side_legend(ax)
        ax.set_title("Positioning-error budget over the travel", fontsize=10)

    def draw(self, x, r):
        b, ax, u = r["budget"], self.ax, self.units
        pos = u.to_display(b.position, "length")
        e = lambda v: u.to_display(np.abs(v), "small_length")  # noqa: E731
        for key, data in (("lead", b.lead), ("thermal", b.thermal), ("elastic", b.elastic),
                          ("accuracy", b.accuracy), ("rss", b.accuracy_rss)):
            self.lines[key].set_data(pos, e(data))
        need = e(x["need_accuracy"])
        self.lines["limit"].set_ydata([need, need])
        self.lines["point"].set_data([pos[-1]], [e(b.accuracy[-1])])
        ax.set_xlim(0, nice_ceil(pos[-1]))
        ax.set_ylim(0, nice_ceil(max(e(b.accuracy).max(), need) * 1.1))
        ax.set_xlabel(f"position along the travel [{u.label('length')}]")
        ax.set_ylabel(f"error [{u.label('small_length')}]")


# ---------------------------------------------------------------------------------------------
# 04 backlash

HELD_LABELS = [("no one-way load (horizontal axis)", "none"),
               ("one-way load toward − (gravity, axis up = +)", "negative"),
               ("one-way load toward +", "positive")]


def reversing_path(first, second, points=150):
    """Commanded positions of a reversing move 0 -> first -> second, densely sampled [m]."""
    out = np.linspace(0.0, first, points)
    back = np.linspace(first, second, points)[1:]
    return np.concatenate([out, back])


class BacklashView(SectionView):
    """Lost motion of a reversing move with backlash (article: Backlash)."""

    title = "Backlash"
    figsize = (8.0, 4.2)

    def _build_controls(self):
        u = self.units
        self.add(NumberControl("backlash", "backlash b", "small_length", 0.010 * inch, 0.0,
                               0.030 * inch, {"inch": 0.0005, "metric": 5}, u))
        self.add(_length("first", "first target (positive move)", 10 * inch, 1 * inch,
                         40 * inch, (0.5, 10), u))
        self.add(_length("second", "return target", 5 * inch, 0.0, 40 * inch, (0.5, 10), u))
        self.add(ChoiceControl("held", "external load", HELD_LABELS, "none"))
        self.add(NumberControl("tolerance", "allowed positioning error", "small_length",
                               0.005 * inch, 0.0001 * inch, 0.030 * inch,
                               {"inch": 0.0005, "metric": 5}, u))

    def _limits(self):
        self.controls["second"].set_range(
            hi=self.controls["first"].raw(),
            reason=" (a reversing move returns below the first target)")

    def compute(self, x):
        path = reversing_path(x["first"], x["second"])
        load = backlash.load_positions(path, x["backlash"], held=x["held"])
        final = backlash.load_positions([0.0, x["first"], x["second"]], x["backlash"],
                                        held=x["held"])
        return {"path": path, "load": load, "final": float(final[-1]),
                "lost": float(final[-1] - x["second"])}

    def make_rows(self, x, r):
        return [
            Row("backlash b", x["backlash"], "small_length", role="input"),
            Row("first target", x["first"], "length", role="input"),
            Row("return target (commanded)", x["second"], "length", role="input"),
            Row("where the load really is", r["final"], "length",
                note="after the reversal"),
            Row("lost motion at the return target", abs(r["lost"]), "small_length",
                x["tolerance"], note=dict(HELD_LABELS_INV)[x["held"]]),
        ]

    export_notes = (
        "Exported from the backlash view. Screw: " + EXPORT_SCREW + " from the catalogue with "
        "the view's backlash; the allowed positioning error is the required backlash. The "
        "one-way load becomes the orientation: none = horizontal, toward - = vertical-up "
        "(gravity), toward + = vertical-down. A slow 1 kg move over the first target; the "
        "return target has no place in the workbook. Fixed-supported over the first target + "
        "100 mm.")

    def export_objects(self, x):
        orientation = {"none": "horizontal", "negative": "vertical-up",
                       "positive": "vertical-down"}[x["held"]]
        stroke = x["first"]
        screw = _export_screw(stroke + 0.2, backlash=x["backlash"])
        inst = Installation(buckling_length=stroke + 0.1, speed_span=stroke + 0.1)
        return (Axis(mass=EXPORT_MASS, orientation=orientation), _slow_move(stroke), screw,
                inst, None, Requirements(backlash=x["tolerance"]))

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.12, right=0.72, top=0.92, bottom=0.12, hspace=0.35)
        self.ax, self.ax_err = fig.subplots(2, 1, sharex=True,
                                            gridspec_kw={"height_ratios": [1.6, 1]})
        ax, ae = self.ax, self.ax_err
        for a in (ax, ae):
            a.grid(True, alpha=0.3)
        self.lines["commanded"], = ax.plot([], [], color="#1f77b4", label="commanded (nut)")
        self.lines["load"], = ax.plot([], [], color="#d62728", ls="--", label="load")
        self.lines["error"], = ae.plot([], [], color="#d62728", lw=2)
        self.lines["tolerance"] = ae.axhline(1.0, color="#2ca02c", ls="--", lw=1.2,
                                             label="allowed error")
        self.lines["point"] = point_marker(ae, "return target")
        side_legend(ax)
        side_legend(ae)
        ax.set_title("A reversing move: out to the first target, back to the second",
                     fontsize=10)

    def draw(self, x, r):
        u = self.units
        step = np.arange(r["path"].size)
        c = u.to_display(r["path"], "length")
        y = u.to_display(r["load"], "length")
        err = u.to_display(r["load"] - r["path"], "small_length")
        self.lines["commanded"].set_data(step, c)
        self.lines["load"].set_data(step, y)
        self.lines["error"].set_data(step, err)
        tol = u.to_display(x["tolerance"], "small_length")
        self.lines["tolerance"].set_ydata([tol, tol])
        self.lines["point"].set_data([step[-1]], [err[-1]])
        self.ax.set_xlim(0, step[-1])
        top = nice_ceil(max(c.max(), y.max()) * 1.05)
        self.ax.set_ylim(-0.05 * top, top)
        bl = u.to_display(x["backlash"], "small_length")
        etop = nice_ceil(max(bl, tol) * 1.15)
        self.ax_err.set_ylim(-0.1 * etop, etop)
        self.ax.set_ylabel(f"position [{u.label('length')}]")
        self.ax_err.set_ylabel(f"load − command\n[{u.label('small_length')}]")
        self.ax_err.set_xlabel("sample along the move")


HELD_LABELS_INV = [(v, k) for k, v in HELD_LABELS]


# ---------------------------------------------------------------------------------------------
# 05 resolution

class ResolutionView(SectionView):
    """Resolution, speed and force against lead (article: Resolution)."""

    title = "Resolution"
    figsize = (8.0, 5.2)

    def _build_controls(self):
        u = self.units
        self.add(_length("lead", "lead l", 0.2 * inch, 0.02 * inch, 1.0 * inch, (0.01, 0.5), u))
        self.add(NumberControl("motor_speed", "motor top speed", "speed", 1500 * rpm, 100 * rpm,
                               6000 * rpm, {"inch": 50, "metric": 50}, u))
        self.add(NumberControl("motor_torque", "motor torque", "torque", 5 * lbf_in,
                               0.2 * lbf_in, 200 * lbf_in, {"inch": 0.2, "metric": 0.02}, u))
        self.add(NumberControl("efficiency", "screw efficiency η", "percent", 0.40, 0.05, 0.95,
                               {"inch": 1, "metric": 1}, u))
        self.add(ChoiceControl("counts", "motor steps or encoder counts per rev",
                               [(f"{n:,}", n) for n in (200, 400, 1000, 2000, 4000, 10000,
                                                        20000)], 200))
        self.add(ChoiceControl("microsteps", "microsteps per step",
                               [(str(n), n) for n in (1, 2, 4, 8, 10, 16, 32, 64, 256)], 8))
        self.add(NumberControl("need_resolution", "required resolution", "small_length",
                               0.0005 * inch, 0.00001 * inch, 0.01 * inch,
                               {"inch": 0.00005, "metric": 1}, u))
        self.add(NumberControl("need_speed", "required linear speed", "linear_speed", 2 * in_s,
                               0.05 * in_s, 40 * in_s, {"inch": 0.1, "metric": 5}, u))
        self.add(NumberControl("need_force", "required thrust", "force", 50 * lbf, 1 * lbf,
                               5000 * lbf, {"inch": 5, "metric": 20}, u))

    def compute(self, x):
        args = (x["motor_speed"], x["motor_torque"], x["efficiency"], x["counts"],
                x["microsteps"])
        leads = np.geomspace(self.controls["lead"].lo, self.controls["lead"].hi, 150)
        curve = resolution.lead_tradeoff(leads, *args)
        point = resolution.lead_tradeoff(x["lead"], *args)
        return {"curve": curve, "point": point,
                "per_degree": resolution.travel_per_degree(x["lead"]),
                "max_lead": resolution.max_lead_for_resolution(x["need_resolution"],
                                                               x["counts"], x["microsteps"])}

    def make_rows(self, x, r):
        p = r["point"]
        return [
            Row("lead l", x["lead"], "length", role="input"),
            Row("counts per screw revolution", float(x["counts"] * x["microsteps"]), "count",
                role="input"),
            # travel_per_degree gives metres per degree; the unit kind is per radian (SI)
            Row("travel per degree of screw rotation", r["per_degree"] / deg,
                "linear_per_angle", note="l/360"),
            Row("resolution per count", float(p.resolution[0]), "small_length",
                x["need_resolution"], note="l/(n·m)"),
            Row("top linear speed", float(p.max_speed[0]), "linear_speed", x["need_speed"],
                sense="min", note="l·ω/(2π)"),
            Row("thrust at motor torque", float(p.max_force[0]), "force", x["need_force"],
                sense="min", note="2π·η·T/l"),
            Row("largest lead for the resolution", r["max_lead"], "length"),
        ]

    export_notes = (
        "Exported from the resolution view. A 1 kg horizontal axis moves 12 in at the required "
        "linear speed (each ramp 5 % of the stroke) against the required thrust on the outbound "
        "move. Screw: a single-start Acme thread of the view's lead and efficiency, 0.75-in "
        "root, nominal = root + lead, 24 in long, fixed-supported over 20 in. Motor: the view's "
        "torque as its peak torque, its top speed, counts and microsteps; rotor inertia "
        "unknown (0).")

    def export_objects(self, x):
        screw = _thread(0.75 * inch, x["lead"], 24 * inch, efficiency=x["efficiency"])
        inst = Installation(buckling_length=20 * inch, speed_span=20 * inch)
        motor = Motor(rotor_inertia=0.0, peak_torque=x["motor_torque"],
                      max_speed=x["motor_speed"], counts_per_rev=x["counts"],
                      microsteps=x["microsteps"])
        axis = Axis(mass=EXPORT_MASS, external_force=x["need_force"])
        return (axis, _move_at(12 * inch, x["need_speed"]), screw, inst, motor,
                Requirements(resolution=x["need_resolution"]))

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.12, right=0.78, top=0.93, bottom=0.1, hspace=0.25)
        self.axes = fig.subplots(3, 1, sharex=True)
        names = ("resolution", "speed", "force")
        colours = ("#1f77b4", "#ff7f0e", "#2ca02c")
        for a, n, col in zip(self.axes, names, colours):
            a.set_xscale("log")
            a.set_yscale("log")
            a.grid(True, which="both", alpha=0.3)
            self.lines[n], = a.plot([], [], color=col, lw=2)
            self.lines[n + "_need"] = a.axhline(1.0, color="k", ls="--", lw=1)
            self.lines[n + "_point"] = point_marker(a, None, ms=8)
        self.axes[0].set_title("What the lead trades: resolution, speed and thrust", fontsize=10)
        side_legend(self.axes[0], [self.lines["resolution"], self.lines["resolution_need"],
                                   self.lines["resolution_point"]],
                    ["this drive", "requirement", "chosen lead"])

    def draw(self, x, r):
        u, c, p = self.units, r["curve"], r["point"]
        L = u.to_display(c.lead, "length")
        Lp = u.to_display(x["lead"], "length")
        for n, data, pdata, need, kind in (
                ("resolution", c.resolution, p.resolution, x["need_resolution"], "small_length"),
                ("speed", c.max_speed, p.max_speed, x["need_speed"], "linear_speed"),
                ("force", c.max_force, p.max_force, x["need_force"], "force")):
            y = u.to_display(data, kind)
            self.lines[n].set_data(L, y)
            nd = u.to_display(need, kind)
            self.lines[n + "_need"].set_ydata([nd, nd])
            self.lines[n + "_point"].set_data([Lp], [u.to_display(pdata[0], kind)])
        ax_r, ax_v, ax_f = self.axes
        for a, n, kind, need in ((ax_r, "resolution", "small_length", x["need_resolution"]),
                                 (ax_v, "speed", "linear_speed", x["need_speed"]),
                                 (ax_f, "force", "force", x["need_force"])):
            y = self.lines[n].get_ydata()
            nd = u.to_display(need, kind)
            a.set_ylim(*decade_limits(min(y.min(), nd), max(y.max(), nd)))
            a.set_ylabel(f"{n}\n[{u.label(kind)}]", fontsize=9)
        ax_r.set_xlim(L[0], L[-1])
        ax_f.set_xlabel(f"lead [{u.label('length')}]")


# ---------------------------------------------------------------------------------------------
# 06 the reader's letter: axial thrust and critical speed

class ReadersLetterView(SectionView):
    """How an axial force shifts the critical speed (the reader's question)."""

    title = "The reader's letter"
    figsize = (8.0, 3.6)

    def _build_controls(self):
        u = self.units
        mats = list(materials())
        self.add(ChoiceControl("material", "screw material", [(m, m) for m in mats], mats[0]))
        self.add(_length("root_diameter", "root diameter d", 0.75 * inch, 0.1 * inch, 3 * inch,
                         (0.01, 0.5), u))
        self.add(_length("span", "length between bearings L", 48 * inch, 4 * inch, 200 * inch,
                         (0.5, 10), u))
        self.add(ChoiceControl("supports", "end supports",
                               [(SUPPORT_LABELS[c], c) for c in supports.SUPPORT_CASES],
                               "supported-supported"))
        self.add(NumberControl("axial_force", "axial force (+ compression, − tension)",
                               "force", 500 * lbf, -20_000 * lbf, 20_000 * lbf,
                               {"inch": 50, "metric": 200}, u))

    def compute(self, x):
        m = materials()[x["material"]]
        d, L, case = x["root_diameter"], x["span"], x["supports"]
        w0 = speed.critical_speed_beam(d, L, case, modulus=m["modulus"], density=m["density"])
        pcr = thrust.buckling_load_euler(d, L, case, modulus=m["modulus"])
        w = speed.critical_speed_under_axial_load(w0, x["axial_force"], pcr)
        ratios = np.linspace(-1.0, 0.999, 300)
        curve = speed.critical_speed_under_axial_load(w0, ratios * pcr, pcr)
        return {"w0": w0, "pcr": pcr, "w": w, "ratios": ratios, "curve": curve,
                "modulus": m["modulus"], "density": m["density"]}

    def make_rows(self, x, r):
        return [
            Row("axial force P", x["axial_force"], "force", role="input"),
            Row("modulus E", r["modulus"], "modulus", role="input", note=x["material"]),
            Row("buckling load Pcr (Euler, exact factors)", r["pcr"], "force"),
            Row("axial force vs Pcr", x["axial_force"], "force", r["pcr"],
                note="the column must not buckle"),
            Row("critical speed without axial force", r["w0"], "speed"),
            Row("critical speed under P", r["w"], "speed", note="ω₀·√(1 − P/Pcr)"),
            Row("change of critical speed", r["w"] / r["w0"] - 1.0, "percent"),
        ]

    export_notes = (
        "Exported from the reader's-letter view. A single-start Acme thread of the view's "
        "material and root diameter (0.2-in lead, nominal = root + lead) over the length "
        "between bearings, both spans on the chosen supports, Euler and beam form (the "
        "material's modulus and density). A slow 1 kg horizontal move over 90 % of the span "
        "carries the axial force on the outbound move.")

    def export_objects(self, x):
        span = x["span"]
        screw = _thread(x["root_diameter"], 0.2 * inch, span, material=x["material"])
        inst = Installation(buckling_length=span, speed_span=span,
                            buckling_supports=x["supports"], speed_supports=x["supports"],
                            form="euler")
        axis = Axis(mass=EXPORT_MASS, external_force=x["axial_force"])
        return axis, _slow_move(0.9 * span), screw, inst, None, Requirements()

    def _build_plot(self):
        fig = self.figure
        fig.subplots_adjust(left=0.1, right=0.72, top=0.9, bottom=0.15)
        ax = self.ax = fig.add_subplot()
        ax.grid(True, alpha=0.3)
        ax.axvline(0, color="0.6", lw=0.8)
        self.lines["curve"], = ax.plot([], [], color="#1f77b4", lw=2)
        self.lines["point"] = point_marker(ax, "operating point")
        ax.set_xlim(-1, 1)
        ax.text(0.03, 0.05, "tension raises it", fontsize=8, transform=ax.transAxes)
        ax.text(0.6, 0.05, "compression lowers it", fontsize=8, transform=ax.transAxes)
        ax.set_xlabel("axial force / buckling load  P/Pcr")
        side_legend(ax)
        ax.set_title("Critical speed under an axial force", fontsize=10)

    def draw(self, x, r):
        u = self.units
        self.lines["curve"].set_data(r["ratios"], u.to_display(r["curve"], "speed"))
        self.lines["point"].set_data([x["axial_force"] / r["pcr"]],
                                     [u.to_display(r["w"], "speed")])
        self.ax.set_ylim(0, nice_ceil(u.to_display(r["curve"].max(), "speed") * 1.05))
        self.ax.set_ylabel(f"critical speed [{u.label('speed')}]")


VIEWS = {"thrust": ThrustView, "speed": SpeedView, "accuracy": AccuracyView,
         "backlash": BacklashView, "resolution": ResolutionView, "letter": ReadersLetterView}


# ---------------------------------------------------------------------------------------------
# 07 sizing: from the requirements to a purchase

_KIND_OPTIONS = [("as in the case file", "case"), ("ball screws", ("ball",)),
                 ("Acme and trapezoidal threads", ("acme", "trapezoidal")),
                 ("every kind", ("ball", "acme", "trapezoidal"))]
#: phase-table columns of PhaseTable.to_frame (SI) -> unit kind shown
_PHASE_KINDS = {"time [s]": ("time", "time"), "distance [m]": ("distance", "length"),
                "mean speed [m/s]": ("mean speed", "linear_speed"),
                "acceleration [m/s²]": ("acceleration", "acceleration"),
                "axial force [N]": ("axial force", "force"),
                "mean screw speed [rpm]": ("mean screw speed", "speed")}
#: size of one unit of those columns in SI (the screw speed column is in rpm)
_PHASE_SIZES = {"mean screw speed [rpm]": rpm}


def _pairs_text(pairs):
    return "; ".join(b if b == v else f"{b} / {v}" for b, v in pairs)


def sig4(x):
    """A number for a projector: 4 significant figures, thousands grouped (170,285 ->
    '170,300'); :func:`fmt` otherwise (engineering notation from a million)."""
    if x is None or isinstance(x, str):
        return "" if x is None else x
    x = float(x)
    if math.isfinite(x) and 1000 <= abs(x) < 1e6:
        digits = int(math.floor(math.log10(abs(x)))) + 1
        return f"{round(x, 4 - digits):,.0f}"
    return fmt(x)


def _margin4(fraction):
    """A margin as a signed percentage to 0.1 %, grouped from 1,000 % ('+1,135 %')."""
    f = float(fraction)
    return f"{100 * f:+,.0f} %" if math.isfinite(f) and abs(f) >= 10 else _percent(f)


#: the candidates' ranking and the side-by-side table on a 1366 px projector: no wrapped number
_WIDE_CSS = (
    "<style>.ls-candidates td,.ls-candidates th,.ls-compare td{white-space:nowrap}"
    ".ls-candidates th,.ls-compare th{white-space:normal;vertical-align:bottom}"
    ".ls-table.ls-cmp{min-width:0}"
    ".ls-table.ls-cmp th.cand{text-align:center;border-left:3px solid #fff}"
    ".ls-table.ls-cmp th.cand small{font-weight:normal;display:block}"
    ".ls-table.ls-cmp td.first{border-left:3px solid #34495e}"
    ".ls-table.ls-cmp td.gov{background:#fff3b0;font-weight:bold}"
    ".ls-table.ls-cmp td.best{color:#0b5e1a;font-weight:bold;background:#dff3e3}"
    ".ls-table.ls-cmp tr.differ td.check{background:#ffe0b2;font-weight:bold}"
    ".ls-table.ls-cmp td.none{color:#999;text-align:center}"
    ".ls-cmp-note{font:13px sans-serif;color:#333;padding:2px 0 6px}</style>")


def render_comparison(cmp, subtitles=()):
    """A :class:`~leadscrew.compare.Comparison` as an HTML table: one row per check, for each
    candidate its value, limit, margin and result; the governing check of each candidate
    shaded, the best margin of a row in bold green (▲), rows whose verdicts differ flagged ≠
    in the check column. ``subtitles``: a line under each candidate's title."""
    n = len(cmp.candidates)
    out = [_TABLE_CSS, _WIDE_CSS, "<table class='ls-table ls-cmp'>",
           "<caption>Side by side: every check of each candidate</caption>",
           "<tr><th rowspan='2'>check</th><th rowspan='2'>unit</th>"]
    for k, c in enumerate(cmp.candidates):
        sub = subtitles[k] if k < len(subtitles) else ""
        verdict = "PASS" if c.passed else "FAIL"
        gov = f"{verdict}, governing {c.governing} {_percent(c.margin)}" if c.governing \
            else verdict
        out.append(f"<th class='cand' colspan='4'>{html.escape(c.title)}<small>"
                   f"{html.escape(sub)}{'<br>' if sub else ''}{html.escape(gov)}</small></th>")
    out.append("</tr><tr>" + "<th>value</th><th>limit</th><th>margin</th><th>result</th>" * n
               + "</tr>")
    for r in cmp.rows:
        differ = r.verdicts_differ
        mark = "≠ " if differ else ""
        cells = [f"<td class='check'>{mark}{html.escape(r.name)}</td>",
                 f"<td>{html.escape(r.unit)}</td>"]
        for c in r.cells:
            if c is None:
                cells.append("<td class='none first' colspan='4'>not checked</td>")
                continue
            g = " gov" if c.governing else ""
            limit = "" if c.limit is None else ("≤ " if r.sense == "max" else "≥ ") + \
                sig4(c.limit)
            margin = "" if c.margin is None else _margin4(c.margin) + (" ▲" if c.best else "")
            result = "" if c.passed is None else ("PASS" if c.passed else "FAIL")
            rc = "pass" if c.passed else "fail" if c.passed is False else ""
            value = c.value if isinstance(c.value, str) else sig4(c.value)
            cells += [f"<td class='num first{g}'>{html.escape(value)}</td>",
                      f"<td class='num{g}'>{html.escape(limit)}</td>",
                      f"<td class='num{g}{' best' if c.best else ''}'>{margin}</td>",
                      f"<td class='{rc}{g}'>{result}{' ◀' if c.governing else ''}</td>"]
        out.append(f"<tr class='{'differ' if differ else ''}'>" + "".join(cells) + "</tr>")
    out.append("</table>")
    differ = [r.name for r in cmp.differing]
    out.append("<div class='ls-cmp-note'>◀ shaded: the governing check of each candidate; "
               "▲ bold green: the best margin of the row; ≠ the verdicts differ"
               + (f" ({html.escape(', '.join(differ))})" if differ else " (in no row)")
               + ".</div>")
    return "".join(out)


class SizingView(SectionView):
    """A case from requirements to a purchase: edit the main inputs, screen the catalogues,
    choose a candidate, see its sizing sheet and export the workbook (notebook 07).

    ``case_choice`` picks a case file of ``data/cases`` (``axis_choice`` the axis of a machine
    case); ``controls`` edit its moving mass, stroke, speed, ramp, dwell, required life, spans,
    the end supports screened and the screw kinds. Each change runs
    :func:`leadscrew.selection.screen` on the edited axis; ``candidates_table`` shows the
    ranked candidates (the top :attr:`TOP` and the count), ``candidate`` chooses one, and
    ``table`` / ``phase_table`` show its :func:`leadscrew.sizing.size_axis` report (the
    governing check marked). ``exporter`` writes the workbook with the candidates.

    ``result`` holds ``axis_case`` (the edited :class:`~leadscrew.cases.AxisCase`),
    ``selection`` (the :class:`~leadscrew.selection.SelectionResult`), ``chosen`` (the
    candidate's index in it) and ``report`` (its :class:`~leadscrew.sizing.SizingReport`).
    """

    title = "Sizing"
    figsize = None
    kept_text = "tables"
    TOP = 15

    def __init__(self, case=None, axis=None, units=None):
        self._cases = {}
        paths = [str(p) for p in example_cases()]
        if case is not None and str(case) not in paths:
            paths.append(str(case))
        start = str(case) if case is not None else next(
            (p for p in paths if Path(p).name == "thk_transfer.toml"), paths[0])
        self.case_choice = ChoiceControl(
            "case", "case file", [(f"{self._load(p).name}  ({Path(p).name})", p) for p in paths],
            start)
        self.case_choice.input.layout.width = "520px"
        self.axis_choice = ChoiceControl("axis", "axis of the machine", [("main", "main")],
                                         "main")
        self.candidate = ChoiceControl("candidate", "candidate to size", [("—", -1)], -1)
        self.candidate.input.layout.width = "760px"
        #: two or three candidates side by side (-1: none); they start on ranks 1 and 2
        self.compare_choices = [ChoiceControl(f"compare_{k}", f"compare {k}", [("—", -1)], -1)
                                for k in "ABC"]
        for ch in self.compare_choices:
            ch.widget.add_class("ls-compare-pick")
            ch.input.layout.width = "560px"
            ch.name_label.layout.width = "110px"
            ch.observe(self._compare_changed)
        self.compare_table = widgets.HTML()
        self.compare_table.add_class("ls-compare")
        self._compare_keys = None    # the picks, by (designation, supports); None: ranks 1, 2
        self.candidates_table = widgets.HTML()
        self.candidates_table.add_class("ls-candidates")
        self.phase_table = widgets.HTML()
        self.phase_table.add_class("ls-phases")
        self._pick = None            # (designation, buckling supports, speed supports) chosen
        self._auto_name = "sizing.xlsx"     # the file name the view proposes
        self._picking = False
        self._set_axis_options(axis)
        self._adding = False         # a case file is being added to the drop-down
        self.upload = widgets.FileUpload(accept=".toml", multiple=False,
                                         description="Open a case file (.toml)",
                                         layout=widgets.Layout(width="230px"))
        self.upload.add_class("ls-upload")
        self.upload_status = widgets.HTML()
        self.upload_status.add_class("ls-upload-status")
        self.upload_error = None
        self.upload.observe(self._uploaded, names="value")
        super().__init__(units or self.case.units)
        self.table.add_class("ls-sizing")
        self.case_choice.observe(self._case_changed)
        self.axis_choice.observe(self._axis_changed)
        self.candidate.observe(self._candidate_changed)

    # --- the case
    def _load(self, path):
        if path not in self._cases:
            self._cases[path] = load_case(path)
        return self._cases[path]

    @property
    def case(self):
        """The :class:`~leadscrew.cases.Case` chosen (as loaded from its file)."""
        return self._load(self.case_choice.value)

    @property
    def axis_case(self):
        """The chosen axis of the case, as in its file."""
        return self.case.axis(self.axis_choice.value)

    def _set_axis_options(self, axis=None):
        names = list(self.case.axes)
        self.axis_choice.input.options = [(n, n) for n in names]
        self.axis_choice.value = axis if axis in names else names[0]
        self.axis_choice.widget.layout.display = "" if self.case.machine else "none"

    def _build_controls(self):
        u = self.units
        self.add(NumberControl("mass", "moving mass", "mass", 10.0, 0.1, 2000.0,
                               {"inch": 0.5, "metric": 0.5}, u))
        self.add(_length("stroke", "stroke", 0.5, 0.01, 4.0, (0.5, 10), u))
        self.add(NumberControl("speed", "feed speed", "linear_speed", 0.5, 0.001, 3.0,
                               {"inch": 0.5, "metric": 10}, u))
        self.add(ChoiceControl("ramp_by", "ramp given by",
                               [("acceleration", "acceleration"), ("ramp time", "ramp_time")],
                               "acceleration"))
        self.add(NumberControl("acceleration", "acceleration", "acceleration", 1.0, 0.01, 50.0,
                               {"inch": 1, "metric": 0.1}, u))
        self.add(NumberControl("ramp_time", "ramp time", "time", 0.1, 0.01, 5.0,
                               {"inch": 0.01, "metric": 0.01}, u))
        self.add(NumberControl("dwell", "dwell at each end", "time", 0.5, 0.0, 60.0,
                               {"inch": 0.1, "metric": 0.1}, u))
        self.add(NumberControl("life_hours", "required life (0: no life check)", "hours",
                               20_000.0, 0.0, 200_000.0, {"inch": 1000, "metric": 1000}, u))
        self.add(_length("buckling_length", "nut-to-bearing length", 0.6, 0.02, 5.0,
                         (0.5, 10), u))
        self.add(_length("speed_span", "span between bearings", 0.6, 0.02, 5.0, (0.5, 10), u))
        self.add(ChoiceControl("supports", "end supports screened",
                               [("as in the case file", "case")]
                               + [(SUPPORT_LABELS[c], c) for c in supports.SUPPORT_CASES],
                               "case"))
        self.add(ChoiceControl("kinds", "screw kinds screened", _KIND_OPTIONS, "case"))
        self.add(NumberControl("min_margin", "minimum margin to pass", "percent", 0.0, 0.0,
                               1.0, {"inch": 1, "metric": 1}, u))
        for name in ("supports", "kinds"):
            self.controls[name].input.layout.width = "440px"
        self._set_from_case()

    def _set_from_case(self):
        """Controls to the values of the chosen axis of the case file (no update)."""
        ax, c = self.axis_case, self.controls
        prof, inst, req, sel = ax.profile, ax.installation, ax.requirements, ax.selection
        pairs = sel.supports or ((inst.buckling_supports, inst.speed_supports),)
        c["supports"].input.options = ([(f"as in the case file: {_pairs_text(pairs)}", "case")]
                                       + [(SUPPORT_LABELS[s], s) for s in supports.SUPPORT_CASES])
        opts = list(_KIND_OPTIONS)
        opts[0] = (f"as in the case file: {', '.join(sel.kinds)}", "case")
        c["kinds"].input.options = opts
        values = dict(mass=ax.axis.mass, stroke=prof.stroke, speed=prof.speed,
                      acceleration=prof.accel, ramp_time=prof.ramp if prof.ramp_time is None
                      else prof.ramp_time, dwell=prof.dwell_time,
                      life_hours=req.life_hours or 0.0, buckling_length=inst.buckling_length,
                      speed_span=inst.speed_span, min_margin=sel.min_margin)
        for name, v in values.items():
            c[name].value = v
        c["ramp_by"].value = "acceleration" if prof.ramp_time is None else "ramp_time"
        c["supports"].value = "case"
        c["kinds"].value = "case"

    #: the largest case file an upload takes [bytes] (the examples are 1-3 kB)
    MAX_UPLOAD = 256 * 1024

    def _uploaded(self, change):
        files = change["new"]
        if not files:
            return
        with self.output:
            item = files[0]
            self.add_case_text(bytes(item["content"]), item.get("name") or "uploaded.toml")

    def add_case_text(self, content, name):
        """Read an uploaded case file (``content``: bytes or text, ``name``: its file name),
        add it to the case drop-down and choose it. A file the library refuses leaves the
        view as it was and shows the library's message in ``upload_status``
        (``upload_error``); returns the :class:`~leadscrew.cases.Case` or None."""
        shown = Path(str(name).replace("\\", "/")).name or "uploaded.toml"
        try:
            if len(content) > self.MAX_UPLOAD:
                raise InputError(shown, f"{len(content):,} bytes", f"must be a case file of at "
                                 f"most {self.MAX_UPLOAD // 1024} kB", unit="")
            if isinstance(content, (bytes, bytearray, memoryview)):
                try:
                    content = bytes(content).decode("utf-8-sig")
                except UnicodeDecodeError:
                    raise InputError(shown, "not UTF-8 text", "must be a UTF-8 TOML case file",
                                     unit="") from None
            case = loads_case(content, source=shown)
            case.axis(next(iter(case.axes)))
        except InputError as err:
            return self._upload_failed(str(err))
        except Exception as err:          # a library bug must not show a traceback either
            return self._upload_failed(f"{shown}: could not be read ({type(err).__name__}: "
                                       f"{err})")
        key = f"uploaded/{safe_filename(shown, '.toml', 'case')}"
        self._cases[key] = case
        label = f"{case.name}  ({shown}, uploaded)"
        options = [o for o in self.case_choice.input.options if o[1] != key] + [(label, key)]
        self._adding = True
        try:
            self.case_choice.input.options = options
            self.case_choice.value = key
        finally:
            self._adding = False
        self._case_changed(None)
        self.upload_error = None
        axes = (f"axes {', '.join(case.axes)}" if case.machine else "one axis")
        self.upload_status.value = _message(
            f"opened <code>{html.escape(shown)}</code>: {html.escape(case.name)} ({axes}, "
            f"{'inch-pound' if case.units == 'inch' else 'metric'} units); it is the chosen "
            "case", ok=True)
        return case

    def _upload_failed(self, text):
        self.upload_error = text
        self.upload_status.value = _message(html.escape(text) + " — the case shown is "
                                            "unchanged.")
        return None

    def _case_changed(self, change):
        if self._adding:
            return
        with self.output:
            self._quiet = True
            try:
                self._set_axis_options()
                self.set_units(self.case.units, update=False)    # the file's units first
                self._set_from_case()
                self._pick = self._compare_keys = None
            finally:
                self._quiet = False
            self.update()

    def _axis_changed(self, change):
        if self._quiet:
            return
        with self.output:
            self._quiet = True
            try:
                self._set_from_case()
                self._pick = self._compare_keys = None
            finally:
                self._quiet = False
            self.update()

    def _limits(self):
        by_time = self.controls["ramp_by"].value == "ramp_time"
        for name, off in (("acceleration", by_time), ("ramp_time", not by_time)):
            ctl = self.controls[name]
            ctl.disabled = off

    # --- the engine
    def edited_axis_case(self, x):
        """The chosen axis of the case with the controls' values ``x`` (SI)."""
        ax = self.axis_case
        ramp = (dict(acceleration=x["acceleration"], ramp_time=None)
                if x["ramp_by"] == "acceleration"
                else dict(acceleration=None, ramp_time=x["ramp_time"]))
        profile = replace(ax.profile, stroke=x["stroke"], speed=x["speed"], dwell=x["dwell"],
                          cycles_per_hour=None, **ramp)
        inst = replace(ax.installation, buckling_length=x["buckling_length"],
                       speed_span=x["speed_span"])
        sel = ax.selection
        if x["supports"] != "case":
            inst = replace(inst, buckling_supports=x["supports"], speed_supports=x["supports"])
            sel = replace(sel, supports=((x["supports"], x["supports"]),))
        if x["kinds"] != "case":
            sel = replace(sel, kinds=x["kinds"])
        sel = replace(sel, min_margin=x["min_margin"])
        req = replace(ax.requirements, life_hours=x["life_hours"] or None)
        return replace(ax, axis=replace(ax.axis, mass=x["mass"]), profile=profile,
                       installation=inst, requirements=req, selection=sel)

    def _key(self, sel, i):
        return (sel.screws[int(sel.screw_index[i])].designation,
                str(sel.buckling_supports[i]), str(sel.speed_supports[i]))

    def _find(self, sel, order, key):
        """The ranked candidate of pick ``key``: the same screw on the same mounting, else the
        same screw (on its best mounting now); None when the screw is not screened."""
        if key is None:
            return None
        hit = next((int(i) for i in order if self._key(sel, i) == key), None)
        if hit is None:
            hit = next((int(i) for i in order if self._key(sel, i)[0] == key[0]), None)
        return hit

    def compute(self, x):
        edited = self.edited_axis_case(x)
        sel = screen(edited)
        order = sel.order()
        chosen = int(order[0])
        if self._pick is not None:
            found = self._find(sel, order, self._pick)
            chosen = chosen if found is None else found
        return {"axis_case": edited, "selection": sel, "order": order, "chosen": chosen,
                "report": sel.report(chosen)}

    # --- the sizing sheet of the chosen candidate
    def make_rows(self, x, r):
        sel, i, rep = r["selection"], r["chosen"], r["report"]
        screw, inst = sel.candidate(i)
        rows = [
            Row("screw", screw.designation, "", role="input", note=screw.kind),
            Row("lead", screw.lead, "length", role="input"),
            Row("root diameter", screw.root_diameter, "length", role="input"),
            Row("screw length", screw.length, "length", role="input"),
            Row("buckling length", inst.buckling_length, "length", role="input",
                note=inst.buckling_supports),
            Row("span between bearings", inst.speed_span, "length", role="input",
                note=inst.speed_supports),
            Row("end-fixity factors", inst.convention_used, "", role="input",
                note=f"{inst.form} form (convention {inst.convention!r})"),
        ]
        if "torque_model" in rep.quantities:
            model = rep.quantities["torque_model"].value
            rows.append(Row("drive torque model", model, "", role="input",
                            note="power flow, both efficiencies" if model == "physical"
                            else "THK's catalogue procedure"))
        for key, label in (("peak_force", "peak axial force"),
                           ("rms_force", "RMS axial force"),
                           ("max_screw_speed", "top screw speed")):
            value, kind, text = rep.quantities[key]
            rows.append(Row(label, value, kind, role="input", note=text))
        rows += [Row(c.name, c.value, c.kind, c.limit, c.sense, note=c.source)
                 for c in rep.checks]
        gov = rep.governing
        self._governing = gov.name if gov is not None else None
        return rows

    def render_rows(self, rows):
        r = self.result
        rep = r["report"]
        verdict = "passes every check" if rep.passed else "fails"
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        return render_table(rows, self.units, highlight=self._governing,
                            caption=f"Sizing sheet: {rep.name} (rank {rank}), {verdict}")

    def draw(self, x, r):
        self._show_candidates(r)
        self._show_compare(r)
        self._show_phases(r["report"])
        self._name_file(r)

    def _label(self, sel, i, rank):
        screw = sel.screws[int(sel.screw_index[i])]
        gov = sel.governing_margin[i]
        name = sel.governing_names[i]
        if sel.passed[i]:
            verdict = f"pass, governing {name} {_percent(gov)}"
        elif sel.below_minimum[i]:
            verdict = f"{BELOW_MINIMUM}: {name} {_percent(gov)}"
        else:
            verdict = f"FAIL: {sel.rejected_by()[i]} {_percent(gov)}"
        supp = _pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
        return f"{rank}. {screw.designation} · {supp} · {verdict}"

    def _show_candidates(self, r):
        sel, order, chosen = r["selection"], r["order"], r["chosen"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        shown = [int(i) for i in order[:self.TOP]]
        if chosen not in shown:
            shown.append(chosen)
        self._picking = True
        try:
            self.candidate.input.options = [(self._label(sel, i, ranks[i]), i) for i in shown]
            self.candidate.value = chosen
        finally:
            self._picking = False
        frame = self.candidates_frame(r)
        top = frame.loc[[ranks[i] for i in shown]]
        counts = sel.rejections(unique=True)
        why = ", ".join(f"{k} {v}" for k, v in counts.items())
        cap = (f"{sel.summary()}. The top {len(shown)} (passing first, smallest screw first)"
               + (f"; screws rejected by: {why}" if why else ""))
        self.candidates_table.value = _WIDE_CSS + render_frame(
            top, caption=cap, status=("passed",), percent=("margin",), chosen=ranks[chosen],
            number=sig4)

    def candidates_frame(self, r=None):
        """The ranked candidates (:meth:`SelectionResult.to_frame`) in the view's units,
        without the spans (they are the installation's, the same for every candidate)."""
        r = r or self.result
        frame = r["selection"].to_frame(self.units.name)
        drop = [c for c in frame.columns if c.startswith(("buckling length", "speed span"))]
        return frame.drop(columns=drop)

    # --- candidates side by side
    def _short_label(self, sel, i, rank):
        screw = sel.screws[int(sel.screw_index[i])]
        supp = _pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
        return f"{rank}. {screw.designation} · {supp}"

    def _show_compare(self, r):
        sel, order, chosen = r["selection"], r["order"], r["chosen"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        if self._compare_keys is None:
            self._compare_keys = [self._key(sel, int(i)) for i in order[:2]]
        keys = (list(self._compare_keys) + [None] * 3)[:3]
        picks = [self._find(sel, order, k) for k in keys]
        shown = [int(i) for i in order[:self.TOP]]
        shown += [i for i in [chosen] + picks if i is not None and i not in shown]
        options = [("—", -1)] + [(self._short_label(sel, i, ranks[i]), i)
                                 for i in sorted(shown, key=ranks.get)]
        self._picking = True
        try:
            for ch, i in zip(self.compare_choices, picks):
                ch.input.options = options
                ch.value = -1 if i is None else i
        finally:
            self._picking = False
        self._compare_keys = [None if i is None else self._key(sel, i) for i in picks]
        self._render_compare(r)

    def compare_picks(self):
        """The candidates picked for the side-by-side table (indices into the selection), in
        the order of the drop-downs, each once."""
        out = []
        for ch in self.compare_choices:
            v = ch.value
            if v is not None and v != -1 and int(v) not in out:
                out.append(int(v))
        return out

    def comparison(self, r=None):
        """The :class:`~leadscrew.compare.Comparison` of the picked candidates (their
        :meth:`SelectionResult.report <leadscrew.selection.SelectionResult.report>`) in the
        view's units; None with fewer than two picked."""
        r = r or self.result
        picks = self.compare_picks()
        if len(picks) < 2:
            return None
        sel, order = r["selection"], r["order"]
        ranks = {int(i): k + 1 for k, i in enumerate(order)}
        reports = [r["report"] if i == r["chosen"] else sel.report(i) for i in picks]
        titles = [f"{ranks[i]}. {sel.screws[int(sel.screw_index[i])].designation}"
                  for i in picks]
        return compare_reports(reports, titles, self.units)

    def _compare_subtitles(self, r):
        sel = r["selection"]
        return [_pairs_text([(str(sel.buckling_supports[i]), str(sel.speed_supports[i]))])
                for i in self.compare_picks()]

    def _render_compare(self, r):
        cmp = self.comparison(r)
        if cmp is None:
            self.compare_table.value = _TABLE_CSS + (
                "<div class='ls-note'>Pick two or three candidates above to see every check "
                "of each side by side.</div>")
            return
        self.compare_table.value = render_comparison(cmp, self._compare_subtitles(r))

    def _compare_changed(self, change):
        if self._picking or self.result is None:
            return
        with self.output:
            sel = self.result["selection"]
            self._compare_keys = [None if ch.value in (None, -1) else self._key(sel, ch.value)
                                  for ch in self.compare_choices]
            self._render_compare(self.result)

    def _show_phases(self, rep):
        self.phase_table.value = render_frame(
            self.phase_frame(rep),
            caption="Duty cycle of the chosen screw: the eight phases of a round trip")

    def phase_frame(self, rep=None):
        """The duty cycle of the chosen screw (``rep``: its report) in the view's units."""
        rep = rep or self.result["report"]
        u = self.units
        frame = rep.phase_table.to_frame()
        out = frame[[]].copy()
        for col, (label, kind) in _PHASE_KINDS.items():
            if col in frame:
                si = frame[col].to_numpy() * _PHASE_SIZES.get(col, 1.0)
                out[f"{label} [{u.label(kind)}]"] = u.to_display(si, kind)
        if rep.drive is not None:
            out[f"motor torque [{u.label('torque')}]"] = u.to_display(rep.drive.torque,
                                                                       "torque")
        return out

    def _candidate_changed(self, change):
        if self._picking or self.result is None or change["new"] in (None, -1):
            return
        with self.output:
            r = dict(self.result)
            sel = r["selection"]
            r["chosen"] = int(change["new"])
            r["report"] = sel.report(r["chosen"])
            self._pick = self._key(sel, r["chosen"])
            self.result = r
            self._rows = self.make_rows(self.inputs, r)
            self.table.value = self.render_rows(self._rows)
            self.draw(self.inputs, r)

    # --- printed summaries (for a notebook cell that nbval checks)
    def candidates_report(self, n=5):
        """The first ``n`` ranked candidates as text, with the count."""
        sel, order = self.result["selection"], self.result["order"]
        lines = [sel.summary()]
        for k, i in enumerate(order[:n]):
            lines.append(self._label(sel, int(i), k + 1))
        return "\n".join(lines)

    # --- export
    def _name_file(self, r):
        screw = r["selection"].screws[int(r["selection"].screw_index[r["chosen"]])]
        parts = [Path(self.case_choice.value).stem]
        if self.case.machine:
            parts.append(self.axis_choice.value)
        name = _slug("-".join(parts + [screw.designation])) + ".xlsx"
        if self.exporter is not None and self.exporter.filename.value in (self._auto_name,
                                                                          ""):
            self.exporter.filename.value = name
        self._auto_name = name

    def export_filename(self):
        return self._auto_name

    def export_objects(self, x):
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        ax = r["axis_case"]
        return ax.axis, ax.profile, screw, inst, ax.motor, ax.requirements

    def export_spec(self):
        """The case with the edited axis and the chosen candidate (a machine's other axes as in
        the case file), and the candidates, for :func:`leadscrew.export.export_axes`."""
        x = self.read_inputs()
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        ax = r["axis_case"]
        case, name = self.case, self.axis_choice.value
        objs = (ax.axis, ax.profile, screw, inst, ax.motor, ax.requirements)
        frame = r["selection"].to_frame(self.units.name)
        if case.machine:
            axes = {n: (objs if n == name else (a.axis, a.profile, a.screw, a.installation,
                                                a.motor, a.requirements))
                    for n, a in case.axes.items() if n == name or a.screw is not None}
            candidates = {name: frame}
        else:
            axes, candidates = {name: objs}, frame
        date = case.date.isoformat() if hasattr(case.date, "isoformat") else (case.date or "")
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        notes = (case.notes + " " if case.notes else "") + (
            f"Sized in notebook 07: {screw.designation}, rank {rank} of "
            f"{r['selection'].count} candidates" + (f" for axis {name}" if case.machine else "")
            + "; inputs as edited in the view.")
        meta = dict(name=case.name, revision=case.revision, date=date, units=self.units.name,
                    quantity=case.quantity, notes=notes, machine=case.machine)
        return axes, meta, candidates

    def export_case(self):
        """The case file's :class:`~leadscrew.cases.Case` with the chosen axis as edited in
        the view and the chosen candidate as its screw (its supports as the installation's),
        in the view's units; a machine's other axes as in the file."""
        x = self.read_inputs()
        r = self.compute(x)
        screw, inst = r["selection"].candidate(r["chosen"])
        edited = replace(r["axis_case"], screw=screw, installation=inst)
        axes = dict(self.case.axes)
        axes[self.axis_choice.value] = edited
        return replace(self.case, axes=axes, units=self.units.name)

    report_source = "notebook 07_sizing"

    def review_part(self):
        """The review report's :class:`leadscrew.review.Part` of the chosen candidate: the
        axis as edited with its screw (as the case file writes it), what was screened, every
        check of its :class:`~leadscrew.sizing.SizingReport` (the governing one marked), its
        quantities, the margin chart, the duty cycle and the top of the ranking."""
        r, u = self.result, self.units
        rep, sel = r["report"], r["selection"]
        screw, inst = sel.candidate(r["chosen"])
        rank = int(np.nonzero(r["order"] == r["chosen"])[0][0]) + 1
        c = self.controls
        screened = (
            review.Line("candidate sized", screw.designation, "",
                        f"rank {rank} of {sel.count} screened, {sel.passed_count} pass"),
            review.Line("end supports screened", next(
                lab for lab, v in c["supports"].input.options if v == c["supports"].value)),
            review.Line("screw kinds screened", next(
                lab for lab, v in c["kinds"].input.options if v == c["kinds"].value)))
        edited = replace(r["axis_case"], screw=screw, installation=inst)
        checks = review.checks_from_report(rep, u)
        chart = review.margin_chart(checks)
        frame = self.candidates_frame(r)
        keep = [k for k in frame.columns if not k.startswith(("screw speed", "life", "RMS"))]
        top = frame[keep].head(10)
        title = f"axis {self.axis_choice.value}: {screw.designation}" if self.case.machine \
            else ""
        return review.Part(
            title=title, inputs=screened + review.case_inputs(edited, u), checks=checks,
            results=review.quantities_from_report(rep, u),
            figures=(review.Figure("Margin of every check of the chosen screw (governing "
                                   "outlined)", chart, width="82%"),) if chart else (),
            tables=(review.table_from_frame("Duty cycle of the chosen screw: the phases of a "
                                            "round trip", self.phase_frame(rep)),
                    review.table_from_frame(
                        f"The ranking: top {len(top)} of {sel.count} candidates", top,
                        percent=("margin",), status=("passed",),
                        note="passing first, smallest screw first; the chosen rank is "
                             f"{rank}")))

    def review_report(self, notes=""):
        """The review report (HTML text) of the chosen candidate, the case's notes and
        ``notes`` under Notes."""
        self.read_inputs()
        if self.error:
            raise InputError("inputs", "refused", f"must be valid for a report: {self.error}")
        case = self.case
        text = "\n\n".join(t for t in (notes.strip(), f"Case notes: {case.notes}"
                                        if case.notes else "") if t)
        return review.review_html(
            case.name, [self.review_part()], revision=case.revision, date=case.date or "",
            units=self.units, source=f"{self.report_source}, case file "
            f"{Path(self.case_choice.value).name}" + (f", axis {self.axis_choice.value}"
                                                      if case.machine else ""),
            notes=text)

    def _layout(self):
        c = self.controls
        head = lambda t: widgets.HTML(f"<h4 style='margin:10px 0 2px'>{html.escape(t)}</h4>")  # noqa: E731
        motion = widgets.VBox([c[n].widget for n in ("mass", "stroke", "speed", "ramp_by",
                                                      "acceleration", "ramp_time", "dwell",
                                                      "life_hours")])
        mount = widgets.VBox([c[n].widget for n in ("buckling_length", "speed_span",
                                                     "supports", "kinds", "min_margin")])
        return widgets.VBox([
            head("1 · The case and its requirements"),
            widgets.HBox([self.case_choice.widget, self.upload],
                         layout=widgets.Layout(flex_flow="row wrap", align_items="center",
                                               grid_gap="0 12px")),
            self.upload_status, self.axis_choice.widget, self.unit_toggle,
            widgets.HBox([motion, mount], layout=widgets.Layout(flex_flow="row wrap",
                                                                grid_gap="0 24px")),
            self.message,
            head("2 · Candidates from the catalogues"),
            self.candidates_table, self.candidate.widget,
            head("3 · Side by side: two or three candidates, check by check"),
            widgets.VBox([ch.widget for ch in self.compare_choices]), self.compare_table,
            head("4 · The sizing sheet of the chosen screw"),
            self.table, self.phase_table,
            head("5 · Take it away: the workbook, the case file, the review report"),
        ] + self._export_widgets() + [self.output])
