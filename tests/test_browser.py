"""Review mode in a real browser: Voilà serves the notebooks, Chromium clicks the real controls.

The browser is where the controls are touched: it snaps sliders to their step grid, clamps them
to their range and sends what it shows back to the kernel. These tests drive the page the way a
user does (clicks, key presses, typing, a drop-down) and assert on what the page then shows: the
input boxes, the results tables and the messages.

Needs Chromium (``apt-get install -y chromium``); skipped where it is missing, failed under CI.
"""

import os
import re
import statistics
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import pytest

from conftest import load_script, needs_program
from leadscrew.cases import load_case, parse_quantity
from leadscrew.selection import screen
from leadscrew.units import unit_system

pytestmark = pytest.mark.external

ROOT = Path(__file__).resolve().parents[1]
screenshot = load_script("tools/screenshot.py")
ARGS, free_port = screenshot.ARGS, screenshot.free_port

#: the lessons with a unit toggle, and the unit system each starts in
TOGGLED = {"01_thrust": "inch", "02_speed": "inch", "03_accuracy": "metric",
           "04_backlash": "inch", "05_resolution": "inch", "06_readers_letter": "inch",
           "07_sizing": "metric"}
LABEL = {"inch": "inch-pound", "metric": "metric"}

#: what the page shows, read in one go: every number box with its label, every table, messages
STATE_JS = """() => ({
  controls: [...document.querySelectorAll('.ls-control')].map(c => [
      c.querySelector('.widget-html-content').innerText.trim(),
      [...c.querySelectorAll('input[type=number]')].find(i => i.offsetParent !== null).value]),
  tables: [...document.querySelectorAll('.ls-results, .ls-candidates, .ls-phases')]
      .map(t => t.innerText),
  message: [...document.querySelectorAll('.ls-message')].map(m => m.innerText).filter(t => t)
      .join('|'),
  toggle: [...document.querySelectorAll('.ls-view')].slice(0, 1)       // the page's first view
      .map(v => v.querySelector('.widget-toggle-button.mod-active').innerText.trim()).join('|'),
})"""


@pytest.fixture(scope="module")
def voila(tmp_path_factory):
    """One Voilà server for the notebooks folder; yields a function: notebook -> URL."""
    needs_program("chromium")
    tmp = tmp_path_factory.mktemp("voila")
    port = free_port()
    voila = Path(sys.executable).with_name("voila")
    log = open(tmp / "voila.log", "w")
    proc = subprocess.Popen(
        [str(voila), "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
         "--MappingKernelManager.cull_idle_timeout=60",
         "--MappingKernelManager.cull_interval=20", str(ROOT / "notebooks")],
        stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=dict(os.environ))
    try:
        screenshot._wait(port, proc)
    except RuntimeError:
        proc.terminate()
        pytest.fail("voila did not start: " + (tmp / "voila.log").read_text())
    yield lambda nb: f"http://127.0.0.1:{port}/voila/render/{nb}.ipynb"
    proc.terminate()
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()
    log.close()


@pytest.fixture
def page(browser):
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    yield page
    page.close()


def open_notebook(page, url):
    page.goto(url, timeout=120_000)
    page.wait_for_selector(".ls-control input[type=number]:visible", timeout=120_000)
    page.wait_for_selector(".ls-results table", timeout=120_000)
    return settle(page)


def settle(page, quiet=1.5, timeout=60):
    """The page's state once it has not changed for ``quiet`` seconds (the kernel is done)."""
    deadline = time.time() + timeout
    last, since = None, time.time()
    while time.time() < deadline:
        now = page.evaluate(STATE_JS)
        if now != last:
            last, since = now, time.time()
        elif time.time() - since >= quiet:
            return now
        page.wait_for_timeout(150)
    raise AssertionError("the page kept changing for a minute")


def click_units(page, system):
    page.locator(f".widget-toggle-button[data-value='{LABEL[system]}']").first.click()


def control(state, label):
    """The shown value (float) and unit label of the control whose label starts ``label``."""
    for text, value in state["controls"]:
        if text.startswith(label):
            unit = re.search(r"\[(.*)\]$", text)
            return float(value), unit.group(1) if unit else ""
    raise KeyError(label)


@pytest.mark.parametrize("nb", list(TOGGLED))
def test_unit_toggle_is_display_only_in_the_browser(voila, page, nb):
    start = TOGGLED[nb]
    other = "inch" if start == "metric" else "metric"
    before = open_notebook(page, voila(nb))
    assert before["toggle"] == LABEL[start] and not before["message"]

    click_units(page, other)                                   # one slow round trip
    there = settle(page)
    assert there["toggle"] == LABEL[other]
    assert there["controls"] != before["controls"] and not there["message"]
    _same_quantities(before, there, start, other)
    click_units(page, start)
    back = settle(page)
    assert back == before

    for _ in range(5):                                         # five quick round trips
        click_units(page, other)
        page.wait_for_timeout(40)
        click_units(page, start)
        page.wait_for_timeout(40)
    assert settle(page) == before


def _same_quantities(a, b, sa, sb):
    """Every control of state ``a`` (system ``sa``) shows the same quantity in ``b`` (``sb``)."""
    ua, ub = unit_system(sa), unit_system(sb)
    for (la, va), (lb, vb) in zip(a["controls"], b["controls"]):
        name = la.split(" [")[0]
        assert lb.startswith(name)
        ka = next((k for k in ua.kinds() if la.endswith(f"[{ua.label(k)}]")
                   and lb.endswith(f"[{ub.label(k)}]")), None)
        if ka is None:
            assert va == vb, name
            continue
        si = ua.from_display(float(va), ka)
        assert ub.to_display(si, ka) == pytest.approx(float(vb), rel=1e-5), name


def test_typed_value_survives_toggles_unrounded(voila, page):
    open_notebook(page, voila("01_thrust"))
    box = page.locator(".ls-control input[type=number]:visible").first      # root diameter d [in]
    box.fill("0.7777")
    box.press("Enter")
    typed = settle(page)
    assert control(typed, "root diameter")[0] == 0.7777
    click_units(page, "metric")
    metric = settle(page)
    assert control(metric, "root diameter") == (pytest.approx(19.7536, abs=1e-4), "mm")
    click_units(page, "inch")
    assert settle(page) == typed


def test_slider_updates_table_and_plot_in_voila(voila, page, tmp_path):
    before = open_notebook(page, voila("01_thrust"))
    plot = page.locator("img.ls-plot").first
    before_src = plot.get_attribute("src")
    assert "PASS" in before["tables"][0] and "root diameter d" in before["tables"][0]
    handle = page.locator(".ls-control .noUi-handle").first   # root diameter slider
    handle.focus()
    times = []
    for _ in range(8):
        old = plot.get_attribute("src")
        t0 = time.perf_counter()
        page.keyboard.press("ArrowRight")
        page.wait_for_function("([sel, old]) => document.querySelector(sel).src !== old",
                               arg=["img.ls-plot", old], polling="raf", timeout=10_000)
        times.append(time.perf_counter() - t0)
    after = settle(page)
    assert after["tables"] != before["tables"]
    assert plot.get_attribute("src") != before_src
    assert control(after, "root diameter") == (0.83, "in")       # 0.75 + 8 × 0.01
    shot = tmp_path / "voila_01_thrust.png"
    page.screenshot(path=str(shot), full_page=True)
    assert shot.stat().st_size > 10_000
    print(f"\nkey press -> new plot in Chromium (Voilà, 01_thrust): median "
          f"{statistics.median(times) * 1e3:.0f} ms, max {max(times) * 1e3:.0f} ms "
          f"over {len(times)} presses; screenshot {shot}")


@pytest.mark.parametrize("nb", ["01_thrust", "02_speed", "05_resolution"])
def test_no_result_on_the_page_goes_stale(voila, page, nb):
    """After a slider move every results table on the page has changed, and no printed text
    on the page still shows a results table (a table with margins) of the starting values."""
    before = open_notebook(page, voila(nb))
    handle = page.locator(".ls-control .noUi-handle").first
    handle.focus()
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    after = settle(page)
    assert after["controls"] != before["controls"]
    for old, new in zip(before["tables"], after["tables"]):
        assert old != new
    printed = page.evaluate("() => [...document.querySelectorAll('pre')].map(p => p.innerText)")
    assert not [p for p in printed if "margin" in p and ("PASS" in p or "FAIL" in p)]


#: the sizing view's controls and where the case file writes each one
CASE_FIELDS = {"moving mass": ("axis", "mass"), "stroke": ("profile", "stroke"),
               "feed speed": ("profile", "speed"), "dwell at each end": ("profile", "dwell"),
               "nut-to-bearing length": ("installation", "buckling_length"),
               "span between bearings": ("installation", "speed_span")}


def select_case(page, filename):
    select = page.locator(".widget-dropdown select").first
    label = next(o for o in select.locator("option").all_inner_texts() if filename in o)
    select.select_option(label=label)


@pytest.mark.parametrize("path", ["teaching.toml", "thk_transfer.toml", "article_acme.toml",
                                  "machine_xyz.toml"])
def test_case_switch_in_07_shows_the_file_and_the_command_line_screen(voila, page, path):
    """Start on another case in the other unit system, switch to ``path``: the controls show
    the file's values and the candidates are those of ``python -m leadscrew select``."""
    open_notebook(page, voila("07_sizing"))
    first = "vertical_axis.toml" if path != "vertical_axis.toml" else "teaching.toml"
    select_case(page, first)
    settle(page)
    select_case(page, path)
    state = settle(page)
    file = ROOT / "data" / "cases" / path
    raw = tomllib.loads(file.read_text())
    case = load_case(file)
    units = unit_system(case.units)
    axis_table = raw["axes"][next(iter(raw["axes"]))] if "axes" in raw else raw
    defaults = raw.get("defaults", {})
    for label, (table, field) in CASE_FIELDS.items():
        text = axis_table.get(table, {}).get(field, defaults.get(table, {}).get(field))
        if text is None:
            continue
        shown, unit = control(state, label)
        kind = next(k for k in units.kinds() if units.label(k) == unit)
        assert shown == pytest.approx(units.to_display(parse_quantity(text, kind), kind),
                                      rel=1e-6), (label, text)
    assert state["toggle"] == LABEL[case.units]
    cli = subprocess.run([sys.executable, "-m", "leadscrew", "select", str(file)],
                         capture_output=True, text=True, check=True, cwd=ROOT).stdout
    m = re.search(r"(\d+) candidates screened, (\d+) pass", cli)
    caption = re.search(r"(\d+) candidates screened, (\d+) pass", state["tables"][0])
    assert caption is not None and caption.groups() == m.groups()
    result = screen(case.axis(next(iter(case.axes))))
    best = result.screws[int(result.screw_index[result.order()[0]])].designation
    assert best in state["tables"][0]


# --- take it away: downloads, the case upload and the review report (issue 8) ---------------

def _export_row(page):
    return page.locator(".ls-export").first


def _download(page, link):
    """Click the download link ``link`` (a locator) and return (file name, bytes)."""
    with page.expect_download(timeout=60_000) as info:
        link.click()
    d = info.value
    return d.suggested_filename, Path(d.path()).read_bytes()


def test_07_downloads_the_workbook_the_case_file_and_the_report(voila, page):
    """In Voilà, 07's export writes the workbook into out/ and the browser downloads it, and
    the case file and the review report come down as files that open."""
    import io
    from openpyxl import load_workbook
    from leadscrew.cases import loads_case
    open_notebook(page, voila("07_sizing"))
    row = _export_row(page)
    name = f"browser-test-{os.getpid()}"
    written = ROOT / "out" / f"{name}.xlsx"
    box = row.locator("input[type=text]").first
    box.fill(f"../../{name}.xlsx")                          # made safe: lands in out/
    box.press("Enter")
    try:
        row.get_by_role("button", name="Export to Excel (.xlsx)").click()
        link = row.locator(".ls-link-xlsx a.ls-download")
        link.wait_for(timeout=60_000)
        assert f"wrote {name}.xlsx" in row.locator(".ls-export-status").inner_text()
        filename, data = _download(page, link)
        assert filename == f"{name}.xlsx"
        assert data == written.read_bytes()
        book = load_workbook(io.BytesIO(data))
        assert {"Inputs", "Checks", "Candidates"} <= set(book.sheetnames)
    finally:
        written.unlink(missing_ok=True)

    row.get_by_role("button", name="Case file (.toml)").click()
    link = row.locator(".ls-link-toml a.ls-download")
    link.wait_for(timeout=60_000)
    filename, data = _download(page, link)
    assert filename == f"{name}.toml"
    raw = tomllib.loads(data.decode("utf-8"))
    case = loads_case(data.decode("utf-8"), source=filename)
    assert raw["name"] == case.name == load_case(ROOT / "data/cases/thk_transfer.toml").name
    assert case.axis().screw is not None

    row.get_by_role("button", name="Review report (.html)").click()
    link = row.locator(".ls-link-html a.ls-download")
    link.wait_for(timeout=60_000)
    filename, data = _download(page, link)
    assert filename == f"{name}-review.html"
    text = data.decode("utf-8")
    assert text.startswith("<!DOCTYPE html>") and "Sign-off" in text
    assert "◀ governing" in text and case.name in text
    assert not (ROOT / "out" / filename).exists()            # offered, not written


def choose_file(page, path):
    """Click 07's upload button and pick ``path`` in the file dialog (the widget's file input
    is not in the page, so Playwright sets the files on the dialog's input)."""
    with page.expect_file_chooser(timeout=30_000) as chooser:
        page.locator(".ls-upload").first.click()
    chooser.value.set_files(str(path))


def test_07_uploads_a_case_file(voila, page, tmp_path):
    """A case file chosen in the browser's file dialog becomes the chosen case, with its own
    values in the boxes; a bad one shows the library's message."""
    open_notebook(page, voila("07_sizing"))
    text = (ROOT / "data/cases/teaching.toml").read_text().replace(
        'name = "Teaching axis: 1/2-10 Acme, resin nut"',
        'name = "Uploaded in the browser"').replace('stroke = "6 in"', 'stroke = "7.5 in"')
    good = tmp_path / "browser_upload.toml"
    good.write_text(text)
    choose_file(page, good)
    page.wait_for_function(                               # the drop-down shows it chosen
        "() => { const s = document.querySelector('.widget-dropdown select');"
        " return s.selectedIndex >= 0 && s.options[s.selectedIndex].textContent"
        ".replace(/\\u00a0/g, ' ').includes('Uploaded in the browser'); }", timeout=60_000)
    state = settle(page)
    assert state["toggle"] == LABEL["inch"]
    assert control(state, "stroke") == (7.5, "in")
    assert control(state, "moving mass") == (3.0, "lb")
    assert "opened browser_upload.toml" in page.locator(".ls-upload-status").inner_text()

    bad = tmp_path / "broken.toml"
    bad.write_text(text.replace('stroke = "7.5 in"', 'stroke = "seven inches"'))
    choose_file(page, bad)
    status = page.locator(".ls-upload-status")
    status.filter(has_text="broken.toml").wait_for(timeout=60_000)
    message = status.inner_text()
    assert "profile.stroke" in message and "Traceback" not in message
    assert "Traceback" not in page.inner_text("body")
    assert control(settle(page), "stroke") == (7.5, "in")      # the case shown is unchanged


#: markup that runs script if a page ever writes it as HTML (each sets window.__pwned)
HOSTILE = {
    "name": "Axis <img src=x onerror=__pwned=1> </style><script>__pwned=2</script>",
    "axis": "<img src=x onerror=__pwned=3>",
    "notes": "<svg onload=__pwned=4></svg>\r\n}body{background:url(http://127.0.0.9/css)}",
    "revision": "\r\"}*{background:url(http://127.0.0.9/rev)}",
}


def _hostile_machine():
    """machine_xyz.toml with markup, CSS and line breaks in every text a case holds."""
    import json
    text = (ROOT / "data/cases/machine_xyz.toml").read_text()
    text = text.replace('name = "Gantry XYZ"', f"name = {json.dumps(HOSTILE['name'])}")
    text = text.replace('revision = "B"', f"revision = {json.dumps(HOSTILE['revision'])}")
    text = re.sub(r'(?m)^notes = ".*"$', lambda m: f"notes = {json.dumps(HOSTILE['notes'])}",
                  text)
    return text.replace("[axes.X.", f'[axes.{json.dumps(HOSTILE["axis"])}.')


def test_hostile_text_in_an_uploaded_case_never_becomes_markup(voila, browser, page, tmp_path):
    """A case whose name, axis name, notes and revision are HTML, script and CSS: 07 shows
    them as text (no element made, no script run), and its review report opened in Chromium
    runs nothing and fetches nothing."""
    from leadscrew import review
    from leadscrew.cases import loads_case
    text = _hostile_machine()
    case = loads_case(text, source="hostile.toml")
    assert case.name == HOSTILE["name"] and HOSTILE["axis"] in case.axes
    path = tmp_path / "hostile.toml"
    path.write_text(text)
    open_notebook(page, voila("07_sizing"))
    choose_file(page, path)
    status = page.locator(".ls-upload-status")
    status.filter(has_text="opened hostile.toml").wait_for(timeout=60_000)
    settle(page)
    assert page.evaluate("() => window.__pwned") is None
    assert page.locator("img[src='x'], svg[onload], script:not([src])").evaluate_all(
        "els => els.filter(e => /__pwned/.test(e.outerHTML)).length") == 0
    assert HOSTILE["axis"] in status.inner_text()                   # shown, as text
    report = tmp_path / "report.html"
    report.write_text(review.sizing_review(case), encoding="utf-8")
    fetched = []
    other = browser.new_page()
    other.on("request", lambda r: fetched.append(r.url))
    other.goto(report.as_uri())
    other.emulate_media(media="print")
    other.wait_for_timeout(500)
    assert other.evaluate("() => window.__pwned") is None
    assert [u for u in fetched if not u.startswith(("file:", "data:"))] == []
    assert HOSTILE["axis"] in other.inner_text("body")
    other.close()


def test_the_review_report_prints_without_cut_off_tables(browser, tmp_path):
    """Chromium prints each report (07 and every lesson) on its paper size with nothing wider
    than the printed page and a readable size of text, in a few pages."""
    from leadscrew import views
    from leadscrew.cases import example_cases
    reports = {"07_sizing": views.SizingView(case=next(
        p for p in example_cases() if p.name == "thk_transfer.toml")).review_report("notes")}
    reports.update({name: cls().review_report() for name, cls in views.VIEWS.items()})
    page = browser.new_page()
    try:
        for name, text in reports.items():
            path = tmp_path / f"{name}.html"
            path.write_text(text, encoding="utf-8")
            page.goto(path.as_uri())
            page.emulate_media(media="print")
            letter = "size: letter" in text
            width_mm = (215.9 if letter else 210.0) - 26          # the @page side margins
            page.set_viewport_size({"width": int(width_mm / 25.4 * 96), "height": 900})
            wide = page.evaluate("""() => [...document.querySelectorAll('table, figure, img')]
                .filter(e => e.getBoundingClientRect().right > window.innerWidth + 1)
                .map(e => e.className || e.tagName)""")
            assert wide == [], (name, wide)
            smallest = page.evaluate("""() => Math.min(...[...document.querySelectorAll(
                'td, th, p, figcaption')].map(e => parseFloat(getComputedStyle(e).fontSize)))""")
            assert smallest >= 11, (name, smallest)                  # 8.5 pt
            pdf = tmp_path / f"{name}.pdf"
            page.pdf(path=str(pdf), prefer_css_page_size=True, print_background=True)
            pages = len(re.findall(rb"/Type\s*/Page(?!s)", pdf.read_bytes()))
            assert 1 <= pages <= 6, (name, pages)
    finally:
        page.close()


# --- side by side (issue 8) -----------------------------------------------------------------

def _pick_compare(page, slot, rank):
    """Choose rank ``rank`` (or '—' for None) in 07's drop-down ``slot`` ('compare A')."""
    select = page.locator(".ls-compare-pick", has_text=slot).locator("select").first
    options = select.locator("option").all_inner_texts()
    # the widget shows the spaces of an option as no-break spaces
    label = "—" if rank is None else next(o for o in options
                                          if o.replace("\xa0", " ").startswith(f"{rank}. "))
    select.select_option(label=label)


def test_07_compares_two_picked_candidates_side_by_side(voila, page):
    """Pick ranks 2 and 12 in Voilà: the side-by-side table shows both, every check of each
    with the library's numbers, the failing one's rows flagged; the ranking the page shows is
    the command line's (each screw once, the same ranks), and nothing wraps at 1366 px."""
    open_notebook(page, voila("07_sizing"))
    page.wait_for_selector(".ls-compare table", timeout=60_000)
    _pick_compare(page, "compare A", 2)
    _pick_compare(page, "compare B", 12)
    _pick_compare(page, "compare C", None)
    page.wait_for_function(
        """() => { const h = [...document.querySelectorAll('.ls-compare th.cand')]
                   .map(t => t.innerText); return h.length == 2 && h[0].startsWith('2. ')
                   && h[1].startsWith('12. '); }""", timeout=60_000)
    case = load_case(ROOT / "data" / "cases" / "thk_transfer.toml")
    sel = screen(case.axis())
    order = sel.order()
    heads = page.locator(".ls-compare th.cand").all_inner_texts()
    for head, rank in zip(heads, (2, 12)):
        i = order[rank - 1]
        assert sel.screws[sel.screw_index[i]].designation in head
    text = page.locator(".ls-compare").first.inner_text()
    rep = sel.report(order[11])
    assert not rep.passed and "FAIL" in text and "≠" in text
    for c in rep.checks:
        assert c.name in text
    # the ranking on the page is the command line's: each screw once, the same ranks
    cli = subprocess.run([sys.executable, "-m", "leadscrew", "select", str(
        ROOT / "data" / "cases" / "thk_transfer.toml"), "--top", "30"], capture_output=True,
        text=True, check=True, cwd=ROOT).stdout
    listed = [re.match(r"(\d+)\s+(.+?)\s+ball\s", ln) for ln in cli.splitlines()]
    listed = [(m.group(1), m.group(2)) for m in listed if m]
    rows = page.evaluate("""() => [...document.querySelectorAll('.ls-candidates tr')].slice(1)
        .map(r => [...r.cells].slice(0, 2).map(c => c.innerText.trim()))""")
    assert listed and [tuple(r) for r in rows[:len(listed)]] == listed
    assert len({d for _, d in rows}) == len(rows)
    # readable at 1366 px: no table wider than the page, no number cell on two lines
    fit = page.evaluate("""() => ({
        width: document.documentElement.scrollWidth,
        right: Math.max(...[...document.querySelectorAll('.ls-candidates table, .ls-compare table')]
                        .map(t => t.getBoundingClientRect().right)),
        tall: [...document.querySelectorAll('.ls-candidates td, .ls-compare td')]
              .filter(td => td.getBoundingClientRect().height > 30).map(td => td.innerText)})""")
    assert fit["width"] <= 1366 and fit["right"] <= 1366 and fit["tall"] == []
