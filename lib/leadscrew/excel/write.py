"""Writing the workbook: :func:`build_workbook` lays the sheets out, :func:`export_axes`
saves it to a new file (a temporary file in the same folder, renamed or hard-linked into
place, so that a failure or a race never leaves a half-written or overwritten workbook) and
:func:`export_case` does it for a :class:`leadscrew.cases.Case`."""

import datetime
import json
import os

from openpyxl.styles import Font

from ..case_writer import section_dict
from ..errors import InputError
from ..files import write_into_place
from ..inputs import Requirements
from ..schema import check_text
from ..sizing import Design
from ..units import unit_system
from .book import Book, cell_ref, put_text, write_meta
from .calculation import AxisSheets
from .candidates import write_candidates
from .charts import write_charts
from .checks import write_checks
from .inputs import write_inputs
from .printing import print_setup
from .purchasing import write_purchasing
from .store import store_values

__all__ = ["build_workbook", "export_axes", "export_case"]


def _check_target(path, overwrite):
    path = os.fspath(path)
    if not str(path).lower().endswith(".xlsx"):
        raise InputError("path", str(path), "must name an .xlsx file")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError("path", str(path), f"must be in an existing folder ({folder} is not)")
    if os.path.isdir(path):
        raise InputError("path", str(path), "is a folder; name an .xlsx file in it")
    if os.path.exists(path) and not overwrite:
        raise InputError("path", str(path), "already exists; pass overwrite=True (--force on "
                         "the command line) to replace it")
    return path


def _valid_prefix(name):
    prefix = "".join(ch if ch.isalnum() else "_" for ch in str(name)).strip("_")
    if not prefix or not prefix[0].isalpha():
        prefix = "A" + prefix
    return prefix



def build_workbook(axes, meta=None, candidates=None):
    """The openpyxl :class:`Workbook` of ``axes`` (see :func:`export_axes`), not saved."""
    meta = _checked_meta(meta)
    if not isinstance(axes, dict) or not axes:
        raise InputError("axes", type(axes).__name__,
                         "must be a non-empty dict {name: (axis, profile, screw, installation, "
                         "motor, requirements)}")
    single = len(axes) == 1 and not meta.get("machine", False)
    book = Book()
    writers, used = [], set()
    for name, objs in axes.items():
        check_text(f"axes[{name!r}] (the axis name)", name)
        objs = getattr(objs, "design", objs)          # an AxisCase gives its Design
        if not isinstance(objs, (tuple, list)):
            raise InputError(f"axes[{name!r}]", type(objs).__name__,
                             "must be a Design or (axis, profile, screw, installation, motor, "
                             "requirements)")
        objs = tuple(objs)
        if len(objs) != 6:
            raise InputError(f"axes[{name!r}]", f"{len(objs)} items",
                             "must be (axis, profile, screw, installation, motor, requirements)")
        axis, profile, screw, inst, motor, req = objs
        if screw is None:
            raise InputError(f"axes[{name!r}].screw", None, "must be a Screw (select one first)")
        objs = Design(axis, profile, screw, inst, motor, req or Requirements())
        prefix = "" if single else _valid_prefix(name)
        if prefix.casefold() in used:         # sheet and defined names ignore case
            raise InputError("axes", name, f"gives the sheet prefix {prefix!r} twice (axis "
                             "names must differ in more than case and punctuation)")
        used.add(prefix.casefold())
        if prefix and len(prefix) > 19:      # 'X Calculation' within Excel's 31 characters
            raise InputError("axes", name, "must be at most 19 characters for sheet names")
        writers.append(AxisSheets(book, str(name), prefix, objs, meta))
    for w in writers:
        write_inputs(w)
    for w in writers:
        w.write_calculation()
        w.store_phase_values()
        write_checks(w)
        write_charts(w)
    if candidates is not None:
        write_candidates(book, candidates)
    write_purchasing(book, writers, meta)
    # axes list for read-back
    ws = book.tables
    r = ws.max_row + 2
    put_text(ws.cell(r, 1), "axes").font = Font(bold=True)
    for k, w in enumerate(writers):
        put_text(ws.cell(r + 1 + k, 1), w.title)
        put_text(ws.cell(r + 1 + k, 2), w.prefix)
    book.name("axes_list", cell_ref("Tables", "A", r + 1, "B", r + len(writers)))
    selections = meta.get("selections") or {}
    for k, w in enumerate(writers):
        if w.title in selections:     # the case's [selection], for read_case (not edited here)
            put_text(ws.cell(r + 1 + k, 3), selections[w.title])
    write_meta(book, meta)
    # sheet order: Purchasing first, Tables last
    wb = book.wb
    wb.move_sheet("Purchasing", offset=-(len(wb.sheetnames) - 1))
    wb.move_sheet("Tables", offset=len(wb.sheetnames) - 1 - wb.sheetnames.index("Tables"))
    wb.active = wb.sheetnames.index(writers[0].inputs_sheet)
    wb.properties.title = str(meta.get("name", ""))
    wb.properties.creator = "leadscrew"
    print_setup(book, meta)
    book.writers = writers
    return book


def _checked_meta(meta):
    """``meta`` as a dict whose texts a worksheet can hold, else an InputError naming the key."""
    if meta is None:
        return {}
    if not isinstance(meta, dict):
        raise InputError("meta", type(meta).__name__, "must be a dict of the case's fields")
    for key in ("name", "revision", "date", "notes", "text"):
        if isinstance(meta.get(key), str):          # (a revision may be a number, a date a date)
            check_text(f"meta[{key!r}]", meta[key])
    unit_system(meta.get("units", "metric"))
    return dict(meta)


def export_axes(path, axes, meta=None, candidates=None, overwrite=False):
    """Write the sizing workbook of ``axes`` to ``path`` (.xlsx) and return the path.

    Parameters
    ----------
    path : str or PathLike
        Target file; it must not exist unless ``overwrite`` is true
    axes : dict
        ``{name: (axis, profile, screw, installation, motor, requirements)}``; one axis gives
        bare sheet and cell names, several a sheet set per axis prefixed with its name
    meta : dict, optional
        ``name``, ``revision``, ``date``, ``units`` ('metric', 'inch' or 'SI'), ``quantity``
        (per machine; a number or ``{axis: number}``), ``notes``
    candidates : table, optional
        The selection's candidates (a DataFrame, a list of dicts, or ``{axis: table}``)
    overwrite : bool
        Replace an existing file

    The file is written to a temporary file in the same folder and renamed into place, so a
    failure never leaves a half-written workbook. Bad input raises
    :class:`~leadscrew.errors.InputError` and writes nothing.
    """
    path = _check_target(path, overwrite)
    book = build_workbook(axes, meta, candidates)

    def write(tmp):
        book.wb.save(tmp)
        store_values(tmp, book.cache)

    try:
        write_into_place(path, write, ".xlsx", overwrite)
    except FileExistsError:
        # the name was free at the check above: another export took it meanwhile
        raise InputError("path", str(path), "already exists (written by another export "
                         "meanwhile); pass overwrite=True (--force on the command line) to "
                         "replace it") from None
    return path



#: temporary files of an export in progress: '.leadscrew-<pid>-<random>.xlsx'


def export_case(case, path, overwrite=False, candidates=None):
    """Write the workbook of a :class:`leadscrew.cases.Case` (see :func:`export_axes`)."""
    axes = {name: a.design for name, a in case.axes.items()}
    date = case.date.isoformat() if isinstance(case.date, (datetime.date,)) else case.date
    selections = {name: json.dumps(section_dict(a.selection, "selection", case.units),
                                   ensure_ascii=False)
                  for name, a in case.axes.items()}
    meta = dict(name=case.name, revision=case.revision, date=date or "", units=case.units,
                quantity=case.quantity, notes=case.notes, machine=case.machine,
                selections=selections, text=case.text)
    return export_axes(path, axes, meta, candidates=candidates, overwrite=overwrite)
