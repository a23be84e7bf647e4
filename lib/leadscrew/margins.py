"""The one rule that judges a value against its limit: the margin, pass or fail, the governing
check.

Every evaluation of a sizing uses these definitions: the sizing report (floats), the catalogue
screen (numpy arrays over candidates), the notebooks' results tables and the workbook (Excel
formulas written from the same kernels), so that no two of them can disagree on a verdict.

* **Margin.** The unused fraction of the limit: ``(limit − value)/|limit|`` for a limit the
  value must not exceed (sense ``"max"``), ``(value − limit)/|limit|`` for a limit it must reach
  (``"min"``). A limit of zero has no size to take a fraction of (a required backlash of 0 µm):
  the margin is then taken against the value, ``(limit − value)/|value|`` (−100 % for any
  positive value against a zero maximum), and is 0 when value and limit are both 0, so the
  check passes exactly when the value meets the limit. Margins are finite and rounded to
  :data:`DECIMALS` decimals, so that a margin of exactly zero (THK's 0.02-mm resolution from a
  40-mm lead and 2000 counts) is zero in every engine and not decided by the last bit of
  floating-point rounding.
* **Pass.** A check passes when its margin is >= 0.
* **Governing check.** The check with the least margin; of equal margins, the first in the
  report's order (Excel's ``MATCH(MIN(r),r,0)``).

    >>> margin(90.0, 100.0, "max"), margin(120.0, 100.0, "min")
    (0.1, 0.2)
    >>> margin(0.0, 0.0, "max"), margin(3e-6, 0.0, "max")
    (0.0, -1.0)
    >>> margin_below.excel(value="v", limit="L")
    '=ROUND((L-v)/IF(L<>0,ABS(L),IF(v<>0,ABS(v),1)),9)'
"""

import numpy as np

from . import checks
from .checks import guarded
from .errors import InputError
from .formula import absolute, formula, round_to, where

__all__ = ["DECIMALS", "SENSES", "margin", "margin_below", "margin_above", "passes",
           "governing_index"]

#: decimals a margin (a fraction of its limit) is rounded to: 1e-9 of the limit
DECIMALS = 9
#: 'max': the value must not exceed the limit; 'min': the value must reach it
SENSES = ("max", "min")


@formula
def _scale(value, limit):
    """What a margin is a fraction of: |limit|, or |value| for a zero limit, or 1."""
    return where(limit != 0, absolute(limit), where(value != 0, absolute(value), 1))


@guarded
@formula
def margin_below(value, limit):
    """Margin of a value that must not exceed ``limit``: (limit − value)/|limit|, rounded."""
    return round_to((limit - value) / _scale.kernel(value, limit), DECIMALS)


@guarded
@formula
def margin_above(value, limit):
    """Margin of a value that must reach ``limit``: (value − limit)/|limit|, rounded."""
    return round_to((value - limit) / _scale.kernel(value, limit), DECIMALS)


def margin(value, limit, sense):
    """The margin of ``value`` against ``limit`` (floats or arrays); None without a limit."""
    if limit is None:
        return None
    if not isinstance(sense, str) or sense not in SENSES:
        raise InputError("sense", sense, "must be 'max' or 'min'")
    kernel = margin_below if sense == "max" else margin_above
    if not (checks.is_array(value) or checks.is_array(limit)):    # one check: finite numbers
        return kernel(checks.scalar("value", value), checks.scalar("limit", limit))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):   # the screen's arrays
        return kernel.kernel(value, limit)


def passes(m):
    """Pass (True), fail (False) or no verdict (None, a check without a limit)."""
    if m is None:
        return None
    if isinstance(m, np.ndarray):
        return m >= 0
    return bool(checks.scalar("m", m) >= 0)


def governing_index(margins):
    """Index of the governing check among ``margins`` (None entries have no limit and never
    govern): the least margin, the first of equal ones. None when no check has a limit."""
    checks.instance("margins", margins, (list, tuple, np.ndarray))
    margins = [None if m is None else checks.scalar(f"margins[{k}]", m)
               for k, m in enumerate(margins)]
    best = None
    for k, m in enumerate(margins):
        if m is not None and (best is None or m < margins[best]):
            best = k
    return best
