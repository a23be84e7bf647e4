"""Input checks shared by every module: they raise :class:`~leadscrew.errors.InputError`.

Each check accepts a Python number or a numpy array, returns it as a float or a float array, and
refuses NaN and infinity, so that no function of the package returns NaN silently.
"""

import dataclasses
import functools
import inspect
import math
import numbers

import numpy as np

from .errors import InputError, Shown, UnknownNameError

__all__ = ["finite", "positive", "non_negative", "fraction", "at_least", "choice", "is_array",
           "guarded", "instance", "lookup", "scalar"]


def is_array(value):
    return isinstance(value, np.ndarray) and value.ndim > 0


def _as_float(name, value, unit):
    if isinstance(value, (bool, np.bool_, str, bytes, dict)) or value is None:
        raise InputError(name, value, "must be a number", unit="")
    if isinstance(value, (complex, np.complexfloating)) or (
            isinstance(value, np.ndarray) and value.dtype.kind == "c"):
        raise InputError(name, value, "must be a real number, not a complex one", unit="")
    try:
        if isinstance(value, numbers.Real):
            return float(value)
        arr = np.asarray(value, dtype=float)
    except OverflowError:                   # an int such as 10**400
        raise InputError(name, Shown("a whole number too large for a float"),
                         "must be a finite number", unit="") from None
    except (TypeError, ValueError, RecursionError):     # RecursionError: a list in itself
        raise InputError(name, Shown(_short(value)), "must be a number or an array of "
                         "numbers") from None
    if arr.ndim and arr.size == 0:
        raise InputError(name, Shown("an empty array"), "must hold at least one number")
    return arr if arr.ndim else float(arr)


def _short(value):
    try:
        return repr(value)[:80]
    except RecursionError:
        return f"a {type(value).__name__} that holds itself"


def scalar(name, value, unit=""):
    """``value`` as a float if it is one finite number: a list, a tuple or an array where
    one number belongs is an :class:`InputError` naming ``name`` (not numpy's 'truth value
    of an array is ambiguous' further on)."""
    if isinstance(value, (list, tuple, dict, set)) or is_array(value):
        raise InputError(name, Shown(_short(value)), "must be one number, not a "
                         f"{type(value).__name__}", unit="")
    return finite(name, value, unit)


def instance(name, value, cls):
    """``value`` if it is a ``cls`` (a class or a tuple of classes); else a TypeError that
    names the parameter, the type received and the type wanted."""
    if not isinstance(value, cls):
        wanted = " or ".join(c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,)))
        raise TypeError(f"{name}: got {type(value).__name__} {_short(value)[:40]}, "
                        f"must be a {wanted}")
    return value


def lookup(name, value, table):
    """``table[value]`` for a name ``value`` of ``table`` (a dict); any other value (an
    unknown text, a number, a list, bytes) an :class:`UnknownNameError` listing the names."""
    try:
        return table[value] if isinstance(value, str) else table[_missing]
    except (KeyError, TypeError):
        raise UnknownNameError(name, Shown(_short(value)) if not isinstance(value, str)
                               else value, table) from None


_missing = object()


def _first_bad(arr, bad):
    idx = int(np.flatnonzero(bad)[0])
    return Shown(f"{float(arr.flat[idx])!r} at index {idx}")


def check(name, value, ok, allowed, unit):
    """``value`` (a number or an array) as a float or float array, if it is finite and
    ``ok(x)`` holds (element-wise for an array); else :class:`InputError` naming ``name``,
    the (first) bad value and ``allowed``. The rule the checks below are written with."""
    x = _as_float(name, value, unit)
    if isinstance(x, float):
        if not (math.isfinite(x) and ok(x)):
            raise InputError(name, x, allowed, unit=unit)
        return x
    bad = ~np.isfinite(x)
    with np.errstate(invalid="ignore"):
        bad |= ~ok(np.where(np.isfinite(x), x, 0.0))
        bad |= ~np.isfinite(x)
    if bad.any():
        raise InputError(name, _first_bad(x, bad), allowed, unit="")
    return x


def finite(name, value, unit=""):
    """``value`` as float (or float array) if it is a finite number."""
    return check(name, value, lambda x: x == x, "must be a finite number", unit)


def positive(name, value, unit=""):
    """``value`` if it is finite and > 0."""
    return check(name, value, lambda x: x > 0, "must be a finite number > 0", unit)


def non_negative(name, value, unit=""):
    """``value`` if it is finite and >= 0."""
    return check(name, value, lambda x: x >= 0, "must be a finite number >= 0", unit)


def at_least(name, value, low, unit=""):
    """``value`` if it is finite and >= ``low``."""
    return check(name, value, lambda x: x >= low, f"must be a finite number >= {low:g}", unit)


def fraction(name, value, low_open=True):
    """``value`` if it lies in (0, 1] (or [0, 1] with ``low_open=False``)."""
    if low_open:
        return check(name, value, lambda x: (x > 0) & (x <= 1), "must lie in (0, 1]", "")
    return check(name, value, lambda x: (x >= 0) & (x <= 1), "must lie in [0, 1]", "")


def choice(name, value, choices):
    """``value`` if it is one of ``choices``; otherwise an error listing them."""
    try:
        known = bool(value in choices)
    except (TypeError, ValueError):         # a list or an array where a name belongs
        known = False
    if not known:
        raise UnknownNameError(name, value, choices)
    return value


def _all_finite(out, depth=0):
    """True if ``out`` holds no nan, inf or complex number (in tuples, lists, dicts, arrays
    and the fields of dataclasses)."""
    if depth > 8 or isinstance(out, (str, bytes, bool)) or out is None:
        return True
    if isinstance(out, (complex, np.complexfloating)):
        return False
    if isinstance(out, (float, np.floating)):
        return math.isfinite(out)
    if isinstance(out, np.ndarray):
        if out.dtype.kind == "c":
            return False
        if out.dtype.kind == "O":
            return all(_all_finite(x, depth + 1) for x in out.flat)
        return out.dtype.kind != "f" or bool(np.isfinite(out).all())
    if isinstance(out, (tuple, list)):
        return all(_all_finite(x, depth + 1) for x in out)
    if isinstance(out, dict):
        return all(_all_finite(x, depth + 1) for x in out.values())
    if dataclasses.is_dataclass(out) and not isinstance(out, type):
        return all(_all_finite(getattr(out, f.name), depth + 1)
                   for f in dataclasses.fields(out))
    return True


def _given(args, kwargs):
    return ", ".join([_short(a) for a in args] +
                     [f"{k}={_short(v)}" for k, v in kwargs.items()])[:200]


def guarded(func):
    """Make a public function's promise hold at the edges of the number range: inputs that
    pass their own checks but overflow or underflow the arithmetic (a 1e308 m diameter, a
    1e-308 m length) raise :class:`InputError` naming the inputs, never OverflowError,
    ZeroDivisionError, RecursionError or a silent inf, nan or complex number (anywhere in
    the result: its tuples, arrays and dataclass fields)."""
    params = set(inspect.signature(func).parameters)

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
                out = func(*args, **kwargs)
        except (OverflowError, ZeroDivisionError, RecursionError):
            out = math.nan
        except TypeError as err:            # an operator's, on a text, a list, None ...
            if str(err).split(":")[0] in params:
                raise                       # names its parameter already (instance())
            raise InputError(func.__name__, Shown("(" + _given(args, kwargs) + ")"),
                             "takes numbers (or arrays of numbers) where it computes: "
                             f"{err}") from None
        if not _all_finite(out):
            given = [_short(a) for a in args] + [f"{k}={_short(v)}" for k, v in kwargs.items()]
            raise InputError(func.__name__, Shown("(" + ", ".join(given)[:200] + ")"),
                             "gives a result too large or too small for a number: use inputs "
                             "of a physical size")
        return out
    return wrapper
