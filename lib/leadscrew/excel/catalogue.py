"""The RFQ catalogue sheet (hidden): the catalogues' screws and threads as the Purchasing
sheet looks them up by designation, and the lookups into it."""

import numpy as np

from ..data import table as _table
from ..formula import Expr, index, join, lower, substitute, sumproduct, where
from .book import cell_ref, put_number_or_text, write_header, write_title

__all__ = ["RFQ_SHEET", "write_rfq_catalogue", "rfq_column", "rfq_entry",
           "catalogue_row_formula"]

#: the title of the catalogue sheet
RFQ_SHEET = "RFQ catalogue"
#: the catalogue sheet's columns by defined name: (column, entry of a row of ``book.rfq_rows``;
#: None for the row number)
_RFQ_COLUMNS = {"tab_rfq_row": ("A", None), "tab_rfq_key": ("B", 0), "tab_rfq_maker": ("D", 2),
                "tab_rfq_nominal": ("E", 3), "tab_rfq_ca": ("F", 4), "tab_rfq_c0a": ("G", 5),
                "tab_rfq_nut": ("H", 6), "tab_rfq_class": ("I", 7), "tab_rfq_source": ("J", 8),
                "tab_rfq_note": ("K", 9)}


def _nominal_name(entry):
    """The nominal size as the catalogue names it: HIWIN 'R25' (the 24.5 mm is the shaft
    outer diameter), an Acme '1/2' in, a trapezoidal 'Tr8'."""
    import re
    d = entry.designation
    m = re.search(r"\bR(\d+)-", d)
    if entry.kind == "ball" and m:
        return f"R{m.group(1)}: nominal {m.group(1)} mm"
    if entry.kind == "acme":
        return f"{d.split('-')[0]} in nominal"
    if entry.kind == "trapezoidal":
        m = re.match(r"Tr(\d+)", d)
        return f"Tr{m.group(1)}: nominal {m.group(1)} mm" if m else ""
    return f"{entry.spec['nominal_diameter'] * 1000:g} mm nominal"


def write_rfq_catalogue(book):
    """The catalogues as the Purchasing sheet looks them up (a hidden sheet): by designation
    (spaces removed, case ignored, also without the maker's name) the maker, the nominal size
    as catalogued, Ca, C0a, the nut type, the thread class and the catalogue."""
    import re
    from ..catalogue import catalogue
    ws = book.wb.create_sheet(RFQ_SHEET)
    write_title(ws, "Catalogue data for the Purchasing sheet", "From data/ball_screws.csv, "
                "acme_threads.csv, trapezoidal_threads.csv (looked up by designation)")
    nut_types = {r["designation"]: r.get("nut_type") or "" for r in _table("ball_screws")}
    cols = ["row", "key", "designation", "maker", "nominal size", "Ca [N]", "C0a [N]",
            "nut type", "thread class", "catalogue", "note"]
    write_header(ws, 4, cols, [6, 30, 30, 14, 24, 10, 10, 10, 12, 40, 40])
    rows, seen = [], set()
    entries = catalogue()
    for e in entries:
        base = e.designation
        keys = [base]
        m = re.match(r"^[A-Z][A-Za-z]+\s+(?=\S*\d)", base)
        if m and e.kind == "ball":
            keys.append(base[m.end():])
        for key in keys:
            key = re.sub(r"\s+", "", key).lower()
            if key in seen:
                continue
            seen.add(key)
            cls = re.search(r"-(\d[GC])\b", base) if e.kind == "acme" else None
            nut = nut_types.get(base, "") if e.kind == "ball" else f"{e.spec['nut_material']}"
            # a thread's 'maker' is its standard (ASME B1.5, ISO 2904): the maker stays blank
            short = re.split(r" formulas| \(|,", e.source)[0].strip()
            rows.append((key, base, e.maker.split()[0] if e.kind == "ball" else "",
                         _nominal_name(e), e.spec.get("dynamic_rating"),
                         e.spec.get("static_rating"),
                         f"{nut} nut" if nut else "", cls.group(1) if cls else "",
                         short, "; ".join(e.notes)))
    book.rfq_rows = rows
    for k, row in enumerate(rows):
        r = 5 + k
        ws.cell(r, 1, k + 1)
        for j, v in enumerate(row, 2):
            put_number_or_text(ws.cell(r, j), v)
    last = 4 + len(rows)
    for name, (col, _) in _RFQ_COLUMNS.items():
        book.name(name, cell_ref(ws.title, col, 5, col, last))
    ws.sheet_state = "hidden"
    return ws


def _cell_value(v):
    """What a catalogue cell holds of ``v`` (:func:`put_number_or_text`): a number, or a text
    ('' for none)."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v)
    return "" if v is None else str(v)


def rfq_column(book, name):
    """The catalogue column ``name`` (a tab_rfq_* name) as an expression whose value is the
    list its cells hold."""
    j = _RFQ_COLUMNS[name][1]
    rows = book.rfq_rows
    if j is None:
        return Expr(name, value=np.arange(1.0, len(rows) + 1))
    values = [_cell_value(r[j]) for r in rows]
    return Expr(name, value=np.array(values) if j == 0 else values)


def rfq_entry(book, row, name):
    """The catalogue column ``name`` at ``row`` (the axis' catalogue row, an expression) as a
    text, '' where the designation is not in the catalogues (row 0)."""
    return where(row == 0, "", join("", index(rfq_column(book, name), row)))


def catalogue_row_formula(book, designation):
    """The catalogue row of the designation (an expression; 0: not catalogued): the key
    column matched by the designation without spaces, in lower case."""
    key = lower(substitute(substitute(designation, " ", ""), "\xa0", ""))
    return sumproduct((rfq_column(book, "tab_rfq_key") == key)
                      * rfq_column(book, "tab_rfq_row"))
