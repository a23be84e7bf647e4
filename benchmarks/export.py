"""Excel export of the three-axis machine (data/cases/machine_xyz.toml) with its candidates.

Timed against a baseline measured in the same process: a bare openpyxl workbook with the same
cells (same values and formula texts, no names, styles, validation or charts) saved the same
way: the least any openpyxl-written workbook of that content costs, so the ratio is what the
names, styles, validation and charts add, not a speed-up. Medians of several runs; the 1 s
target of the export is printed, never enforced.
"""

import os
import shutil
import statistics
import tempfile
import time

from openpyxl import Workbook, load_workbook

from leadscrew.cases import load_case
from leadscrew.data import data_dir
from leadscrew.excel import export_case
from leadscrew.selection import screen

REPEAT = 5


def median_time(fn):
    times = []
    for _ in range(REPEAT):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main():
    case = load_case(data_dir() / "cases" / "machine_xyz.toml")
    t = time.perf_counter()
    candidates = {}
    for name, ax in case.axes.items():
        try:
            candidates[name] = screen(ax).to_frame(case.units).head(20)
        except Exception as exc:          # selection is another module: report, go on
            print(f"selection of axis {name} failed ({exc}); exporting without it")
    t_select = time.perf_counter() - t
    folder = tempfile.mkdtemp(prefix="leadscrew-bench-")
    try:
        run(case, candidates, t_select, folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def run(case, candidates, t_select, folder):
    path = os.path.join(folder, "machine.xlsx")

    def export():
        export_case(case, path, overwrite=True, candidates=candidates or None)

    t_export = median_time(export)
    wb = load_workbook(path)
    cells = [[(c.row, c.column, c.value) for row in ws.iter_rows() for c in row
              if c.value is not None] for ws in wb]
    n_cells = sum(len(s) for s in cells)
    bare = os.path.join(folder, "bare.xlsx")

    def baseline():
        out = Workbook()
        out.remove(out.active)
        for k, sheet in enumerate(cells):
            ws = out.create_sheet(f"S{k}")
            for r, c, v in sheet:
                ws.cell(r, c, v)
        out.save(bare)

    t_base = median_time(baseline)
    size = os.path.getsize(path) / 1024
    print(f"machine workbook: {len(wb.sheetnames)} sheets, {n_cells} cells, "
          f"{len(wb.defined_names)} names, {size:.0f} kB")
    print(f"candidates (selection, not timed below): {t_select * 1e3:.0f} ms")
    print(f"export_case       {t_export * 1e3:7.1f} ms  (median of {REPEAT})  target < 1000 ms")
    print(f"bare openpyxl     {t_base * 1e3:7.1f} ms  same cells, no names/styles/charts")
    print(f"ratio             {t_export / t_base:7.2f} x  (the cost of the workbook's extras)")


if __name__ == "__main__":
    main()
