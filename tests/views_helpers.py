"""What the tests of the notebook views (tests/test_views_*.py) share: a table row's value, a
control label's shown text, and the export button clicked and its workbook read back."""


def value_of(view, quantity):
    return view.row(quantity).value


def shown_text(label_html, system):
    """The text of a control's label the page shows in unit ``system``: the span of that
    system (the page's CSS hides the other's), or the label where it has no spans; inner tags
    dropped, entities read, as the browser's innerText gives it."""
    import html
    import re
    parts = re.split(r"<span class='ls-u-(\w+)'>", label_html)
    spans = {name: body[:-len("</span>")] for name, body in zip(parts[1::2], parts[2::2])}
    return html.unescape(re.sub(r"<[^>]+>", "", spans[system] if spans else label_html))


def named_input(path, name):
    """The SI value (or text) of the workbook input called ``name``: its defined name points at
    the SI cell (display value x the size of its unit, as the sheet's formula computes) or, for
    a text input, at the text cell."""
    from openpyxl import load_workbook
    from leadscrew.excel import INPUTS, input_name
    from leadscrew.units import unit_system
    wb = load_workbook(path)
    (sheet, ref), = wb.defined_names[name].destinations
    ws = wb[sheet]
    cell = ws[ref.replace("$", "")]
    (usheet, uref), = wb.defined_names["units"].destinations
    units = unit_system(wb[usheet][uref.replace("$", "")].value)
    kind = {input_name(g, f): k for g, f, k, *_ in INPUTS}[name]
    if kind is None:
        return cell.value
    assert f"C{cell.row}*INDEX(unit_sizes" in str(cell.value)       # SI = display x unit
    shown = ws.cell(cell.row, 3).value
    return shown if kind in ("dn", "count", "ratio") else units.from_display(shown, kind)


def click_export(view, folder):
    view.exporter.folder.value = str(folder)
    view.exporter.button.click()
    assert view.exporter.error is None, view.exporter.error
    assert view.exporter.path.exists()
    assert "wrote" in view.exporter.status.value
    return view.exporter.path

