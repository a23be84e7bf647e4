"""The declaration's evaluations in numbers (leadscrew.evaluations): one design in floats
(Report) and every candidate of a screen in numpy arrays (Candidates), with the compact
candidate values (CandidateValues) and the blocks a large screen is cut in (grid_blocks)."""

from dataclasses import replace

import numpy as np
import pytest

from leadscrew.cases import example_cases, load_case
from leadscrew.evaluations import Candidates, CandidateValues, Report, grid_blocks
from leadscrew.margins import margin
from leadscrew.model import CHECK_DECLARATIONS, declare
from leadscrew.motion import phases
from leadscrew.sizing import declared_check

KEYS = tuple(key for key, _, _ in CHECK_DECLARATIONS)


def axis_case(stem):
    return load_case(next(p for p in example_cases() if p.stem == stem)).axis()


def evaluated(ax, cls, *args):
    design = ax.design
    ev = cls(design, phases(design.axis, design.profile, design.screw.lead), *args)
    declare(ev)
    return ev


@pytest.mark.parametrize("stem", ["thk_transfer", "vertical_axis", "article_acme"])
def test_a_report_evaluation_orders_its_checks_as_declared(stem):
    """Report keeps the checks in the order of CHECK_DECLARATIONS, whatever order declare()
    evaluates them in, each a Check whose margin is margins.margin of its value and limit."""
    ev = evaluated(axis_case(stem), Report, declared_check)
    ordered = [c.key for c in ev.ordered_checks]
    assert ordered == sorted(ordered, key=KEYS.index)
    for c in ev.ordered_checks:
        if c.limit is not None:
            assert c.margin == margin(c.value, c.limit, c.sense)
    assert ev.drive_result is not None                  # every example axis has a motor


@pytest.mark.parametrize("stem", ["thk_transfer", "vertical_axis", "article_acme", "teaching"])
def test_one_candidate_of_the_design_itself_has_the_reports_margins_and_quantities(stem):
    """The array evaluation of a grid of one (the axis's own screw and mounting) gives the
    float evaluation's numbers: two evaluations of one declaration."""
    ax = axis_case(stem)
    inst = ax.installation
    report = evaluated(ax, Report, declared_check)
    grid = evaluated(ax, Candidates, [ax.screw], [(inst.buckling_supports, inst.speed_supports)],
                     [(inst.buckling_length, inst.speed_span)], KEYS)
    assert grid.shape == (1, 1) and grid.n == 1
    table = grid.margins()
    for c in report.ordered_checks:
        if c.limit is None:
            continue
        assert table[0, KEYS.index(c.key)] == pytest.approx(c.margin, rel=1e-12, abs=1e-12)
    for key, (value, _, _) in report.quantities.items():
        if isinstance(value, float) and key in grid.values:
            assert float(np.ravel(grid.values[key])[0]) == pytest.approx(value, rel=1e-12), key


def test_candidates_vary_by_screw_in_rows_and_by_mounting_in_columns():
    """Two screws × (one support pair × two spans): candidate (i·P + j)·S + k. The buckling
    load of a screw depends on its root and its span: it falls as 1/L² along a row."""
    ax = axis_case("thk_transfer")
    inst = ax.installation
    other = replace(ax.screw, root_diameter=0.8 * ax.screw.root_diameter)
    grid = evaluated(ax, Candidates, [ax.screw, other],
                     [(inst.buckling_supports, inst.speed_supports)],
                     [(0.5, 0.6), (1.0, 1.1)], KEYS)
    assert grid.shape == (2, 2) and grid.n == 4
    P = np.asarray(grid.values["buckling_load"]).reshape(2, 2)
    assert P[0, 0] / P[0, 1] == pytest.approx((1.0 / 0.5) ** 2, rel=1e-12)   # Euler: 1/L²
    assert P[0, 0] / P[1, 0] == pytest.approx(1 / 0.8 ** 4, rel=1e-12)       # d_r⁴
    assert grid.margins().shape == (4, len(KEYS))


def test_a_check_of_no_candidate_is_nan_and_a_check_not_asked_for_is_left_out():
    ax = axis_case("thk_transfer")                       # a ball screw: no nut pressure
    inst = ax.installation
    grid = evaluated(ax, Candidates, [ax.screw], [(inst.buckling_supports, inst.speed_supports)],
                     [(inst.buckling_length, inst.speed_span)], ("buckling", "nut_pressure"))
    table = grid.margins()
    assert table.shape == (1, 2) and np.isfinite(table[0, 0]) and np.isnan(table[0, 1])
    assert set(grid.checked) == {"buckling"}


def test_candidate_values_are_kept_compact_and_given_out_per_candidate():
    """A float is every candidate's; (screws, 1) a screw's; (1, mountings) a mounting's."""
    v = CandidateValues((2, 3))
    dict.__setitem__(v, "same", 5.0)
    dict.__setitem__(v, "screw", np.array([[1.0], [2.0]]))
    dict.__setitem__(v, "mounting", np.array([[10.0, 20.0, 30.0]]))
    assert v.at("screw", [0, 2, 3, 5]).tolist() == [1.0, 1.0, 2.0, 2.0]
    assert v.at("mounting", [0, 4]).tolist() == [10.0, 20.0]
    assert v.at("same", [1, 2]).tolist() == [5.0, 5.0]
    table = v.table(["screw", "mounting", "missing"])
    assert table.shape == (6, 3)
    assert table[:, 0].tolist() == [1, 1, 1, 2, 2, 2]
    assert table[:, 1].tolist() == [10, 20, 30, 10, 20, 30]
    assert np.isnan(table[:, 2]).all()
    assert v["screw"].tolist() == [1, 1, 1, 2, 2, 2] and v["same"] == 5.0
    assert v.get("absent", "none") == "none"


def test_blocks_put_back_together_are_the_grid():
    """Each block's values taken into the grid's: a screw's value lands in its row, a
    mounting's in its column; a quantity some block lacks is NaN there (finish)."""
    shape = (3, 2)
    blocks = grid_blocks(*shape, chunk=2)              # one screw (row) per block
    assert blocks == [(slice(i, i + 1), slice(0, 2)) for i in range(3)]
    whole = CandidateValues(shape)
    for k, (rows, cols) in enumerate(blocks):
        part = CandidateValues((1, 2))
        dict.__setitem__(part, "per_screw", np.array([[float(rows.start)]]))
        dict.__setitem__(part, "per_mounting", np.array([[7.0, 8.0]]))
        if k != 1:
            dict.__setitem__(part, "sometimes", np.array([[1.0, 1.0]]))
        whole.take(k, (rows, cols), part)
    whole.finish(blocks)
    assert whole["per_screw"].tolist() == [0, 0, 1, 1, 2, 2]
    assert whole["per_mounting"].tolist() == [7, 8, 7, 8, 7, 8]
    assert np.isnan(whole["sometimes"]).tolist() == [False, False, True, True, False, False]


# moved from tests/test_selection.py: grid_blocks is this module's
def test_the_grid_blocks_cover_every_candidate_once():
    for n_screws, n_mountings, chunk in ((5, 7, None), (5, 7, 35), (5, 7, 14), (5, 7, 15),
                                         (5, 7, 3), (5, 7, 1), (1, 10, 4), (3, 1, 2)):
        seen = np.zeros((n_screws, n_mountings), int)
        blocks = grid_blocks(n_screws, n_mountings, chunk)
        for rows, cols in blocks:
            assert chunk is None or seen[rows, cols].size <= chunk
            seen[rows, cols] += 1
        assert (seen == 1).all(), (n_screws, n_mountings, chunk)
        assert len(blocks) == 1 or chunk is not None
