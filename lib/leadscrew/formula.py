"""One definition per formula, evaluated in Python and written into Excel.

A *kernel* is a small function of plain arithmetic (``+ - * / **``, comparisons and the helpers
below). Called with floats or numpy arrays it computes; called with :class:`Expr` cell names it
returns the same expression as Excel formula text. The public functions of the package validate
their inputs and call a kernel; the Excel export calls the very same kernel with cell names, so
the workbook's live formulas cannot drift from the library.

    >>> @formula
    ... def column_load(K, Fc, d, L):
    ...     return K * Fc * d**4 / L**2
    >>> column_load(2.0, 1.0, 1.0, 2.0)
    0.5
    >>> column_load.excel(K="K", Fc="Fc", d="d", L="L")
    '=K*Fc*d^4/L^2'
    >>> sqrt(Expr("x") + 1).text
    'SQRT(x+1)'

The sheets that are no sizing kernel (the Purchasing and Inputs sheets) write their formulas
with the same algebra: texts joined (:func:`join`) and compared (``==`` as Excel compares,
case ignored), ``IF``/``IFERROR``, text functions and lookups, each computing its value as
the spreadsheet would, so that no formula text is written by hand and each cell stores the
value of its own formula. An Excel error has the value NaN; a constant that is not finite, a
comparison Excel would not compute alike and arithmetic on a text are refused.
"""

import functools
import inspect
import math
import operator

import numpy as np

__all__ = ["Expr", "formula", "pi", "sqrt", "minimum", "maximum", "where", "both", "absolute",
           "sin", "cos", "either", "lookup", "blank", "given", "range_abs", "total",
           "sumproduct", "peak_abs", "largest", "smallest", "round_to", "excel_number",
           "excel_text", "join", "iferror", "text_part", "trim", "lower", "is_number", "index",
           "vlookup", "match", "count_if", "left", "mid", "find", "length", "substitute",
           "decimal_text", "number_of", "not_available", "choose"]

# precedence of Excel operators, low to high (& joins texts below + and -)
_CMP, _CAT, _ADD, _MUL, _NEG, _POW, _ATOM = 1, 2, 3, 4, 5, 6, 7

pi = math.pi


def excel_number(x):
    """Excel text for a number, exact to double precision (``1.403E+7``, signed exponent).

    A spreadsheet has no infinity and no NaN: those are refused, not written as text that a
    spreadsheet would read as a name (``INF``) or an error.

    >>> excel_number(14.03e6)
    '14030000'
    >>> excel_number(float("inf"))
    Traceback (most recent call last):
    ...
    ValueError: a formula cannot hold the number inf
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"a formula cannot hold the number {x!r}")
    if x == math.pi:
        return "PI()"
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    text = repr(x).upper()
    if "E" in text and "E-" not in text and "E+" not in text:
        text = text.replace("E", "E+")
    return text


class Expr:
    """A piece of Excel formula text that supports Python arithmetic.

    An expression may carry the ``value`` it stands for (a number, a text, or an array for a
    range): arithmetic and the functions below then compute the value alongside the text, so
    a kernel called with valued cells gives its formula and its result at once (the workbook
    stores both). Without a value (None) only the text is built.

    >>> e = Expr("a", value=2.0) * 3 + 1
    >>> e.text, e.value
    ('a*3+1', 7.0)
    """

    __slots__ = ("text", "prec", "value")
    __array_ufunc__ = None  # make numpy defer to Expr's reflected operators

    def __init__(self, text, prec=_ATOM, value=None):
        self.text = str(text)
        self.prec = prec
        self.value = value

    def __repr__(self):
        return f"Expr({self.text!r})"

    @property
    def formula(self):
        """The expression as a cell's formula: ``=`` and its text."""
        return "=" + self.text

    @staticmethod
    def wrap(x):
        """``x`` as an expression: a number, TRUE/FALSE, or a text literal for a str (a cell
        or a defined name is an ``Expr`` already). Anything else is refused (TypeError): a
        formula has no None (a blank is :func:`blank`), no list and no object."""
        if isinstance(x, Expr):
            return x
        if isinstance(x, np.ndarray) and x.ndim == 0:       # a numpy result of one number
            x = x.item()
        if isinstance(x, (bool, np.bool_)):
            return Expr("TRUE" if x else "FALSE", value=float(x))
        if isinstance(x, str):
            return Expr('"' + x.replace('"', '""') + '"', value=x)
        if not isinstance(x, (int, float, np.integer, np.floating)):
            raise TypeError(f"a formula cannot hold {x!r} ({type(x).__name__}): numbers, "
                            "texts and TRUE/FALSE only (a blank cell: blank() or given())")
        text = excel_number(x)
        return Expr(text, _ADD if text.startswith("-") else _ATOM, value=float(x))

    def _bin(self, op, other, prec, swap=False):
        a, b = (Expr.wrap(other), self) if swap else (self, Expr.wrap(other))
        if prec == _CMP:
            _comparable(a, op, b)
        left = a.text if a.prec >= prec and not (prec == _POW and a.prec == _POW) else f"({a.text})"
        # the right side needs brackets at equal precedence for - / ^ (left-associative in Excel)
        strict = op in ("-", "/", "^")
        right = b.text if (b.prec > prec or (b.prec == prec and not strict)) else f"({b.text})"
        value = None
        if a.value is not None and b.value is not None:
            if prec == _CMP:                   # TRUE/FALSE count as 1/0 in arithmetic
                value = _plain(np.asarray(_compare(op, a.value, b.value), float))
            else:
                value = _OPS[op](_number(a.value, op), _number(b.value, op))
        return Expr(f"{left}{op}{right}", prec, value)

    def __add__(self, o): return self._bin("+", o, _ADD)
    def __radd__(self, o): return self._bin("+", o, _ADD, swap=True)
    def __sub__(self, o): return self._bin("-", o, _ADD)
    def __rsub__(self, o): return self._bin("-", o, _ADD, swap=True)
    def __mul__(self, o): return self._bin("*", o, _MUL)
    def __rmul__(self, o): return self._bin("*", o, _MUL, swap=True)
    def __truediv__(self, o): return self._bin("/", o, _MUL)
    def __rtruediv__(self, o): return self._bin("/", o, _MUL, swap=True)
    def __pow__(self, o): return self._bin("^", o, _POW)
    def __rpow__(self, o): return self._bin("^", o, _POW, swap=True)
    def __lt__(self, o): return self._bin("<", o, _CMP)
    def __le__(self, o): return self._bin("<=", o, _CMP)
    def __gt__(self, o): return self._bin(">", o, _CMP)
    def __ge__(self, o): return self._bin(">=", o, _CMP)
    # == and != write Excel's = and <> (a kernel's comparison, not Python identity); texts
    # compare without regard to case, as in Excel
    def __eq__(self, o): return self._bin("=", o, _CMP)
    def __ne__(self, o): return self._bin("<>", o, _CMP)
    __hash__ = None

    def __neg__(self):
        # Excel binds unary minus tighter than ^, so -x^2 would square -x: keep brackets
        inner = self.text if self.prec == _ATOM else f"({self.text})"
        return Expr(f"-{inner}", _ADD, None if self.value is None else -self.value)

    def __pos__(self):
        return self

    def __bool__(self):
        raise TypeError("an Excel expression has no truth value; use where() in kernels")


_OPS = {"+": operator.add, "-": operator.sub, "*": operator.mul, "/": operator.truediv,
        "^": operator.pow, "<": operator.lt, "<=": operator.le, ">": operator.gt,
        ">=": operator.ge, "=": operator.eq, "<>": operator.ne}


def _comparable(a, op, b):
    """Refuse (TypeError) a comparison that would not be right in Excel: one of TRUE/FALSE or
    of another comparison. Excel holds TRUE apart from 1 (``1=TRUE`` is FALSE, ``1<TRUE`` is
    TRUE) while a value here is 1.0 for both, and it would read ``a>0=b`` as ``(a>0)=b``."""
    for x in (a, b):
        if x.prec == _CMP or x.text in ("TRUE", "FALSE"):
            raise TypeError(f"{a.text}{op}{b.text}: a comparison with TRUE/FALSE or another "
                            "comparison is not what Excel computes; use the condition itself, "
                            "both(), either() or where(cond, 1, 0)")


def _is_text(v):
    """Whether a value is a text (or an array of texts)."""
    return isinstance(v, str) or (isinstance(v, np.ndarray) and v.dtype.kind in "US")


def _compare(op, a, b):
    """Excel's comparison of two values: texts without regard to case, and a number below
    any text (``1<"a"`` is TRUE), where Python would refuse or compare case."""
    if _is_text(a) and _is_text(b):
        a, b = np.char.lower(np.asarray(a, str)), np.char.lower(np.asarray(b, str))
    elif _is_text(a) or _is_text(b):
        a = np.full(np.shape(a), float(_is_text(a)))
        b = np.full(np.shape(b), float(_is_text(b)))
    return _OPS[op](a, b)


def _number(v, op):
    """A value in arithmetic: a text is refused (Excel gives #VALUE! for ``"a"+1``, Python
    would join two texts)."""
    if _is_text(v):
        raise TypeError(f"a text ({v!r}) in arithmetic ({op}): join texts with join()")
    return v


def _plain(x):
    """A 0-d numpy result as a Python scalar (arrays stay arrays)."""
    if isinstance(x, np.ndarray) and x.ndim == 0:
        return x.item()
    if isinstance(x, np.generic):
        return x.item()
    return x


def _call(name, *args, fn=None):
    """``NAME(args)``; with ``fn``, its value ``fn(*values)`` when every argument has one."""
    args = [Expr.wrap(a) for a in args]
    value = None
    if fn is not None and all(a.value is not None for a in args):
        with np.errstate(all="ignore"):
            value = _plain(fn(*(a.value for a in args)))
    return Expr(f"{name}({','.join(a.text for a in args)})", value=value)


def _is_expr(*args):
    return any(isinstance(a, Expr) for a in args)


def sqrt(x):
    """Square root: ``np.sqrt`` on numbers, ``SQRT()`` on expressions."""
    return _call("SQRT", x, fn=np.sqrt) if _is_expr(x) else np.sqrt(x)


def absolute(x):
    """Magnitude: ``np.abs`` on numbers, ``ABS()`` on expressions."""
    return _call("ABS", x, fn=np.abs) if _is_expr(x) else np.abs(x)


def range_abs(x):
    """Element-wise |x| of a cell range inside ``SUMPRODUCT``: ``x*((x>0)-(x<0))`` in Excel,
    since Gnumeric gives #VALUE! for ``ABS()`` of a range there (LibreOffice does not).

    >>> range_abs(Expr("w")).text
    'w*((w>0)-(w<0))'
    """
    if _is_expr(x):
        return x * ((x > 0) - (x < 0))
    return np.abs(x)


def sin(x):
    """Sine of an angle in radians: ``SIN()`` in Excel."""
    return _call("SIN", x, fn=np.sin) if _is_expr(x) else np.sin(x)


def cos(x):
    """Cosine of an angle in radians: ``COS()`` in Excel."""
    return _call("COS", x, fn=np.cos) if _is_expr(x) else np.cos(x)


def _along_last(reduce, x):
    """``reduce`` over the last axis: the phases of one design, or of each candidate's row."""
    x = np.asarray(x)
    return reduce(x) if x.ndim == 0 else reduce(x, axis=-1)


def total(x):
    """Sum of an array: ``SUM()`` of a cell range in Excel.

    >>> total(Expr("T")).text
    'SUM(T)'
    """
    return _call("SUM", x, fn=np.sum) if _is_expr(x) else _along_last(np.sum, x)


def sumproduct(a, *rest):
    """Sum of element-wise products: ``SUMPRODUCT()`` in Excel, which evaluates its arguments
    as arrays, so ``(F>0)*F^3`` over a range works without an array formula (one argument:
    the sum of that array; TRUE/FALSE inside need an arithmetic operator, ``(k=x)*r``, as
    Excel's SUMPRODUCT counts a bare TRUE as 0).

    >>> sumproduct(Expr("F") ** 2, Expr("t")).text
    'SUMPRODUCT(F^2,t)'
    """
    arrays = (a,) + rest
    if _is_expr(*arrays):
        return _call("SUMPRODUCT", *arrays,
                     fn=lambda *v: np.sum(functools.reduce(np.multiply, v)))
    return _along_last(np.sum, functools.reduce(operator.mul, arrays))


def peak_abs(x):
    """Largest magnitude of an array: ``MAX(MAX(r),-MIN(r))`` in Excel (no array formula).

    >>> peak_abs(Expr("F")).text
    'MAX(MAX(F),-MIN(F))'
    """
    if _is_expr(x):
        return _call("MAX", _call("MAX", x, fn=np.max), -_call("MIN", x, fn=np.min),
                     fn=max)
    return _along_last(np.max, np.abs(x))


def largest(x):
    """Largest element of an array: ``MAX()`` of a range in Excel."""
    return _call("MAX", x, fn=np.max) if _is_expr(x) else _along_last(np.max, x)


def smallest(x):
    """Smallest element of an array: ``MIN()`` of a range in Excel."""
    return _call("MIN", x, fn=np.min) if _is_expr(x) else _along_last(np.min, x)


def minimum(a, b):
    """Element-wise smaller of two values: ``MIN()`` in Excel."""
    return _call("MIN", a, b, fn=np.minimum) if _is_expr(a, b) else np.minimum(a, b)


def maximum(a, b):
    """Element-wise larger of two values: ``MAX()`` in Excel."""
    return _call("MAX", a, b, fn=np.maximum) if _is_expr(a, b) else np.maximum(a, b)


def _logical(name, decisive, a, b):
    """``NAME(a,b)`` (AND or OR); its value decided by a known ``decisive`` value (FALSE for
    AND, TRUE for OR) even where the other argument has none."""
    e = _call(name, a, b)
    values = [Expr.wrap(x).value for x in (a, b)]
    if any(v is not None and not np.ndim(v) and bool(v) == decisive for v in values):
        e.value = float(decisive)
    elif all(v is not None for v in values):
        logic = np.logical_or if decisive else np.logical_and
        e.value = _plain(np.asarray(logic(*values), float))
    return e


def both(a, b):
    """Logical and: ``AND()`` in Excel.

    >>> both(Expr("f") == "euler", Expr("c") == "article").text
    'AND(f="euler",c="article")'
    """
    return _logical("AND", False, a, b) if _is_expr(a, b) else np.logical_and(a, b)


def lookup(table, key, keys, column=None, columns=None, value=None):
    """The entry of a table for ``key`` in its list ``keys`` (and, for a two-way table,
    ``column`` in ``columns``): ``INDEX(table,MATCH(key,keys,0)[,MATCH(column,columns,0)])``,
    exact matches only. ``value`` is what the library finds there (the expression's value);
    without it, a one-way lookup finds its value in the values of ``table`` and ``keys``
    (lists; texts matched without regard to case), #N/A (NaN) where the key is missing.

    >>> lookup(Expr("tab_E"), Expr("screw_material"), Expr("materials")).text
    'INDEX(tab_E,MATCH(screw_material,materials,0))'
    >>> lookup(Expr("E", value=[1.0, 2.0]), "Steel", Expr("m", value=["brass", "steel"])).value
    2.0
    """
    match = _call_or_error("MATCH", lambda k, ks, _: next(
        (float(n) for n, x in enumerate(ks, 1) if _same_text(x, k)), math.nan), key, keys, 0)
    args = [table, match]
    if column is not None:
        args.append(_call("MATCH", column, columns, 0))
    e = index(*args) if column is None else _call("INDEX", *args)
    if value is not None or column is not None:
        e.value = value
    return e


def blank(x):
    """Whether an optional input is left blank: ``x=""`` in Excel (its value: whether the
    library has no value or an empty text, ``x.value in (None, "")``).

    >>> blank(Expr("screw_friction")).text
    'screw_friction=""'
    """
    x = Expr.wrap(x)
    return Expr(f'{x.text}=""', _CMP, float(_is_blank(x.value)))


def given(x):
    """Whether an optional input is filled in: ``x<>""`` in Excel."""
    x = Expr.wrap(x)
    return Expr(f'{x.text}<>""', _CMP, float(not _is_blank(x.value)))


def _is_blank(v):
    return v is None or (isinstance(v, str) and v == "")


def either(a, b):
    """Logical or: ``OR()`` in Excel."""
    return _logical("OR", True, a, b) if _is_expr(a, b) else np.logical_or(a, b)


def where(cond, a, b):
    """``a`` where ``cond`` holds, else ``b``: ``IF()`` in Excel. Its value is the value of
    the branch the condition's value takes (the other branch may have none); an error or a
    text as the condition is an error."""
    if not _is_expr(cond, a, b):
        return np.where(cond, a, b)
    e = _call("IF", cond, a, b)
    cond, a, b = (Expr.wrap(x) for x in (cond, a, b))
    if cond.value is None:
        return e
    if np.ndim(cond.value):
        if a.value is not None and b.value is not None:
            e.value = _plain(np.where(cond.value, a.value, b.value))
    elif _is_error(cond.value) or _is_text(cond.value):     # #N/A, or #VALUE! for a text
        e.value = math.nan
    else:
        e.value = (a if cond.value else b).value
    return e


def round_to(x, digits):
    """``x`` rounded to ``digits`` decimals: ``ROUND()`` in Excel.

    Python rounds an exact half to even, Excel away from zero; the two differ only on a value
    that lies exactly half-way at that decimal, which a computed double practically never does.

    >>> round_to(Expr("m"), 9).text
    'ROUND(m,9)'
    """
    return _call("ROUND", x, digits, fn=np.round) if _is_expr(x) else np.round(x, digits)


# -- texts, errors and lookups: each writes one Excel function and computes its value.
# An Excel error (#N/A, #VALUE!, #DIV/0!) has the value NaN here; a text function of an
# error is an error, as in Excel.

def _is_error(v):
    """Whether a value stands for an Excel error: a NaN or an infinity."""
    return isinstance(v, (float, np.floating)) and not math.isfinite(v)


def excel_text(v):
    """A value as Excel writes it into a text (``""&x``): a text as it is, a number in up to
    15 significant digits without a trailing ``.0`` (``3``, ``0.3``, ``1E+20``).

    >>> excel_text(3.0), excel_text(0.1 + 0.2), excel_text("ball")
    ('3', '0.3', 'ball')
    """
    if isinstance(v, str):
        return v
    return f"{float(v) + 0.0:.15g}".upper()


def _call_or_error(name, fn, *args):
    """``NAME(args)``; its value ``fn(*values)`` when every argument has one, an error (NaN)
    when one of them is an error, as Excel's text and lookup functions give."""
    e = _call(name, *args)
    values = [Expr.wrap(a).value for a in args]
    if all(v is not None for v in values):
        e.value = math.nan if any(map(_is_error, values)) else fn(*values)
    return e


def join(*parts):
    """Texts and numbers joined into one text: ``a&b&c`` in Excel (a number as Excel writes
    it, :func:`excel_text`). TRUE/FALSE are refused (TypeError): Excel writes them as words,
    while their value here is 1.0 or 0.0; join ``where(cond, "yes", "no")`` instead.

    >>> e = join(Expr("kind", value="ball"), " screw, ", Expr("n", value=2.0))
    >>> e.text, e.value
    ('kind&" screw, "&n', 'ball screw, 2')
    """
    parts = [Expr.wrap(p) for p in parts]
    for p in parts:
        if p.prec == _CMP or p.text in ("TRUE", "FALSE"):
            raise TypeError(f"join() of a TRUE/FALSE ({p.text}): Excel writes it as a word; "
                            "join where(cond, text, other text)")
    text = "&".join(p.text if p.prec >= _CAT else f"({p.text})" for p in parts)
    values = [p.value for p in parts]
    value = None
    if all(v is not None for v in values):
        value = math.nan if any(map(_is_error, values)) else "".join(map(excel_text, values))
    return Expr(text, _CAT, value)


def iferror(x, fallback):
    """``x``, or ``fallback`` where ``x`` is an error: ``IFERROR()`` in Excel. Its value is
    the fallback's where the value of ``x`` is an error (NaN), else that of ``x``.

    >>> iferror(Expr("r", value=math.nan), "none").value
    'none'
    """
    e = _call("IFERROR", x, fallback)
    x, fallback = Expr.wrap(x), Expr.wrap(fallback)
    e.value = fallback.value if _is_error(x.value) else x.value
    return e


def text_part(x):
    """The text a value is, '' where it is a number or a blank: ``T()`` in Excel (a blank
    cell looked up reads '' in every spreadsheet, where ``""&x`` gives "0" in Gnumeric)."""
    return _call_or_error("T", lambda v: v if isinstance(v, str) else "", x)


def trim(x):
    """A text without leading, trailing and repeated spaces: ``TRIM()`` in Excel (a number
    becomes its text)."""
    return _call_or_error("TRIM", lambda v: " ".join(w for w in excel_text(v).split(" ") if w), x)


def lower(x):
    """A text in lower case: ``LOWER()`` in Excel."""
    return _call_or_error("LOWER", lambda v: excel_text(v).lower(), x)


def length(x):
    """The number of characters of a text: ``LEN()`` in Excel."""
    return _call_or_error("LEN", lambda v: float(len(excel_text(v))), x)


def left(x, n):
    """The first ``n`` characters of a text: ``LEFT()`` in Excel."""
    return _call_or_error("LEFT", lambda v, k: excel_text(v)[:max(0, int(k))], x, n)


def mid(x, start, n):
    """``n`` characters of a text from the ``start``-th (1 the first): ``MID()`` in Excel."""
    return _call_or_error("MID", lambda v, a, k: excel_text(v)[int(a) - 1:int(a) - 1 + int(k)],
                      x, start, n)


def find(needle, x):
    """Where ``needle`` first occurs in the text ``x`` (1 the first character; case counts):
    ``FIND()`` in Excel, an error (#VALUE!) where it does not occur."""
    def position(n, v):
        k = excel_text(v).find(excel_text(n))
        return math.nan if k < 0 else float(k + 1)
    return _call_or_error("FIND", position, needle, x)


def decimal_text(x, decimals):
    """A number as a text with ``decimals`` decimals: ``TEXT(x,"0.0")`` in Excel (rounded as
    Python formats the double, which differs from Excel only on an exact half)."""
    code = "0." + "0" * decimals if decimals else "0"
    return _call_or_error("TEXT", lambda v, _: f"{float(v):.{decimals}f}", x, code)


def number_of(x):
    """The number a text spells: ``VALUE()`` in Excel (an error, #VALUE!, for other text)."""
    def parse(v):
        try:
            return float(v)
        except ValueError:
            return math.nan
    return _call_or_error("VALUE", parse, x)


def is_number(x):
    """Whether a cell holds a number: ``ISNUMBER()`` in Excel (a text, an error and a blank,
    value None, are none)."""
    x = Expr.wrap(x)
    v = x.value
    number = v is not None and not _is_text(v) and not _is_error(v)
    return Expr(f"ISNUMBER({x.text})", value=float(number))


def not_available():
    """The error #N/A: ``NA()`` in Excel (its value NaN)."""
    return Expr("NA()", value=math.nan)


def _entry(values, k):
    """Entry ``k`` (1 the first) of a list of values; an error (NaN) outside it."""
    k = int(k)
    return values[k - 1] if 1 <= k <= len(values) else math.nan


def index(table, row):
    """Entry ``row`` (1 the first) of a one-column range: ``INDEX(table,row)`` in Excel. Its
    value is that entry of the table's value (a list); an error (NaN) outside the table.

    >>> index(Expr("tab", value=["a", "b"]), Expr("r", value=2.0)).value
    'b'
    """
    return _call_or_error("INDEX", lambda t, r: _plain(_entry(list(t), r)), table, row)


def substitute(x, old, new):
    """The text ``x`` with every ``old`` replaced by ``new``: ``SUBSTITUTE()`` in Excel."""
    return _call_or_error("SUBSTITUTE", lambda v, o, n: excel_text(v).replace(
        excel_text(o), excel_text(n)), x, old, new)


def _same_text(a, b):
    """Excel's equality of two cell values (texts without regard to case)."""
    return bool(_compare("=", a, b))


def vlookup(key, table, column):
    """Column ``column`` of the first row of ``table`` whose first column equals ``key``
    (exactly; texts without regard to case): ``VLOOKUP(key,table,column,FALSE)`` in Excel,
    #N/A (NaN) where no row matches. The table's value is a list of rows."""
    def find_row(k, rows, col, _exact):
        return next((r[int(col) - 1] for r in rows if _same_text(r[0], k)), math.nan)
    return _call_or_error("VLOOKUP", find_row, key, table, column, False)


def match(key, keys):
    """Position (1 the first) of the first of ``keys`` that equals ``key`` (exactly; texts
    without regard to case): ``MATCH(key,keys,0)`` in Excel, #N/A (NaN) where none does.

    >>> match(Expr("m", value=0.1), Expr("r", value=[0.3, 0.1, 0.1])).value
    2.0
    """
    def position(k, values, _exact):
        return next((float(j) for j, v in enumerate(values, 1) if _same_text(v, k)), math.nan)
    return _call_or_error("MATCH", position, key, keys, 0)


def count_if(cells, criterion):
    """How many cells of a range equal ``criterion`` (texts without regard to case):
    ``COUNTIF(cells,criterion)`` in Excel. A criterion with an operator (``">0"``) is refused,
    its value would not be an equality."""
    if isinstance(criterion, str) and criterion[:1] in "<>=":
        raise ValueError(f"count_if() counts equal cells, not {criterion!r}")
    return _call_or_error("COUNTIF", lambda c, k: float(sum(_same_text(v, k) for v in c)),
                      cells, criterion)


def choose(k, *options):
    """Option ``k`` (1 the first) of ``options``: ``CHOOSE(k,options...)`` in Excel; an error
    (NaN) outside them."""
    e = _call("CHOOSE", k, *options)
    k = Expr.wrap(k)
    if k.value is not None:
        e.value = _entry([Expr.wrap(o).value for o in options], round(k.value))
    return e


def formula(kernel):
    """Give ``kernel`` ``.expr(**cells)``, the :class:`Expr` it computes from those cells (to
    compose into a larger formula), and ``.excel(**cells)``, that expression as formula text.

    Scalars come back as Python floats, arrays as arrays.
    """
    params = tuple(inspect.signature(kernel).parameters)

    @functools.wraps(kernel)
    def evaluate(*args, **kwargs):
        out = kernel(*args, **kwargs)
        if isinstance(out, np.ndarray) and out.ndim == 0:
            return float(out) if out.dtype.kind in "fiub" else out.item()
        if isinstance(out, np.floating):
            return float(out)
        return out

    def expr(**cells):
        missing = set(params) - set(cells)
        if missing:
            raise TypeError(f"{kernel.__name__}.excel() needs cells for {sorted(missing)}")
        unknown = set(cells) - set(params)
        if unknown:
            raise TypeError(f"{kernel.__name__}() has no parameters {sorted(unknown)}")
        return Expr.wrap(kernel(**{p: c if isinstance(c, Expr) else Expr(c)
                                   for p, c in cells.items()}))

    def excel(**cells):
        return "=" + expr(**cells).text

    evaluate.expr = expr
    evaluate.excel = excel
    evaluate.params = params
    evaluate.kernel = kernel
    return evaluate
