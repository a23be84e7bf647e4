"""The workbook recalculated in-process, with no spreadsheet program: every formula equals the
library's value stored beside it, and edited inputs recalculate like the library.

The engine is the pure-Python ``formulas`` package (pinned in requirements.txt): it reads the
exported file, compiles every cell and defined name and computes the book from its formulas
alone (a stored value is never read back as a result). LibreOffice and Gnumeric recalculate the
same books in tests/test_export.py (mark ``external``, ``make check``).

Loading a one-axis book into the engine takes about 5-7 s of CPU, a full recalculation about
2 s and one of the named results alone about 0.5-1 s: each workbook is loaded once per module
(``engine``), and an edit is a recalculation of the loaded model with the edited Inputs cells.
The three-axis machine (about 16 s to load) and the teaching case are recalculated in
``make check`` only (LEADSCREW_CHECK=1), to keep ``make test`` short.
"""

import contextlib
import math
import os
import re
import time
import zipfile
from dataclasses import replace
from pathlib import Path

import formulas
import numpy as np
import pytest
import schedula
from formulas.cell import Cell, CellWrapper, wrap_cell_func
from formulas.tokens.operand import XlError
from openpyxl import load_workbook

from leadscrew.export import export_case, read_inputs
from test_export import case, cell_of, compare, set_input

#: the example cases whose every formula is recalculated in make test; make check
#: (LEADSCREW_CHECK=1) adds the other two (about 30 s more)
BOOK_CASES = ["thk_transfer", "article_acme", "vertical_axis"] + (
    ["teaching", "machine_xyz"] if os.environ.get("LEADSCREW_CHECK", "") == "1" else [])

_KEY = re.compile(r"'\[(?P<book>[^\]]+)\](?P<sheet>.+)'!(?P<ref>[A-Z]+[0-9]+)")

#: seconds each workbook took: {(case, what): (wall, CPU)}; printed at the end of the module
TIMES = {}


class Engine:
    """An exported workbook loaded into ``formulas`` once. :meth:`recalculate` computes it,
    with some Inputs cells edited, and gives every cell's value; ``book`` is the workbook as
    openpyxl reads it (``data_only``) holding the last recalculation's values, the
    recalculated book test_export's ``compare`` and ``cell_of`` read; ``stored`` is the
    library's value stored beside each formula, ``formulas`` each formula's text."""

    def __init__(self, path, label):
        self.path, self.label = Path(path), label
        clock = time.perf_counter(), time.process_time()
        self.model = formulas.ExcelModel().loads(str(path)).finish()
        TIMES[label, "load"] = time.perf_counter() - clock[0], time.process_time() - clock[1]
        self.source = load_workbook(path)
        self.formulas = {(ws.title, c.coordinate): c.value for ws in self.source
                         for row in ws.iter_rows() for c in row if c.data_type == "f"}
        self.book = load_workbook(path, data_only=True)
        self.stored = {(s, r): self.book[s][r].value for s, r in self.formulas}
        self.sheets = {ws.title.upper(): ws.title for ws in self.source}
        #: the named results: every cell of a defined name, and every formula on a Checks
        #: sheet (each check's value, limit, margin, result and governing mark)
        self.results = {(s, r.replace("$", "")) for dn in self.source.defined_names.values()
                        for s, r in dn.destinations if ":" not in r} | \
            {(s, r) for s, r in self.formulas if s.endswith("Checks")}
        self.file = Path(path).name
        self.edited = {}

    def key(self, sheet, ref):
        """The engine's name of the cell ``sheet!ref``."""
        return f"'[{self.file}]{sheet.upper()}'!{ref}"

    def recalculate(self, edits=None, what="full", results_only=False):
        """``{(sheet, ref): value}`` of every cell (formulas and constants), ``edits``
        ({(sheet, ref): value}, None for a blank cell) typed into the book first; with
        ``results_only``, of the :attr:`results` and what they need (about a fifth of the
        time: the Candidates, Purchasing and Inputs unit labels are not computed)."""
        inputs = {self.key(s, r): [[schedula.EMPTY]] if v is None else v
                  for (s, r), v in (edits or {}).items()}
        want = self.results if results_only else self.formulas
        clock = time.perf_counter(), time.process_time()
        sol = self.model.calculate(inputs=inputs, outputs=[self.key(s, r) for s, r in want]
                                   if results_only else None)
        TIMES[self.label, what] = time.perf_counter() - clock[0], \
            time.process_time() - clock[1]
        out = {}
        for k, rng in sol.items():
            m = _KEY.fullmatch(k) if isinstance(k, str) else None
            if m and m["book"] == self.file and m["sheet"] in self.sheets:
                out[self.sheets[m["sheet"]], m["ref"]] = plain(rng)
        missing = set(want) - set(out)
        assert not missing, f"the engine computed no value for {sorted(missing)[:10]}"
        return self.show(out)

    def show(self, values):
        """Put ``values`` (of :meth:`recalculate`) into ``book``; ``values``."""
        for (sheet, ref), v in values.items():
            self.book[sheet][ref].value = v
        return values

    def input_cell(self, name):
        """(sheet, ref) of the Inputs cell a user types input ``name`` into (test_export's
        ``set_input``: column C of the named cell's row)."""
        cell = cell_of(self.source, name)
        return cell.parent.title, cell.parent.cell(cell.row, 3).coordinate

    def named(self, name):
        """(sheet, ref) of the cell of defined name ``name``."""
        cell = cell_of(self.source, name)
        return cell.parent.title, cell.coordinate

    @contextlib.contextmanager
    def wrong_formula(self, sheet, ref, text):
        """The model with cell ``sheet!ref``'s formula replaced by ``text``, compiled by the
        engine as it compiles the file's (for a self-test; the file's formula comes back)."""
        key = self.key(sheet, ref)
        node, = [d for d in self.model.dsp.function_nodes.values()
                 if d.get("outputs") == [key] and isinstance(d["function"], CellWrapper)]
        cell = Cell(key, text).compile(references=self.model.references)
        assert list(cell.inputs) == list(node["inputs"]), "the wrong formula's inputs differ"
        good, node["function"] = node["function"], wrap_cell_func(cell.func, cell._args)
        try:
            yield
        finally:
            node["function"] = good


def plain(rng):
    """A Python value of one engine cell: a number, a bool, a text ('' for an empty text) or
    an error's text ('#N/A', as openpyxl reads a stored error)."""
    v = rng.value[0, 0] if hasattr(rng, "value") else rng
    if isinstance(v, np.ndarray):
        v = v.ravel()[0]
    if v is schedula.EMPTY:
        return None
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, XlError):
        return str(v)
    return v


def same(got, stored):
    """A recalculated value equals the stored one: numbers to a relative 1e-9 (the engine
    rounds each numeric constant it loads to 15 decimal places, so a unit size such as
    lb*in^2 = 2.93e-4 kg*m^2 keeps 12 digits: the books differ from the library by at most
    7e-13, in the unit conversions), texts exactly (an empty text reads as None from a stored
    value), booleans as booleans, never as 0 or 1."""
    if isinstance(got, bool) or isinstance(stored, bool):
        return type(got) is type(stored) and got == stored
    if isinstance(got, (int, float)) and isinstance(stored, (int, float)):
        return math.isclose(got, stored, rel_tol=1e-9, abs_tol=1e-300)
    return ("" if got is None else got) == ("" if stored is None else stored)


def assert_book_equals_stored(engine, values, stored):
    """Every formula cell's recalculated value is the stored one; else each mismatch named
    by sheet and cell, with both values and the formula."""
    wrong = [f"{s}!{r}: recalculated {values[s, r]!r}, stored {stored[s, r]!r}, "
             f"formula {engine.formulas[s, r][:120]}"
             for s, r in engine.formulas if not same(values[s, r], stored[s, r])]
    assert not wrong, f"{len(wrong)} of {len(engine.formulas)} formulas differ:\n" + \
        "\n".join(wrong[:40])
    return len(engine.formulas)


def assert_checks_follow(wb, report, prefix=""):
    """Each row of the Checks sheet (value, limit, margin, pass/FAIL/info, governing) is the
    report's; and test_export's ``compare``: every named quantity, margin and verdict."""
    n = compare(wb, {"": report}, lambda name: prefix)
    ws = cell_of(wb, prefix + "governing").parent
    rows = {ws.cell(r, 2).value: r for r in range(5, 5 + len(report.checks))}
    gov = report.governing
    for ck in report.checks:
        r = rows[ck.key]
        got = {"value": ws.cell(r, 9).value, "result": ws.cell(r, 7).value}
        want = {"value": ck.value,
                "result": "info" if ck.passed is None else ("pass" if ck.passed else "FAIL")}
        if ck.limit is not None:
            got.update(limit=ws.cell(r, 10).value, margin=ws.cell(r, 6).value,
                       governing=ws.cell(r, 8).value)
            want.update(limit=ck.limit, margin=ck.margin,
                        governing="governing" if ck is gov else "")
        for field in want:
            assert same(got[field], want[field]), \
                f"{ws.title}!B{r} {ck.key} {field}: recalculated {got[field]!r}, library " \
                f"{want[field]!r}"
        n += len(want)
    return n


# ------------------------------------------------------------------------------ the engines

@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    """``engine(name)``: the exported example case ``name`` loaded into the engine once per
    module; ``(engine, values of its full recalculation)``."""
    cache = {}
    folder = tmp_path_factory.mktemp("recalc")

    def get(name):
        if name not in cache:
            eng = Engine(export_case(case(name), folder / f"{name}.xlsx"), name)
            cache[name] = eng, eng.recalculate()
        return cache[name]
    yield get
    print(f"\nin-process recalculation (formulas {formulas.__version__}), seconds (wall, CPU):")
    for (label, what), (wall, cpu) in TIMES.items():
        print(f"  {label:14s} {what:24s} {wall:5.1f} {cpu:5.1f}")


@pytest.mark.parametrize("name", BOOK_CASES)
def test_every_formula_recalculates_to_the_stored_value(engine, name):
    """Every formula cell of the example book, recalculated in-process, is the value the
    library stored beside it; and the named results are the library's report."""
    eng, values = engine(name)
    assert assert_book_equals_stored(eng, values, eng.stored) > 500
    eng.show(values)
    c = case(name)
    for axis, report in c.reports().items():
        assert assert_checks_follow(eng.book, report, f"{axis}_" if c.machine else "") > 40


# ------------------------------------------------------------------------------- the edits

THK = "thk_transfer"

#: edits a reviewer types on the Inputs sheet (display units: kg, mm, mm/s, N) and the same
#: change to the case in Python: {input name: value typed}, {part: {field: SI value}}
EDITS = {
    "a reviewer's edits": (
        {"axis_mass": 120, "profile_stroke": 800, "profile_speed": 1200,
         "axis_guide_resistance": 25, "inst_buckling_supports": "fixed-supported",
         "inst_form": "article", "inst_convention": "article", "screw_efficiency": None,
         "req_reliability": 0.95, "req_equivalent_load_method": "all-phase"},
        {"axis": {"mass": 120.0, "guide_resistance": 25.0},
         "profile": {"stroke": 0.8, "speed": 1.2},
         "installation": {"buckling_supports": "fixed-supported", "form": "article",
                          "convention": "article"},
         "screw": {"efficiency": None},
         "requirements": {"reliability": 0.95, "equivalent_load_method": "all-phase"}}),
    "too heavy and too fast": (
        {"axis_mass": 600, "profile_speed": 2500},
        {"axis": {"mass": 600.0}, "profile": {"speed": 2.5}}),
}


def edited_case(c, change):
    """The case with ``change`` ({part: {field: value}}) made to its axis in Python."""
    ax = c.axis()
    ax = replace(ax, **{part: replace(getattr(ax, part), **fields)
                        for part, fields in change.items()})
    return replace(c, axes={ax.name: ax})


def edited(eng, label):
    """The values of ``eng``'s book recalculated with the edits ``label`` typed in (once)."""
    if label not in eng.edited:
        typed_values, _ = EDITS[label]
        eng.edited[label] = eng.recalculate(
            {eng.input_cell(name): v for name, v in typed_values.items()}, what=label,
            results_only=True)
    return eng.show(eng.edited[label])


@pytest.mark.parametrize("label", list(EDITS))
def test_edited_inputs_recalculate_like_the_library(engine, tmp_path, label):
    """Inputs edited as a reviewer would: the recalculated checks (values, limits, margins,
    pass/FAIL, governing) and every named quantity are size_axis on the same edited case."""
    eng, _ = engine(THK)
    typed_values, change = EDITS[label]
    report = edited_case(case(THK), change).report()
    edited(eng, label)
    assert assert_checks_follow(eng.book, report) > 40
    if label == "too heavy and too fast":
        assert not report.passed and cell_of(eng.book, "passed").value == "NO"
    # the cells typed into are the ones `import` reads: the workbook saved with the same
    # edits reads back as the case edited in Python
    wb = load_workbook(eng.path)
    for name, v in typed_values.items():
        set_input(wb, name, v)
    wb.save(tmp_path / "edited.xlsx")
    (objs,) = read_inputs(tmp_path / "edited.xlsx").values()
    parts = dict(zip(("axis", "profile", "screw", "installation", "motor", "requirements"),
                     objs))
    for part, fields in change.items():
        for f, want in fields.items():
            got = getattr(parts[part], f)
            assert got == want or same(got, want), (part, f, got, want)


# --------------------------------------------------------------- the checks can fail at all

def corrupt_stored_value(src, dst, sheet_index, ref, change):
    """A copy of workbook ``src`` whose stored value of formula cell ``ref`` (on the
    ``sheet_index``-th sheet, from 1) is ``change(stored text)``: a stored value the
    library got wrong, its formula unchanged."""
    pat = re.compile(rf'(<c r="{ref}"[^>]*><f>.*?</f><v>)(.*?)(</v></c>)', re.S)
    with zipfile.ZipFile(src) as z, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as out:
        for info in z.infolist():
            data = z.read(info.filename)
            if info.filename == f"xl/worksheets/sheet{sheet_index}.xml":
                xml, n = pat.subn(lambda g: g[1] + change(g[2]) + g[3], data.decode(), 1)
                assert n == 1, ref
                data = xml.encode()
            out.writestr(info, data)
    return dst


def test_a_wrong_stored_value_or_formula_is_caught(engine, tmp_path):
    """Self-test of both checks. A stored value 0.1 % off (the buckling load's, in a copy of
    the file) and a wrong formula (the equivalent load's times 1.01, compiled into the loaded
    model) are each named, by sheet and cell, by the full-book check; the wrong formula is
    named by the named-results check (as the equivalent load); and the edited book fails
    against the library's report of the unedited case: the edits reach the results."""
    eng, values = engine(THK)
    sheet_b, ref_b = eng.named("buckling_load")
    sheet_e, ref_e = eng.named("equivalent_load")
    bad = corrupt_stored_value(eng.path, tmp_path / "corrupt.xlsx",
                               eng.source.sheetnames.index(sheet_b) + 1, ref_b,
                               lambda v: repr(float(v) * 1.001))
    wb = load_workbook(bad, data_only=True)
    stored = {(s, r): wb[s][r].value for s, r in eng.formulas}
    assert stored[sheet_b, ref_b] != eng.stored[sheet_b, ref_b]
    with pytest.raises(AssertionError) as e:
        assert_book_equals_stored(eng, values, stored)
    assert f"1 of {len(eng.formulas)} formulas differ" in str(e.value)
    assert f"{sheet_b}!{ref_b}: recalculated {values[sheet_b, ref_b]!r}, stored" in str(e.value)

    with eng.wrong_formula(sheet_e, ref_e, f"=({eng.formulas[sheet_e, ref_e][1:]})*1.01"):
        wrong = eng.recalculate(what="a wrong formula")
    assert same(wrong[sheet_e, ref_e], values[sheet_e, ref_e] * 1.01)
    with pytest.raises(AssertionError) as e:
        assert_book_equals_stored(eng, wrong, eng.stored)
    assert f"{sheet_e}!{ref_e}: recalculated {wrong[sheet_e, ref_e]!r}" in str(e.value)
    with pytest.raises(AssertionError, match="equivalent_load"):
        assert_checks_follow(eng.book, case(THK).report())

    label = "a reviewer's edits"
    edited(eng, label)
    assert_checks_follow(eng.book, edited_case(case(THK), EDITS[label][1]).report())
    with pytest.raises(AssertionError):
        assert_checks_follow(eng.book, case(THK).report())
    eng.show(values)                   # the full recalculation again, for a later test
