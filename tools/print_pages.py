"""Print the example cases' workbooks with LibreOffice and count the pages, per case and per
sheet (the sheet is named in every page's footer, "sheet ... page N of M"). A workbook is
written as ``python -m leadscrew export CASE -o FILE --force`` writes it (with its
Candidates sheet).

    python tools/print_pages.py                    # every case in data/cases/
    python tools/print_pages.py thk_transfer       # some of them
    python tools/print_pages.py --keep out/print   # keep the .xlsx and .pdf files there
    python tools/print_pages.py --fill             # and how full each page is

Needs ``soffice``, ``pdfinfo`` and ``pdftotext``; each conversion runs with a private
LibreOffice profile in a temporary folder.
"""

import argparse
import collections
import pathlib
import re
import subprocess
import sys
import tempfile

CASES = pathlib.Path(__file__).resolve().parent.parent / "data" / "cases"
FOOTER = re.compile(r"\s*(.*?)\s+page \d+ of \d+\s*$")


def to_pdf(xlsx, folder):
    """The LibreOffice PDF of the workbook ``xlsx``, written into ``folder``."""
    profile = pathlib.Path(folder) / "profile"
    subprocess.run(["soffice", f"-env:UserInstallation=file://{profile}", "--headless",
                    "--convert-to", "pdf", "--outdir", str(folder), str(xlsx)],
                   check=True, capture_output=True, timeout=300)
    return pathlib.Path(folder) / (pathlib.Path(xlsx).stem + ".pdf")


def page_sheets(pdf):
    """The sheet each page of ``pdf`` prints (from its footer; None where there is none)."""
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True,
                          check=True).stdout
    count = int(re.search(r"Pages:\s+(\d+)", info).group(1))
    sheets = []
    for k in range(1, count + 1):
        text = subprocess.run(["pdftotext", "-f", str(k), "-l", str(k), "-layout", str(pdf),
                               "-"], capture_output=True, text=True, check=True).stdout
        lines = [line for line in text.splitlines() if line.strip()]
        m = FOOTER.match(lines[-1]) if lines else None
        sheets.append(m.group(1) if m else None)
    return sheets


def page_fill(pdf, margin=50):
    """How far down each page of ``pdf`` its text reaches [%], between the header and the
    footer (``margin`` points from the top and the bottom edge)."""
    boxes = subprocess.run(["pdftotext", "-bbox", str(pdf), "-"], capture_output=True,
                           text=True, check=True).stdout
    fill = []
    for page in boxes.split("<page ")[1:]:
        height = float(re.search(r'height="([\d.]+)"', page).group(1))
        ys = [float(y) for y in re.findall(r'yMax="([\d.]+)"', page)]
        body = [y for y in ys if margin < y < height - margin]
        fill.append(round(100 * (max(body) - margin) / (height - 2 * margin)) if body else 0)
    return fill


def count_case(name, folder):
    """(pages, {sheet: pages}, [fill of each page, %]) of the example case ``name``'s
    workbook."""
    xlsx = pathlib.Path(folder) / f"{name}.xlsx"
    subprocess.run([sys.executable, "-m", "leadscrew", "export", str(CASES / f"{name}.toml"),
                    "-o", str(xlsx), "--force"], check=True, capture_output=True, timeout=300)
    pdf = to_pdf(xlsx, folder)
    sheets = page_sheets(pdf)
    return len(sheets), collections.Counter(sheets), page_fill(pdf)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", help="case names (default: every example case)")
    parser.add_argument("--keep", help="folder to keep the workbooks and PDFs in")
    parser.add_argument("--fill", action="store_true",
                        help="also print how far down each page its text reaches")
    args = parser.parse_args(argv)
    names = args.cases or sorted(p.stem for p in CASES.glob("*.toml"))
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(args.keep or tmp)
        folder.mkdir(parents=True, exist_ok=True)
        for name in names:
            total, per_sheet, fill = count_case(name, folder)
            sheets = ", ".join(f"{sheet}: {n}" for sheet, n in per_sheet.items())
            print(f"{name}: {total} pages ({sheets})")
            if args.fill:
                print("  page fill %: " + " ".join(map(str, fill)))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
