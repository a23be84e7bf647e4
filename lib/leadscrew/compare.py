"""Candidates side by side: every check of two or three sizing reports in one table.

:func:`compare_reports` takes the :class:`~leadscrew.sizing.SizingReport` of each candidate (in
notebook 07, ``SelectionResult.report(i)``) and lines up their checks, one row per check in the
report's order: for each candidate the value, the limit and the margin in display units, pass or
fail, and whether that check governs it. The differences are marked: the best margin of a row
(the largest, where the margins differ at the 0.1 % shown) and the rows whose verdicts differ
(one candidate passes the check, another fails it). A check one candidate has and another has
not (a ball nut's DN limit against a thread's nut rating) is left empty for the other.

It only arranges what the reports computed: no number here is computed anew except the
conversion to display units. ``leadscrew.views`` renders it as HTML.

    >>> from leadscrew.cases import load_case, example_cases
    >>> from leadscrew.selection import screen
    >>> case = load_case([p for p in example_cases() if p.name == "thk_transfer.toml"][0])
    >>> sel = screen(case.axis())
    >>> first, second = sel.order()[:2]
    >>> cmp = compare_reports([sel.report(first), sel.report(second)])
    >>> [c.title for c in cmp.candidates]
    ['THK WTF2040-2', 'HIWIN R25-25K2-FSCDIN']
    >>> row = cmp.row("resolution")
    >>> row.best, row.verdicts_differ
    ((1,), False)
"""

import math
from dataclasses import dataclass

from .selection import BELOW_MINIMUM
from .units import unit_system

__all__ = ["Cell", "CompareRow", "Candidate", "Comparison", "compare_reports"]

#: margins that agree to this (the 0.1 % a margin is shown to) are equal: no best among them
SHOWN_MARGIN = 1e-3


@dataclass(frozen=True)
class Cell:
    """One candidate's side of a check: value and limit in display units (limit None: a
    check without a limit), margin (a fraction, None without a limit), ``passed`` (None
    without a verdict), ``governing``: the check that governs this candidate, ``best``: the
    best margin of the row."""

    value: object
    limit: float
    margin: float
    passed: bool
    governing: bool = False
    best: bool = False


@dataclass(frozen=True)
class CompareRow:
    """One check across the candidates: ``cells`` has one :class:`Cell` per candidate, None
    where the candidate has no such check."""

    key: str
    name: str
    unit: str
    sense: str
    cells: tuple

    @property
    def best(self):
        """Indices of the candidates with the best margin (empty where all margins agree)."""
        return tuple(k for k, c in enumerate(self.cells) if c is not None and c.best)

    @property
    def verdicts_differ(self):
        """One candidate passes this check and another fails it."""
        verdicts = {c.passed for c in self.cells if c is not None and c.passed is not None}
        return len(verdicts) > 1

    @property
    def governs(self):
        """Indices of the candidates this check governs."""
        return tuple(k for k, c in enumerate(self.cells) if c is not None and c.governing)


@dataclass(frozen=True)
class Candidate:
    """A column group: the candidate's ``title`` (its designation unless given), its overall
    verdict and its governing check (name, margin). ``below_minimum``: every check passes
    but the governing margin is below the minimum margin asked for, which is not a pass (as
    the ranking says, :data:`leadscrew.selection.BELOW_MINIMUM`)."""

    title: str
    passed: bool
    governing: str
    margin: float
    below_minimum: bool = False

    @property
    def verdict(self):
        """'PASS', 'FAIL' or 'below the minimum margin'."""
        return BELOW_MINIMUM if self.below_minimum else ("PASS" if self.passed else "FAIL")


@dataclass(frozen=True)
class Comparison:
    """The side-by-side table: ``candidates`` and ``rows`` (one per check), in ``units``."""

    candidates: tuple
    rows: tuple
    units: str

    def row(self, key):
        """The row of check ``key`` ('critical_speed')."""
        for r in self.rows:
            if r.key == key:
                return r
        raise KeyError(key)

    @property
    def differing(self):
        """The rows whose verdicts differ."""
        return tuple(r for r in self.rows if r.verdicts_differ)

    def to_frame(self):
        """The table as a DataFrame: index the check names, columns (candidate title, one of
        'value', 'limit', 'margin', 'result', 'governing', 'best') and ('', 'unit'),
        ('', 'verdicts differ')."""
        import pandas as pd
        data = {("", "unit"): [r.unit for r in self.rows]}
        for k, cand in enumerate(self.candidates):
            cells = [r.cells[k] for r in self.rows]
            get = lambda attr: [None if c is None else getattr(c, attr) for c in cells]  # noqa: E731
            data[(cand.title, "value")] = get("value")
            data[(cand.title, "limit")] = get("limit")
            data[(cand.title, "margin")] = get("margin")
            data[(cand.title, "result")] = ["" if c is None or c.passed is None else
                                            ("PASS" if c.passed else "FAIL") for c in cells]
            data[(cand.title, "governing")] = [bool(c and c.governing) for c in cells]
            data[(cand.title, "best")] = [bool(c and c.best) for c in cells]
        data[("", "verdicts differ")] = [r.verdicts_differ for r in self.rows]
        frame = pd.DataFrame(data, index=pd.Index([r.name for r in self.rows], name="check"))
        frame.columns = pd.MultiIndex.from_tuples(frame.columns)
        return frame


def _finite(x):
    return x is not None and not isinstance(x, str) and math.isfinite(float(x))


def compare_reports(reports, titles=None, units="metric", min_margin=None):
    """The :class:`Comparison` of two or three (or more) sizing reports.

    Parameters
    ----------
    reports : sequence of SizingReport
        One per candidate, in the order the columns show them
    titles : sequence of str, optional
        Column titles (default: each report's name, its screw's designation); titles must
        differ, so a repeated one gets ' (2)' appended
    units : str or UnitSystem
        Display units of the values and limits
    min_margin : float, optional
        The least governing margin that passes (a fraction, as the ranking's): a candidate
        whose checks all pass by less is not a pass (:attr:`Candidate.below_minimum`)
    """
    reports = list(reports)
    if not reports:
        raise ValueError("compare_reports needs at least one report")
    us = unit_system(units)
    titles = list(titles) if titles is not None else [r.name for r in reports]
    seen = {}
    for k, t in enumerate(titles):
        seen[t] = seen.get(t, 0) + 1
        if seen[t] > 1:
            titles[k] = f"{t} ({seen[t]})"
    order, meta = [], {}
    for rep in reports:                       # the checks in report order, every key once
        for c in rep.checks:
            if c.key not in meta:
                order.append(c.key)
                meta[c.key] = c
    governing = [rep.governing.key if rep.governing is not None else None for rep in reports]
    rows = []
    for key in order:
        first = meta[key]
        cells = []
        for rep, gov in zip(reports, governing):
            c = next((c for c in rep.checks if c.key == key), None)
            if c is None:
                cells.append(None)
                continue
            value = c.value if isinstance(c.value, str) else us.to_display(c.value, c.kind)
            limit = None if c.limit is None else us.to_display(c.limit, c.kind)
            m = c.margin
            cells.append(Cell(value, limit, None if m is None else float(m), c.passed,
                              governing=key == gov))
        rated = [c.margin for c in cells if c is not None and _finite(c.margin)]
        if len(rated) > 1 and max(rated) - min(rated) >= SHOWN_MARGIN / 2:
            top = max(rated)
            cells = [c if c is None or not _finite(c.margin) or top - c.margin >= SHOWN_MARGIN / 2
                     else Cell(c.value, c.limit, c.margin, c.passed, c.governing, True)
                     for c in cells]
        rows.append(CompareRow(key, first.name, us.label(first.kind) if first.kind else "",
                               first.sense, tuple(cells)))
    def below(rep):
        return bool(rep.passed) and min_margin is not None and rep.governing is not None \
            and float(rep.governing.margin) < float(min_margin)
    candidates = tuple(
        Candidate(t, bool(rep.passed) and not below(rep),
                  rep.governing.name if rep.governing else "",
                  float(rep.governing.margin) if rep.governing else float("nan"), below(rep))
        for t, rep in zip(titles, reports))
    return Comparison(candidates, tuple(rows), us.name)
