"""Number formats and tables of the views: the results table (:class:`Row`, HTML and text), a
DataFrame as a table, the worked-example comparison, and candidates side by side (07)."""

import html
import math
import re
from dataclasses import dataclass

import numpy as np

from .. import margins
from ..review import number


def fmt(x, sig=4):
    """A number at engineering precision: 4 significant digits, thousands separated; the one
    number format of the views and the review report (:func:`leadscrew.review.number`)."""
    return number(x, sig)


def plain_fmt(x, sig=4):
    """:func:`fmt`, except that a number from 1e-8 to 1e-4 is written out (0.00003937 in, as
    the control's box shows it) rather than in powers of ten: for the bounds in a message."""
    if x and 1e-8 <= abs(x) < 1e-4:
        return f"{x:.{sig - 1 - math.floor(math.log10(abs(x)))}f}"
    return fmt(x, sig)


def round_display(x):
    """A display value rounded to 6 significant digits (no 0.75000000001 in the readout)."""
    return float(f"{x:.6g}")


@dataclass(frozen=True)
class Row:
    """One line of a results table, in SI units.

    ``sense`` says how ``value`` is judged against ``limit``: 'max' (must not exceed it) or
    'min' (must reach it). ``role`` is 'input' (an echo of a control) or 'result'.
    """

    quantity: str
    value: float
    kind: str
    limit: float = None
    sense: str = "max"
    role: str = "result"
    note: str = ""

    @property
    def margin(self):
        """Fraction of the limit left over (negative: the check fails); None without a limit
        (the one rule of :mod:`leadscrew.margins`, as the report and the workbook use it)."""
        return margins.margin(self.value, self.limit, self.sense)

    @property
    def ok(self):
        return margins.passes(self.margin)

    def shown(self, units):
        """(quantity, value, unit, limit, margin, status) as display text."""
        conv = (lambda v: units.to_display(v, self.kind)) if self.kind else (lambda v: v)
        label = units.label(self.kind) if self.kind else ""
        value = self.value if isinstance(self.value, str) else fmt(conv(self.value))
        limit = "" if self.limit is None else fmt(conv(self.limit))
        limit = ("≤ " if self.sense == "max" else "≥ ") + limit if limit else ""
        margin = "" if self.margin is None else f"{100 * self.margin:+.1f} %"
        status = "" if self.ok is None else ("PASS" if self.ok else "FAIL")
        return self.quantity, value, label, limit, margin, status


#: the unit systems of the views' toggle; each has a CSS class that shows only its own
#: sliders and labels (``ls-show-inch`` on the view hides every ``ls-u-metric``)
UNIT_NAMES = ("inch", "metric")

TABLE_CSS = (
    "<style>.ls-show-inch .ls-u-metric,.ls-show-metric .ls-u-inch{display:none!important}"
    ".ls-table{border-collapse:collapse;font:13px/1.35 sans-serif;min-width:560px}"
    ".ls-table th{background:#34495e;color:#fff;padding:3px 8px;text-align:left}"
    ".ls-table td{border-bottom:1px solid #ddd;padding:2px 8px}"
    ".ls-table td.num{text-align:right;font-family:monospace}"
    ".ls-table tr.input td{background:#f3f5f7;color:#333}"
    ".ls-table tr.section td{background:#e8ecef;font-weight:bold}"
    ".ls-table td.pass{background:#c8e6c9;color:#1b5e20;font-weight:bold;text-align:center}"
    ".ls-table td.fail{background:#ffcdd2;color:#b71c1c;font-weight:bold;text-align:center}"
    ".ls-table tr.governing td{background:#fff3b0;font-weight:bold}"
    ".ls-table tr.governing td.pass{background:#c8e6c9}"
    ".ls-table tr.governing td.fail{background:#ffcdd2}"
    ".ls-table tr.chosen td{background:#e3f2fd}"
    ".ls-table caption{caption-side:top;text-align:left;font:bold 13px sans-serif;"
    "padding:6px 0 3px}"
    ".ls-error{background:#fff3cd;border:1px solid #d39e00;color:#7a5200;padding:4px 8px;"
    "font:13px sans-serif;max-width:760px}"
    ".ls-ok{background:#e8f5e9;border:1px solid #2e7d32;color:#1b5e20;padding:4px 8px;"
    "font:13px sans-serif;max-width:760px;word-break:break-all}"
    ".ls-note{font:13px sans-serif;color:#333;padding:2px 0}</style>")


def render_table(rows, units, highlight=None, caption=""):
    """The rows as a spreadsheet-style HTML table in ``units`` (inputs shaded, pass/fail
    coloured). The row whose quantity is ``highlight`` (the governing check) is marked."""
    out = [TABLE_CSS, "<table class='ls-table'>"]
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    out.append("<tr><th>quantity</th><th>value</th><th>unit</th>"
               "<th>limit</th><th>margin</th><th>check</th><th>note</th></tr>")
    last_role = None
    for r in rows:
        if r.role != last_role:
            title = "inputs" if r.role == "input" else "results"
            out.append(f"<tr class='section'><td colspan='7'>{title}</td></tr>")
            last_role = r.role
        q, v, u, lim, m, s = r.shown(units)
        cls = "pass" if s == "PASS" else "fail" if s == "FAIL" else ""
        governing = highlight is not None and r.role != "input" and r.quantity == highlight
        note = ("◀ governing (least margin)" + ("; " if r.note else "") if governing else "") \
            + r.note
        out.append(f"<tr class='{r.role}{' governing' if governing else ''}'>"
                   f"<td>{html.escape(q)}</td><td class='num'>{html.escape(str(v))}</td>"
                   f"<td>{html.escape(u)}</td><td class='num'>{html.escape(lim)}</td>"
                   f"<td class='num'>{m}</td><td class='{cls}'>{s}</td>"
                   f"<td>{html.escape(note)}</td></tr>")
    out.append("</table>")
    return "".join(out)


def render_frame(frame, caption="", status=(), percent=(), chosen=None, index=True,
                 number=None):
    """A DataFrame as an HTML table in the style of :func:`render_table`.

    Numbers are shown by ``number`` (default :func:`fmt`); columns named in ``percent`` as
    signed percentages;
    boolean columns named in ``status`` as coloured PASS/FAIL; the row whose index label is
    ``chosen`` is shaded.
    """
    cols = list(frame.columns)
    out = [TABLE_CSS, "<table class='ls-table'>"]
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    head = ([html.escape(str(frame.index.name or ""))] if index else []) + \
        [html.escape(str(c)) for c in cols]
    out.append("<tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>")
    for label, row in frame.iterrows():
        cells = [f"<td>{html.escape(str(label))}</td>"] if index else []
        for c in cols:
            v = row[c]
            if c in status:
                ok = bool(v)
                cells.append(f"<td class='{'pass' if ok else 'fail'}'>"
                             f"{'PASS' if ok else 'FAIL'}</td>")
            elif c in percent and isinstance(v, (int, float, np.floating)):
                cells.append(f"<td class='num'>{percent_text(v)}</td>")
            elif isinstance(v, (int, float, np.integer, np.floating)) and \
                    not isinstance(v, (bool, np.bool_)):
                cells.append(f"<td class='num'>{(number or fmt)(v)}</td>")
            else:
                cells.append(f"<td>{html.escape(str(v))}</td>")
        cls = " class='chosen'" if chosen is not None and label == chosen else ""
        out.append(f"<tr{cls}>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def percent_text(fraction):
    """A margin as a signed percentage ('+12.3 %'), '—' where it is not finite."""
    f = float(fraction)
    return f"{100 * f:+.1f} %" if math.isfinite(f) else "—"


def message_html(text, ok=False):
    """A message box (warning, or a green confirmation) in the view's style."""
    return (TABLE_CSS + f"<div class='{'ls-ok' if ok else 'ls-error'}'>"
            + ("✔ " if ok else "⚠ ") + text + "</div>")


def text_table(rows, units):
    """The rows as fixed-width text (what a notebook prints for nbval to check)."""
    shown = [r.shown(units) for r in rows]
    head = ("quantity", "value", "unit", "limit", "margin", "check")
    widths = [max(len(str(s[i])) for s in shown + [head]) for i in range(6)]
    lines = []
    for s in [head] + shown:
        cells = [str(s[0]).ljust(widths[0])] + [str(c).rjust(w) for c, w in
                                                 zip(s[1:], widths[1:])]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines)


def compare(label, article, library, unit=""):
    """One line 'label: published A, library L, difference D (P %)' for a worked example."""
    diff = library - article
    rel = diff / article * 100 if article else float("nan")
    return (f"{label}: published {fmt(article)} {unit}, library {fmt(library)} {unit}, "
            f"difference {fmt(diff)} {unit} ({rel:+.2f} %)").replace("  ", " ")


def comparison_table(items):
    """Print-ready text for a list of (label, published value, library value, unit)."""
    head = ("worked example", "published", "library", "difference", "unit")
    rows = [(lab, fmt(a), fmt(b), f"{(b - a) / a * 100:+.2f} %" if a else "", u)
            for lab, a, b, u in items]
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(5)]
    out = []
    for r in [head] + rows:
        out.append("  ".join([r[0].ljust(widths[0])] + [c.rjust(w) for c, w in
                                                          zip(r[1:4], widths[1:4])]
                             + [r[4]]).rstrip())
    return "\n".join(out)


#: the inline styles of :data:`TABLE_CSS` for HTML that is shown without its style sheet
_INLINE = {
    "table": "border-collapse:collapse;font:13px/1.35 sans-serif",
    "th": "background:#34495e;color:#fff;padding:3px 8px;text-align:left",
    "td": "border-bottom:1px solid #ddd;padding:2px 8px;text-align:left",
    "td.num": "text-align:right;font-family:monospace",
    "td.pass": "background:#c8e6c9;color:#1b5e20;font-weight:bold;text-align:center",
    "td.fail": "background:#ffcdd2;color:#b71c1c;font-weight:bold;text-align:center",
    "tr.input": "background:#f3f5f7;color:#333",
    "tr.section": "background:#e8ecef;font-weight:bold",
    "tr.governing": "background:#fff3b0;font-weight:bold",
    "tr.chosen": "background:#e3f2fd",
    "caption": "caption-side:top;text-align:left;font:bold 13px sans-serif;padding:6px 0 3px",
}


def inline_table_css(text):
    """A results table of :func:`render_table` with its classes written as inline styles (a
    notebook's HTML sanitizer drops ``<style>`` blocks but keeps ``style`` attributes)."""
    text = re.sub(r"<style>.*?</style>", "", text, flags=re.S)

    def tag(m):
        name, classes = m.group(1), (m.group(3) or "").split()
        style = ";".join(filter(None, [_INLINE.get(name, "")]
                                + [_INLINE.get(f"{name}.{c}", "") for c in classes]))
        return f"<{name}" + (f" style='{style}'" if style else "") + m.group(4) + ">"

    return re.sub(r"<(table|tr|th|td|caption)(\s+class='([^']*)')?([^>]*)>", tag, text)


def sig4(x):
    """A number for a projector: 4 significant figures, thousands grouped (170,285 ->
    '170,300'); :func:`fmt` otherwise (engineering notation from a million)."""
    if x is None or isinstance(x, str):
        return "" if x is None else x
    x = float(x)
    if math.isfinite(x) and 1000 <= abs(x) < 1e6:
        digits = int(math.floor(math.log10(abs(x)))) + 1
        return f"{round(x, 4 - digits):,.0f}"
    return fmt(x)


def _margin4(fraction):
    """A margin as a signed percentage to 0.1 %, grouped from 1,000 % ('+1,135 %')."""
    f = float(fraction)
    return f"{100 * f:+,.0f} %" if math.isfinite(f) and abs(f) >= 10 else percent_text(f)


#: the candidates' ranking and the side-by-side table on a 1366 px projector: no wrapped number
WIDE_CSS = (
    "<style>.ls-candidates td,.ls-candidates th,.ls-compare td{white-space:nowrap}"
    ".ls-candidates th,.ls-compare th{white-space:normal;vertical-align:bottom}"
    ".ls-table.ls-cmp{min-width:0}"
    ".ls-table.ls-cmp th.cand{text-align:center;border-left:3px solid #fff}"
    ".ls-table.ls-cmp th.cand small{font-weight:normal;display:block}"
    ".ls-table.ls-cmp td.first{border-left:3px solid #34495e}"
    ".ls-table.ls-cmp td.gov{background:#fff3b0;font-weight:bold}"
    ".ls-table.ls-cmp td.best{color:#0b5e1a;font-weight:bold;background:#dff3e3}"
    ".ls-table.ls-cmp tr.differ td.check{background:#ffe0b2;font-weight:bold}"
    ".ls-table.ls-cmp td.none{color:#999;text-align:center}"
    ".ls-cmp-note{font:13px sans-serif;color:#333;padding:2px 0 6px}</style>")


def render_comparison(cmp, subtitles=()):
    """A :class:`~leadscrew.compare.Comparison` as an HTML table: one row per check, for each
    candidate its value, limit, margin and result; the governing check of each candidate
    shaded, the best margin of a row in bold green (▲), rows whose verdicts differ flagged ≠
    in the check column. ``subtitles``: a line under each candidate's title."""
    n = len(cmp.candidates)
    out = [TABLE_CSS, WIDE_CSS, "<table class='ls-table ls-cmp'>",
           "<caption>Side by side: every check of each candidate</caption>",
           "<tr><th rowspan='2'>check</th><th rowspan='2'>unit</th>"]
    for k, c in enumerate(cmp.candidates):
        sub = subtitles[k] if k < len(subtitles) else ""
        verdict = c.verdict
        gov = f"{verdict}, governing {c.governing} {percent_text(c.margin)}" if c.governing \
            else verdict
        out.append(f"<th class='cand' colspan='4'>{html.escape(c.title)}<small>"
                   f"{html.escape(sub)}{'<br>' if sub else ''}{html.escape(gov)}</small></th>")
    out.append("</tr><tr>" + "<th>value</th><th>limit</th><th>margin</th><th>result</th>" * n
               + "</tr>")
    for r in cmp.rows:
        differ = r.verdicts_differ
        mark = "≠ " if differ else ""
        cells = [f"<td class='check'>{mark}{html.escape(r.name)}</td>",
                 f"<td>{html.escape(r.unit)}</td>"]
        for c in r.cells:
            if c is None:
                cells.append("<td class='none first' colspan='4'>not checked</td>")
                continue
            g = " gov" if c.governing else ""
            limit = "" if c.limit is None else ("≤ " if r.sense == "max" else "≥ ") + \
                sig4(c.limit)
            margin = "" if c.margin is None else _margin4(c.margin) + (" ▲" if c.best else "")
            result = "" if c.passed is None else ("PASS" if c.passed else "FAIL")
            rc = "pass" if c.passed else "fail" if c.passed is False else ""
            value = c.value if isinstance(c.value, str) else sig4(c.value)
            cells += [f"<td class='num first{g}'>{html.escape(value)}</td>",
                      f"<td class='num{g}'>{html.escape(limit)}</td>",
                      f"<td class='num{g}{' best' if c.best else ''}'>{margin}</td>",
                      f"<td class='{rc}{g}'>{result}{' ◀' if c.governing else ''}</td>"]
        out.append(f"<tr class='{'differ' if differ else ''}'>" + "".join(cells) + "</tr>")
    out.append("</table>")
    differ = [r.name for r in cmp.differing]
    out.append("<div class='ls-cmp-note'>◀ shaded: the governing check of each candidate; "
               "▲ bold green: the best margin of the row; ≠ the verdicts differ"
               + (f" ({html.escape(', '.join(differ))})" if differ else " (in no row)")
               + ".</div>")
    return "".join(out)
