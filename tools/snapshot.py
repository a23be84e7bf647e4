"""Write every number the product gives for the example cases into one folder, for a diff.

    python tools/snapshot.py OUT_DIR

For each case in data/cases/: the JSON report in metric and in inch units, the catalogue
selection (JSON), and the exported workbook's every cell (its formula and the value stored
beside it) with the book's defined names. A refactoring that must not change a number is
checked with two snapshots, one before and one after: `diff -r before after`. The export
date is the one line that may differ between days.
"""

import contextlib
import io
import json
import sys
import tempfile
from pathlib import Path

import openpyxl

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "lib"))

from leadscrew.cli import main  # noqa: E402


def _run(args):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = main(args)
    if status not in (0, None):
        raise SystemExit(f"{' '.join(args)} exited with {status}")
    return out.getvalue()


def _cells(path):
    formulas = openpyxl.load_workbook(path)
    values = openpyxl.load_workbook(path, data_only=True)
    lines = [f"name {n} = {d.attr_text}" for n, d in sorted(formulas.defined_names.items())]
    for ws in formulas.worksheets:
        stored = values[ws.title]
        for row in ws.iter_rows():
            for cell in row:
                if cell.value is None:
                    continue
                value = stored[cell.coordinate].value
                lines.append(f"{ws.title}!{cell.coordinate}\t{cell.value!r}\t{value!r}")
    return "\n".join(lines) + "\n"


def snapshot(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    for case in sorted((ROOT / "data" / "cases").glob("*.toml")):
        for units in ("metric", "inch"):
            text = _run(["report", str(case), "--format", "json", "--units", units])
            (out_dir / f"{case.stem}.report.{units}.json").write_text(
                json.dumps(json.loads(text), indent=1, sort_keys=True) + "\n")
        (out_dir / f"{case.stem}.select.txt").write_text(_run(["select", str(case), "--all"]))
        with tempfile.TemporaryDirectory() as tmp:
            book = Path(tmp) / f"{case.stem}.xlsx"
            _run(["export", str(case), "-o", str(book)])
            (out_dir / f"{case.stem}.workbook.txt").write_text(_cells(book))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    snapshot(sys.argv[1])
