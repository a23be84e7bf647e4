"""End supports of a screw and the named end-fixity conventions.

A screw span is held at each end by a *fixed* support (a pair of angular-contact bearings that
resists moment), a *supported* (simple, pinned) bearing, or left *free*. Four cases matter:

====================  ===================================================
``fixed-free``        cantilever: one fixed end, the other end free
``supported-supported``  simple bearing at both ends
``fixed-supported``   one fixed end, one simple bearing
``fixed-fixed``       fixed at both ends
====================  ===================================================

Each source tabulates a factor for each case, relative to the supported-supported (pinned)
span, for column buckling and for critical speed; the sets differ slightly. A *convention* names
one source's set (``data/end_fixity.csv``); the article's is the default. Results are only
comparable with a source when computed with that source's convention.

    >>> end_supports("Fixed - Simple")
    'fixed-supported'
    >>> end_fixity_factor("fixed-fixed", "critical_speed")
    2.23
    >>> end_fixity_factor("fixed-fixed", "critical_speed", convention="euler")
    2.266888
"""

import functools

from . import checks
from .data import table
from .errors import InputError
from .formula import both, formula, where
# the support cases and their spellings are the input schema's vocabulary
from .schema import SUPPORT_CASES, end_supports

__all__ = ["SUPPORT_CASES", "DEFAULT_CONVENTION", "end_supports", "conventions",
           "end_fixity_factor", "convention_table", "convention_used"]

DEFAULT_CONVENTION = "article"
_KINDS = {"buckling": "buckling_factor", "critical_speed": "speed_factor"}


@functools.lru_cache(maxsize=None)
def _registry():
    reg = {}
    for row in table("end_fixity"):
        reg.setdefault(row["convention"], {})[row["supports"]] = row
    return reg


def conventions(kind=None):
    """Names of the conventions, optionally only those that give factors for ``kind``."""
    reg = _registry()
    if kind is None:
        return tuple(reg)
    column = _kind_column(kind)
    return tuple(c for c, rows in reg.items() if any(r[column] for r in rows.values()))


def _kind_column(kind):
    return _KINDS[checks.choice("kind", kind, tuple(_KINDS))]


def end_fixity_factor(supports, kind, convention=DEFAULT_CONVENTION):
    """End-fixity factor of ``supports`` for ``kind`` ('buckling' or 'critical_speed').

    The factor multiplies the supported-supported (pinned) result: for buckling it is 1/K² of the
    effective-length factor K; for critical speed it is (λ/π)² of the beam's first eigenvalue.

    Raises :class:`~leadscrew.errors.InputError` when the convention does not publish a factor
    for that case.
    """
    case = end_supports(supports)
    column = _kind_column(kind)
    reg = _registry()
    checks.choice("convention", convention, conventions(kind))
    row = reg[convention].get(case)
    if row is None or not row[column]:
        have = [c for c in SUPPORT_CASES if c in reg[convention] and reg[convention][c][column]]
        raise InputError("supports", case,
                         f"convention {convention!r} gives {kind} factors only for "
                         + ", ".join(repr(c) for c in have))
    return float(row[column])


def convention_table(kind):
    """``{convention: {supports: factor}}`` for every published factor of ``kind``."""
    column = _kind_column(kind)
    return {c: {s: float(r[column]) for s, r in rows.items() if r[column]}
            for c, rows in _registry().items() if any(r[column] for r in rows.values())}


@formula
def convention_used(form, convention):
    """The factor set a sizing uses: the installation's ``convention``, except that the
    article's rounded factors give way to exact theory ('euler') in the Euler form.

    The one statement of this rule: the report, the screen and the workbook (its
    ``convention_used`` cell, written from this kernel) all take it from here.

    >>> convention_used("article", "article"), convention_used("euler", "article")
    ('article', 'euler')
    >>> convention_used("euler", "thk")
    'thk'
    """
    return where(both(form == "euler", convention == DEFAULT_CONVENTION), "euler", convention)
