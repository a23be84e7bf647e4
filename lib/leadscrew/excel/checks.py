"""The Checks sheet of one axis: each check's value against its limit, the margin, pass or
FAIL and the governing check, every cell a live formula of the Calculation sheet; under the
checks, the phase table of the cycle they judge (written by
:meth:`leadscrew.excel.calculation.AxisSheets.write_calculation`)."""

from openpyxl.formatting.rule import FormulaRule
from openpyxl.styles import Alignment, Font
from openpyxl.utils import get_column_letter

from ..formula import Expr, count_if, lookup, match, smallest, where
from ..margins import margin_above, margin_below
from .book import (GOV_DXF, GREEN_DXF, RED_DXF, SCI, THIN, UNKNOWN, cell_ref, put_formula,
                   put_text, write_header, write_title)
from .formats import display_format, percent_format

__all__ = ["checks_sheet", "write_checks"]

#: the columns of the check table (heading, width); the basis spans the last six columns,
#: which the phase table under the checks needs (16 in all)
CHECK_COLUMNS = (("check", 26), ("key", 16), ("value", 13), ("limit", 13), ("unit", 9),
                 ("margin", 10), ("result", 13), ("governing", 11), ("value SI", 14),
                 ("limit SI", 14), ("basis", 9))
BASIS_COLUMNS = (11, 16)        # first and last column of a check's basis (K:P, merged)
FIRST_ROW = 5                   # the first check's row (the Purchasing sheet reads from it)


def checks_sheet(ax):
    """The Checks sheet of the axis ``ax`` (:class:`leadscrew.excel.calculation.AxisSheets`):
    its title and headings, the rows from :data:`FIRST_ROW` kept for the checks and their
    summary (:func:`write_checks`). Returns the sheet's :class:`.book.Layout`
    (``ax.checks_layout``), whose next row is the first free under them."""
    ws = ax.sheet("Checks")
    ax.checks_sheet = ws.title
    write_title(ws, f"Checks: {ax.heading}", "Value against limit; margin is the unused "
                "fraction of the limit. The governing check has the least margin.")
    write_header(ws, FIRST_ROW - 1, [t for t, _ in CHECK_COLUMNS],
                 [w for _, w in CHECK_COLUMNS])
    first, last = BASIS_COLUMNS
    for j in range(first + 1, last + 1):
        ws.column_dimensions[get_column_letter(j)].width = CHECK_COLUMNS[-1][1]
    _merge_basis(ws, FIRST_ROW - 1)
    ws.freeze_panes = f"A{FIRST_ROW}"
    # the checks, a blank row, the governing check and the all-pass rows, a blank row
    lay = ax.checks_layout = ax.book.layout(ws)
    lay.next = FIRST_ROW + len(ax.report.checks) + 4
    return lay


def _merge_basis(ws, row):
    first, last = BASIS_COLUMNS
    ws.merge_cells(start_row=row, start_column=first, end_row=row, end_column=last)


def write_checks(ax):
    """The check table on the axis's Checks sheet (:func:`checks_sheet`), from the checks the
    Calculation sheet kept (``ax.cells.checks``); names ``margin_<key>``, ``governing`` and
    ``passed``. The sheet's print area: the checks and the phase table under them (the
    charts, written next, extend it: :func:`.charts.write_charts`)."""
    lay = ax.checks_layout
    ws = lay.ws
    r = FIRST_ROW
    first = r
    margins = Expr(f"$F${first}:$F${first + len(ax.report.checks) - 1}")
    gov = ax.report.governing
    for ck in ax.report.checks:
        vexpr, lexpr = ax.cells.checks.get(ck.key, (None, None))
        put_text(ws.cell(r, 1), ck.name).alignment = Alignment(wrap_text=True, vertical="top")
        put_text(ws.cell(r, 2), ck.key)
        vs, ls = ws.cell(r, 9), ws.cell(r, 10)
        # the live value and limit (the library's number where the calculation kept none)
        put_formula(ax.book, vs, ck.value if vexpr is None else vexpr, ck.value)
        if ck.limit is not None:
            put_formula(ax.book, ls, ck.limit if lexpr is None else lexpr, ck.limit)
        vs.number_format = ls.number_format = SCI
        vs.number_format = display_format(ck.value)
        ls.number_format = display_format(ck.limit)
        size = ax.size_expr(ck.kind)
        value = ax.display(ck.value, ck.kind)
        put_formula(ax.book, ws.cell(r, 3), Expr(f"I{r}") / size, value).number_format = \
            display_format(value)
        if ck.limit is not None:
            limit = ax.display(ck.limit, ck.kind)
            put_formula(ax.book, ws.cell(r, 4), Expr(f"J{r}") / size, limit).number_format = \
                display_format(limit)
            kern = margin_below if ck.sense == "max" else margin_above
            m = put_formula(ax.book, ws.cell(r, 6), kern.excel(value=f"I{r}", limit=f"J{r}"),
                            ck.margin)
            m.number_format = percent_format(ck.margin)
            ax.book.name(ax.n(f"margin_{ck.key}"), cell_ref(ws.title, "F", r))
            put_formula(ax.book, ws.cell(r, 7), where(Expr(f"F{r}") >= 0, "pass", "FAIL"),
                        "pass" if ck.passed else "FAIL")
            # one governing row: the first of the least margins (margins.governing_index)
            put_formula(ax.book, ws.cell(r, 8),
                        where(match(smallest(margins), margins) == r - first + 1,
                              "governing", ""), "governing" if ck is gov else "")
        else:
            put_text(ws.cell(r, 7), "info")
        ax.write_label(ws, r, 5, ck.kind)
        put_text(ws.cell(r, 11), ck.source)
        if vexpr is None or ck.limit is not None and lexpr is None:
            ws.cell(r, 11).value = (ck.source + " (value or limit: library value at export)"
                                    ).strip()
        ws.cell(r, 11).alignment = Alignment(wrap_text=True, vertical="top", indent=1)
        for j in range(1, BASIS_COLUMNS[1] + 1):
            ws.cell(r, j).border = THIN
            if 1 < j < BASIS_COLUMNS[0]:     # level with the first line of a wrapped name
                ws.cell(r, j).alignment = Alignment(vertical="top")
        _merge_basis(ws, r)
        r += 1
    last = r - 1
    put_text(ws.cell(r + 1, 1), "governing check").font = Font(bold=True)
    g = put_formula(ax.book, ws.cell(r + 1, 2),
                    lookup(Expr(f"$B${first}:$B${last}"), smallest(margins), margins),
                    gov.key if gov else UNKNOWN)
    g.font = Font(bold=True)
    ax.book.name(ax.n("governing"), cell_ref(ws.title, "B", r + 1))
    put_text(ws.cell(r + 2, 1), "all checks pass").font = Font(bold=True)
    # every row a pass (or info): a check that is an error (a mistyped input) is no pass
    res = Expr(f"$G${first}:$G${last}")
    put_formula(ax.book, ws.cell(r + 2, 2),
                where(count_if(res, "pass") + count_if(res, "info") == last - first + 1,
                      "yes", "NO"), "yes" if ax.report.passed else "NO")
    ax.book.name(ax.n("passed"), cell_ref(ws.title, "B", r + 2))
    res = f"G{first}:G{last}"
    ws.conditional_formatting.add(res, FormulaRule(
        formula=[(Expr(f"G{first}") == "pass").text], fill=GREEN_DXF))
    ws.conditional_formatting.add(res, FormulaRule(
        formula=[(Expr(f"G{first}") == "FAIL").text], fill=RED_DXF))
    ws.conditional_formatting.add(f"A{first}:H{last}", FormulaRule(
        formula=[(Expr(f"$H{first}") == "governing").text], fill=GOV_DXF,
        font=Font(bold=True)))
    ws.print_area = f"A1:{get_column_letter(BASIS_COLUMNS[1])}{lay.next - 1}"
