"""What a sizing returns: a :class:`SizingReport` of :class:`Check` (value against limit, its
margin and pass or fail) and of :class:`Quantity` (every computed quantity by key), naming the
governing (least-margin) check. All values are SI.
"""

import functools
from dataclasses import dataclass, field
from typing import NamedTuple

from .errors import InputError
from .margins import governing_index, margin, passes
from .model import CHECK_DECLARATIONS
from .units import SI, unit_system

__all__ = ["Check", "declared_check", "Quantity", "SizingReport"]


_DECLARED = {key: (name, sense) for key, name, sense in CHECK_DECLARATIONS}


@dataclass(frozen=True)
class Check:
    """One check: ``value`` against ``limit``; ``sense`` 'max' means value must not exceed the
    limit, 'min' that it must reach it. ``margin`` is the unused fraction of the limit."""

    key: str
    name: str
    value: float
    limit: float
    sense: str
    kind: str
    source: str = ""

    @functools.cached_property          # (a frozen check: worked out once, when first read)
    def margin(self):
        """The unused fraction of the limit (:func:`leadscrew.margins.margin`)."""
        return margin(self.value, self.limit, self.sense)

    @property
    def passed(self):
        return passes(self.margin)


def declared_check(key, value, limit, kind, source=""):
    """The :class:`Check` ``key`` of :data:`CHECK_DECLARATIONS` (its name and sense from
    there) of ``value`` against ``limit``."""
    name, sense = _DECLARED[key]
    return Check(key, name, value, limit, sense, kind, source)


class Quantity(NamedTuple):
    """One computed quantity of a sizing: its value (SI units, or a text such as 'yes'), its
    unit kind (:mod:`leadscrew.units`) and what it is. Its key is the JSON key and the
    workbook's defined name."""

    value: object
    kind: str
    text: str


@dataclass(frozen=True)
class SizingReport:
    """Every check and every computed quantity of one axis and screw."""

    name: str
    checks: tuple
    quantities: dict = field(default_factory=dict)   # key -> Quantity
    phase_table: object = None
    drive: object = None

    @property
    def passed(self):
        return all(c.passed is not False for c in self.checks)

    @property
    def governing(self):
        """The check with the least margin."""
        k = governing_index([c.margin for c in self.checks])
        return None if k is None else self.checks[k]

    def check(self, key):
        for c in self.checks:
            if c.key == key:
                return c
        raise InputError("key", key, "must be one of " + ", ".join(c.key for c in self.checks))

    def to_frame(self, units="metric"):
        """Table of checks shown in ``units`` ('metric' or 'inch')."""
        import pandas as pd
        us = unit_system(units)
        gov = self.governing
        rows = []
        for c in self.checks:
            rows.append({
                "check": c.name,
                "value": us.to_display(c.value, c.kind),
                "limit": None if c.limit is None else us.to_display(c.limit, c.kind),
                "unit": us.label(c.kind),
                "margin": c.margin,
                "result": "info" if c.passed is None else ("pass" if c.passed else "FAIL"),
                "governing": c is gov,
            })
        return pd.DataFrame(rows).set_index("check")

    def to_dict(self, units=SI):
        """Every input and computed quantity by key, with its unit, for JSON."""
        us = unit_system(units)
        out = {}
        for key, (value, kind, text) in self.quantities.items():
            shown = value if isinstance(value, str) else us.to_display(value, kind)
            out[key] = {"value": shown, "unit": us.label(kind), "description": text}
        out["checks"] = [{"key": c.key, "name": c.name, "value": us.to_display(c.value, c.kind),
                          "limit": None if c.limit is None else us.to_display(c.limit, c.kind),
                          "unit": us.label(c.kind), "margin": c.margin, "passed": c.passed}
                         for c in self.checks]
        g = self.governing
        out["governing"] = g.key if g else None
        return out

    def _repr_html_(self):
        frame = self.to_frame()
        def colour(row):
            r = row["result"]
            c = "#c8f0c8" if r == "pass" else "#f4c2c2" if r == "FAIL" else "#eeeeee"
            return [f"background-color: {c}"] * len(row)
        return frame.style.apply(colour, axis=1).format(precision=4, na_rep="").to_html()
