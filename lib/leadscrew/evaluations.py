"""The declaration's evaluations in numbers: one design in floats (:class:`Report`, the
sizing report) and every screened candidate in numpy arrays (:class:`Candidates`, the
catalogue screen). The third, the workbook's cells, is :class:`leadscrew.cells.Cells`.
"""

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

__all__ = ["Evaluation", "Report", "Candidates", "CandidateValues", "grid_blocks"]


class _Columns(dict):
    """The phase table's columns by name, for :meth:`phase_column`: the table's own columns
    on first use, and the columns computed before."""

    def __init__(self, evaluation):
        super().__init__()
        self.evaluation = evaluation

    def __missing__(self, name):
        return self.evaluation.phase(name)


class Evaluation:
    """What :func:`leadscrew.model.declare` asks of an evaluation of one axis case, the same
    for :class:`Report` and :class:`Candidates`: the duty cycle's phase table, the inputs
    that are the same for every candidate, and nothing for the workbook's layout."""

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

    # what only the workbook uses
    def sheet(self, title, subtitle=""):
        pass

    def section(self, text):
        pass

    @staticmethod
    def step(key, kind, text, value):
        return value

    # inputs that are the same for every candidate
    def given(self, name):
        return self.static(name) is not None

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


class Report(Evaluation):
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


class Candidates(Evaluation):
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

    def note(self, key, text):
        pass

    def drive(self, torque, motor_speed, load_inertia):
        pass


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
