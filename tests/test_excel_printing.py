"""The print set-up (leadscrew.excel.printing): the case's paper (A4 for metric, Letter for
inch), one page wide, the orientation that prints a sheet larger, the case and revision in the
header (an '&' doubled, Excel's escape in a header), the sheet and page in the footer; hidden
sheets left alone. The orientation is worked out here from the page sizes (A4 595 × 842 pt,
margins 0.5 in at the sides and 0.75 in at top and bottom) and a column of width w printing
about 7·w points wide.
"""

import subprocess
from pathlib import Path

import pytest
from openpyxl import load_workbook

from conftest import needs_program
from leadscrew.excel.book import Book
from leadscrew.excel.printing import print_setup
from leadscrew.export import export_case
from test_export import ALL_CASES, case


def sheet_book(cols, rows, width=13):
    """A Book with one visible sheet of ``cols`` columns of width ``width`` and ``rows`` rows,
    its print area all of them (the hidden Tables beside it)."""
    book = Book()
    ws = book.wb.create_sheet("Sheet")
    for j in range(1, cols + 1):
        ws.cell(1, j).value = "x"
        ws.column_dimensions[ws.cell(1, j).column_letter].width = width
    for r in range(1, rows + 1):
        ws.cell(r, 1).value = r
    ws.print_area = f"A1:{ws.cell(1, cols).column_letter}{rows}"
    return book, ws


def test_a_wide_sheet_prints_landscape_and_a_tall_one_portrait():
    """20 columns × 91 pt = 1820 pt wide, 5 rows: on A4 upright the scale would be
    523/1820 = 0.29, sideways (734 + 36)/1820 = 0.42: landscape. 3 columns, 80 rows
    (273 × 1200 pt): upright min(1, 523/273, 734/1200) = 0.61 beats sideways 0.44: portrait."""
    book, ws = sheet_book(20, 5)
    print_setup(book, {"units": "metric", "name": "wide"})
    assert ws.page_setup.orientation == "landscape"
    book, ws = sheet_book(3, 80)
    print_setup(book, {"units": "metric", "name": "tall"})
    assert ws.page_setup.orientation == "portrait"


def test_paper_margins_header_and_footer():
    book, ws = sheet_book(3, 5)
    print_setup(book, {"units": "inch", "name": "Tom & Jerry", "revision": "B"})
    assert str(ws.page_setup.paperSize) == "1"                   # Letter
    assert ws.page_setup.fitToWidth == 1 and ws.sheet_properties.pageSetUpPr.fitToPage
    assert (ws.page_margins.left, ws.page_margins.top) == (0.5, 0.75)
    assert ws.oddHeader.left.text == "Tom && Jerry, revision B"
    assert ws.oddFooter.left.text == "&A" and ws.oddFooter.right.text == "page &P of &N"
    book, ws = sheet_book(3, 5)
    print_setup(book, {"units": "metric", "name": "x"})
    assert str(ws.page_setup.paperSize) == "9"                   # A4
    assert ws.oddHeader.left.text == "x"


def test_a_hidden_sheet_is_not_set_up_for_print():
    book, ws = sheet_book(3, 5)
    print_setup(book, {"units": "inch", "name": "x"})
    tables = book.wb["Tables"]
    assert tables.sheet_state == "hidden" and tables.oddHeader.left.text is None


@pytest.mark.parametrize("name", ALL_CASES)
def test_print_setup_paper_headers_and_hidden_tables(tmp_path, name):
    """Every printed sheet: the case's paper (A4 metric, Letter inch), one page wide, the case
    and revision in the header and the sheet and page number in the footer; the Tables and
    the RFQ catalogue are hidden (not printed); no sheet prints its SI values as 0.00000E+00."""
    c = case(name)
    path = export_case(c, tmp_path / f"{name}.xlsx")
    wb = load_workbook(path)
    assert wb["Tables"].sheet_state == "hidden"
    assert wb["RFQ catalogue"].sheet_state == "hidden"
    paper = "1" if c.units == "inch" else "9"              # Letter, A4
    for ws in wb.worksheets:
        if ws.sheet_state != "visible":
            continue
        assert str(ws.page_setup.paperSize) == paper, ws.title
        assert ws.page_setup.fitToWidth == 1 and ws.sheet_properties.pageSetUpPr.fitToPage
        assert c.name[:40] in ws.oddHeader.left.text.replace("&&", "&"), ws.title
        assert ws.oddFooter.left.text == "&A" and "&P" in ws.oddFooter.right.text
        formats = {cell.number_format for row in ws.iter_rows() for cell in row}
        assert "0.00000E+00" not in formats, ws.title


def pdf_pages(tmp_path, path):
    """[(page width, height in points, footer sheet name, page text)] of the LibreOffice PDF."""
    import re
    soffice = needs_program("soffice")
    needs_program("pdftotext")
    needs_program("pdfinfo")
    profile = tmp_path / "pdf-profile"
    out = tmp_path / "pdf"
    subprocess.run([soffice, f"-env:UserInstallation=file://{profile}", "--headless",
                    "--convert-to", "pdf", "--outdir", str(out), str(path)],
                   check=True, capture_output=True, timeout=180)
    pdf = out / (Path(path).stem + ".pdf")
    info = subprocess.run(["pdfinfo", "-f", "1", "-l", "999", str(pdf)], capture_output=True,
                          text=True, check=True).stdout
    sizes = [tuple(float(x) for x in m) for m in
             re.findall(r"Page\s+\d+ size:\s+([\d.]+) x ([\d.]+)", info)]
    pages = []
    for k, (w, h) in enumerate(sizes, 1):
        text = subprocess.run(["pdftotext", "-f", str(k), "-l", str(k), "-layout", str(pdf),
                               "-"], capture_output=True, text=True, check=True).stdout
        lines = [line for line in text.splitlines() if line.strip()]
        m = re.match(r"\s*(.*?)\s+page \d+ of \d+\s*$", lines[-1])
        pages.append((w, h, m.group(1) if m else None, text))
    return pages


@pytest.mark.external
@pytest.mark.parametrize("name", ALL_CASES)
def test_the_workbook_prints_in_a_few_clean_pages(tmp_path, name):
    """The LibreOffice print of each example case: every page on the case's paper with its
    sheet named in the footer; the Calculation on at most two pages, the Checks (with the
    phase table and the charts) on one, Inputs on at most two and Purchasing on at most
    three; neither Tables nor a hidden sheet printed; 7 pages at most for one axis (it was
    10-12 with a sheet per calculation step) and 18 for the three-axis machine (it was 32),
    without a Candidates sheet (one page more); no section heading left at a page's foot and
    no '###', 'nan' or over-long number anywhere."""
    import re
    from collections import Counter
    c = case(name)
    path = export_case(c, tmp_path / f"{name}.xlsx")
    pages = pdf_pages(tmp_path, path)
    letter = (612.0, 792.0)
    a4 = (595.0, 842.0)
    paper = letter if c.units == "inch" else a4
    for w, h, sheet, _ in pages:
        assert sorted((round(w), round(h))) == sorted(round(x) for x in paper), (sheet, w, h)
    per_sheet = Counter(sheet for *_, sheet, _ in pages)
    assert None not in per_sheet, per_sheet
    wb = load_workbook(path)
    printed = [ws.title for ws in wb.worksheets if ws.sheet_state == "visible"]
    assert set(per_sheet) == set(printed)
    allowed = {"Inputs": 2, "Purchasing": 3, "Calculation": 2, "Checks": 1}
    for sheet, n in per_sheet.items():
        assert n <= allowed[sheet.split()[-1]], (sheet, n)
    axes = len(c.axes)
    assert len(pages) <= (7 if axes == 1 else 18), per_sheet
    headings = {sec for sec, *_ in __import__("leadscrew.export", fromlist=["x"])
                .PURCHASE_FIELDS} | {"Move", "Thrust", "Speed", "Life", "Nut", "Accuracy",
                                     "Drive", "Charts"}
    for *_, sheet, page in pages:                  # no section heading left at a page's foot
        lines = [line.strip() for line in page.splitlines() if line.strip()]
        assert lines[-2] not in headings and lines[-3] not in headings, (sheet, lines[-3:])
    text = "\n".join(t for *_, t in pages)
    bad = re.findall(r"###|\bnan\b|\d\.\d{5}E[+-]|\d{1,3}(?:,\d{3}){2,}\.\d+|\d{4,}\.\d%", text)
    assert not bad, bad[:10]
