"""Candidates side by side (leadscrew.compare): every check of each report in one table, the
differences marked; and its HTML in notebook 07's view."""

import math

import numpy as np
import pytest

from leadscrew.cases import example_cases, load_case
from leadscrew.compare import compare_reports
from leadscrew.data import data_dir
from leadscrew.selection import screen
from leadscrew.units import unit_system

CASES = data_dir() / "cases"


@pytest.fixture(scope="module")
def thk():
    sel = screen(load_case(CASES / "thk_transfer.toml").axis())
    return sel, [int(i) for i in sel.order()]


def test_every_check_of_each_report_with_its_own_numbers(thk):
    sel, order = thk
    reports = [sel.report(i) for i in order[:3]]
    cmp = compare_reports(reports, units="metric")
    us = unit_system("metric")
    keys = [c.key for c in reports[0].checks]
    assert [r.key for r in cmp.rows] == keys
    for k, rep in enumerate(reports):
        for c in rep.checks:
            cell = cmp.row(c.key).cells[k]
            assert cmp.row(c.key).name == c.name
            assert cell.value == pytest.approx(us.to_display(c.value, c.kind))
            if c.limit is None:
                assert cell.limit is None and cell.margin is None
            else:
                assert cell.limit == pytest.approx(us.to_display(c.limit, c.kind))
                assert cell.margin == pytest.approx(c.margin) and cell.passed == c.passed
            assert cell.governing == (c.key == rep.governing.key)
    assert [c.title for c in cmp.candidates] == [r.name for r in reports]
    assert [c.governing for c in cmp.candidates] == [r.governing.name for r in reports]
    # each candidate has exactly one governing check
    for k in range(3):
        assert sum(r.cells[k].governing for r in cmp.rows if r.cells[k]) == 1


def test_the_best_margin_of_each_row_is_marked_and_equal_margins_are_not(thk):
    sel, order = thk
    cmp = compare_reports([sel.report(i) for i in order[:3]])
    res = cmp.row("resolution")           # WTF2040-2: 40 mm lead, 0 %; both R25s: +37.5 %
    assert res.best == (1, 2) and res.governs == (0,)
    for row in cmp.rows:
        margins = [c.margin for c in row.cells if c is not None and c.margin is not None]
        if max(margins) - min(margins) < 5e-4:
            assert row.best == ()
        else:
            assert row.best and all(row.cells[k].margin == max(margins) for k in row.best)
    # the same report twice: nothing differs, titles stay apart
    same = compare_reports([sel.report(order[0])] * 2)
    assert all(r.best == () and not r.verdicts_differ for r in same.rows)
    assert [c.title for c in same.candidates] == ["THK WTF2040-2", "THK WTF2040-2 (2)"]


def test_rows_where_the_verdicts_differ_are_flagged(thk):
    sel, order = thk
    failing = next(i for i in order if not sel.passed[i])
    cmp = compare_reports([sel.report(order[0]), sel.report(failing)])
    assert not cmp.candidates[1].passed and cmp.candidates[0].passed
    differ = {r.key for r in cmp.differing}
    rep = sel.report(failing)
    assert differ == {c.key for c in rep.checks if c.passed is False}
    assert differ and all(cmp.row(k).verdicts_differ for k in differ)
    frame = cmp.to_frame()
    assert list(frame.index[frame[("", "verdicts differ")]]) == [cmp.row(k).name for k in
                                                                  [r.key for r in cmp.rows
                                                                   if r.key in differ]]


def test_a_ball_screw_against_a_thread_leaves_the_other_kinds_checks_empty():
    sel = screen(load_case(CASES / "article_acme.toml").axis())
    order = [int(i) for i in sel.order()]
    ball = next((i for i in order if sel.screws[sel.screw_index[i]].kind == "ball"), None)
    thread = next((i for i in order if sel.screws[sel.screw_index[i]].kind != "ball"), None)
    if ball is None or thread is None:
        pytest.skip("the case screens one kind only")
    cmp = compare_reports([sel.report(ball), sel.report(thread)], units="inch")
    assert cmp.row("dn_limit").cells[1] is None and cmp.row("dn_limit").cells[0] is not None
    assert cmp.row("nut_rating").cells[0] is None
    assert not cmp.row("dn_limit").verdicts_differ      # an absent check is no verdict
    assert cmp.row("buckling").unit == "lbf"


def test_the_view_renders_the_comparison_of_two_or_three_picks():
    from leadscrew import views
    v = views.SizingView(case=next(p for p in example_cases() if p.name == "thk_transfer.toml"))
    sel, order = v.result["selection"], [int(i) for i in v.result["order"]]
    # the view starts comparing ranks 1 and 2
    assert v.compare_picks() == order[:2]
    html = v.compare_table.value
    assert "THK WTF2040-2" in html and "HIWIN R25-25K2-FSCDIN" in html
    assert " best'>" in html and "▲" in html and "governing" in html
    v.compare_choices[2].value = order[3]
    assert v.compare_picks() == order[:2] + [order[3]]
    cmp = v.comparison()
    assert [c.title for c in cmp.candidates][2] == \
        f"4. {sel.screws[sel.screw_index[order[3]]].designation}"
    # the picks stay through an input change, and a failing candidate flags its rows
    failing = next(i for i in order if not sel.passed[i])
    v.compare_choices[1].value = failing
    assert "verdicts differ" in v.compare_table.value
    v.controls["dwell"].value = 3.0
    assert v.compare_picks() == [order[0], failing, order[3]]
    # one pick only: a hint, no table
    v.compare_choices[1].value = -1
    v.compare_choices[2].value = -1
    assert "<table" not in v.compare_table.value and "two or three" in v.compare_table.value
    # the numbers as the projector shows them: 3-4 significant figures, thousands grouped
    v.compare_choices[1].value = order[1]
    assert "15,470" in v.compare_table.value          # 15,471.5 N column buckling limit
    life = v.comparison().row("life").cells[0].value
    assert views.sig4(life) in v.compare_table.value
    assert views.sig4(170_285.28) == "170,300" and views.sig4(1_662_942.0) == "1.663e6"
    assert views.sig4(2182.1) == "2,182" and views.sig4(24.696) == "24.7"
    assert not math.isnan(cmp.candidates[0].margin)
    assert np.isfinite(sel.governing_margin[order[0]])


def test_a_pass_below_the_minimum_margin_is_not_a_pass_side_by_side(thk):
    """The side-by-side judges the minimum margin as the ranking does: a candidate whose
    checks all pass, by less than the margin asked for, is 'below the minimum margin', not
    PASS (it showed PASS where the ranking said it fails; issue 21)."""
    from leadscrew import views
    sel, _ = thk
    passing = [int(i) for i in sel.order() if sel.passed[i]][:2]
    reps = [sel.report(i) for i in passing]
    low = min(float(r.governing.margin) for r in reps)
    plain = compare_reports(reps)
    assert [c.verdict for c in plain.candidates] == ["PASS", "PASS"]
    strict = compare_reports(reps, min_margin=low + 0.01)
    below = [c for c in strict.candidates if c.below_minimum]
    assert below and all(not c.passed and c.verdict == "below the minimum margin" for c in below)
    assert [c.below_minimum for c in strict.candidates] == \
        [float(r.governing.margin) < low + 0.01 for r in reps]
    html = views.tables.render_comparison(strict)
    assert "below the minimum margin, governing" in html
