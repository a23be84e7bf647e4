"""The print set-up of every printed sheet: paper, orientation, scale, page breaks between
sections, row heights of wrapped text, header and footer."""

import math

from openpyxl.utils import get_column_letter
from openpyxl.worksheet.pagebreak import Break

__all__ = ["print_setup"]

#: the printable area of a page [points], (width, height) upright, inside the margins that
#: :func:`print_setup` sets (0.5 in at the sides, 0.75 in top and bottom, which hold the
#: header and the footer)
_PAGE_POINTS = {"A4": (595 - 72, 842 - 108), "Letter": (612 - 72, 792 - 108)}
_ROW_POINTS = 15.0       # a row of no set height
_READABLE = 60           # [%] the least scale a sheet of pages is printed at by choice


def _column_points(ws, letter):
    """The printed width of a column [points]: LibreOffice gives a width of w characters
    about 7w points (measured)."""
    dim = ws.column_dimensions[letter]
    return 0.0 if dim.hidden else (dim.width or 13) * 7.0


def _row_height(ws, r):
    return ws.row_dimensions[r].height or _ROW_POINTS


def _text_width(ws, cell, merged):
    """The width [characters] a cell's text wraps in: its column's, or that of the columns it
    is merged across (``merged``: (row, column) of a merged range's first cell -> its last
    column)."""
    last = merged.get((cell.row, cell.column), cell.column)
    return sum(ws.column_dimensions[get_column_letter(j)].width or 13
               for j in range(cell.column, last + 1))


def _fit_rows(ws):
    """Rows whose wrapped text takes more than one line are given the height of its lines
    (LibreOffice and Excel keep a row's height as the file gives it): nothing cut off."""
    merged = {(m.min_row, m.min_col): m.max_col for m in ws.merged_cells.ranges}
    lines = {}
    for (r, _), c in list(ws._cells.items()):       # the cells written (ws[r] would add more)
        if (isinstance(c.value, str) and c.data_type == "s" and c.alignment.wrap_text
                and len(c.value) > 8):
            w = _text_width(ws, c, merged)
            lines[r] = max(lines.get(r, 1), math.ceil(len(c.value) / (1.05 * w)))
    for r, n in lines.items():
        if n > 1 and not ws.row_dimensions[r].height:
            ws.row_dimensions[r].height = 13.5 * n + 2


def _page_breaks(ws, blocks, capacity, rows):
    """Rows to start a new page at: only where a block (a section with its heading, a group
    of inputs) begins, when the block would not fit on the page so far, so that no heading is
    left at the foot of a page. ``rows``: the last row printed."""
    if not blocks:
        return []
    repeat = _row_height(ws, blocks[0] - 1) if ws.print_title_rows else 0
    used = sum(_row_height(ws, r) for r in range(1, blocks[0]))
    breaks = []
    for start, end in zip(blocks, blocks[1:] + [rows + 1]):
        h = sum(_row_height(ws, r) for r in range(start, end))
        if used + h > capacity and used > repeat:
            breaks.append(start)
            used = repeat
        used += h
    return breaks


def _layout(ws, blocks, width, rows, height, across, down):
    """(pages, page-break rows, scale) of a sheet of sections printed one page wide on a page
    of ``across`` x ``down`` points: the scale its width allows (at most 100 %), breaks
    between its sections (``blocks``, their first rows) or, a sheet without sections,
    wherever a page is full."""
    percent = max(10, min(100, 100 * across / width))
    capacity = 0.97 * down * 100 / percent
    if blocks:
        breaks = _balanced_breaks(ws, blocks, capacity, rows)
        return len(breaks) + 1, breaks, percent
    return max(1, math.ceil(height / capacity)), [], percent


def _balanced_breaks(ws, blocks, capacity, rows):
    """The page breaks of :func:`_page_breaks` for the least page height that needs no more
    pages than a full page does: the pages filled evenly, the last one not left mostly empty
    (a bisection on the height, to a point)."""
    breaks = _page_breaks(ws, blocks, capacity, rows)
    low, high = 0.0, capacity
    while high - low > 1:
        mid = (low + high) / 2
        if len(_page_breaks(ws, blocks, mid, rows)) > len(breaks):
            low = mid
        else:
            high = mid
    return _page_breaks(ws, blocks, high, rows)


def _tall_orientation(ws, blocks, width, rows, height, page_w, page_h):
    """(upright, page-break rows) of a sheet that may take pages (its sections from the rows
    ``blocks``), printed to row ``rows`` (``height`` points): the orientation that prints it
    in fewer pages at a readable scale (:data:`_READABLE` or more), else in fewer pages; at
    the larger scale in as many."""
    up = _layout(ws, blocks, width, rows, height, page_w, page_h)
    side = _layout(ws, blocks, width, rows, height, page_h + 36, page_w - 36)
    rank = lambda pages, _, percent: (percent < _READABLE, pages, -percent)  # noqa: E731
    upright = rank(*up) <= rank(*side)
    return upright, (up if upright else side)[1]


def print_setup(book, meta):
    """One print style for every printed sheet: A4 for a metric case, Letter for an inch
    one; one page wide; a sheet fitted whole on its page in the orientation that prints it
    larger, or a sheet that takes pages (its :class:`.book.Layout`'s ``blocks``, its sections:
    Calculation, Purchasing; or ``flow``: Inputs) at the scale its width allows, in the
    orientation that needs fewer pages, with a page break before a section that would not
    fit; the case and revision in the header, the sheet and page number in the footer.
    Hidden sheets (Tables, the RFQ catalogue) are not printed."""
    from openpyxl.utils import column_index_from_string
    letter = meta.get("units") == "inch"
    paper = "Letter" if letter else "A4"
    head = (f"{meta.get('name', '')}" + (f", revision {meta['revision']}"
                                         if meta.get("revision") else ""))[:120]
    page_w, page_h = _PAGE_POINTS[paper]
    for ws in book.wb.worksheets:
        if ws.sheet_state != "visible":
            continue
        ws.page_setup.paperSize = ws.PAPERSIZE_LETTER if letter else ws.PAPERSIZE_A4
        area = ws.print_area
        cols = area.split("!")[-1].replace("$", "").split(":") if area else ["A1", "A1"]
        first, last = (column_index_from_string("".join(ch for ch in c if ch.isalpha()))
                       for c in (cols[0], cols[-1]))
        width = sum(_column_points(ws, get_column_letter(j)) for j in range(first, last + 1))
        _fit_rows(ws)
        rows = int("".join(ch for ch in cols[-1] if ch.isdigit()) or ws.max_row)
        height = sum(_row_height(ws, r) for r in range(1, rows + 1))
        lay = book.layouts.get(ws)
        if lay is not None and lay.takes_pages:
            upright, breaks = _tall_orientation(ws, lay.blocks, width, rows, height, page_w,
                                                page_h)
        else:
            # a sheet fitted whole on its page: the orientation that prints it larger
            scale_up = min(1, page_w / width, page_h / height)
            scale_side = min(1, (page_h + 36) / width, (page_w - 36) / height)
            upright, breaks = scale_up >= scale_side, None
        ws.page_setup.orientation = "portrait" if upright else "landscape"
        ws.sheet_properties.pageSetUpPr.fitToPage = True
        ws.page_setup.fitToWidth = 1
        ws.page_setup.fitToHeight = 0 if breaks is not None else 1
        for r in breaks or []:
            ws.row_breaks.append(Break(id=r - 1))
        ws.page_margins.left = ws.page_margins.right = 0.5
        ws.page_margins.top = ws.page_margins.bottom = 0.75
        ws.page_margins.header = ws.page_margins.footer = 0.3
        ws.print_options.horizontalCentered = True
        ws.oddHeader.left.text = head.replace("&", "&&")
        ws.oddHeader.left.size = 8
        ws.oddHeader.right.text = "leadscrew sizing workbook"
        ws.oddHeader.right.size = 8
        ws.oddFooter.left.text = "&A"
        ws.oddFooter.left.size = 8
        ws.oddFooter.right.text = "page &P of &N"
        ws.oddFooter.right.size = 8
