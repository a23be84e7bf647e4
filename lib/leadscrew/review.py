"""The review report: one case on paper, every check and its margin, and the sign-off.

A review report is one self-contained HTML page (CSS inline, plots as embedded PNG data URIs, no
scripts, no widgets) that prints well on A4 or Letter: the case, its revision and date, the
inputs in the chosen unit system, every check with value, limit, margin and PASS/FAIL (the
governing check marked), the other results, the plots, the notes and the sign-off fields
(prepared, checked, approved).

The functions here are pure: data in, text (or PNG bytes) out. Nothing is read from or written
to disk. The building blocks are plain records of display text:

* :class:`Line` (an input or a result: label, value, unit, note),
* :class:`CheckLine` (a check: value, limit, unit, margin, result, governing or not),
* :class:`Figure` (a caption and PNG bytes), :class:`Table` (a titled grid of text),
* :class:`Part` (the lines, checks, figures and tables of one axis or one lesson).

:func:`review_html` lays out one or more parts as the report. The adapters turn the engine's
objects into those records in a unit system: :func:`checks_from_report` and
:func:`quantities_from_report` (a :class:`~leadscrew.sizing.SizingReport`),
:func:`checks_from_rows`, :func:`results_from_rows` and :func:`inputs_from_rows` (the results
table of a notebook view, :class:`leadscrew.views.Row`), :func:`table_from_frame` (a DataFrame
of display values). :func:`sizing_review` makes the whole report of a case file (what
``python -m leadscrew report CASE --format html`` prints).
"""

import base64
import datetime
import html
import io
import math
import numbers
import re
from dataclasses import dataclass

from .units import unit_system

__all__ = ["Line", "CheckLine", "Figure", "Table", "Part", "SIGNOFF", "number", "margin_text",
           "checks_from_report", "quantities_from_report", "checks_from_rows",
           "results_from_rows", "inputs_from_rows", "table_from_frame", "margin_chart",
           "review_html", "sizing_review", "paper_for", "exact", "case_inputs"]

#: the sign-off roles of the last section
SIGNOFF = ("prepared", "checked", "approved")
#: page sizes the report knows (CSS @page size)
PAPERS = {"A4": "A4", "Letter": "letter"}


@dataclass(frozen=True)
class Line:
    """One input or result: ``label``, ``value`` and ``unit`` as display text, a ``note``."""

    label: str
    value: str
    unit: str = ""
    note: str = ""


@dataclass(frozen=True)
class CheckLine:
    """One check as display text: ``value`` and ``limit`` (with ``≤``/``≥`` from ``sense``)
    in ``unit``; ``margin`` the unused fraction of the limit (a float, None without a limit);
    ``passed`` True, False or None (no limit: information only); ``governing`` marks the
    check with the least margin."""

    name: str
    value: str
    limit: str
    unit: str
    margin: float = None
    passed: bool = None
    sense: str = "max"
    note: str = ""
    governing: bool = False

    @property
    def result(self):
        """'PASS', 'FAIL' or '' (no limit)."""
        return "" if self.passed is None else ("PASS" if self.passed else "FAIL")


@dataclass(frozen=True)
class Figure:
    """A plot: ``png`` bytes and a ``caption``; ``width`` a CSS width ('60%') for a small
    one (default: the width of the page at most)."""

    caption: str
    png: bytes
    width: str = ""


@dataclass(frozen=True)
class Table:
    """A titled grid of display text: ``columns`` (header texts) and ``rows`` (tuples of
    text, one per column); ``numeric`` names the columns to align right."""

    title: str
    columns: tuple
    rows: tuple
    numeric: tuple = ()
    note: str = ""


@dataclass(frozen=True)
class Part:
    """What the report shows of one axis (or one lesson): its ``title`` ('' for the only
    part), ``inputs`` and ``results`` (:class:`Line`), ``checks`` (:class:`CheckLine`),
    ``figures`` (:class:`Figure`) and ``tables`` (:class:`Table`)."""

    title: str = ""
    inputs: tuple = ()
    checks: tuple = ()
    results: tuple = ()
    figures: tuple = ()
    tables: tuple = ()

    @property
    def governing(self):
        """The governing :class:`CheckLine` (marked, or else the least margin), or None."""
        marked = [c for c in self.checks if c.governing]
        if marked:
            return marked[0]
        rated = [c for c in self.checks if c.margin is not None and not _nan(c.margin)]
        return min(rated, key=lambda c: c.margin) if rated else None

    @property
    def failed(self):
        return [c for c in self.checks if c.passed is False]


# --- numbers ------------------------------------------------------------------------------------

def _nan(x):
    return isinstance(x, float) and math.isnan(x)


def number(x, sig=4):
    """A number as display text: ``sig`` significant digits, thousands grouped (12,345),
    engineering notation from a million (29.00e6), '—' where it is not finite; text is
    returned as it is."""
    if x is None:
        return ""
    if isinstance(x, str):
        return x
    x = float(x)
    if not math.isfinite(x):
        return "—" if math.isnan(x) else ("∞" if x > 0 else "−∞")
    if x == 0:
        return "0"
    a = abs(x)
    if a >= 1e6:
        e3 = 3 * int(math.floor(math.log10(a) / 3))
        m = x / 10**e3
        return f"{m:.{max(sig - len(str(int(abs(m)))), 0)}f}e{e3}"
    if a < 1e-4:
        return f"{x:.{sig - 1}e}"
    if a >= 1000:
        return f"{x:,.0f}"
    return f"{x:.{sig}g}"


def margin_text(margin):
    """A margin (fraction of the limit) as a signed percentage, '+12.3 %'; '' for None."""
    if margin is None:
        return ""
    m = float(margin)
    if not math.isfinite(m):
        return "—" if math.isnan(m) else ("+∞" if m > 0 else "−∞")
    return f"{100 * m:+,.1f} %"


def _limit_text(limit, sense):
    return "" if limit in (None, "") else ("≤ " if sense == "max" else "≥ ") + limit


# --- adapters: engine objects -> display records ----------------------------------------------

def checks_from_report(report, units):
    """The checks of a :class:`~leadscrew.sizing.SizingReport` as :class:`CheckLine` in
    ``units`` ('metric', 'inch' or a UnitSystem), its ``governing`` check marked."""
    us = unit_system(units)
    gov = report.governing
    out = []
    for c in report.checks:
        out.append(CheckLine(
            name=c.name, value=number(us.to_display(c.value, c.kind)),
            limit=number(None if c.limit is None else us.to_display(c.limit, c.kind)),
            unit=us.label(c.kind), margin=c.margin, passed=c.passed, sense=c.sense,
            note=c.source, governing=c is gov))
    return tuple(out)


def quantities_from_report(report, units):
    """The computed quantities of a :class:`~leadscrew.sizing.SizingReport`
    (``report.quantities``: key -> (SI value, kind, description)) as :class:`Line` in
    ``units``; the label is the description, the note the key."""
    us = unit_system(units)
    out = []
    for key, (value, kind, text) in report.quantities.items():
        shown = value if isinstance(value, str) else number(us.to_display(value, kind))
        unit = "" if isinstance(value, str) else us.label(kind)
        out.append(Line(text or key, shown, unit, key))
    return tuple(out)


def _row_texts(row, us):
    conv = (lambda v: us.to_display(v, row.kind)) if row.kind else (lambda v: v)
    value = row.value if isinstance(row.value, str) else number(conv(row.value))
    limit = None if row.limit is None else number(conv(row.limit))
    return value, limit, us.label(row.kind) if row.kind else ""


def checks_from_rows(rows, units, governing=None):
    """The rows of a view's results table (:class:`leadscrew.views.Row`: ``quantity``,
    ``value``, ``kind``, ``limit``, ``sense``, ``role``, ``note``, ``margin``, ``ok``; SI) that
    have a limit, as :class:`CheckLine` in ``units``. The check called ``governing`` is
    marked; None marks the one with the least margin."""
    us = unit_system(units)
    rated = [r for r in rows if r.limit is not None and r.role != "input"]
    if governing is None:
        finite = [r for r in rated if r.margin is not None]
        governing = min(finite, key=lambda r: r.margin).quantity if finite else None
    out, marked = [], False
    for r in rated:
        value, limit, unit = _row_texts(r, us)
        gov = not marked and r.quantity == governing
        marked = marked or gov
        out.append(CheckLine(r.quantity, value, limit, unit, r.margin, r.ok, r.sense, r.note,
                             gov))
    return tuple(out)


def results_from_rows(rows, units):
    """The result rows without a limit (information) as :class:`Line` in ``units``."""
    us = unit_system(units)
    out = []
    for r in rows:
        if r.limit is None and r.role != "input":
            value, _, unit = _row_texts(r, us)
            out.append(Line(r.quantity.strip(" …"), value, unit, r.note))
    return tuple(out)


def inputs_from_rows(rows, units, skip=()):
    """The input rows (``role == 'input'``) as :class:`Line` in ``units``, leaving out those
    whose quantity is in ``skip`` (shown already, e.g. as a control)."""
    us = unit_system(units)
    out = []
    for r in rows:
        if r.role == "input" and r.quantity not in skip:
            value, _, unit = _row_texts(r, us)
            out.append(Line(r.quantity, value, unit, r.note))
    return tuple(out)


def table_from_frame(title, frame, percent=(), status=(), index=True, note=""):
    """A DataFrame of display values as a :class:`Table`: numbers by :func:`number`, the
    columns named in ``percent`` as margins, those in ``status`` as PASS/FAIL."""
    cols = ([str(frame.index.name or "")] if index else []) + [str(c) for c in frame.columns]
    rows, numeric = [], set()
    for label, row in frame.iterrows():
        cells = [str(label)] if index else []
        for c in frame.columns:
            v = row[c]
            if c in status:
                cells.append("PASS" if bool(v) else "FAIL")
            elif isinstance(v, bool) or type(v).__name__ == "bool_":
                cells.append("yes" if v else "no")
            elif isinstance(v, numbers.Real):
                cells.append(margin_text(float(v)) if c in percent else number(float(v)))
                numeric.add(str(c))
            else:
                cells.append("" if v is None else str(v))
        rows.append(tuple(cells))
    return Table(title, tuple(cols), tuple(rows), tuple(sorted(numeric)), note)


# --- plots --------------------------------------------------------------------------------------

def _png(fig, dpi):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def margin_chart(checks, title="Margin of every check", dpi=150, cap=2.0):
    """PNG bytes of a horizontal bar chart of the checks' margins (:class:`CheckLine`): pass
    green, fail red, the governing check outlined; bars are cut at ``cap`` (+200 %) and -100 %
    and every bar carries its margin as text. None when no check has a margin."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure as MplFigure

    rated = [c for c in checks if c.margin is not None and not _nan(c.margin)]
    if not rated:
        return None
    n = len(rated)
    fig = MplFigure(figsize=(7.0, 0.8 + 0.32 * n))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ys = list(range(n))[::-1]
    for y, c in zip(ys, rated):
        m = float(c.margin)
        shown = max(min(m, cap), -1.0)
        colour = "#43a047" if c.passed else "#e53935"
        ax.barh(y, 100 * shown, color=colour, height=0.62,
                edgecolor="k" if c.governing else colour, linewidth=1.6 if c.governing else 0)
        text = margin_text(m) + ("  ◀ governing" if c.governing else "")
        x = 100 * shown
        inside = x > 100 * cap * 0.55
        ax.text(x - 3 if inside else max(x, 0) + 3, y, text, va="center",
                ha="right" if inside else "left", fontsize=8.5,
                color="white" if inside else "black",
                fontweight="bold" if c.governing else "normal")
    ax.set_yticks(ys)
    ax.set_yticklabels([c.name for c in rated], fontsize=9)
    ax.axvline(0, color="k", lw=1)
    ax.set_xlim(-100, 100 * cap * 1.02)
    ax.set_xlabel(f"margin [%] (bars cut at −100 % and +{100 * cap:.0f} %)", fontsize=9)
    ax.tick_params(axis="x", labelsize=8.5)
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return _png(fig, dpi)


# --- the page -----------------------------------------------------------------------------------

_CSS = """
@page { size: %(paper)s; margin: 14mm 13mm 16mm 13mm;
  @bottom-left { content: "%(footer)s"; font: 8pt sans-serif; color: #555; }
  @bottom-right { content: "page " counter(page) " of " counter(pages);
                  font: 8pt sans-serif; color: #555; } }
* { box-sizing: border-box; -webkit-print-color-adjust: exact; print-color-adjust: exact; }
html { background: #e9ecef; }
body { font: 10pt/1.38 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: #111;
       background: #fff; max-width: 190mm; margin: 12px auto; padding: 10mm 12mm; }
h1 { font-size: 17pt; margin: 0 0 2mm; }
h2 { font-size: 12.5pt; margin: 6mm 0 2mm; padding-bottom: 1mm; border-bottom: 2px solid #34495e;
     break-after: avoid; }
h3 { font-size: 11pt; margin: 4mm 0 1.5mm; break-after: avoid; }
table { border-collapse: collapse; width: 100%%; margin: 1mm 0 2mm; }
thead { display: table-header-group; }
tr { break-inside: avoid; }
th { background: #34495e; color: #fff; text-align: left; padding: 1.2mm 2mm; font-size: 9pt;
     font-weight: bold; }
td { border-bottom: 1px solid #cfd4d9; padding: 1mm 2mm; vertical-align: top; }
td.text { text-align: left; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
td.num { white-space: nowrap; }
td.unit { white-space: nowrap; }
td.note { color: #444; font-size: 8.5pt; }
table.lines { table-layout: fixed; }
table.lines th:nth-child(1) { width: 43%%; } table.lines th:nth-child(2) { width: 22%%; }
table.lines th:nth-child(3) { width: 11%%; } table.lines th:nth-child(4) { width: 24%%; }
table.checks { table-layout: fixed; }
table.checks th:nth-child(1) { width: 23%%; } table.checks th:nth-child(2) { width: 10%%; }
table.checks th:nth-child(3) { width: 12%%; } table.checks th:nth-child(4) { width: 7%%; }
table.checks th:nth-child(5) { width: 13%%; } table.checks th:nth-child(6) { width: 8%%; }
table.checks th:nth-child(7) { width: 27%%; }
td.note, td.text { overflow-wrap: anywhere; }
table.grid { font-size: 9pt; }
table.grid td:first-child { white-space: nowrap; }
table.grid th { font-size: 8.5pt; }
td.pass { background: #c8e6c9; color: #1b5e20; font-weight: bold; text-align: center; }
td.fail { background: #ffcdd2; color: #b71c1c; font-weight: bold; text-align: center; }
tr.governing td { background: #fff3b0; font-weight: bold; }
tr.governing td.pass { background: #a5d6a7; }
tr.governing td.fail { background: #ef9a9a; }
.meta td { border: none; padding: 0.4mm 3mm 0.4mm 0; }
.meta td:first-child { color: #555; width: 32mm; }
.verdict { margin: 3mm 0; padding: 2.5mm 3.5mm; border: 1.5px solid; font-size: 11pt; }
.verdict.pass { border-color: #2e7d32; background: #e8f5e9; }
.verdict.fail { border-color: #c62828; background: #ffebee; }
figure { margin: 2mm 0 4mm; break-inside: avoid; text-align: center; }
figure img { max-width: 100%%; height: auto; }
figcaption { font-size: 9pt; color: #333; margin-top: 1mm; }
.notes { white-space: pre-wrap; border: 1px solid #cfd4d9; padding: 2.5mm 3mm; min-height: 18mm; }
.small { font-size: 8.5pt; color: #444; }
.part + .part { break-before: page; }
section.newpage { break-before: page; }
.signoff, .closing { break-inside: avoid; }
table.signoff { border-collapse: separate; border-spacing: 4mm 0; }
.signoff td { height: 15mm; vertical-align: bottom; border-bottom: none; padding: 0 3mm 1.5mm 0; }
.signoff td.role { width: 30mm; white-space: nowrap; font-weight: bold; text-transform: capitalize;
                   vertical-align: bottom; }
.signoff td.line { border-bottom: 1px solid #111; }
.signoff th { background: none; color: #111; border-bottom: 1.5px solid #111; }
.signoff th:first-child { border-bottom: none; }
@media screen { section.newpage { border-top: 2px dashed #adb5bd; padding-top: 4mm;
                                  margin-top: 8mm; } }
@media print { html { background: none; }
  body { margin: 0; padding: 0; max-width: none; } }
"""


def _e(text):
    return html.escape(str(text))


#: characters written as themselves inside a CSS string; every other one is hex-escaped
_CSS_PLAIN = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 .,:()-_")


def _css_string(text):
    """``text`` as the inside of a double-quoted CSS string: every character but letters,
    digits, space and ``.,:()-_`` written as a hex escape closed by one space (CSS Syntax
    Level 3, section 4.3.7, "consume an escaped code point": the parser takes up to six hex
    digits and the one white space after them), so no quote, backslash, line break (``\\n``,
    ``\\r``, ``\\f``), ``<`` or control character can end the string, the rule or the style
    element it stands in, and a space after an escaped character stays a space.

    >>> _css_string('a"b\\r} c')
    'a\\\\22 b\\\\d \\\\7d  c'
    """
    return "".join(c if c in _CSS_PLAIN else f"\\{ord(c):x} " for c in str(text))


def _data_uri(png):
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def _lines_table(lines, first="quantity"):
    out = [f"<table class='lines'><thead><tr><th>{_e(first)}</th><th class='num'>value</th>"
           "<th>unit</th><th>note</th></tr></thead><tbody>"]
    for ln in lines:
        cls = "num" if _is_number(ln.value) else "text"
        out.append(f"<tr><td>{_e(ln.label)}</td><td class='{cls}'>{_e(ln.value)}</td>"
                   f"<td class='unit'>{_e(ln.unit)}</td><td class='note'>{_e(ln.note)}</td>"
                   "</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def _checks_table(checks):
    out = ["<table class='checks'><thead><tr><th>check</th><th class='num'>value</th>"
           "<th class='num'>limit</th><th>unit</th><th class='num'>margin</th><th>result</th>"
           "<th>note</th></tr></thead><tbody>"]
    for c in checks:
        cls = "pass" if c.passed else "fail" if c.passed is False else ""
        note = ("◀ governing (least margin)" + ("; " if c.note else "") if c.governing
                else "") + (c.note or "")
        out.append(f"<tr class='check{' governing' if c.governing else ''}'>"
                   f"<td>{_e(c.name)}</td><td class='num'>{_e(c.value)}</td>"
                   f"<td class='num'>{_e(_limit_text(c.limit, c.sense))}</td>"
                   f"<td class='unit'>{_e(c.unit)}</td>"
                   f"<td class='num'>{_e(margin_text(c.margin))}</td>"
                   f"<td class='{cls}'>{c.result or 'info'}</td>"
                   f"<td class='note'>{_e(note)}</td></tr>")
    out.append("</tbody></table>")
    return "".join(out)


def _grid_table(t):
    num = set(t.numeric)
    out = [f"<h3>{_e(t.title)}</h3>" if t.title else "", "<table class='grid'><thead><tr>"]
    out += [f"<th{' class=num' if c in num else ''}>{_e(c)}</th>" for c in t.columns]
    out.append("</tr></thead><tbody>")
    for row in t.rows:
        cells = []
        for c, v in zip(t.columns, row):
            cls = ("pass" if v == "PASS" else "fail" if v == "FAIL" else
                   "num" if c in num else "")
            cells.append(f"<td{f' class={cls}' if cls else ''}>{_e(v)}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    if t.note:
        out.append(f"<p class='small'>{_e(t.note)}</p>")
    return "".join(out)


def _verdict(part):
    if not part.checks:
        return ""
    failed, gov = part.failed, part.governing
    rated = [c for c in part.checks if c.passed is not None]
    if failed:
        head = (f"<b>FAIL</b>: {len(failed)} of {len(rated)} checks fail ("
                + ", ".join(_e(c.name) for c in failed) + ")")
    else:
        head = f"<b>PASS</b>: all {len(rated)} checks pass"
    if gov is not None:
        head += (f"; governing check: <b>{_e(gov.name)}</b>, margin "
                 f"{_e(margin_text(gov.margin))}")
    return f"<div class='verdict {'fail' if failed else 'pass'}'>{head}</div>"


def _part_html(part, n, many):
    t = (lambda s: f"{s}: {part.title}") if many and part.title else (lambda s: s)
    out = [f"<div class='part' id='part-{n}'>"]
    if many and part.title:
        out.append(f"<h2>{_e(part.title)}</h2>")
    out.append(_verdict(part))
    if part.checks:
        out.append(f"<section class='checks'><h2>{_e(t('Checks'))}</h2>"
                   + _checks_table(part.checks)
                   + "<p class='small'>margin: the unused fraction of the limit, "
                     "(limit − value)/limit for a maximum, (value − limit)/limit for a minimum; "
                     "a negative margin fails. The governing check has the least margin.</p>"
                     "</section>")
    if part.inputs:
        out.append(f"<section class='inputs'><h2>{_e(t('Inputs'))}</h2>"
                   + _lines_table(part.inputs, "input") + "</section>")
    if part.figures:
        figs = "".join(f"<figure><img alt='{_e(f.caption)}' src='{_data_uri(f.png)}'"
                       + (f" style='width:{_e(f.width)}'" if f.width else "") + ">"
                       f"<figcaption>{_e(f.caption)}</figcaption></figure>"
                       for f in part.figures)
        out.append(f"<section class='figures'><h2>{_e(t('Plots'))}</h2>{figs}"
                   "</section>")
    if part.results or part.tables:
        body = ""
        if part.results:
            body += _lines_table(part.results, "result")
        body += "".join(_grid_table(tb) for tb in part.tables)
        out.append(f"<section class='results'><h2>{_e(t('Results'))}</h2>{body}"
                   "</section>")
    out.append("</div>")
    return "".join(out)


def _signoff(roles):
    rows = "".join(f"<tr><td class='role'>{_e(r)}</td><td class='line'></td>"
                   f"<td class='line'></td><td class='line'></td></tr>" for r in roles)
    return ("<section class='signoff'><h2>Sign-off</h2><table class='signoff'><thead><tr>"
            "<th></th><th style='width:38%'>name</th><th style='width:20%'>date</th>"
            f"<th style='width:30%'>signature</th></tr></thead><tbody>{rows}</tbody></table>"
            "</section>")


def paper_for(units):
    """'Letter' for inch-pound units, 'A4' otherwise."""
    return "Letter" if unit_system(units).name == "inch" else "A4"


def review_html(case_name, parts, revision="", date="", units="metric", source="", notes="",
                paper=None, generated=None, signoff=SIGNOFF, title="Review report"):
    """The review report as one self-contained HTML document (text).

    Parameters
    ----------
    case_name : str
        The case's name (the report's heading)
    parts : sequence of Part
        One :class:`Part` per axis (or the lesson's one part); several parts each start on a
        new printed page, headed by their title
    revision, date : str
        The case's revision and date (a ``datetime.date`` is written ISO)
    units : str or UnitSystem
        The unit system the values are shown in (named on the first page)
    source : str
        Where the report comes from ('notebook 07_sizing', a case file ...)
    notes : str
        Free text printed under "Notes" (line breaks kept)
    paper : 'A4' or 'Letter'
        The printed page size; None: Letter for inch-pound units, A4 for metric
    generated : datetime.datetime, optional
        When the report was made (default: now, to the second)
    signoff : sequence of str
        The roles that sign (default :data:`SIGNOFF`)
    title : str
        The document's title
    """
    us = unit_system(units)
    paper = paper or paper_for(us)
    if paper not in PAPERS:
        raise ValueError(f"paper: got {paper!r}, must be one of {', '.join(PAPERS)}")
    generated = generated or datetime.datetime.now().replace(microsecond=0)
    date = date.isoformat() if hasattr(date, "isoformat") else (date or "")
    parts = list(parts)
    units_text = {"inch": "inch-pound", "metric": "metric"}.get(us.name, us.name)
    footer = f"{title}: {case_name}" + (f", revision {revision}" if revision else "")
    meta = [("case", case_name), ("revision", revision or "—"), ("date", date or "—"),
            ("units", units_text), ("source", source or "—"),
            ("report made", generated.isoformat(sep=" ") if hasattr(generated, "isoformat")
             else str(generated))]
    head = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{_e(title)}: {_e(case_name)}</title><style>"
            + _CSS % {"paper": PAPERS[paper], "footer": _css_string(footer)}
            + "</style></head><body>")
    body = [f"<header><h1>{_e(title)}: {_e(case_name)}</h1><table class='meta'>"
            + "".join(f"<tr><td>{_e(k)}</td><td>{_e(v)}</td></tr>" for k, v in meta)
            + "</table></header>"]
    many = len(parts) > 1
    if many:
        body.append("<h2>Summary</h2>" + "".join(
            f"<h3>{_e(p.title)}</h3>{_verdict(p)}" for p in parts))
    body += [_part_html(p, n, many) for n, p in enumerate(parts, 1)]
    body.append("<section class='closing newpage'><h2>Notes</h2>"
                f"<div class='notes'>{_e(notes.strip()) if notes else ''}</div>"
                + _signoff(signoff) + "</section>")
    return head + "".join(body) + "</body></html>\n"


# --- a whole case file ------------------------------------------------------------------------

def _phase_table(report, us):
    from . import units as U
    frame = report.phase_table.to_frame()
    kinds = {"time [s]": ("time", "time", 1.0), "distance [m]": ("distance", "length", 1.0),
             "mean speed [m/s]": ("mean speed", "linear_speed", 1.0),
             "acceleration [m/s²]": ("acceleration", "acceleration", 1.0),
             "axial force [N]": ("axial force", "force", 1.0),
             "mean screw speed [rpm]": ("screw speed", "speed", U.rpm)}
    out = frame[[]].copy()
    for col, (label, kind, size) in kinds.items():
        if col in frame:
            out[f"{label} [{us.label(kind)}]"] = us.to_display(frame[col].to_numpy() * size, kind)
    if report.drive is not None:
        out[f"motor torque [{us.label('torque')}]"] = us.to_display(report.drive.torque,
                                                                     "torque")
    return table_from_frame("Duty cycle: the phases of a round trip", out)


def case_inputs(axis_case, us):
    """The case file's inputs of one axis, as the file writes them, in ``us``."""
    from .case_writer import case_to_dict
    from .cases import Case
    one = Case(name="-", axes={"main": axis_case}, units=us.name)
    d = case_to_dict(one)
    lines = []
    for sec in ("axis", "profile", "installation", "motor", "requirements", "screw"):
        for key, value in d.get(sec, {}).items():
            text = value if not isinstance(value, dict) else "; ".join(
                f"{k}: {v}" for k, v in value.items())
            text = str(text)
            val, _, unit = text.partition(" ") if isinstance(value, str) else (text, "", "")
            if isinstance(value, str) and not _is_number(val):
                val, unit = text, ""
            if _is_number(val):
                val = exact(float(val.replace(",", "")))
            lines.append(Line(f"{sec} · {key.replace('_', ' ')}", val, _unit_text(unit)))
    return tuple(lines)


def _is_number(text):
    try:
        float(str(text).replace(",", ""))
    except ValueError:
        return False
    return True


_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def _unit_text(unit):
    """A unit as a case file writes it ('kg*cm^2') as the report shows it ('kg·cm²')."""
    return re.sub(r"\^(-?\d+)", lambda m: m.group(1).translate(_SUPERSCRIPTS),
                  unit.replace("*", "·"))


def exact(x):
    """An input as written: up to 10 significant digits, thousands grouped (13,600)."""
    return f"{x:,.10g}"


def sizing_review(case, axes=None, units=None, notes=None, source=None, generated=None,
                  paper=None):
    """The review report (HTML text) of a loaded :class:`~leadscrew.cases.Case`: every axis
    with a screw (or the ``axes`` named), its inputs as the case file writes them, its
    :func:`~leadscrew.sizing.size_axis` checks, margin chart, quantities and duty cycle, in
    ``units`` (default: the case's)."""
    us = unit_system(units or case.units)
    names = list(axes) if axes else [n for n, a in case.axes.items() if a.screw is not None]
    parts = []
    for name in names:
        report = case.report(name)
        checks = checks_from_report(report, us)
        chart = margin_chart(checks)
        ax = case.axis(name)
        title = f"axis {name}: {ax.screw.designation}" if case.machine else ""
        parts.append(Part(
            title=title, inputs=case_inputs(ax, us), checks=checks,
            results=quantities_from_report(report, us),
            figures=(Figure("Margin of every check (governing outlined)", chart, "82%"),)
            if chart else (),
            tables=(_phase_table(report, us),)))
    return review_html(case.name, parts, revision=case.revision, date=case.date or "",
                       units=us, source=source or f"case file {case.source or ''}".strip(),
                       notes=case.notes if notes is None else notes, paper=paper,
                       generated=generated)
