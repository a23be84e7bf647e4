"""The controls of the views: a number slider with a typed box and its unit
(:class:`NumberControl`, its value in SI whatever the units shown) and a drop-down
(:class:`ChoiceControl`)."""

import html
import math

import ipywidgets as widgets

from .. import schema
from ..errors import InputError
from ..units import INCH, unit_system
from .tables import UNIT_NAMES, plain_fmt, round_display


def label_html(label, unit):
    """A control's name with its unit in brackets (none without ``unit``), as HTML. The last
    word and ``[unit]`` stay on one line: a long name wraps between its words in the narrow
    label column, never before the unit or inside it (after the '/' of 'N/µm'), and its two
    lines sit close together (a block of 16-px lines, not two of the widget row's 28 px)."""
    if unit:
        head, _, last = label.rpartition(" ")
        text = (html.escape(head + " ") if head else "") + \
            f"<span style='white-space:nowrap'>{html.escape(f'{last} [{unit}]')}</span>"
    else:
        text = html.escape(label)
    return f"<span style='display:inline-block;line-height:16px'>{text}</span>"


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
    old one. A unit toggle shows the other system's slider (kept hidden since the last toggle,
    its value set while it is hidden; built anew when there is none). The page's CSS does the
    hiding: each slider, text box and label span carries its system's class (``ls-u-inch``,
    ``ls-u-metric``) and the view's widget the class of the system shown (``ls-show-inch``), so
    a toggle sends one class change for every slider and label of the view. Only the shown slider's messages are listened to, and only when they move it by at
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
        #: one text box per unit system, shown like the sliders by the page's CSS; a box
        #: hidden since the last toggle is brought up to date when it is shown again
        self._texts = {name: widgets.FloatText(layout=widgets.Layout(width="95px"),
                                               _dom_classes=(f"ls-u-{name}",))
                       for name in dict.fromkeys(UNIT_NAMES + (self.units.name,))}
        self.unit_label = widgets.HTML(layout=widgets.Layout(width="60px"))
        self.name_label = widgets.HTML(layout=widgets.Layout(width="200px"))
        self.widget = widgets.HBox([self.name_label, *self._texts.values(), self.unit_label])
        self.widget.add_class("ls-control")
        for box in self._texts.values():
            box.observe(self._from_text, names="value")
        self._show()

    # --- what the control shows
    def _display(self, si):
        return round_display(self.units.to_display(si, self.kind))

    def _grid(self):
        """(min, max, step) of the slider in display units: a grid of whole steps in range."""
        lo, hi = self._display(self.lo), self._display(self.hi)
        step = self.steps[self.units.name]
        smin = round_display(math.ceil(lo / step - 1e-9) * step)
        smax = round_display(math.floor(hi / step + 1e-9) * step)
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
        elif kept is not None:
            self._drop(kept[0])
        if slider is None:
            slider = widgets.FloatSlider(min=grid[0], max=grid[1], step=grid[2],
                                         value=position, readout=False,
                                         continuous_update=True, disabled=self._disabled,
                                         layout=widgets.Layout(width="180px"),
                                         _dom_classes=(f"ls-u-{self.units.name}",))
            slider.observe(self._from_slider, names="value")
        self._slider_at = slider.value
        old, old_units, old_grid = self.slider, self._slider_units, self._slider_grid
        self.slider, self._slider_units, self._slider_grid = slider, self.units.name, grid
        if old is not None and old is not slider:
            if toggle:                          # kept (hidden by the page's CSS) for the way back
                self._kept[old_units] = (old, old_grid)
            else:
                self._drop(old)
        if not toggle:
            for units, (other, _) in list(self._kept.items()):
                self._drop(other)
                del self._kept[units]
        if text:
            self._show_text()
        self.unit_label.value = self._labels(html.escape)
        self.name_label.value = self._labels(lambda unit: label_html(self.label, unit))
        sliders = {self._slider_units: slider, **{u: k[0] for u, k in self._kept.items()}}
        children = [self.name_label] + [sliders[u] for u in sorted(sliders)] + \
            list(self._texts.values()) + [self.unit_label]
        if list(self.widget.children) != children:
            self.widget.children = children

    def _labels(self, markup):
        """The HTML ``markup(unit)`` for every unit system of the toggle, each in a span the
        page's CSS shows only while its system is on (:data:`~leadscrew.views.tables.TABLE_CSS`):
        a unit toggle sends no label. One HTML text where the unit is the same in each."""
        shown = {name: markup(unit_system(name).label(self.kind)) for name in UNIT_NAMES}
        if self.units.name not in shown or len(set(shown.values())) == 1:
            return markup(self.units.label(self.kind))
        return "".join(f"<span class='ls-u-{name}'>{s}</span>" for name, s in shown.items())

    @property
    def text(self):
        """The text box of the unit system shown."""
        return self._texts[self.units.name]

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
        shown = round_display(change["new"])
        self._set(self.units.from_display(shown, self.kind), shown=True)

    def _from_text(self, change):
        if self._syncing or change["owner"] is not self.text:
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
        self.slider.disabled = self._disabled
        for box in self._texts.values():
            box.disabled = self._disabled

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
                             f"must lie between {plain_fmt(lo)} and {plain_fmt(hi)} {unit}".rstrip()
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
        """Change the bounds (SI), e.g. when another input bounds this one; clamps the value.

        A bound that would cross the other one stops at it (the range shrinks to one value):
        the bounding input was typed outside its own range, and its own message says so."""
        lo = self.lo if lo is None else lo
        hi = self.hi if hi is None else hi
        if hi < lo:
            if hi != self.hi:
                hi = lo
            else:
                lo = hi
        if lo == self.lo and hi == self.hi:
            return
        si = self._si
        inside = self.lo * (1 - 1e-9) <= si <= self.hi * (1 + 1e-9) or self.lo == si
        self.lo, self.hi = lo, hi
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
        self.name_label = widgets.HTML(label_html(label, ""),
                                       layout=widgets.Layout(width="200px"))
        self.widget = widgets.HBox([self.name_label, self.input])
        self.widget.add_class(f"ls-choice-{name}")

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


def field_control(group, field, label, value, lo, hi, steps, units=INCH, zero_is_none=False):
    """A :class:`NumberControl` of the input ``group.field`` of the one input schema
    (:mod:`leadscrew.schema`): its name and unit kind are the field's, and its range must lie
    inside what the field allows (a slider that could offer a value the engine refuses is a
    mistake in the view, raised at once). ``steps`` is ``(inch step, metric step)`` in display
    units. With ``zero_is_none`` the control's 0 stands for an optional field left out (a
    required life of 0: no life check).

    >>> field_control("axis", "mass", "moving mass", 10.0, 0.0, 100.0, (1, 1))
    Traceback (most recent call last):
    ...
    leadscrew.errors.InputError: mass: got 0.0 kg, must be a finite number >= 0.001 and <= 1e+06
    """
    f = schema.field_of(group, field)
    for bound in (lo, hi):
        if not (zero_is_none and f.optional and bound == 0):
            f.check(bound)
    return NumberControl(field, label, f.kind, value, lo, hi,
                         {"inch": steps[0], "metric": steps[1]}, units)


def length_control(name, label, value, lo, hi, steps=(0.1, 1.0), units=INCH):
    return NumberControl(name, label, "length", value, lo, hi,
                         {"inch": steps[0], "metric": steps[1]}, units)
