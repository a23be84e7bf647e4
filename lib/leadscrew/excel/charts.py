"""The charts of one axis, at the foot of its Checks sheet: the permissible load and speed
against length, live formulas of the Inputs and the calculation, with the operating point."""

from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.drawing.spreadsheet_drawing import AnchorMarker, TwoCellAnchor
from openpyxl.utils import get_column_letter

from ..formula import Expr
from ..speed import allowable, permissible, whirl
from ..thrust import permissible_column_load
from .book import SECTION_FONT, note_row, put_formula, put_text, write_header
from .formats import sig_format

__all__ = ["write_charts"]


#: rows the charts stand on (of the default height: 18 rows, 270 points)
CHART_ROWS = 18
#: the charts side by side across the Checks sheet's printed columns A to P: the first on
#: columns A to G, the second on H to P
_CHART_COLUMNS = ((0, 7), (7, 16))
_GAP = 9525 * 7                       # a character's width [EMU]: 7 pixels


def write_charts(ax):
    """The charts of the axis ``ax`` (:class:`leadscrew.excel.calculation.AxisSheets`) on its
    Checks sheet, under the phase table: the permissible load and speed against length with
    the operating point, side by side; the data they plot under them, outside the print
    area (which ends with the charts)."""
    lay = ax.checks_layout
    ws, top = lay.ws, lay.next + 1
    put_text(ws.cell(top, 1), "Charts").font = SECTION_FONT
    ws.row_dimensions[top].height = 18
    note_row(ws, top + 1, "Permissible load and speed against length, with the operating "
             "point (display units; the data plotted are under the charts, not printed)",
             _CHART_COLUMNS[-1][1])
    first = top + 2
    ws.print_area = f"A1:{get_column_letter(_CHART_COLUMNS[-1][1])}{first + CHART_ROWS - 1}"
    head = first + CHART_ROWS + 1
    put_text(ws.cell(head, 1), "Chart data").font = SECTION_FONT
    _write_chart_data(ax, ws, head + 1)
    data = head + 3
    last = data + len(FACTORS) - 1
    us = ax.units
    for k, (xc, yc, ox, oy, title, ylab, xlab) in enumerate((
            (1, 2, 3, 4, "Column buckling: permissible load", f"force [{us.label('force')}]",
             f"buckling length [{us.label('length')}]"),
            (6, 7, 8, 9, "Permissible screw speed", f"speed [{us.label('speed')}]",
             f"span [{us.label('length')}]"))):
        ch = _chart(ws, title, ylab, xlab, (xc, yc), (ox, oy), data, last)
        ch.anchor = _anchor(first, *_CHART_COLUMNS[k], gap=_GAP if k else 0)
        ws.add_chart(ch)
    lay.next = last + 1


def _anchor(row, start, end, gap=0):
    """A chart's anchor on :data:`CHART_ROWS` rows from ``row``, from the column ``start``
    (0: A; ``gap`` EMU into it) to the left edge of the column ``end``."""
    anchor = TwoCellAnchor(editAs="oneCell")
    anchor._from = AnchorMarker(col=start, colOff=gap, row=row - 1)
    anchor.to = AnchorMarker(col=end, row=row - 1 + CHART_ROWS)
    return anchor


#: the lengths the charts plot: 0.5 ... 2.0 x the axis's own
FACTORS = [0.5 + 0.06 * k for k in range(26)]


def _write_chart_data(ax, ws, row):
    """The charts' data from ``row``: headings, unit labels, then a row per length
    (:data:`FACTORS`) of the permissible load and speed, the operating point in the first
    (in the sheet's own column widths)."""
    E = lambda key: Expr(ax.names[key])    # noqa: E731
    I = lambda key: Expr(ax.i(key))        # noqa: E731
    lsize, fsize, wsize = (ax.size_expr(k) for k in ("length", "force", "speed"))
    write_header(ws, row, ["buckling length", "permissible load", "operating length",
                           "peak force", "", "span", "permissible speed", "operating span",
                           "max screw speed"])
    put = lambda r, c, expr, value: put_formula(ax.book, ws.cell(r, c), expr, value)  # noqa
    v = ax.value_of
    inst, s = ax.inst, ax.screw
    for j, kind in ((1, "length"), (2, "force"), (3, "length"), (4, "force"), (6, "length"),
                    (7, "speed"), (8, "length"), (9, "speed")):
        ax.write_label(ws, row + 1, j, kind)
    first = row + 2
    for k, f in enumerate(FACTORS):
        r = first + k
        length = I("installation.buckling_length") * f
        put(r, 1, length / lsize, ax.display(inst.buckling_length * f, "length"))
        put(r, 2, permissible_column_load.expr(
            constant=E("buckling_constant"), factor=E("fixity_buckling"),
            root_diameter=I("screw.root_diameter"), length=length,
            safety_factor=I("installation.buckling_safety")) / fsize,
            ax.display(permissible_column_load(
                v("buckling_constant"), v("fixity_buckling"), s.root_diameter,
                inst.buckling_length * f, inst.buckling_safety), "force"))
        span = I("installation.speed_span") * f
        put(r, 6, span / lsize, ax.display(inst.speed_span * f, "length"))
        critical = whirl.expr(constant=E("speed_constant"),
                              factor=E("fixity_critical_speed"),
                              root_diameter=I("screw.root_diameter"), length=span)
        nc = whirl(v("speed_constant"), v("fixity_critical_speed"), s.root_diameter,
                   inst.speed_span * f)
        if ax.ball:
            perm = permissible.expr(critical=critical,
                                    margin=I("installation.speed_margin"),
                                    dn_speed=E("dn_speed"))
            value = permissible(nc, inst.speed_margin, v("dn_speed"))
        else:
            perm = allowable.expr(critical=critical, margin=I("installation.speed_margin"))
            value = allowable(nc, inst.speed_margin)
        put(r, 7, perm / wsize, ax.display(float(value), "speed"))
    put(first, 3, I("installation.buckling_length") / lsize,
        ax.display(inst.buckling_length, "length"))
    put(first, 4, E("peak_force") / fsize, ax.display(v("peak_force"), "force"))
    put(first, 8, I("installation.speed_span") / lsize, ax.display(inst.speed_span, "length"))
    put(first, 9, E("max_screw_speed") / wsize, ax.display(v("max_screw_speed"), "speed"))
    last = first + len(FACTORS) - 1
    for j in (1, 2, 6, 7, 3, 4, 8, 9):      # one format per column, by its largest value
        rows = range(first, last + 1) if j in (1, 2, 6, 7) else (first,)
        values = [ax.book.cache.get((ws.title, f"{get_column_letter(j)}{r}"))
                  for r in rows]
        top = max((abs(v) for v in values if isinstance(v, (int, float))), default=0)
        for r in rows:
            ws.cell(r, j).number_format = sig_format(top, 4)


def _chart(ws, title, ylab, xlab, curve, point, first, last):
    """A scatter chart of the permissible curve (columns ``curve`` = (x, y), rows ``first``
    to ``last``) and the operating point (columns ``point``, row ``first``)."""
    ch = ScatterChart()
    ch.title, ch.style = title, 13
    ch.y_axis.title, ch.x_axis.title = ylab, xlab
    (xc, yc), (ox, oy) = curve, point
    s = Series(Reference(ws, min_col=yc, min_row=first, max_row=last),
               Reference(ws, min_col=xc, min_row=first, max_row=last),
               title="permissible")
    s.marker.symbol = "none"
    s.smooth = False            # straight segments: a smoothed curve overshoots
    ch.series.append(s)
    op = Series(Reference(ws, min_col=oy, min_row=first, max_row=first),
                Reference(ws, min_col=ox, min_row=first, max_row=first),
                title="operating point")
    op.marker.symbol = "diamond"
    op.marker.size = 10
    op.marker.graphicalProperties.solidFill = "C00000"
    op.marker.graphicalProperties.line.solidFill = "C00000"
    op.graphicalProperties.line.noFill = True
    op.smooth = False
    ch.scatterStyle = "lineMarker"
    ch.series.append(op)
    ch.x_axis.number_format = ch.y_axis.number_format = "#,##0"
    ch.x_axis.delete = False
    ch.y_axis.delete = False
    ch.x_axis.axPos, ch.y_axis.axPos = "b", "l"      # length along the bottom
    return ch
