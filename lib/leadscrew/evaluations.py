"""How the declaration of the sizing is evaluated: the one interface (:class:`Evaluation`) and
its evaluations in numbers.

:func:`leadscrew.model.declare` states every quantity and check once, on an *evaluation*: an
object with the methods of :class:`Evaluation`, which say what an input is and what to do with
each quantity and check. Three evaluations implement it:

* :class:`DesignEvaluation`: one design in floats, the sizing report
  (:func:`leadscrew.sizing.size_axis`);
* :class:`Candidates`: every screened candidate at once in numpy arrays, the catalogue screen
  (:func:`leadscrew.selection.screen`);
* :class:`leadscrew.excel.cells.Cells`: the workbook's cells, each an Excel formula of named cells
  that stores its value (:mod:`leadscrew.excel`).

The two evaluations in numbers share the phase table and the inputs that are the same for every
candidate (:class:`_Numbers`). ``tests/test_evaluations.py`` checks that every name
``declare()`` calls on its evaluation is declared on :class:`Evaluation` and that each of the
three implements every abstract method.
"""

import abc
import functools
import math
import os
from contextlib import contextmanager

import numpy as np

from .drive import DriveResult
from .errors import InputError
from .life import reliability_factor
from .margins import margin
from .model import DERIVED, ORDER, SENSE
from .results import Quantity
from .supports import end_fixity_factor

__all__ = ["Evaluation", "DesignEvaluation", "Candidates", "CandidateValues", "grid_blocks"]


def _not_given(evaluation, method):
    """The message of an evaluation that does not give ``method`` of :class:`Evaluation`."""
    return (f"{type(evaluation).__name__} does not implement Evaluation.{method}(), which "
            f"leadscrew.model.declare() calls on its evaluation (the interface and what each "
            f"evaluation gives: leadscrew.evaluations.Evaluation)")


class Evaluation(abc.ABC):
    """What :func:`leadscrew.model.declare` asks of its evaluation ``ev``: the interface that
    :class:`DesignEvaluation` (floats, one design), :class:`Candidates` (numpy arrays, every
    screened candidate) and :class:`leadscrew.excel.cells.Cells` (Excel formulas, the workbook)
    implement.

    A *value* is what the declaration computes with: a float in the report, an array in the
    candidates (shape (screws, 1) for a value of the screw alone, (1, mountings) for one of the
    mounting, (screws, mountings) for both; a phase column adds a last axis of phases), an
    :class:`leadscrew.formula.Expr` in the workbook (a formula that carries its value). The
    kernels (:mod:`leadscrew.formula`) take any of the three. A *condition* is a value of
    comparisons (``x > 0``, ``either``, ``both``); inside the declaration it decides a branch
    through :meth:`only` (per candidate) or :meth:`any`/:meth:`all`, never a plain ``if``.

    Every method below is abstract (each evaluation implements it) except the ones that only
    some evaluations need, whose default here is the answer of the others: :meth:`sheet`,
    :meth:`section` and :meth:`step` (only the workbook places cells), :meth:`given` (the same
    for all three), :meth:`note` and :meth:`drive` (only the report keeps them). An abstract
    method called on an evaluation that does not override it raises NotImplementedError.
    """

    # -- placing cells: the workbook's layout -------------------------------------------------
    def sheet(self, title, subtitle=""):
        """Start the section ``title`` of the workbook's Calculation sheet (``subtitle``: the
        line under its heading) for what follows; ``"Phases"`` is the duty cycle's own sheet,
        Phases. Returns None.

        * report, candidates: nothing (the default here).
        * workbook: the section is started when its first cell is written (a branch that
          declares nothing leaves no empty section); ``"Phases"`` writes onto the Phases sheet.
        """

    def section(self, text):
        """A sub-heading ``text`` over what follows in the current section. Returns None.

        * report, candidates: nothing (the default here).
        * workbook: a bold row above the next cell written (none if no cell follows before
          the next sub-heading or section).
        """

    def step(self, key, kind, text, value):
        """An intermediate ``value`` the workbook shows in a cell of its own, named ``key``
        (``kind``: its unit kind, :data:`leadscrew.units.KINDS`; ``text``: what it is); not
        a result of the report. Returns the value to compute on with.

        * report, candidates: ``value`` itself, not kept (the default here).
        * workbook: the named cell, written with its formula and value; returns the
          expression of its name.
        """
        return value

    # -- inputs --------------------------------------------------------------------------------
    @abc.abstractmethod
    def value(self, name):
        """The input ``name`` (``"group.field"``, after the dataclasses of a design:
        ``"screw.lead"``; or a derived input of the screw, :data:`leadscrew.model.DERIVED`) as
        a value; None for an optional input that is not given.

        * report: the design's number (a derived input computed from the screw).
        * candidates: the design's number, except that a field of the screw is an array
          (screws, 1) (NaN where a screw has none) and the mounting's fields (the supports,
          the buckling length, the speed span) an array (1, mountings).
        * workbook: the expression of the input's defined name on the Inputs sheet; a derived
          input is a formula written into a cell of its own on first use (the material's
          properties and the accuracy class looked up on Tables, the efficiencies), or the
          library's number where its table is not in the book (the nut's limits, the preload
          limit).
        """
        raise NotImplementedError(_not_given(self, "value"))

    @abc.abstractmethod
    def text(self, name):
        """The input ``name`` as a text to compare (``ev.text("screw.kind") == "ball"`` is a
        condition) or to write into a check's source; as :meth:`value`.

        * report: the design's text.
        * candidates: the design's text, an object array of the screws' or the mountings'
          texts for a field of the screw or the mounting.
        * workbook: the expression of its Inputs cell (a comparison is a formula).
        """
        raise NotImplementedError(_not_given(self, "text"))

    @abc.abstractmethod
    def static(self, name):
        """The design's own value of the input ``name``, the same for every candidate and
        never a formula (for a text of the report, or a branch of the declaration itself).

        * report, candidates, workbook: the field of the design's dataclass.
        """
        raise NotImplementedError(_not_given(self, "static"))

    def given(self, name):
        """Whether the optional input ``name`` is given: a bool, the same for every candidate
        (a plain ``if`` of the declaration).

        * report, candidates, workbook: ``static(name) is not None`` (the default here).
        """
        return self.static(name) is not None

    @abc.abstractmethod
    def flag(self, name):
        """The yes/no input ``name`` as a condition.

        * report, candidates: a bool.
        * workbook: the formula ``name="yes"`` (the Inputs cell reads yes or no).
        """
        raise NotImplementedError(_not_given(self, "flag"))

    @abc.abstractmethod
    def has(self, group):
        """Whether the design has the optional group of inputs ``group`` (``"motor"``): a
        bool, the same for every candidate.

        * report, candidates, workbook: the design's group is not None.
        """
        raise NotImplementedError(_not_given(self, "has"))

    @abc.abstractmethod
    def lookup(self, name):
        """A factor looked up in a table by the inputs; ``name`` is
        ``"reliability_factor"`` (a1 of ``requirements.reliability``, ISO 3408-5), the one
        the declaration has.

        * report, candidates: the number (:func:`leadscrew.life.reliability_factor`).
        * workbook: a LOOKUP formula in the Tables sheet's reliability table.
        """
        raise NotImplementedError(_not_given(self, "lookup"))

    @abc.abstractmethod
    def fixity(self, supports, kind, missing=False):
        """The end-fixity factor for ``kind`` (``"buckling"`` or ``"critical_speed"``) of the
        supports of the installation field ``supports`` (``"buckling_supports"`` or
        ``"speed_supports"``), in the convention the installation uses. A convention without
        that factor raises :class:`leadscrew.errors.InputError`; with ``missing`` it gives
        "none" instead (test it with :meth:`known`).

        * report: the float (None where missing).
        * candidates: an array (1, mountings), one factor per support pair (NaN where
          missing).
        * workbook: a LOOKUP formula in the Tables sheet's fixity table, with its value
          (None where missing).
        """
        raise NotImplementedError(_not_given(self, "fixity"))

    # -- the duty cycle's phase table ----------------------------------------------------------
    @abc.abstractmethod
    def phase(self, name):
        """The column ``name`` of the phase table, one value per phase: ``"force"``,
        ``"time"``, ``"distance"``, ``"direction"``, ``"acceleration"``, ``"max_speed"``, or
        a column :meth:`phase_column` computed before.

        * report, candidates: an array (phases,).
        * workbook: the expression of the column's range on the Phases sheet, with its values.
        """
        raise NotImplementedError(_not_given(self, "phase"))

    @abc.abstractmethod
    def phase_column(self, key, fn):
        """A new column ``key`` of the phase table: ``fn(columns)``, where ``columns`` are the
        phase's values by name (the table's own, and the columns computed before). Returns
        the column, as :meth:`phase` will.

        * report, candidates: ``fn`` of the whole columns at once (the candidates' values
          broadcast with :meth:`per_phase`).
        * workbook: ``fn`` of each phase's row of cells, written row by row into the Phases
          sheet's column ``key`` (:data:`leadscrew.excel.cells.PHASE_COLUMNS`); the range's
          expression.
        """
        raise NotImplementedError(_not_given(self, "phase_column"))

    @abc.abstractmethod
    def per_phase(self, x):
        """The value ``x`` made to combine with a phase column, one value per phase.

        * report, workbook: ``x`` (a float broadcasts; a cell stands in each row's formula).
        * candidates: ``x`` with a last axis for the phases, ``x[..., None]``.
        """
        raise NotImplementedError(_not_given(self, "per_phase"))

    # -- conditions and values -----------------------------------------------------------------
    @abc.abstractmethod
    def known(self, x):
        """Whether the value ``x`` is a number (not None, not NaN, not a cell's n/a): a
        condition.

        * report: ``x is not None``.
        * candidates: per candidate, not NaN (False for None).
        * workbook: the formula ISNUMBER(x) (False for None).
        """
        raise NotImplementedError(_not_given(self, "known"))

    @abc.abstractmethod
    def any(self, cond):
        """Whether some candidate meets the condition ``cond``: a bool, for a plain ``if``.

        * report: ``bool(cond)``.
        * candidates: ``np.any(cond)``.
        * workbook: the design's own value of the condition.
        """
        raise NotImplementedError(_not_given(self, "any"))

    @abc.abstractmethod
    def all(self, cond):
        """Whether every candidate meets the condition ``cond``: a bool, for a plain ``if``.

        * report: ``bool(cond)``.
        * candidates: ``np.all(cond)``.
        * workbook: the design's own value of the condition.
        """
        raise NotImplementedError(_not_given(self, "all"))

    @abc.abstractmethod
    def fill(self, x, default):
        """``x`` where it is a number, else ``default`` (a value used only where it is known,
        kept finite elsewhere; None counts as not known).

        * report: ``default`` if ``x`` is None, else ``x``.
        * candidates: ``np.where(np.isnan(x), default, x)``.
        * workbook: the formula IF(ISNUMBER(x), x, default) with x's value.
        """
        raise NotImplementedError(_not_given(self, "fill"))

    @abc.abstractmethod
    def choose(self, cond, a, b):
        """``a`` where the condition ``cond`` holds, else ``b`` (two texts: "yes", "no").

        * report: ``a`` or ``b``.
        * candidates: None (a text per candidate is not kept).
        * workbook: the formula IF(cond, a, b).
        """
        raise NotImplementedError(_not_given(self, "choose"))

    @abc.abstractmethod
    def pick(self, options, index):
        """``options[index]``, for a computed ``index`` (a value 0, 1, ...).

        * report: the option at ``index`` rounded.
        * candidates: None (a text per candidate is not kept).
        * workbook: the formula CHOOSE(index + 1, options...).
        """
        raise NotImplementedError(_not_given(self, "pick"))

    @abc.abstractmethod
    def only(self, cond, otherwise=None):
        """A context manager: what is declared inside holds only where the condition ``cond``
        holds. It yields whether any candidate is left; the body declares under ``if on:``.
        ``otherwise`` (a text, or a function giving an expression) is what a cell says where
        ``cond`` does not hold.

        * report: yields ``bool(cond)``.
        * candidates: narrows the mask of candidates (inside an outer :meth:`only`, both
          hold): a quantity or margin declared inside is NaN where ``cond`` does not hold;
          yields whether any candidate is left.
        * workbook: yields the design's own value of ``cond``; with ``otherwise``, each cell
          written inside is IF(cond, formula, otherwise), live for any edit of the inputs.
        """
        raise NotImplementedError(_not_given(self, "only"))

    # -- results -------------------------------------------------------------------------------
    @abc.abstractmethod
    def quantity(self, key, kind, text, value):
        """A result of the sizing: ``key`` (its JSON key and the workbook's defined name),
        ``kind`` (its unit kind, :data:`leadscrew.units.KINDS`), ``text`` (what it is) and its
        ``value`` (a number or a text). Returns the value to compute on with.

        * report: kept as a :class:`leadscrew.results.Quantity` of ``key``; returns the float
          (or the text).
        * candidates: kept in :attr:`Candidates.values` (NaN where an :meth:`only` leaves a
          candidate out); a text or None is not kept; returns ``value``.
        * workbook: written into the named cell ``key`` with its formula, its value and the
          report's text, and compared with the report's value; returns the expression of the
          cell's name.
        """
        raise NotImplementedError(_not_given(self, "quantity"))

    @abc.abstractmethod
    def check(self, key, value, limit, kind, source=""):
        """The check ``key`` of :data:`leadscrew.model.CHECK_DECLARATIONS`: ``value`` against
        ``limit`` (None: shown, not judged), in the unit kind ``kind``; ``source`` is the
        basis the report gives, a text or a function giving it (called only by the report).
        Returns None.

        * report: a :class:`leadscrew.results.Check` (its margin in the declared sense).
        * candidates: the margin per candidate (NaN where an :meth:`only` leaves a candidate
          out), for a check asked for that has a limit.
        * workbook: the value's and the limit's expressions, kept for the Checks sheet.
        """
        raise NotImplementedError(_not_given(self, "check"))

    def note(self, key, text):
        """Add ``text()`` (a function giving a text) to the text of the quantity ``key``
        declared before. Returns None.

        * report: appended to the quantity's text.
        * candidates: nothing (the default here).
        * workbook: nothing (the default here): the cell is written with the report's text,
          the note included.
        """

    def drive(self, torque, motor_speed, load_inertia):
        """The drive's phase columns (the motor ``torque`` and ``motor_speed`` per phase) and
        the ``load_inertia`` at the motor, for the drive's summary. Returns None.

        * report: kept as the report's :class:`leadscrew.drive.DriveResult` (with the rotor
          inertia and the peak acceleration at the motor).
        * candidates, workbook: nothing (the default here).
        """


class _Columns(dict):
    """The phase table's columns by name, for :meth:`phase_column`: the table's own columns
    on first use, and the columns computed before."""

    def __init__(self, evaluation):
        super().__init__()
        self.evaluation = evaluation

    def __missing__(self, name):
        return self.evaluation.phase(name)


class _Numbers(Evaluation):
    """What the two evaluations in numbers share (:class:`DesignEvaluation` and
    :class:`Candidates`): the duty cycle's phase table as arrays, the inputs that are the same
    for every candidate, and nothing of the workbook's layout."""

    def __init__(self, design, table):
        self.design = design
        self.table = table
        self._phases = {}

    # the duty cycle
    #: the phase table's own columns: from the table, or from each phase
    _PHASE_COLUMNS = {
        "force": lambda t: t.forces, "time": lambda t: t.times,
        "distance": lambda t: t.distances,
        "direction": lambda t: np.array([p.direction for p in t], float),
        "acceleration": lambda t: np.array([p.acceleration for p in t]),
        "max_speed": lambda t: np.array([p.max_speed for p in t])}

    def phase(self, name):
        """A column of the phase table (one value per phase), worked out on first use."""
        if name not in self._phases:
            self._phases[name] = self._PHASE_COLUMNS[name](self.table)
        return self._phases[name]

    def phase_column(self, key, fn):
        """A new column of the phase table, ``fn(columns)`` (the workbook writes it row by
        row; here it is one array operation)."""
        columns = _Columns(self)
        self._phases[key] = fn(columns)
        return self._phases[key]

    # inputs that are the same for every candidate
    def static(self, name):
        group, field = name.split(".")
        return getattr(getattr(self.design, group), field)

    def flag(self, name):
        return bool(self.static(name))

    def lookup(self, name):
        assert name == "reliability_factor"
        return reliability_factor(self.design.requirements.reliability)

    def has(self, group):
        return getattr(self.design, group) is not None


class DesignEvaluation(_Numbers):
    """One design in floats (:func:`leadscrew.sizing.size_axis`): the quantities by key, the
    checks in the declared order, the drive's phase torques."""

    def __init__(self, design, table, check_type):
        super().__init__(design, table)
        self._check = check_type
        self.quantities = {}
        self.checks = []
        self.drive_result = None

    # inputs
    def value(self, name):
        group, field = name.split(".")
        if group == "screw" and field in DERIVED:
            return DERIVED[field](self.design.screw, self.design.profile.stroke)
        return getattr(getattr(self.design, group), field)

    text = value

    def fixity(self, supports, kind, missing=False):
        inst = self.design.installation
        try:
            return end_fixity_factor(getattr(inst, supports), kind, inst.convention_used)
        except InputError:
            if missing:
                return None
            raise

    # conditions and values
    @staticmethod
    def known(x):
        return x is not None

    @staticmethod
    def any(cond):
        return bool(cond)

    all = any

    @staticmethod
    def fill(x, default):
        return default if x is None else x

    @staticmethod
    def choose(cond, a, b):
        return a if cond else b

    @staticmethod
    def per_phase(x):
        return x

    @staticmethod
    def pick(options, index):
        return options[int(round(float(index)))]

    @contextmanager
    def only(self, cond, otherwise=None):
        yield bool(cond)

    # results
    def quantity(self, key, kind, text, value):
        value = value if isinstance(value, str) else float(value)
        self.quantities[key] = Quantity(value, kind, text)
        return value

    @property
    def ordered_checks(self):
        """The checks in the order of :data:`CHECK_DECLARATIONS`."""
        return tuple(sorted(self.checks, key=lambda c: ORDER[c.key]))

    def check(self, key, value, limit, kind, source=""):
        self.checks.append(self._check(key, float(value),
                                       None if limit is None else float(limit), kind,
                                       source() if callable(source) else source))

    def note(self, key, text):
        q = self.quantities[key]
        self.quantities[key] = q._replace(text=q.text + text())

    def drive(self, torque, motor_speed, load_inertia):
        lead, gear = self.value("screw.lead"), self.value("motor.gear_ratio")
        self.drive_result = DriveResult(
            tuple(p.name for p in self.table), self.table.times, np.asarray(torque, float),
            np.asarray(motor_speed, float), float(load_inertia),
            self.value("motor.rotor_inertia"),
            max(abs(p.acceleration * 2 * math.pi / lead * gear) for p in self.table))


#: the float evaluation by its former name (it evaluates, the report is
#: :class:`leadscrew.results.SizingReport`), for the tests and scripts written before
Report = DesignEvaluation


class Candidates(_Numbers):
    """Every candidate at once, as numpy arrays (:func:`leadscrew.selection.screen`).

    The candidates are the grid ``screws`` × ``supports`` pairs × ``spans`` (buckling length,
    speed span), in that order (candidate ``(i·P + j)·S + k`` is screw i on pair j and spans
    k): rows of screws, columns of *mountings* (a pair and its spans). ``block`` (a pair of
    slices, :func:`grid_blocks`) evaluates those rows and columns of the grid only, the
    screen's way of keeping the arrays of one evaluation small on a large grid;
    :attr:`shape` is then the block's. A value of the screw alone is an array of shape
    (screws, 1), one of the mounting alone (1, mountings), so numpy broadcasting computes what
    depends on the screw only once per screw (the drive's phase torques, the life) and the
    rest per candidate. The rest of the design is the axis case's. :attr:`values` holds each
    quantity over the candidates (NaN where a candidate has none), :attr:`checked` the
    margins of each check of ``keys`` that some candidate has (NaN where it does not apply),
    both in that compact broadcast form (:class:`CandidateValues`); :meth:`margins` is the
    (candidates, checks) table.
    """

    #: the installation fields that vary per candidate
    _MOUNTING = ("buckling_supports", "speed_supports", "buckling_length", "speed_span")

    def __init__(self, design, table, screws, supports, spans, keys, block=None):
        super().__init__(design, table)
        screws = tuple(screws)
        self.supports = supports
        self.spans = np.asarray(spans, float).reshape(-1, 2)
        grid = (len(screws), len(supports) * len(self.spans))
        self.block = block or (slice(0, grid[0]), slice(0, grid[1]))
        rows, cols = (range(*b.indices(size)) for b, size in zip(self.block, grid))
        self.screws = screws[self.block[0]]
        # the support pair and spans of each column
        self._pair, self._span = np.divmod(np.arange(cols.start, cols.stop, cols.step),
                                           len(self.spans))
        self.shape = (len(rows), len(cols))
        self.n = self.shape[0] * self.shape[1]
        self.keys = keys
        self.values = CandidateValues(self.shape)
        self.checked = CandidateValues(self.shape)
        self.mask = None
        # every screw's columns (the whole grid's rows), taken for the block's rows
        self._all_screws = screws
        self._columns = _columns_of(screws, design.profile.stroke)

    def _mounting(self, per_pair=None, per_span=None):
        """A row (1, mountings) from values per support pair or per spans pair."""
        if per_pair is not None:
            return np.asarray(per_pair)[self._pair][None, :]
        return np.asarray(per_span)[self._span][None, :]

    # inputs
    def _per_screw(self, field):
        if field not in self._columns:
            self._columns[field] = _screw_column(self._all_screws, self.design.profile.stroke,
                                                 field)
        return self._columns[field][self.block[0]]

    def value(self, name):
        group, field = name.split(".")
        if group == "screw":
            return self._per_screw(field)
        if group == "installation" and field in self._MOUNTING:
            j = int(field.startswith("speed"))
            if field.endswith("supports"):
                return self._mounting(per_pair=np.array([p[j] for p in self.supports],
                                                        dtype=object))
            return self._mounting(per_span=self.spans[:, j])
        return getattr(getattr(self.design, group), field)

    text = value

    def fixity(self, supports, kind, missing=False):
        args = (self.supports, int(supports == "speed_supports"), kind,
                self.design.installation.convention_used, missing)
        try:
            factors = _shared_fixities(*args, os.environ.get("LEADSCREW_DATA"))
        except TypeError:                   # supports not hashable (a list)
            factors = _fixities(*args)
        return self._mounting(per_pair=factors)

    # conditions and values
    @staticmethod
    def known(x):
        if x is None:
            return np.False_
        return ~np.isnan(np.asarray(x, float))

    @staticmethod
    def any(cond):
        return bool(np.any(cond))

    @staticmethod
    def all(cond):
        return bool(np.all(cond))

    @staticmethod
    def fill(x, default):
        if x is None:
            return default
        return np.where(np.isnan(x), default, x)

    @staticmethod
    def choose(cond, a, b):
        return None                     # a text per candidate is not kept

    @staticmethod
    def pick(options, index):
        return None

    @staticmethod
    def per_phase(x):
        return np.asarray(x, float)[..., None]

    @contextmanager
    def only(self, cond, otherwise=None):
        cond = np.asarray(cond, bool)
        outer = self.mask
        self.mask = cond if outer is None else outer & cond
        try:
            yield bool(self.mask.any())
        finally:
            self.mask = outer

    def _masked(self, x):
        x = np.asarray(x, float)
        return x if self.mask is None else np.where(self.mask, x, np.nan)

    # results
    def quantity(self, key, kind, text, value):
        if value is None or isinstance(value, str):
            return value
        if np.ndim(value) == 0 and self.mask is None:
            self.values[key] = float(value)
        else:
            self.values[key] = self._masked(value)
        return value

    def check(self, key, value, limit, kind, source=""):
        if limit is None or key not in self.keys:
            return
        self.checked[key] = self._masked(margin(np.asarray(value, float),
                                                np.asarray(limit, float), SENSE[key]))

    def margins(self):
        """The (candidates, checks) margin table: column ``j`` is check ``keys[j]``, NaN where
        it does not apply (:meth:`CandidateValues.table`)."""
        return self.checked.table(self.keys)


def _columns_of(screws, stroke):
    """The inputs of every screw built so far for ``screws`` and ``stroke``, by field
    (:func:`_screw_column`). The screws are immutable, so their columns are kept between
    screens of the same screws and stroke: the derived inputs look tables up per screw, which
    costs more than the rest of a small screen, and a view screens the same screws again on
    every change. A new, unshared dict when the screws are not hashable."""
    try:
        return _shared_columns(screws, stroke, os.environ.get("LEADSCREW_DATA"))
    except TypeError:
        return {}


@functools.lru_cache(maxsize=16)
def _shared_columns(screws, stroke, data):
    return {}


def _fixities(pairs, j, kind, convention, missing):
    """The end-fixity factor for ``kind`` of support ``j`` of each of the support ``pairs``, a
    read-only array; NaN where the convention has none when ``missing``, else that raises."""
    out = []
    for pair in pairs:
        try:
            out.append(end_fixity_factor(pair[j], kind, convention))
        except InputError:
            if not missing:
                raise
            out.append(np.nan)
    factors = np.array(out, float)
    factors.flags.writeable = False
    return factors


@functools.lru_cache(maxsize=64)
def _shared_fixities(pairs, j, kind, convention, missing, data):
    """:func:`_fixities`, kept between screens (the factors are read from a table)."""
    return _fixities(pairs, j, kind, convention, missing)


def _screw_column(screws, stroke, field):
    """One input of every screw, as a read-only column (screws, 1): float (NaN where a screw
    has none), else object."""
    get = DERIVED.get(field)
    out = []
    for s in screws:
        try:
            x = get(s, stroke) if get else getattr(s, field)
        except InputError:
            x = None                   # e.g. no tabulated class for this travel
        out.append(x)
    if all(x is None or isinstance(x, (int, float)) for x in out):
        col = np.array([np.nan if x is None else x for x in out], float)
    else:
        col = np.array(out, dtype=object)
    col = col[:, None]
    col.flags.writeable = False
    return col


def grid_blocks(n_screws, n_mountings, chunk=None):
    """Blocks ``(rows, cols)`` (slices) covering the grid of ``n_screws`` × ``n_mountings``
    candidates, each of at most ``chunk`` candidates (None: one block, the whole grid): whole
    rows of screws, as many as fit, else one screw's mountings cut in runs of ``chunk``. In
    the grid's order, so the blocks of rows are runs of candidates."""
    if chunk is None or n_screws * n_mountings <= chunk:
        return [(slice(0, n_screws), slice(0, n_mountings))]
    chunk = max(int(chunk), 1)
    rows = max(chunk // max(n_mountings, 1), 1)
    width = min(n_mountings, chunk)
    return [(slice(i, min(i + rows, n_screws)), slice(j, min(j + width, n_mountings)))
            for i in range(0, n_screws, rows) for j in range(0, n_mountings, width)]


def _in_block(grid, block):
    """The part of ``grid`` (an array of the whole grid, (screws or 1, mountings or 1)) that
    holds the candidates of ``block``: its rows and columns, or the one row or column."""
    return grid[tuple(b if size != 1 else slice(0, 1) for b, size in zip(block, grid.shape))]


class CandidateValues(dict):
    """Quantities over candidates by key: kept in their compact (screws, mountings) form,
    given out as one value per candidate (a float where all candidates share it)."""

    def __init__(self, shape):
        super().__init__()
        self.shape = shape
        self._blocks = {}          # key -> the blocks (index) take() wrote it for

    def take(self, k, block, part):
        """Place ``part``, the :class:`CandidateValues` of block ``k`` of the grid (``block``:
        its rows and columns, :func:`grid_blocks`), in these of the whole grid: a float is
        the same in every block; an array goes to its place in an array of the grid,
        (screws, 1) for a value of the screw alone, (1, mountings) for one of the mounting
        alone (told by the block's broadcasting; a block one row or one column wide keeps
        that row or column). The block of the whole grid is kept as it is."""
        shape = part.shape
        for key in dict.keys(part):
            x = dict.__getitem__(part, key)
            if isinstance(x, float):
                super().__setitem__(key, x)
                continue
            x = np.asarray(x, float)
            x = x.reshape((1,) * (2 - x.ndim) + x.shape)
            if shape == self.shape:                 # one block: the grid's own arrays
                super().__setitem__(key, x)
                self._blocks[key] = {k}
                continue
            if key not in self._blocks:
                self._blocks[key] = set()
                size = tuple(g if (b == 1 or d != 1) else 1
                             for g, b, d in zip(self.shape, shape, x.shape))
                super().__setitem__(key, np.empty(size))
            _in_block(super().__getitem__(key), block)[...] = x
            self._blocks[key].add(k)

    def finish(self, blocks):
        """NaN in the blocks (of ``blocks``, :func:`grid_blocks`) that had no value of a
        quantity (declared for the other blocks' candidates only)."""
        for key, written in self._blocks.items():
            for k, block in enumerate(blocks):
                if k not in written:
                    _in_block(super().__getitem__(key), block)[...] = np.nan

    def __getitem__(self, key):
        x = super().__getitem__(key)
        if isinstance(x, float) or np.shape(x) == (self.shape[0] * self.shape[1],):
            return x
        full = np.broadcast_to(x, self.shape).reshape(-1)
        super().__setitem__(key, full)
        return full

    def get(self, key, default=None):
        return self[key] if key in self else default

    def at(self, key, index):
        """The value of ``key`` for the candidates ``index`` (an array of candidate indices),
        taken from the compact form: nothing is expanded to every candidate."""
        x = super().__getitem__(key)
        index = np.asarray(index, dtype=np.intp)
        if isinstance(x, float):
            return np.full(index.shape, x)
        if np.ndim(x) == 1:
            return x[index]
        rows, cols = np.divmod(index, self.shape[1])
        return x[rows * (x.shape[0] != 1), cols * (x.shape[1] != 1)]

    def table(self, keys):
        """The (candidates, keys) table of these values, one column per key (NaN for a key
        without values), each column contiguous (the table is the transpose of one row per
        key). The values are not expanded in place."""
        n = self.shape[0] * self.shape[1]
        by_key = np.empty((len(keys), n))
        for j, key in enumerate(keys):
            x = dict.get(self, key, np.nan)
            if np.shape(x) == (n,):
                by_key[j] = x
            else:
                by_key[j].reshape(self.shape)[...] = x
        return by_key.T

    def items(self):
        return ((k, self[k]) for k in self)

    def values(self):
        return (self[k] for k in self)
