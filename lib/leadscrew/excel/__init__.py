"""The Excel sizing workbook: inputs as named cells, every result a live formula.

:func:`export_axes` writes one workbook for one axis (bare sheet and cell names) or a machine
(sheets ``'X Inputs'``, names ``X_peak_force`` ...). Every computed cell is written from the
engine's own kernels (:mod:`leadscrew.formula`): ``kernel.excel(param="cell name")`` is the
formula the library evaluates, so the workbook cannot drift from it. A reviewer who changes an
input sees every check recalculate. Computed cells carry the defined name of their key in
:attr:`leadscrew.sizing.SizingReport.quantities` and hold SI values; each row also shows the
value in the case's display units.

The flank and self-locking verdicts, the holding torque, the axial stiffness and the accuracy
budget are live too: the lead deviation of the accuracy class is looked up, by standard, grade
and travel band, in the lead-accuracy table of the Tables sheet with the kernels
:func:`leadscrew.accuracy.lead_deviation` evaluates. No quantity is left as a value.

:func:`read_inputs` reads an edited workbook's inputs back into engine objects,
:func:`read_case` into a :class:`leadscrew.cases.Case` to save as a case file.

The modules, in the order a workbook is written:

========================  ==========================================================
:mod:`.book`              the workbook object (:class:`Book`), styles, cell writers,
                          defined names, each sheet's layout (:class:`.book.Layout`:
                          its next row and page blocks, beside the worksheet), the
                          Tables sheet and its case block
:mod:`.formats`           number formats of printed values and typed inputs
:mod:`.inputs`            the input rows (:data:`INPUTS`) and the Inputs sheet
:mod:`.cells`             the sizing's evaluation in cells (:class:`.cells.Cells`):
                          each quantity of :func:`leadscrew.model.declare` a named
                          cell, a live formula
:mod:`.calculation`       the sheet set of one axis (:class:`AxisSheets`): the
                          Calculation sheet, its sections written by
                          :class:`leadscrew.excel.cells.Cells` through the interface
                          :class:`leadscrew.excel.cells.Sheets`, and the phase table
:mod:`.checks`            the Checks sheet (the checks, then the phase table)
:mod:`.charts`            the charts at the foot of the Checks sheet
:mod:`.candidates`        the Candidates sheet
:mod:`.catalogue`         the hidden RFQ catalogue sheet and its lookups
:mod:`.purchasing`        the Purchasing sheet (the request for quotation)
:mod:`.printing`          paper, orientation, scale and page breaks
:mod:`.store`             the library's values stored beside the formulas at save
:mod:`.write`             :func:`build_workbook`, :func:`export_axes`, :func:`export_case`
:mod:`.readback`          :func:`read_inputs`, :func:`read_case`
========================  ==========================================================
"""

from .book import Book
from .calculation import AxisSheets
from .inputs import INPUTS, input_name
from .purchasing import PURCHASE_FIELDS
from .readback import MAX_WORKBOOK_BYTES, read_case, read_inputs
from .write import build_workbook, export_axes, export_case

__all__ = ["export_axes", "export_case", "read_inputs", "read_case", "INPUTS",
           "build_workbook", "PURCHASE_FIELDS", "MAX_WORKBOOK_BYTES", "input_name",
           "AxisSheets", "Book"]
