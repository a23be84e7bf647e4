"""The sizing's third evaluation: workbook cells, each a live formula that stores its value.

:class:`Cells` runs the one declaration of the sizing (:func:`leadscrew.model.declare`) on an
axis of the Excel workbook (:mod:`leadscrew.excel`): an input is the defined name of its
Inputs cell, a quantity or a step is written into a named cell of the current calculation
sheet, a check's value and limit are kept for the Checks sheet. Every expression carries the
value it stands for (:class:`leadscrew.formula.Expr`), computed by the same kernels from the
design's numbers, so each cell is written with its formula and its result, and the result is
checked against the sizing report (:attr:`Cells.differences`).

Branches that the declaration takes per candidate (a ball nut's life, a speed span with a
buckling factor) are decided here by the design's own values: the workbook has the sheets and
rows of its design; a formula inside a row stays live for any edit of the inputs.
"""

from contextlib import contextmanager
from typing import Any, Protocol, runtime_checkable

import numpy as np

from ..accuracy import (STANDARD_ALIASES, accuracy_table, class_deviation, class_hits, class_rows,
                       class_variation)
from ..drive import screw_inertia_kernel
from ..formula import (Expr, blank, choose, given as filled, iferror, is_number, join, lookup,
                      lower, not_available, trim, vlookup, where)
from ..model import DERIVED
from ..supports import end_fixity_factor
from ..threads import (ACME_HALF_ANGLE, BALL_FRICTION, TRAPEZOIDAL_HALF_ANGLE, back_from_forward,
                      ball_backward, ball_forward, thread_backward, thread_efficiency_kernel)
from ..inputs import thread_mean_diameter
from ..errors import InputError
from ..evaluations import Evaluation
from ..life import reliability_factor

__all__ = ["Cells", "Sheets", "PHASE_COLUMNS", "accuracy_columns", "standard_used",
           "accuracy_rows"]

#: the phase table's computed columns (column number on the Phases sheet) by key
PHASE_COLUMNS = {"w": 11, "wm": 12, "T": 13, "P": 14, "Fb": 15, "E": 16}
#: the phase table's input columns: the declaration's name -> the Phases sheet's key
_PHASE_KEYS = {"force": "force", "time": "time", "distance": "distance",
               "direction": "direction", "acceleration": "acc", "max_speed": "vmax"}


def _same(a, b):
    """Whether a cell's value equals the report's (texts equal, numbers to 1e-9)."""
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    a, b = float(a), float(b)
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) or (np.isnan(a) and np.isnan(b))


#: the lead-accuracy table's columns on the Tables sheet: defined name -> accuracy_table() key
_ACCURACY_COLUMNS = {"grade": "tab_accuracy_grade", "standard": "tab_accuracy_standard",
                     "transport": "tab_accuracy_transport", "travel_min": "tab_accuracy_min",
                     "travel_max": "tab_accuracy_max", "ep": "tab_accuracy_ep",
                     "vu": "tab_accuracy_vu", "v300": "tab_accuracy_v300"}


def accuracy_columns():
    """The lead-accuracy table's columns (:func:`leadscrew.accuracy.accuracy_table`) as the
    expressions of their Tables ranges, each with its values, by the table's keys."""
    tab = accuracy_table()
    return {key: Expr(name, value=tab[key]) for key, name in _ACCURACY_COLUMNS.items()}


def standard_used(standard):
    """The standard of a class as the table names it (:func:`leadscrew.accuracy.standard_name`):
    another spelling looked up in the alias table, any other text as it is, '' when blank."""
    aliases = Expr("tab_accuracy_aliases", value=list(STANDARD_ALIASES.items()))
    return where(trim(standard) == "", "",
                 iferror(vlookup(lower(trim(standard)), aliases, 2), standard))


def accuracy_rows(grade, used):
    """The :func:`leadscrew.accuracy.class_rows` mask of the class ``grade`` of the standard
    ``used`` (:func:`standard_used`; '': any) over the table's rows."""
    col = accuracy_columns()
    return class_rows.expr(grade_match=col["grade"] == trim(join("", grade)),
                           standard_given=used != "", standard_match=col["standard"] == used)


@runtime_checkable
class Sheets(Protocol):
    """The workbook's sheet set of one axis as :class:`Cells` sees it: all that Cells reads
    of it and calls back (:class:`leadscrew.excel.calculation.AxisSheets` implements it).

    The design and its report, read only:

    ``axis``, ``profile``, ``screw``, ``inst``, ``motor``, ``req``
        the design's objects (those of :class:`leadscrew.sizing.Design`, in its order);
    ``report``
        the sizing report of the same design, which each cell's value is checked against.

    The eight members through which Cells writes the workbook:

    ``names``
        key -> the defined name of the cell written for it so far (Cells reads it);
    ``i(name)``
        the defined name of the input ``name`` (``"screw.lead"``);
    ``qsheet(title, subtitle)``
        start the section ``title`` (with the line ``subtitle``) of the calculation sheet and
        return the handle of the sheet to write its rows on
        (a :class:`leadscrew.excel.book.Layout`);
    ``sub(sheet, text)``
        a sub-heading row on the sheet of the handle ``sheet``;
    ``q(sheet, key, formula, kind, text)``
        a quantity row on ``sheet``: ``formula`` (an :class:`~leadscrew.formula.Expr` with
        its value, or formula text) in the cell named for ``key``, its value in display
        units of ``kind``; returns the defined name;
    ``phases_ws``
        the handle of the sheet of the phase table: ``q`` writes under the table, and its
        ``cell(row, column, value)`` is the worksheet's cell (the computed phase columns);
    ``phase_cols``
        the phase table's columns by key: (column letter, the Expr of its range);
    ``phase_rows``
        the phase table's rows, one per phase in the order of the report's phase table.
    """

    axis: Any
    profile: Any
    screw: Any
    inst: Any
    motor: Any
    req: Any
    report: Any
    names: dict
    phases_ws: Any
    phase_cols: dict
    phase_rows: Any

    def i(self, name): ...

    def qsheet(self, title, subtitle): ...

    def sub(self, sheet, text): ...

    def q(self, sheet, key, formula, kind, text): ...


class Cells(Evaluation):
    """One axis of the workbook as an evaluation of :func:`leadscrew.model.declare`, in Excel
    formulas (:class:`leadscrew.evaluations.Evaluation` says what each method gives).

    ``axis`` is the workbook's sheet set of one axis, a :class:`Sheets`
    (:class:`leadscrew.excel.calculation.AxisSheets`): Cells reads and calls nothing of it
    but the members that protocol declares. What the sheets read back of Cells:
    :attr:`values`, :attr:`checks` and :attr:`phase_values`.
    """

    def __init__(self, axis):
        self.axis = axis
        self.design = (axis.axis, axis.profile, axis.screw, axis.inst, axis.motor, axis.req)
        self.groups = dict(zip(("axis", "profile", "screw", "installation", "motor",
                                "requirements"), self.design))
        self.report = axis.report
        table = self.report.phase_table
        self._table = {"force": table.forces, "time": table.times,
                       "distance": table.distances,
                       "direction": np.array([p.direction for p in table], float),
                       "acceleration": np.array([p.acceleration for p in table]),
                       "max_speed": np.array([p.max_speed for p in table])}
        self.checks = {}            # key -> (value Expr, limit Expr or None)
        self.sheets = []            # the calculation sheets written, in order
        self.differences = []       # (key, cell value, report value) that disagree
        self.values = {}            # key -> the value of the formula written for it
        self._ws = None
        self._pending = None        # (title, subtitle) of a sheet not yet written to
        self._section = None
        self._derived = {}
        self._computed = {}         # phase columns written: key -> (values)
        self._guards = []           # (condition, what the cell says otherwise), outer first

    # -- placing cells
    def sheet(self, title, subtitle=""):
        if title == "Phases":
            self._ws, self._pending = self.axis.phases_ws, None
        else:
            self._ws, self._pending = None, (title, subtitle)
        self._section = None

    def section(self, text):
        self._section = text

    def _sheet(self):
        if self._pending is not None:
            self._ws = self.axis.qsheet(*self._pending)
            self.sheets.append(self._ws)
            self._pending = None
        if self._section is not None:
            self.axis.sub(self._ws, self._section)
            self._section = None
        return self._ws

    def _write(self, key, kind, text, value):
        expr = Expr.wrap(value)
        for cond, otherwise in reversed(self._guards):
            expr = Expr(where(cond, expr, otherwise).text, value=expr.value)
        rep = self.report.quantities.get(key)
        if rep is not None:
            text = rep.text
            if expr.value is not None and not _same(expr.value, rep.value):
                self.differences.append((key, expr.value, rep.value))
        name = self.axis.q(self._sheet(), key, expr, kind, text)
        if expr.value is not None:
            self.values[key] = expr.value
        return Expr(name, value=expr.value)

    quantity = _write
    step = _write

    def check(self, key, value, limit, kind, source=""):
        self.checks[key] = (Expr.wrap(value), None if limit is None else Expr.wrap(limit))

    # -- inputs
    def static(self, name):
        group, field = name.split(".")
        return getattr(self.groups[group], field)

    def has(self, group):
        return self.groups[group] is not None

    def flag(self, name):
        """A yes/no input as a condition: ``name="yes"``."""
        return Expr(self.axis.i(name), value="yes" if self.static(name) else "no") == "yes"

    def value(self, name):
        group, field = name.split(".")
        if group == "screw" and field in DERIVED:
            if field not in self._derived:
                self._derived[field] = getattr(self, "_derive_" + field)()
            return self._derived[field]
        return self._input(name)

    text = value

    def _input(self, name):
        v = self.static(name)
        if isinstance(v, bool):
            v = float(v)
        return Expr(self.axis.i(name), value=v)

    # -- values of a screw from tables and properties, as formulas
    def _material(self, prop):
        if "material_modulus" not in self.axis.names:
            from ..data import material
            mat = material(self.axis.screw.material)
            for p in ("modulus", "shear_modulus", "density", "expansion"):
                kind = {"density": "density", "expansion": "thermal_expansion"}.get(p, "modulus")
                self._write(f"material_{p}", kind, f"screw material: {p}", lookup(
                    Expr(f"tab_material_{p}"), self._input("screw.material"),
                    Expr("materials"), value=mat[p]))
        return Expr(self.axis.names[f"material_{prop}"],
                    value=DERIVED[prop](self.axis.screw, None))

    def _derive_modulus(self):
        return self._material("modulus")

    def _derive_density(self):
        return self._material("density")

    def _derive_expansion(self):
        return self._material("expansion")

    def _derive_shear_modulus(self):
        return self._material("shear_modulus")

    def _kind_is(self, kind):
        return self._input("screw.kind") == kind

    def _friction(self):
        """A ball screw's friction: given, or the default."""
        f = self._input("screw.friction")
        return where(blank(f), BALL_FRICTION, f)

    def _half_cos(self):
        return where(self._kind_is("acme"), np.cos(ACME_HALF_ANGLE),
                     np.cos(TRAPEZOIDAL_HALF_ANGLE))

    def _derive_efficiency(self):
        s = self.axis.screw
        I = self._input
        mean = self.value("screw.mean_diameter")
        ball = ball_forward(I("screw.lead"), I("screw.ball_center_diameter"), self._friction())
        thread = thread_efficiency_kernel(I("screw.lead"), mean, I("screw.friction"),
                                          self._half_cos(), 0, 0)
        computed = where(self._kind_is("ball"), ball, thread)
        return self._given_or(I("screw.efficiency"), computed, s.forward_efficiency)

    def _mean_diameter(self):
        """A ball screw's ball-centre diameter; a thread's pitch diameter, given or
        (nominal + root)/2 (:attr:`leadscrew.sizing.Screw.mean_diameter`)."""
        I = self._input
        thread = self._given_or(I("screw.pitch_diameter"), thread_mean_diameter(
            I("screw.nominal_diameter"), I("screw.root_diameter")), None)
        e = where(self._kind_is("ball"), I("screw.ball_center_diameter"), thread)
        return Expr(e.text, e.prec, self.axis.screw.mean_diameter)

    def _given_or(self, given, computed, value):
        """The input ``given`` where it is filled in, else the ``computed`` formula; ``value``
        is what the library uses."""
        e = where(filled(given), given, computed)
        return Expr(e.text, e.prec, value)

    def _derive_back_efficiency(self):
        s = self.axis.screw
        I = self._input
        eta = Expr(self.axis.names["efficiency"], value=s.forward_efficiency)
        mean = Expr(self.axis.names["mean_diameter"])
        ball = ball_backward(I("screw.lead"), I("screw.ball_center_diameter"), self._friction())
        thread = where(blank(I("screw.friction")),
                       back_from_forward(eta),
                       thread_backward(I("screw.lead"), mean, I("screw.friction"),
                                       self._half_cos()))
        computed = where(self._kind_is("ball"), ball, thread)
        return self._given_or(I("screw.back_efficiency"), computed, s.backward_efficiency)

    def _derive_inertia(self):
        s = self.axis.screw
        I = self._input
        return self._given_or(I("screw.inertia"), screw_inertia_kernel(
            self.value("screw.density"), I("screw.nominal_diameter"), I("screw.length")),
            DERIVED["inertia"](s, None))

    def _derive_mean_diameter(self):
        if "mean_diameter" not in self.axis.names:
            self._write("mean_diameter", "length", "mean diameter: a ball screw's ball-centre "
                        "diameter; a thread's pitch diameter, or (nominal + root)/2",
                        self._mean_diameter())
        return Expr(self.axis.names["mean_diameter"], value=self.axis.screw.mean_diameter)

    def _derive_nut_allowable_pressure(self):
        # the nut materials' limits are not on the Tables sheet: the library's, as numbers
        return self._number("nut_allowable_pressure")

    def _derive_nut_pv_limit(self):
        return self._number("nut_pv_limit")

    def _number(self, field):
        value = DERIVED[field](self.axis.screw, self.axis.profile.stroke)
        return None if value is None else Expr.wrap(value)

    def _derive_preload_limit(self):
        # the preload methods are not on the Tables sheet: the library's limit, as a number
        return Expr.wrap(DERIVED["preload_limit"](self.axis.screw, None))

    def _derive_lead_deviation(self):
        s = self.axis.screw
        if s.accuracy_grade is None:
            return None
        I = self._input
        used = self._write("accuracy_standard_used", "text", "standard of the class, other "
                           "spellings resolved (blank: by grade alone)",
                           standard_used(self._text_input("screw.accuracy_standard")))
        rows = accuracy_rows(self._text_input("screw.accuracy_grade"), used)
        col = accuracy_columns()
        table = {k: col[k] for k in ("transport", "travel_min", "travel_max")}
        hits = self._write("accuracy_class_rows", "count", "rows of the lead-accuracy table "
                           "that apply (1: class and band found)",
                           class_hits.expr(travel=I("profile.stroke"), rows=rows, **table))
        deviation = where(hits == 1, class_deviation.expr(
            travel=I("profile.stroke"), rows=rows, v300=col["v300"], ep=col["ep"], **table),
            not_available())
        self._class = (rows, table, hits)
        return self._write("class_lead_deviation", "small_length", "permissible lead "
                           "deviation ep of the class over the stroke (Tables)", deviation)

    def _text_input(self, name):
        """A text input with the text its cell holds ('' when blank)."""
        v = self.static(name)
        return Expr(self.axis.i(name), value="" if v is None else str(v))

    def _derive_travel_variation(self):
        s = self.axis.screw
        if s.accuracy_grade is None:
            return None
        self.value("screw.lead_deviation")         # the class's rows, written once
        rows, table, hits = self._class
        vu = where(hits == 1, class_variation.expr(
            travel=self._input("profile.stroke"), rows=rows, vu=accuracy_columns()["vu"],
            **table), not_available())
        return self._write("class_travel_variation", "small_length", "travel variation vu of "
                           "the class over the stroke (Tables; 0 for a transport class)", vu)

    # -- lookups
    def fixity(self, supports, kind, missing=False):
        inst = self.axis.inst
        try:
            value = end_fixity_factor(getattr(inst, supports), kind, inst.convention_used)
        except InputError:
            if not missing:
                raise
            value = None
        return lookup(Expr(f"tab_fixity_{kind}"), self._input("installation." + supports),
                      Expr(f"tab_fixity_{kind}_supports"),
                      Expr(self.axis.names["convention_used"]),
                      Expr(f"tab_fixity_{kind}_conventions"), value=value)

    def lookup(self, name):
        assert name == "reliability_factor"
        return lookup(Expr("reliability_a1"), self._input("requirements.reliability"),
                      Expr("reliabilities"), value=reliability_factor(self.axis.req.reliability))

    # -- conditions and values
    @staticmethod
    def known(x):
        return False if x is None else is_number(x)

    @staticmethod
    def _on(cond):
        return bool(cond.value) if isinstance(cond, Expr) else bool(cond)

    any = all = _on

    def fill(self, x, default):
        if x is None:
            return default
        e = where(self.known(x), x, default)
        return Expr(e.text, e.prec, x.value if x.value is not None else default)

    @staticmethod
    def choose(cond, a, b):
        return where(cond, a, b)

    @staticmethod
    def pick(options, index):
        return choose(index + 1, *options)

    @staticmethod
    def per_phase(x):
        return x

    @contextmanager
    def only(self, cond, otherwise=None):
        """The design's own branch (its value of ``cond``). With ``otherwise`` (a text, or a
        function giving an expression), the cells written inside follow ``cond`` live:
        ``IF(cond, formula, otherwise)``, so an edit that leaves the branch says why."""
        if otherwise is not None:
            self._guards.append((cond, otherwise() if callable(otherwise) else otherwise))
        try:
            yield self._on(cond)
        finally:
            if otherwise is not None:
                self._guards.pop()

    # -- the duty cycle
    def phase(self, name):
        if name in self._computed:
            return self._computed[name]
        rng = self.axis.phase_cols[_PHASE_KEYS[name]][1]
        return Expr(rng.text, rng.prec, self._table[name])

    def _row(self, k, r):
        """The cells of phase row ``r`` (the ``k``-th phase) by column name."""
        cols = self.axis.phase_cols
        out = {}
        for name, key in _PHASE_KEYS.items():
            out[name] = Expr(f"{cols[key][0]}{r}", value=float(self._table[name][k]))
        for key, values in self._values.items():
            out[key] = Expr(f"{cols[key][0]}{r}", value=float(values[k]))
        return out

    _values = None

    @property
    def phase_values(self):
        """The phase table's computed columns written so far (:data:`PHASE_COLUMNS`): key ->
        the value of each phase's formula, in the order of ``axis.phase_rows`` (a copy)."""
        return dict(self._values or {})

    def phase_column(self, key, fn):
        if self._values is None:
            self._values = {}
        ws = self.axis.phases_ws
        col = PHASE_COLUMNS[key]
        values = []
        for k, r in enumerate(self.axis.phase_rows):
            e = Expr.wrap(fn(self._row(k, r)))
            ws.cell(r, col, e.formula).number_format = "0.0000"
            values.append(np.nan if e.value is None else float(e.value))
        self._values[key] = np.array(values)
        rng = self.axis.phase_cols[key][1]
        self._computed[key] = Expr(rng.text, rng.prec, self._values[key])
        return self._computed[key]

